// SPDX-License-Identifier: MIT
#pragma once
// Shared by the loader tests: a refusal must be a util::Error that names the file and says why.
#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>
#include <string>

#include "app/io/VolumeLoader.h"
#include "core/util/Error.h"

namespace tessera::loaders {

// Loads p with `load` (default: loadVolumeFile) and expects a refusal naming p and containing part.
template <typename Load>
void expectRefused(const std::filesystem::path& p, const std::string& part, Load load) {
  try {
    load(p);
    ADD_FAILURE() << "accepted " << p;
  } catch (const util::Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(p.string()), std::string::npos) << what;
    EXPECT_NE(what.find(part), std::string::npos) << "'" << part << "' not in: " << what;
    std::cout << "[ refused  ] " << what << "\n";
  }
}

inline void expectRefused(const std::filesystem::path& p, const std::string& part) {
  expectRefused(p, part, [](const std::filesystem::path& q) { return loadVolumeFile(q); });
}

}  // namespace tessera::loaders
