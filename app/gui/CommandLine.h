// SPDX-License-Identifier: MIT
#pragma once
// The parts of tessera's command line that must be read before the QApplication exists.
#include <QString>

#include <optional>

namespace tessera::gui {

// Qt's X11 platform reads "-session" / "--session NAME" as X session management (and drops them), so the
// documented `tessera --session FILE` would silently do nothing. Takes our --session FILE,
// --session=FILE and -session FILE out of argv (argc shrinks) and returns FILE; none: nullopt.
// Arguments after "--" are file names and are left alone. A --session without a value is left for the
// parser, which reports it.
std::optional<QString> takeSessionArgument(int& argc, char** argv);

}  // namespace tessera::gui
