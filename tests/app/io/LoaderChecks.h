// SPDX-License-Identifier: MIT
#pragma once
// Shared by the loader tests: a refusal must be a util::Error that names the file and says why.
#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>
#include <unistd.h>
#include <string>

#include "app/io/VolumeLoader.h"
#include "core/util/Error.h"

namespace tessera::loaders {

// A fixture with a fresh temporary folder per test (removed afterwards).
class LoaderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("tessera-loader-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
};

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
