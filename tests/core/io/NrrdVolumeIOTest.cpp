// SPDX-License-Identifier: MIT
#include "core/io/NrrdVolumeIO.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "core/util/Error.h"

namespace tessera::io {
namespace {

namespace fs = std::filesystem;
using volume::Geometry;
using volume::Volume;
using volume::VoxelType;

class NrrdVolumeIO : public ::testing::Test {
 protected:
  void SetUp() override {
    std::random_device rd;
    dir_ = fs::temp_directory_path() /
           ("tessera-nrrd-test-" + std::to_string(rd()) + "-" + std::to_string(rd()));
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }

  fs::path file(const std::string& name) const { return dir_ / name; }

  fs::path write(const std::string& name, const std::string& bytes) const {
    const fs::path p = file(name);
    std::ofstream out(p, std::ios::binary);
    out.write(bytes.data(), std::streamsize(bytes.size()));
    return p;
  }

  // Reads p expecting util::Error whose message names the file and contains `part`.
  static void expectRefused(const fs::path& p, const std::string& part) {
    try {
      readNrrd(p);
      ADD_FAILURE() << p << " was accepted, expected an error containing: " << part;
    } catch (const util::Error& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(p.string()), std::string::npos) << "message does not name the file: " << what;
      EXPECT_NE(what.find(part), std::string::npos) << "expected '" << part << "' in: " << what;
    }
  }

  fs::path dir_;
};

std::string bytesOf(const std::vector<unsigned char>& v) {
  return std::string(v.begin(), v.end());
}

// A small test volume with an oblique orientation and a value pattern that uses the type's range.
Volume makeVolume(VoxelType type) {
  Geometry g;
  g.dims = {5, 4, 3};
  g.spacing = {0.5, 0.75, 2.5};
  g.origin = {-10.25, 3.0, 100.125};
  const double c = std::cos(0.3), s = std::sin(0.3);
  g.direction = glm::dmat3(glm::dvec3(c, s, 0.0), glm::dvec3(-s, c, 0.0), glm::dvec3(0.0, 0.0, 1.0));
  Volume v(type, g);
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < 5; ++i) {
        const int n = int(v.linearIndex(i, j, k));
        double value = n;
        switch (type) {
          case VoxelType::UInt8:
            value = (n * 37) % 256;
            break;
          case VoxelType::Int16:
            value = n == 0 ? -32768 : n == 59 ? 32767 : n * 1000 - 30000;
            break;
          case VoxelType::UInt16:
            value = (n * 3001) % 65536;
            break;
          case VoxelType::Float32:
            value = n * 0.37 - 5.5;
            break;
        }
        v.setValue(i, j, k, value);
      }
  v.updateRange();
  return v;
}

void expectSameVolume(const Volume& a, const Volume& b) {
  ASSERT_EQ(a.type(), b.type());
  ASSERT_EQ(a.dims(), b.dims());
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(a.geometry().spacing[i], b.geometry().spacing[i], 1e-12);
    EXPECT_NEAR(a.geometry().origin[i], b.geometry().origin[i], 1e-12);
    for (int j = 0; j < 3; ++j)
      EXPECT_NEAR(a.geometry().direction[i][j], b.geometry().direction[i][j], 1e-12);
  }
  ASSERT_EQ(a.byteSize(), b.byteSize());
  EXPECT_EQ(std::memcmp(a.bytes(), b.bytes(), a.byteSize()), 0);
  EXPECT_EQ(a.minValue(), b.minValue());
  EXPECT_EQ(a.maxValue(), b.maxValue());
}

TEST_F(NrrdVolumeIO, RoundTrip_everyVoxelType) {
  for (VoxelType t : {VoxelType::UInt8, VoxelType::Int16, VoxelType::UInt16, VoxelType::Float32}) {
    SCOPED_TRACE(std::string(volume::voxelTypeName(t)));
    const Volume v = makeVolume(t);
    const fs::path p = file("v.nrrd");
    writeNrrd(p, v);
    expectSameVolume(v, readNrrd(p));
  }
  // Axis-aligned geometry comes back bit for bit.
  Geometry g;
  g.dims = {3, 2, 2};
  g.spacing = {0.5703125, 0.1, 5.0};
  g.origin = {-146.0, -325.0, -777.49999999999977};
  Volume v(VoxelType::Int16, g);
  v.setValue(2, 1, 1, -1024);
  writeNrrd(file("a.nrrd"), v);
  const Volume back = readNrrd(file("a.nrrd"));
  EXPECT_EQ(back.geometry().spacing, g.spacing);
  EXPECT_EQ(back.geometry().origin, g.origin);
  EXPECT_EQ(back.geometry().direction, glm::dmat3(1.0));
  EXPECT_EQ(back.value(2, 1, 1), -1024.0);
  EXPECT_EQ(back.minValue(), -1024.0);
}

TEST_F(NrrdVolumeIO, RoundTrip_detachedHeader) {
  const Volume v = makeVolume(VoxelType::UInt16);
  const fs::path p = file("d.nhdr");
  writeNrrd(p, v, true);
  ASSERT_TRUE(fs::exists(file("d.raw")));
  EXPECT_EQ(fs::file_size(file("d.raw")), v.byteSize());
  std::ifstream in(p);
  const std::string header((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(header.find("data file: d.raw\n"), std::string::npos);
  expectSameVolume(v, readNrrd(p));
  EXPECT_THROW(writeNrrd(file("x.raw"), v, true), util::Error);
}

TEST_F(NrrdVolumeIO, Read_bigEndian) {
  std::string h = "NRRD0004\ntype: short\ndimension: 3\nsizes: 2 1 1\nendian: big\nencoding: raw\n\n";
  const fs::path p = write("be16.nrrd", h + bytesOf({0x01, 0x02, 0xFC, 0x00}));
  const Volume v = readNrrd(p);
  EXPECT_EQ(v.type(), VoxelType::Int16);
  EXPECT_EQ(v.value(0, 0, 0), 0x0102);
  EXPECT_EQ(v.value(1, 0, 0), -1024);

  h = "NRRD0005\ntype: float\ndimension: 3\nsizes: 1 1 2\nendian: big\nencoding: raw\n\n";
  const Volume f = readNrrd(write("bef.nrrd", h + bytesOf({0x3F, 0xC0, 0, 0, 0xC2, 0x28, 0, 0})));
  EXPECT_EQ(f.value(0, 0, 0), 1.5);
  EXPECT_EQ(f.value(0, 0, 1), -42.0);

  h = "NRRD0001\ntype: unsigned short\ndimension: 3\nsizes: 1 1 1\nendian: big\nencoding: raw\n\n";
  EXPECT_EQ(readNrrd(write("beu.nrrd", h + bytesOf({0xFF, 0x01}))).value(0, 0, 0), 0xFF01);
}

TEST_F(NrrdVolumeIO, Read_rasIsConvertedToLps) {
  const std::string h =
      "NRRD0004\n# comment\ntype: uchar\ndimension: 3\nspace: right-anterior-superior\nsizes: 2 2 2\n"
      "space directions: (1,0,0) (0,2,0) (0,0,3)\nspace origin: (10,20,30)\nkinds: domain domain domain\n"
      "encoding: raw\nmy key:=my value\n\n";
  const Volume v = readNrrd(write("ras.nrrd", h + std::string(8, '\x07')));
  const Geometry& g = v.geometry();
  EXPECT_EQ(g.spacing, glm::dvec3(1, 2, 3));
  EXPECT_EQ(g.direction[0], glm::dvec3(-1, 0, 0));
  EXPECT_EQ(g.direction[1], glm::dvec3(0, -1, 0));
  EXPECT_EQ(g.direction[2], glm::dvec3(0, 0, 1));
  EXPECT_EQ(g.origin, glm::dvec3(-10, -20, 30));
  // The same voxel lands at the same physical place, expressed in LPS.
  EXPECT_EQ(g.indexToWorld(glm::dvec3(1, 1, 1)), glm::dvec3(-11, -22, 33));
  EXPECT_EQ(v.value(1, 1, 1), 7.0);
}

TEST_F(NrrdVolumeIO, Read_spacingsAndSkips) {
  std::string h =
      "NRRD0003\r\ntype: uint8\r\ndimension: 3\r\nsizes: 2 1 1\r\nspacings: 0.5 2 3\r\nencoding: raw\r\n\r\n";
  Volume v = readNrrd(write("sp.nrrd", h + "\x01\x02"));
  EXPECT_EQ(v.geometry().spacing, glm::dvec3(0.5, 2, 3));
  EXPECT_EQ(v.geometry().direction, glm::dmat3(1.0));
  EXPECT_EQ(v.value(1, 0, 0), 2.0);

  h = "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 2 1 1\nencoding: raw\nline skip: 2\nbyte skip: 3\n\n";
  v = readNrrd(write("skip.nrrd", h + "first line\nsecond\nabc\x05\x06"));
  EXPECT_EQ(v.value(0, 0, 0), 5.0);
  EXPECT_EQ(v.value(1, 0, 0), 6.0);

  h = "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 2 1 1\nencoding: raw\nbyte skip: -1\n\n";
  v = readNrrd(write("end.nrrd", h + "whatever precedes\x08\x09"));
  EXPECT_EQ(v.value(0, 0, 0), 8.0);
  EXPECT_EQ(v.value(1, 0, 0), 9.0);

  // Detached, data file in a subfolder, relative to the header.
  fs::create_directories(file("sub"));
  write("sub/data.bin", "\x03\x04");
  h = "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 1 2 1\nencoding: raw\ndatafile: sub/data.bin\n";
  v = readNrrd(write("det.nhdr", h));
  EXPECT_EQ(v.value(0, 1, 0), 4.0);
}

const std::string kGood = "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 4 4 4\nencoding: raw\n\n";

TEST_F(NrrdVolumeIO, Broken_dataSize) {
  expectRefused(write("short.nrrd", kGood + std::string(63, 'x')),
                "expected " + std::to_string(kGood.size() + 64) + " bytes");
  expectRefused(write("short2.nrrd", kGood + std::string(63, 'x')),
                "the file has " + std::to_string(kGood.size() + 63));
  expectRefused(write("long.nrrd", kGood + std::string(65, 'x')), "64 voxels x 1 bytes");
  expectRefused(write("none.nrrd", kGood), "the file has " + std::to_string(kGood.size()) + " bytes");
  const std::string h16 =
      "NRRD0004\ntype: int16\ndimension: 3\nsizes: 4 4 4\nendian: little\nencoding: raw\n\n";
  expectRefused(write("short16.nrrd", h16 + std::string(64, 'x')), "64 voxels x 2 bytes");
  // A size claiming far more data than the file holds is refused before anything is allocated.
  expectRefused(
      write("huge.nrrd", "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 4096 4096 4096\nencoding: raw\n\nxx"),
      "expected");
  expectRefused(write("toohuge.nrrd",
                      "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 1000000 1000000 1000000\n"
                      "encoding: raw\n\nxx"),
                "exceeds the limit of 2^36 voxels");
  expectRefused(write("lineskip.nrrd",
                      "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 1 1 1\nencoding: raw\n"
                      "line skip: 5\n\nx\n"),
                "line skip");
}

TEST_F(NrrdVolumeIO, Broken_header) {
  expectRefused(write("magic.nrrd", "NRRX0004\n" + kGood.substr(9) + std::string(64, 'x')),
                "not a NRRD file");
  expectRefused(write("version.nrrd", "NRRD0009\n" + kGood.substr(9) + std::string(64, 'x')),
                "unsupported NRRD magic 'NRRD0009'");
  expectRefused(write("empty.nrrd", ""), "empty");
  expectRefused(file("missing.nrrd"), "file not found");
  expectRefused(dir_, "not a regular file");
  const auto withField = [&](const std::string& name, const std::string& from, const std::string& to) {
    std::string h = kGood;
    const auto at = h.find(from);
    EXPECT_NE(at, std::string::npos);
    h.replace(at, from.size(), to);
    return write(name, h + std::string(64, 'x'));
  };
  expectRefused(withField("type.nrrd", "type: uint8", "type: quaternion"), "unknown type 'quaternion'");
  expectRefused(withField("int8.nrrd", "type: uint8", "type: signed char"),
                "'signed char' (int8) is not supported");
  expectRefused(withField("double.nrrd", "type: uint8", "type: double"), "voxel type 'double'");
  expectRefused(withField("int32.nrrd", "type: uint8", "type: int"), "(int32) is not supported");
  expectRefused(withField("gzip.nrrd", "encoding: raw", "encoding: gzip"),
                "encoding 'gzip' is not supported by the core reader");
  expectRefused(withField("bz2.nrrd", "encoding: raw", "encoding: bz2"), "encoding 'bz2' is not supported");
  expectRefused(withField("ascii.nrrd", "encoding: raw", "encoding: ascii"),
                "encoding 'ascii' is not supported");
  expectRefused(withField("enc.nrrd", "encoding: raw", "encoding: magic"), "unknown encoding 'magic'");
  expectRefused(withField("dim2.nrrd", "dimension: 3\nsizes: 4 4 4", "dimension: 2\nsizes: 4 16"),
                "only 3-dimensional volumes are supported, this one has dimension 2");
  expectRefused(withField("dim4.nrrd", "dimension: 3", "dimension: 4"), "dimension 4");
  expectRefused(withField("sizes.nrrd", "sizes: 4 4 4", "sizes: 4 4"), "expected 3 sizes, found 2");
  expectRefused(withField("sizes0.nrrd", "sizes: 4 4 4", "sizes: 4 0 4"), "expected positive integers");
  expectRefused(withField("sizesx.nrrd", "sizes: 4 4 4", "sizes: 4 4 four"), "found 'four'");
  expectRefused(withField("nosizes.nrrd", "sizes: 4 4 4\n", ""), "no 'sizes' field");
  expectRefused(withField("notype.nrrd", "type: uint8\n", ""), "no 'type' field");
  expectRefused(withField("space.nrrd", "encoding: raw", "encoding: raw\nspace: scanner-xyz"),
                "space 'scanner-xyz' is not supported");
  expectRefused(withField("both.nrrd", "encoding: raw",
                          "encoding: raw\nspacings: 1 1 1\nspace directions: (1,0,0) (0,1,0) (0,0,1)"),
                "may not be given together");
  expectRefused(withField("dirs.nrrd", "encoding: raw", "encoding: raw\nspace directions: (1,0,0) (0,1,0)"),
                "expected 3 vectors");
  expectRefused(
      withField("dirs0.nrrd", "encoding: raw", "encoding: raw\nspace directions: (1,0,0) (0,0,0) (0,0,1)"),
      "finite and non-zero");
  expectRefused(
      withField("dirsp.nrrd", "encoding: raw", "encoding: raw\nspace directions: (1,0,0) (2,0,0) (0,0,1)"),
      "parallel");
  expectRefused(
      withField("dirsn.nrrd", "encoding: raw", "encoding: raw\nspace directions: (1,0,0) none (0,0,1)"),
      "no 'none'");
  expectRefused(
      withField("dirsb.nrrd", "encoding: raw", "encoding: raw\nspace directions: (1,0 (0,1,0) (0,0,1)"),
      "space directions");
  expectRefused(withField("origin.nrrd", "encoding: raw", "encoding: raw\nspace origin: (1,x,0)"),
                "'x' is not a number");
  expectRefused(withField("spacings.nrrd", "encoding: raw", "encoding: raw\nspacings: 1 nan 1"),
                "expected positive finite numbers");
  expectRefused(withField("dup.nrrd", "encoding: raw", "encoding: raw\ntype: uint8"),
                "field 'type' is given twice");
  expectRefused(withField("line.nrrd", "encoding: raw", "encoding: raw\nthis is not a field"),
                "expected 'field: value'");
  expectRefused(withField("list.nrrd", "encoding: raw", "encoding: raw\ndata file: LIST"), "multi-file");
  expectRefused(withField("pattern.nrrd", "encoding: raw", "encoding: raw\ndata file: s%03d.raw 1 10 1"),
                "multi-file");
  expectRefused(withField("nodata.nrrd", "encoding: raw", "encoding: raw\ndata file: nowhere.raw"),
                "file not found");
  expectRefused(withField("skip.nrrd", "encoding: raw", "encoding: raw\nbyte skip: -2"), "byte skip");
  const std::string h16 = "NRRD0004\ntype: int16\ndimension: 3\nsizes: 1 1 1\nencoding: raw\n\nxx";
  expectRefused(write("noendian.nrrd", h16), "no 'endian' field");
  expectRefused(write("endian.nrrd",
                      "NRRD0004\ntype: int16\ndimension: 3\nsizes: 1 1 1\nendian: middle\n"
                      "encoding: raw\n\nxx"),
                "expected 'little' or 'big'");
  // A detached header that ends with the file but names no data file.
  expectRefused(write("open.nhdr", "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 1 1 1\nencoding: raw\n"),
                "does not end with a blank line");
  // A header that never ends.
  std::string endless = "NRRD0004\n";
  while (endless.size() < (std::size_t(1) << 21)) endless += "# a comment line that goes on and on\n";
  expectRefused(write("endless.nrrd", endless), "within its first 1 MiB");
}

TEST_F(NrrdVolumeIO, Broken_garbageNeverCrashes) {
  std::mt19937 rng(99);
  std::uniform_int_distribution<int> byte(0, 255);
  std::string junk(4096, '\0');
  for (char& c : junk) c = char(byte(rng));
  expectRefused(write("junk.nrrd", junk), "not a NRRD file");
  expectRefused(write("junk2.nrrd", "NRRD0004\n" + junk), "line 2");

  // Mutations of a valid file: each either loads or is refused with util::Error naming the file.
  std::string good =
      "NRRD0004\ntype: int16\ndimension: 3\nspace: left-posterior-superior\nsizes: 3 2 2\n"
      "space directions: (0.5,0,0) (0,0.5,0) (0,0,2)\nendian: little\nencoding: raw\n"
      "space origin: (1,2,3)\n\n" +
      std::string(24, '\x11');
  std::uniform_int_distribution<std::size_t> at(0, good.size() - 1);
  const fs::path p = file("mutant.nrrd");
  int loaded = 0;
  for (int i = 0; i < 400; ++i) {
    std::string m = good;
    const int edits = 1 + i % 3;
    for (int e = 0; e < edits; ++e) {
      if (m.empty()) break;
      const std::size_t k = at(rng) % m.size();
      switch ((i + e) % 4) {
        case 0:
          m[k] = char(byte(rng));
          break;
        case 1:
          m.erase(k, 1);
          break;
        case 2:
          m.insert(k, 1, "0123456789 ,()-\n"[byte(rng) % 16]);
          break;
        case 3:
          m.resize(k);
          break;
      }
    }
    {
      std::ofstream out(p, std::ios::binary | std::ios::trunc);
      out.write(m.data(), std::streamsize(m.size()));
    }
    try {
      readNrrd(p);
      ++loaded;
    } catch (const util::Error& e) {
      EXPECT_NE(std::string(e.what()).find(p.string()), std::string::npos) << e.what();
    }
  }
  EXPECT_GT(loaded, 0);
}

TEST_F(NrrdVolumeIO, SharedData_gzipLungIsRefusedClearly) {
  const fs::path lung = fs::path(TESSERA_SHARED_DATA_DIR) / "ct-lung-nrrd" / "lung1_image.nrrd";
  ASSERT_TRUE(fs::exists(lung)) << "test data missing: " << lung << " (see ../shared/data/README.md)";
  try {
    readNrrd(lung);
    FAIL() << "a gzip NRRD was accepted by the core reader";
  } catch (const util::Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(lung.string()), std::string::npos) << what;
    EXPECT_NE(what.find("encoding 'gzip' is not supported by the core reader"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace tessera::io

namespace tessera::io {
namespace {

// A write reports progress, and a cancelled or failed one leaves the earlier file as it was and no
// partial file behind.
TEST_F(NrrdVolumeIO, Write_progressCancelAndNoPartialFile) {
  volume::Geometry g;
  g.dims = {256, 256, 160};  // 20 MiB of int16: two chunks
  volume::Volume big(volume::VoxelType::Int16, g);
  big.setValue(255, 255, 159, 77);
  const fs::path p = file("big.nrrd");
  std::vector<double> seen;
  writeNrrd(p, big, false, [&](double f) {
    seen.push_back(f);
    return true;
  });
  EXPECT_EQ(seen, (std::vector<double>{16.0 / 20.0, 1.0}));
  const auto before = fs::file_size(p);

  const volume::Volume small = makeVolume(volume::VoxelType::UInt8);
  try {
    writeNrrd(p, big, false, [](double) { return false; });
    ADD_FAILURE() << "not cancelled";
  } catch (const util::Error& e) {
    EXPECT_NE(std::string(e.what()).find("cancelled"), std::string::npos);
  }
  EXPECT_EQ(fs::file_size(p), before);
  EXPECT_EQ(readNrrd(p).value(255, 255, 159), 77.0);
  for (const auto& e : fs::directory_iterator(p.parent_path()))
    EXPECT_EQ(e.path().string().find(".partial-"), std::string::npos) << e.path();
  // A folder that cannot be written: the message names the file.
  try {
    writeNrrd(p.parent_path() / "no-such-folder" / "x.nrrd", small);
    ADD_FAILURE() << "wrote into a missing folder";
  } catch (const util::Error& e) {
    EXPECT_NE(std::string(e.what()).find("x.nrrd: cannot open"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tessera::io
