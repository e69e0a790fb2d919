// SPDX-License-Identifier: MIT
// Raw files of every offered voxel type and both byte orders (app/io/RawReader.cpp), the exact-size
// rule, progress and cancel.
#include <gtest/gtest.h>

#include <bit>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <vector>

#include "app/io/VolumeLoader.h"
#include "tests/app/io/LoaderChecks.h"

namespace tessera::loaders {
namespace {

namespace fs = std::filesystem;

class RawFile : public LoaderTest {
 protected:
  // 4x3x2 voxels valued i * 7 - 50 (as T), after `header` bytes, in the given byte order.
  template <typename T>
  fs::path write(const std::string& name, bool big, std::size_t header = 0) {
    std::string bytes(header, 'H');
    for (int i = 0; i < 24; ++i) {
      const T v = T(i * 7 - 50);
      char b[sizeof(T)];
      std::memcpy(b, &v, sizeof(T));
      if (big != (std::endian::native == std::endian::big)) std::reverse(b, b + sizeof(T));
      bytes.append(b, sizeof(T));
    }
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << bytes;
    return p;
  }
  RawSpec spec(const std::string& type, bool big = false, std::uint64_t header = 0) {
    RawSpec s;
    s.dims = {4, 3, 2};
    s.type = type;
    s.bigEndian = big;
    s.headerOffset = header;
    s.spacing = {0.5, 0.5, 2.0};
    return s;
  }
  // S: how the engine stores T (floats round values beyond their 24-bit mantissa).
  template <typename T, typename S = T>
  void expectValues(const std::string& type) {
    for (bool big : {false, true}) {
      const volume::Volume v = readRawFile(write<T>(type + ".raw", big, 16), spec(type, big, 16));
      EXPECT_EQ(v.dims(), glm::ivec3(4, 3, 2));
      EXPECT_EQ(v.geometry().spacing, glm::dvec3(0.5, 0.5, 2.0));
      for (int i = 0; i < 24; ++i)
        ASSERT_EQ(v.value(i % 4, (i / 4) % 3, i / 12), double(S(T(i * 7 - 50)))) << type << (big ? " big" : " little");
    }
  }
};

TEST_F(RawFile, EveryTypeInBothByteOrders) {
  expectValues<std::uint8_t>("u8");
  expectValues<std::int8_t, std::int16_t>("i8");
  expectValues<std::uint16_t>("u16");
  expectValues<std::int16_t>("i16");
  expectValues<std::uint32_t, float>("u32");
  expectValues<std::int32_t, float>("i32");
  expectValues<float>("f32");
  expectValues<double, float>("f64");
  EXPECT_EQ(readRawFile(write<std::int8_t>("t.raw", false), spec("i8")).type(), volume::VoxelType::Int16);
  EXPECT_EQ(readRawFile(write<double>("d.raw", false), spec("f64")).type(), volume::VoxelType::Float32);
}

TEST_F(RawFile, SizeMustMatchExactly) {
  const auto load = [&](const std::string& type, std::uint64_t header) {
    return [this, type, header](const fs::path& p) { return readRawFile(p, spec(type, false, header)); };
  };
  const fs::path p = write<std::int32_t>("i32.raw", false, 8);
  expectRefused(p, "expected 96 bytes", load("i32", 0));            // header not declared
  expectRefused(p, "the file has 104 bytes", load("i32", 0));
  expectRefused(p, "expected 56 bytes", load("i16", 8));            // wrong type
  expectRefused(p, "unknown voxel type 'int'", load("int", 8));
  expectRefused(dir_ / "nope.raw", "file not found", load("u8", 0));
}

TEST_F(RawFile, ProgressAndCancel) {
  for (const std::string type : {"i16", "f64"}) {
    const fs::path p = type == "i16" ? write<std::int16_t>("p.raw", false) : write<double>("p.raw", false);
    std::vector<double> seen;
    readRawFile(p, spec(type), [&](double f) {
      seen.push_back(f);
      return true;
    });
    ASSERT_FALSE(seen.empty()) << type;
    EXPECT_DOUBLE_EQ(seen.back(), 1.0) << type;
    expectRefused(p, "cancelled", [&](const fs::path& q) { return readRawFile(q, spec(type), [](double) { return false; }); });
  }
}

}  // namespace
}  // namespace tessera::loaders

namespace tessera::loaders {
namespace {

// A 2 GiB file (sparse: zeros, with marked voxels at both ends) read in 16 MiB chunks: progress after
// each, and a cancel part-way stops the read there.
TEST_F(RawFile, TwoGigabyteFileReadsInChunksWithProgressAndCancels) {
  const fs::path p = dir_ / "big.raw";
  const std::uint64_t header = 64, voxels = std::uint64_t(1024) * 1024 * 1024;
  {
    std::ofstream out(p, std::ios::binary);
    const std::uint16_t first = 0x1234, last = 0xBEEF;
    out.seekp(std::streamoff(header));
    out.write(reinterpret_cast<const char*>(&first), 2);
    out.seekp(std::streamoff(header + 2 * voxels - 2));
    out.write(reinterpret_cast<const char*>(&last), 2);
  }
  ASSERT_EQ(fs::file_size(p), header + 2 * voxels);
  RawSpec s;
  s.dims = {1024, 1024, 1024};
  s.type = "u16";
  s.headerOffset = header;

  int calls = 0;
  double reached = 0.0;
  expectRefused(p, "cancelled", [&](const fs::path& q) {
    return readRawFile(q, s, [&](double f) {
      ++calls;
      reached = f;
      return f < 0.25;
    });
  });
  EXPECT_GE(reached, 0.25);
  EXPECT_LT(reached, 0.27);  // stopped at the first chunk past a quarter, not at the end
  EXPECT_GE(calls, 30);

  std::vector<double> seen;
  const volume::Volume v = readRawFile(p, s, [&](double f) {
    seen.push_back(f);
    return true;
  });
  EXPECT_GE(seen.size(), 128u);  // 2 GiB / 16 MiB
  EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
  EXPECT_EQ(seen.back(), 1.0);
  EXPECT_EQ(v.value(0, 0, 0), double(0x1234));
  EXPECT_EQ(v.value(1023, 1023, 1023), double(0xBEEF));
  EXPECT_EQ(v.value(512, 512, 512), 0.0);
  EXPECT_EQ(v.maxValue(), double(0xBEEF));
}

}  // namespace
}  // namespace tessera::loaders
