// SPDX-License-Identifier: MIT
// gzip NRRD (app/io/NrrdGzipReader.cpp): the real lung CT of ../shared/data, round trips of written
// files in both byte orders, and every way the compressed data can be wrong.
#include <gtest/gtest.h>
#include <zlib.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "app/io/VolumeLoader.h"
#include "tests/app/io/LoaderChecks.h"
#include "core/io/NrrdVolumeIO.h"
#include "core/util/Error.h"
#include "core/volume/Fixtures.h"

namespace tessera::loaders {
namespace {

namespace fs = std::filesystem;

std::string gzip(const std::string& data) {
  z_stream z{};
  EXPECT_EQ(deflateInit2(&z, 6, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY), Z_OK);  // 15 + 16: gzip wrapper
  std::string out(deflateBound(&z, uLong(data.size())) + 32, '\0');
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(data.data()));
  z.avail_in = uInt(data.size());
  z.next_out = reinterpret_cast<Bytef*>(out.data());
  z.avail_out = uInt(out.size());
  EXPECT_EQ(deflate(&z, Z_FINISH), Z_STREAM_END);
  out.resize(z.total_out);
  deflateEnd(&z);
  return out;
}

class NrrdGzip : public LoaderTest {
 protected:
  void SetUp() override {
    LoaderTest::SetUp();
    volume::FixtureSpec s;
    s.name = "marschner-lobb";
    s.dims = {13, 11, 7};
    s.type = volume::VoxelType::Int16;
    s.spacing = {0.5, 0.75, 2.0};
    vol_ = volume::makeFixture(s);
  }
  // A gzip NRRD of vol_: the header of core's writer with the encoding changed and the voxels
  // compressed (big endian on request); `mangle` may edit the compressed bytes.
  fs::path writeGzip(const std::string& name, bool bigEndian = false,
                     const std::function<void(std::string&)>& mangle = {}, const std::string& encoding = "gzip") {
    const fs::path raw = dir_ / "plain.nrrd";
    io::writeNrrd(raw, vol_);
    std::ifstream in(raw, std::ios::binary);
    std::stringstream all;
    all << in.rdbuf();
    const std::string text = all.str();
    const std::size_t end = text.find("\n\n") + 2;
    std::string header = text.substr(0, end), voxels = text.substr(end);
    header.replace(header.find("encoding: raw"), 13, "encoding: " + encoding);
    if (bigEndian) {
      header.replace(header.find("endian: little"), 14, "endian: big");
      for (std::size_t i = 0; i + 1 < voxels.size(); i += 2) std::swap(voxels[i], voxels[i + 1]);
    }
    std::string packed = gzip(voxels);
    if (mangle) mangle(packed);
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << header << packed;
    return p;
  }

  void expectRefused(const fs::path& p, const std::string& part) {
    loaders::expectRefused(p, part, [](const fs::path& q) { return readNrrdAnyEncoding(q); });
  }

  volume::Volume vol_;
};

bool sameVoxels(const volume::Volume& a, const volume::Volume& b) {
  return a.dims() == b.dims() && a.type() == b.type() && a.byteSize() == b.byteSize() &&
         std::equal(a.bytes(), a.bytes() + a.byteSize(), b.bytes());
}

TEST_F(NrrdGzip, RoundTripBothByteOrders) {
  for (bool big : {false, true}) {
    const volume::Volume back = readNrrdAnyEncoding(writeGzip(big ? "big.nrrd" : "little.nrrd", big));
    EXPECT_TRUE(sameVoxels(back, vol_)) << (big ? "big endian" : "little endian");
    EXPECT_EQ(back.geometry().spacing, vol_.geometry().spacing);
    EXPECT_EQ(back.minValue(), vol_.minValue());
    EXPECT_EQ(back.maxValue(), vol_.maxValue());
  }
  const LoadedVolume l = loadVolumeFile(writeGzip("a.nrrd"));
  EXPECT_EQ(l.format, "nrrd (gzip)");
  io::writeNrrd(dir_ / "raw.nrrd", vol_);
  EXPECT_EQ(loadVolumeFile(dir_ / "raw.nrrd").format, "nrrd (raw)");
}

TEST_F(NrrdGzip, ProgressIsMonotoneEndsAtOneAndCancels) {
  const fs::path p = writeGzip("p.nrrd");
  std::vector<double> seen;
  readNrrdAnyEncoding(p, [&](double f) {
    seen.push_back(f);
    return true;
  });
  ASSERT_FALSE(seen.empty());
  EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
  EXPECT_DOUBLE_EQ(seen.back(), 1.0);
  try {
    readNrrdAnyEncoding(p, [](double) { return false; });
    ADD_FAILURE() << "a cancelled load returned a volume";
  } catch (const util::Error& e) {
    EXPECT_NE(std::string(e.what()).find("cancelled"), std::string::npos) << e.what();
  }
}

TEST_F(NrrdGzip, BrokenDataAreRefusedNamingTheFile) {
  expectRefused(writeGzip("truncated.nrrd", false, [](std::string& d) { d.resize(d.size() / 2); }), "ends early");
  expectRefused(writeGzip("corrupt.nrrd", false, [](std::string& d) { for (std::size_t i = 20; i < 60; ++i) d[i] = char(0x5a); }),
                "corrupt");
  expectRefused(writeGzip("bzip2.nrrd", false, {}, "bzip2"), "encoding 'bzip2' is not supported");
  // More voxels in the stream than the header's sizes: the header says 13x11x6 for 13x11x7 of data.
  const fs::path more = writeGzip("more.nrrd");
  {
    std::ifstream in(more, std::ios::binary);
    std::stringstream all;
    all << in.rdbuf();
    std::string text = all.str();
    text.replace(text.find("sizes: 13 11 7"), 14, "sizes: 13 11 6");
    std::ofstream(more, std::ios::binary) << text;
  }
  expectRefused(more, "too many");
  expectRefused(dir_ / "missing.nrrd", "missing.nrrd");
}

// The real gzip NRRD of the shared data: pyradiomics' lung CT, 512x512x48 int16 HU, 0.570 mm pixels,
// 5 mm slices, LPS.
TEST(NrrdGzipSharedData, LungCtLoadsWithItsGeometryAndHuRange) {
  const fs::path p = fs::path(TESSERA_SHARED_DATA_DIR) / "ct-lung-nrrd" / "lung1_image.nrrd";
  ASSERT_TRUE(fs::exists(p)) << p << " is missing: the shared test data (../shared/data) must be present";
  const LoadedVolume l = loadVolumeFile(p);
  const volume::Volume& v = *l.volume;
  EXPECT_EQ(l.format, "nrrd (gzip)");
  EXPECT_EQ(v.dims(), glm::ivec3(512, 512, 48));
  EXPECT_EQ(v.type(), volume::VoxelType::Int16);
  EXPECT_NEAR(v.geometry().spacing.x, 0.570, 0.001);
  EXPECT_NEAR(v.geometry().spacing.y, 0.570, 0.001);
  EXPECT_NEAR(v.geometry().spacing.z, 5.0, 0.001);
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(std::abs(v.geometry().direction[a][a]), 1.0, 1e-6);
  EXPECT_LT(v.minValue(), -900.0) << "air";
  EXPECT_GT(v.maxValue(), 300.0) << "bone";
  EXPECT_GE(v.minValue(), -3024.0);
  EXPECT_LE(v.maxValue(), 4095.0);
}

}  // namespace
}  // namespace tessera::loaders
