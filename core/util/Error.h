// SPDX-License-Identifier: MIT
#pragma once
// tessera::util::Error - the one exception type of the project.
//
// Thrown where bad input arrives (a file, a scene, a setting committed to the engine). It carries the
// context a person needs to act on it: which file (or "<scene>" / "<engine>"), where in it (an offset,
// a line or a JSON path) and a reason that says what was expected and what was found. what() is the
// whole message, ready to show in a dialog or on stderr.
#include <stdexcept>
#include <string>

namespace tessera::util {

class Error : public std::runtime_error {
 public:
  Error(std::string source, std::string where, std::string reason)
      : std::runtime_error(compose(source, where, reason)),
        source_(std::move(source)),
        where_(std::move(where)),
        reason_(std::move(reason)) {}
  explicit Error(std::string reason) : Error("", "", std::move(reason)) {}

  const std::string& source() const { return source_; }
  const std::string& where() const { return where_; }
  const std::string& reason() const { return reason_; }

 private:
  static std::string compose(const std::string& source, const std::string& where, const std::string& reason) {
    std::string m;
    for (const std::string* part : {&source, &where, &reason}) {
      if (part->empty()) continue;
      if (!m.empty()) m.append(": ");
      m.append(*part);
    }
    return m;
  }
  std::string source_, where_, reason_;
};

}  // namespace tessera::util
