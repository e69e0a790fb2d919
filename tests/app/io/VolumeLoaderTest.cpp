// SPDX-License-Identifier: MIT
// The loaders' one dispatcher: a file whose name tells nothing is read by its first bytes, raw files
// are refused without their dimensions, unknown files are refused naming the file and what Tessera
// reads, and every format of a scene goes to its reader (fixtures included).
#include "app/io/VolumeLoader.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <cstring>
#include <random>

#include "core/io/NrrdVolumeIO.h"
#include "core/util/Error.h"
#include "core/volume/Fixtures.h"

namespace tessera::loaders {
namespace {

namespace fs = std::filesystem;

class VolumeLoaderFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    std::random_device rd;
    dir_ = fs::temp_directory_path() / ("tessera-loader-test-" + std::to_string(rd()));
    fs::create_directories(dir_);
    volume::FixtureSpec spec;
    spec.name = "sphere";
    spec.dims = {12, 10, 8};
    sphere_ = volume::makeFixture(spec);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  fs::path dir_;
  volume::Volume sphere_;
};

std::string errorOf(const fs::path& p) {
  try {
    loadVolumeFile(p);
  } catch (const util::Error& e) {
    return e.what();
  }
  return "";
}

TEST_F(VolumeLoaderFiles, AFileWithoutATellingNameIsReadByItsFirstBytes) {
  io::writeNrrd(dir_ / "scan.nrrd", sphere_);
  fs::copy_file(dir_ / "scan.nrrd", dir_ / "scan-without-extension");
  const LoadedVolume named = loadVolumeFile(dir_ / "scan.nrrd");
  const LoadedVolume sniffed = loadVolumeFile(dir_ / "scan-without-extension");
  EXPECT_EQ(named.kind, io::VolumeFormat::Nrrd);
  EXPECT_EQ(sniffed.kind, io::VolumeFormat::Nrrd);
  EXPECT_EQ(sniffed.format, "nrrd (raw)");
  ASSERT_EQ(sniffed.volume->byteSize(), sphere_.byteSize());
  EXPECT_EQ(std::memcmp(sniffed.volume->bytes(), sphere_.bytes(), sphere_.byteSize()), 0);
}

TEST_F(VolumeLoaderFiles, RawAndUnknownFilesAreRefusedWithTheReason) {
  std::ofstream(dir_ / "voxels.raw", std::ios::binary) << std::string(960, '\0');
  std::ofstream(dir_ / "notes.txt") << "not a volume\n";
  const std::string raw = errorOf(dir_ / "voxels.raw"), text = errorOf(dir_ / "notes.txt");
  EXPECT_NE(raw.find("voxels.raw"), std::string::npos) << raw;
  EXPECT_NE(raw.find("need their dimensions"), std::string::npos) << raw;
  EXPECT_NE(text.find("notes.txt"), std::string::npos) << text;
  EXPECT_NE(text.find("unknown file type '.txt'"), std::string::npos) << text;
  EXPECT_NE(text.find("*.nii.gz"), std::string::npos) << text;
  EXPECT_NE(errorOf(dir_ / "missing.nrrd").find("no such file"), std::string::npos);
}

TEST_F(VolumeLoaderFiles, EverySceneFormatGoesToItsReader) {
  io::VolumeSource fixture;
  fixture.format = io::VolumeFormat::Fixture;
  fixture.fixture.name = "sphere";
  fixture.fixture.dims = {12, 10, 8};
  const LoadedVolume f = readVolumeSource(fixture);
  EXPECT_EQ(f.kind, io::VolumeFormat::Fixture);
  EXPECT_EQ(std::memcmp(f.volume->bytes(), sphere_.bytes(), sphere_.byteSize()), 0);
  io::writeNrrd(dir_ / "v.nrrd", sphere_);
  io::VolumeSource nrrd;
  nrrd.format = io::VolumeFormat::Nrrd;
  nrrd.path = dir_ / "v.nrrd";
  EXPECT_EQ(readVolumeSource(nrrd).kind, io::VolumeFormat::Nrrd);
}

}  // namespace
}  // namespace tessera::loaders
