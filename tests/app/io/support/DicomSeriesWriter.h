// SPDX-License-Identifier: MIT
#pragma once
// Writes synthetic DICOM series with GDCM for the loader tests: every geometry case (shuffled names,
// missing slices, tilt, oblique, two series, mixed sizes) and every transfer syntax, with voxel values
// the tests can predict: value(i, j, slice) = 10 * slice + (i + 2 * j) % 7 in stored units.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace tessera::loaders::testing {

struct SliceSpec {
  glm::dvec3 position{0.0};
  int value = 0;       // the slice's base value (10 * slice index by default)
  int columns = 16, rows = 12;
  std::string fileName;  // default: "slice-<n>.dcm"
  std::string imageType = "ORIGINAL\\PRIMARY\\AXIAL";
};

struct SeriesSpec {
  std::string seriesUid = "1.2.826.0.1.3680043.8.498.1";
  std::string description = "Synthetic";
  std::string modality = "CT";
  glm::dvec3 row{1.0, 0.0, 0.0}, column{0.0, 1.0, 0.0};
  glm::dvec2 pixelSpacing{0.5, 0.75};  // along a row, along a column
  double slope = 1.0, intercept = -1024.0;
  std::string transferSyntax = "1.2.840.10008.1.2.1";  // explicit VR little endian
  std::vector<SliceSpec> slices;
};

// Stored value of voxel (i, j) of a slice with base value v.
inline int storedValue(int v, int i, int j) { return v + (i + 2 * j) % 7 + 1100; }

// Slices at z = 0, dz, 2 dz, ... with value 10 * index.
std::vector<SliceSpec> evenSlices(int count, double dz, const glm::dvec3& start = glm::dvec3(0.0));

// Writes one file per slice into dir; returns the paths.
std::vector<std::filesystem::path> writeSeries(const std::filesystem::path& dir, const SeriesSpec& spec);

// Writes root/DICOMDIR listing `files` (paths below root) with GDCM's DICOMDIR generator.
void writeDicomDir(const std::filesystem::path& root, const std::vector<std::filesystem::path>& files);

}  // namespace tessera::loaders::testing
