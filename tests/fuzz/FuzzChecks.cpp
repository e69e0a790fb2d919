// SPDX-License-Identifier: MIT
#include "tests/fuzz/FuzzChecks.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>

#include "core/io/RawVolumeIO.h"

namespace tessera::fuzz {
namespace {

// Where checkVolume leaves the sum of the bytes it read, so that the reads are not optimised away.
volatile unsigned byteSum = 0;

bool finite(const glm::dvec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

}  // namespace

bool printRefusals() {
  static const bool print = [] {
    const char* v = std::getenv("TESSERA_FUZZ_PRINT_REFUSALS");
    return v && *v && std::string(v) != "0";
  }();
  return print;
}

void fail(const std::string& what) {
  std::fprintf(stderr, "\ntessera fuzz finding: %s\n", what.c_str());
  std::fflush(stderr);
  std::abort();
}

void checkVolume(const volume::Volume& v, const std::string& who) {
  const glm::ivec3 d = v.dims();
  check(d.x > 0 && d.y > 0 && d.z > 0, who + ": returned a volume with non-positive dimensions");
  const std::uint64_t voxels = std::uint64_t(d.x) * std::uint64_t(d.y) * std::uint64_t(d.z);
  check(voxels <= io::kMaxVoxels, who + ": returned more than 2^36 voxels");
  check(v.voxelCount() == voxels, who + ": voxelCount() disagrees with the dimensions");
  check(v.byteSize() == voxels * volume::voxelSize(v.type()),
        who + ": byteSize() is not voxels x voxel size");
  check(v.bytes() != nullptr, who + ": a volume without storage");
  // Read every byte: ASan reports a buffer shorter than byteSize() (a wrapped VTK array, say).
  const std::byte* bytes = v.bytes();
  unsigned sum = 0;
  for (std::size_t i = 0; i < v.byteSize(); ++i) sum += unsigned(bytes[i]);
  byteSum = sum;

  const volume::Geometry& g = v.geometry();
  for (int a = 0; a < 3; ++a)
    check(g.spacing[a] > 0.0 && std::isfinite(g.spacing[a]),
          who + ": spacing that is not positive and finite");
  check(finite(g.origin), who + ": a non-finite origin");
  check(finite(g.direction[0]) && finite(g.direction[1]) && finite(g.direction[2]),
        who + ": a non-finite direction matrix");
  const double det = glm::determinant(g.direction);
  check(std::isfinite(det) && det != 0.0, who + ": a singular direction matrix");
}

std::function<bool(double)> checkedProgress(const std::string& who) {
  auto last = std::make_shared<double>(0.0);
  return [who, last](double p) {
    check(p >= 0.0 && p <= 1.0, who + ": progress " + std::to_string(p) + " outside [0, 1]");
    check(p >= *last,
          who + ": progress went back from " + std::to_string(*last) + " to " + std::to_string(p));
    *last = p;
    return true;
  };
}

}  // namespace tessera::fuzz
