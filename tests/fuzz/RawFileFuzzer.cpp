// SPDX-License-Identifier: MIT
// Fuzz target "raw": loaders::readRawFile (app/io/VolumeLoader.h) with a RawSpec taken from the
// input's first bytes (RawSpecPrefix.h) and the rest as the file. Besides soundness (FuzzChecks.h) an
// accepted volume must hold the file's values: voxel i is the i-th value after the offset, in the
// spec's byte order, converted to the engine type the raw type maps to.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

#include "app/io/VolumeLoader.h"
#include "tests/fuzz/FuzzChecks.h"
#include "tests/fuzz/RawSpecPrefix.h"
#include "tests/fuzz/ScratchFolder.h"

using namespace tessera;

namespace {

template <typename T>
T load(const std::uint8_t* p, bool bigEndian) {
  std::uint8_t b[sizeof(T)];
  std::memcpy(b, p, sizeof(T));
  if (bigEndian) std::reverse(b, b + sizeof(T));  // the fuzzers run on little-endian hosts
  T v;
  std::memcpy(&v, b, sizeof(T));
  return v;
}

// The file's value at p as the engine type stores it (float targets rounded to float first).
double fileValue(const std::string& type, const std::uint8_t* p, bool bigEndian) {
  if (type == "u8") return p[0];
  if (type == "i8") return std::int8_t(p[0]);
  if (type == "u16") return load<std::uint16_t>(p, bigEndian);
  if (type == "i16") return load<std::int16_t>(p, bigEndian);
  if (type == "u32") return float(load<std::uint32_t>(p, bigEndian));
  if (type == "i32") return float(load<std::int32_t>(p, bigEndian));
  if (type == "f32") return load<float>(p, bigEndian);
  return float(load<double>(p, bigEndian));
}

bool same(double a, double b) {
  return a == b || (std::isnan(a) && std::isnan(b));
}

void checkValues(const volume::Volume& v, const loaders::RawSpec& spec, const std::uint8_t* file,
                 std::size_t fileSize) {
  const std::size_t size = loaders::rawTypeInfo(spec.type, "fuzz").size;
  fuzz::check(fileSize == spec.headerOffset + v.voxelCount() * size,
              "readRawFile accepted a file whose size is not offset + voxels x type size");
  const std::uint8_t* p = file + spec.headerOffset;
  const glm::ivec3 d = v.dims();
  for (int k = 0; k < d.z; ++k)
    for (int j = 0; j < d.y; ++j)
      for (int i = 0; i < d.x; ++i, p += size)
        fuzz::check(same(v.value(i, j, k), fileValue(spec.type, p, spec.bigEndian)),
                    "readRawFile: voxel (" + std::to_string(i) + ", " + std::to_string(j) + ", " +
                        std::to_string(k) + ") is not the file's value (type " + spec.type + ")");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < fuzz::kRawSpecBytes) return 0;
  const loaders::RawSpec spec = fuzz::rawSpecFromPrefix(data);
  const std::uint8_t* file = data + fuzz::kRawSpecBytes;
  const std::filesystem::path input =
      fuzz::ScratchFolder::get().write("input.raw", file, size - fuzz::kRawSpecBytes);
  fuzz::refusalsAllowed([&] {
    const volume::Volume v = loaders::readRawFile(input, spec, fuzz::checkedProgress("readRawFile"));
    fuzz::checkVolume(v, "readRawFile");
    fuzz::check(v.dims() == spec.dims, "readRawFile: the volume's dims are not the spec's");
    fuzz::check(v.type() == loaders::rawTypeInfo(spec.type, "fuzz").target,
                "readRawFile: the wrong engine type");
    fuzz::check(v.geometry().spacing == spec.spacing && v.geometry().origin == spec.origin,
                "readRawFile: spacing or origin differ from the spec's");
    checkValues(v, spec, file, size - fuzz::kRawSpecBytes);
  });
  return 0;
}
