// SPDX-License-Identifier: MIT
#include "app/gui/CommandLine.h"

#include <string_view>

namespace tessera::gui {

std::optional<QString> takeSessionArgument(int& argc, char** argv) {
  std::optional<QString> file;
  int out = 1;
  bool filesOnly = false;
  for (int i = 1; i < argc; ++i) {
    const std::string_view a = argv[i];
    if (!filesOnly && a == "--") filesOnly = true;
    if (!filesOnly && (a == "--session" || a == "-session") && i + 1 < argc) {
      file = QString::fromLocal8Bit(argv[++i]);
      continue;
    }
    if (!filesOnly && a.substr(0, 10) == "--session=") {
      file = QString::fromLocal8Bit(argv[i] + 10);
      continue;
    }
    argv[out++] = argv[i];
  }
  argc = out;
  argv[argc] = nullptr;
  return file;
}

}  // namespace tessera::gui
