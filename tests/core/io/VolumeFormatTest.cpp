// SPDX-License-Identifier: MIT
// The registry of volume formats: names both ways, detection by name (any case), by folder and by the
// first bytes of files without a telling name, and the dialog filters it makes.
#include "core/io/VolumeFormat.h"

#include <gtest/gtest.h>

#include <sys/stat.h>

#include <fstream>
#include <random>

namespace tessera::io {
namespace {

namespace fs = std::filesystem;

class VolumeFormatFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    std::random_device rd;
    dir_ = fs::temp_directory_path() / ("tessera-format-test-" + std::to_string(rd()));
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  fs::path write(const std::string& name, const std::string& bytes) {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << bytes;
    return p;
  }
  fs::path dir_;
};

TEST(VolumeFormat, NamesBothWays) {
  for (const VolumeFormatInfo& f : volumeFormats()) {
    EXPECT_EQ(formatNamed(f.name), f.format) << f.name;
    EXPECT_EQ(formatName(f.format), f.name);
    EXPECT_EQ(&formatInfo(f.format), &f);
    EXPECT_FALSE(f.description.empty());
  }
  EXPECT_EQ(formatNamed("tiff"), std::nullopt);
  EXPECT_EQ(formatNamed("NRRD"), std::nullopt) << "scene words are lower case";
}

TEST(VolumeFormat, ByNameInAnyCase) {
  EXPECT_EQ(detectFormat("/nowhere/head.nrrd"), VolumeFormat::Nrrd);
  EXPECT_EQ(detectFormat("/nowhere/head.NHDR"), VolumeFormat::Nrrd);
  EXPECT_EQ(detectFormat("/nowhere/brain.Nii.Gz"), VolumeFormat::Nifti);
  EXPECT_EQ(detectFormat("/nowhere/brain.nii"), VolumeFormat::Nifti);
  EXPECT_EQ(detectFormat("/nowhere/x.mhd"), VolumeFormat::MetaImage);
  EXPECT_EQ(detectFormat("/nowhere/IM0001.DCM"), VolumeFormat::Dicom);
  EXPECT_EQ(detectFormat("/nowhere/DICOMDIR"), VolumeFormat::Dicom);
  EXPECT_EQ(detectFormat("/nowhere/v.raw"), VolumeFormat::Raw);
  EXPECT_EQ(detectFormat("/nowhere/notes.txt"), std::nullopt);
  EXPECT_EQ(detectFormat("/nowhere/archive.gz"), std::nullopt) << "only .nii.gz of the .gz names";
}

TEST_F(VolumeFormatFiles, FoldersAndFirstBytes) {
  EXPECT_EQ(detectFormat(dir_), VolumeFormat::Dicom);
  std::string dicom(128, '\0');
  dicom += "DICM";
  dicom += std::string(64, 'x');
  EXPECT_EQ(detectFormat(write("IM0001", dicom)), VolumeFormat::Dicom);
  EXPECT_EQ(detectFormat(write("scan", "NRRD0004\ntype: short\n")), VolumeFormat::Nrrd);
  std::string nifti(348, '\0');
  nifti[0] = char(92);
  nifti[1] = char(1);
  nifti.replace(344, 4, std::string("n+1\0", 4));
  EXPECT_EQ(detectFormat(write("brain", nifti)), VolumeFormat::Nifti);
  nifti.replace(344, 4, std::string("ni1\0", 4));
  EXPECT_EQ(detectFormat(write("pair", nifti)), VolumeFormat::Nifti);
  EXPECT_EQ(detectFormat(write("meta", "ObjectType = Image\nNDims = 3\n")), VolumeFormat::MetaImage);
  EXPECT_EQ(detectFormat(write("text", "hello, world\n")), std::nullopt);
  EXPECT_EQ(detectFormat(write("empty", "")), std::nullopt);
  EXPECT_EQ(detectFormat(write("short-dicom", std::string(100, '\0'))), std::nullopt);
  EXPECT_EQ(detectFormat(dir_ / "missing"), std::nullopt);
  // A FIFO is never opened (that would block): not a file to read.
  const fs::path fifo = dir_ / "pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(detectFormat(fifo), std::nullopt);
}

TEST(VolumeFormat, DialogFiltersHoldWhatOpensByNameAlone) {
  const std::string f = nameFilters();
  for (const char* pattern : {"*.nrrd", "*.nhdr", "*.nii", "*.nii.gz", "*.mha", "*.mhd", "*.dcm", "DICOMDIR"})
    EXPECT_NE(f.find(pattern), std::string::npos) << pattern;
  EXPECT_EQ(f.find("*.raw"), std::string::npos) << "raw files need their dimensions";
}

}  // namespace
}  // namespace tessera::io
