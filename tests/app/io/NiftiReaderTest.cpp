// SPDX-License-Identifier: MIT
// NIfTI (app/io/NiftiReader.cpp) on the scivis volumes of ../shared/data, and refusals of broken and
// non-NIfTI files naming the file.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "app/io/VolumeLoader.h"
#include "tests/app/io/LoaderChecks.h"
#include "core/util/Error.h"
#include "vtkImageData.h"
#include "vtkMatrix4x4.h"
#include "vtkNIFTIImageWriter.h"
#include "vtkSmartPointer.h"

namespace tessera::loaders {
namespace {

namespace fs = std::filesystem;

fs::path scivis(const std::string& name) {
  const fs::path p = fs::path(TESSERA_SHARED_DATA_DIR) / "scivis" / name;
  EXPECT_TRUE(fs::exists(p)) << p << " is missing: the shared test data (../shared/data) must be present";
  return p;
}

void expectScivis(const std::string& name, glm::ivec3 dims) {
  const LoadedVolume l = loadVolumeFile(scivis(name));
  ASSERT_TRUE(l.volume);
  const volume::Volume& v = *l.volume;
  EXPECT_EQ(l.format, "nifti");
  EXPECT_EQ(v.dims(), dims) << name;
  EXPECT_EQ(v.type(), volume::VoxelType::UInt8) << name;
  for (int a = 0; a < 3; ++a) {
    EXPECT_GT(v.geometry().spacing[a], 0.0) << name;
    EXPECT_NEAR(glm::length(v.geometry().direction[a]), 1.0, 1e-9) << name;
  }
  EXPECT_NEAR(std::abs(glm::determinant(v.geometry().direction)), 1.0, 1e-6) << name << ": orthonormal axes";
  EXPECT_LT(v.minValue(), v.maxValue()) << name << ": not a constant volume";
  EXPECT_LE(v.maxValue(), 255.0);
}

TEST(NiftiReader, SciVisVolumesLoadWithTheirSizes) {
  expectScivis("bonsai.nii.gz", {256, 256, 256});
  expectScivis("engine.nii.gz", {256, 256, 128});
  expectScivis("heptane.nii.gz", {302, 302, 302});
  expectScivis("fuel.nii.gz", {64, 33, 32});
}

// A file written with a known qform (RAS): the loaded geometry is the same placement in LPS (x and y
// negated), spacing from pixdim, and the voxel at index (i, j, k) where the qform puts it.
TEST(NiftiReader, QformBecomesLpsGeometry) {
  const fs::path p = fs::temp_directory_path() / ("tessera-qform-" + std::to_string(::getpid()) + ".nii");
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(6, 5, 4);
  image->SetSpacing(1.0, 2.0, 3.0);
  image->AllocateScalars(VTK_SHORT, 1);
  auto* voxels = static_cast<short*>(image->GetScalarPointer());
  for (vtkIdType i = 0; i < image->GetNumberOfPoints(); ++i) voxels[i] = short(i);
  // RAS: a 30 degree rotation about z and a translation.
  const double c = std::cos(glm::radians(30.0)), s = std::sin(glm::radians(30.0));
  auto q = vtkSmartPointer<vtkMatrix4x4>::New();
  const double m[16] = {c, -s, 0, 10, s, c, 0, -20, 0, 0, 1, 30, 0, 0, 0, 1};
  q->DeepCopy(m);
  auto writer = vtkSmartPointer<vtkNIFTIImageWriter>::New();
  writer->SetInputData(image);
  writer->SetQFormMatrix(q);
  writer->SetFileName(p.string().c_str());
  writer->Write();
  const volume::Volume v = readNifti(p);
  fs::remove(p);
  EXPECT_EQ(v.dims(), glm::ivec3(6, 5, 4));
  EXPECT_NEAR(v.geometry().spacing.y, 2.0, 1e-6);
  EXPECT_NEAR(v.geometry().spacing.z, 3.0, 1e-6);
  // Index (1, 2, 3) in RAS: R * (1, 4, 9) + t; in LPS: x and y negated.
  const glm::dvec3 ras(c * 1 - s * 4 + 10, s * 1 + c * 4 - 20, 9 + 30);
  const glm::dvec3 lps = v.geometry().indexToWorld(glm::dvec3(1, 2, 3));
  EXPECT_NEAR(lps.x, -ras.x, 1e-4);
  EXPECT_NEAR(lps.y, -ras.y, 1e-4);
  EXPECT_NEAR(lps.z, ras.z, 1e-4);
  EXPECT_EQ(v.value(1, 2, 3), double(1 + 6 * (2 + 5 * 3)));
}

using NiftiBroken = LoaderTest;

TEST_F(NiftiBroken, TruncatedAndForeignFilesAreRefused) {
  // The fuel volume cut to half: the header is intact, the voxels are not all there.
  std::ifstream in(scivis("fuel.nii.gz"), std::ios::binary);
  std::stringstream all;
  all << in.rdbuf();
  const std::string bytes = all.str();
  std::ofstream(dir_ / "cut.nii.gz", std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  expectRefused(dir_ / "cut.nii.gz", "could not be read completely");
  std::ofstream(dir_ / "text.nii", std::ios::binary) << "this is not a NIfTI header, just text\n";
  expectRefused(dir_ / "text.nii", "not a NIfTI-1 file");
  expectRefused(dir_ / "volume.xyz", "no such file");
  std::ofstream(dir_ / "volume.xyz", std::ios::binary) << std::string(200, 'x');
  expectRefused(dir_ / "volume.xyz", "unknown file type");
}

}  // namespace
}  // namespace tessera::loaders
