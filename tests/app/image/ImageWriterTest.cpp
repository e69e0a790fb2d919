// SPDX-License-Identifier: MIT
#include "app/image/ImageWriter.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <string>

#include "core/util/Error.h"

namespace tessera::app {
namespace {

namespace fs = std::filesystem;
using render::Image;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / "tessera-image-writer-test";
  fs::create_directories(dir);
  const fs::path file = dir / name;
  fs::remove(file);
  return file;
}

// Values that a lossy or half-precision path would change: tiny, odd mantissas, exact 0 and 1.
Image sample(int w, int h) {
  Image img(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      float* p = img.pixel(x, y);
      const float a = float(x + 1) / float(w + 1) + 1e-7f * float(y);
      p[0] = a * 0.123456789f;
      p[1] = a * float(y) / float(h);
      p[2] = x == 0 ? 0.0f : 1e-30f;
      p[3] = y == 0 ? 0.0f : a;
      img.depth[std::size_t(y) * w + x] = y == 0 ? std::numeric_limits<float>::infinity() : 10.0f + float(x);
    }
  return img;
}

void write(const fs::path& file, const std::string& bytes) {
  std::ofstream out(file, std::ios::binary);
  out.write(bytes.data(), std::streamsize(bytes.size()));
}

std::string read(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

TEST(ImageWriter, FormatFromExtension) {
  EXPECT_EQ(imageFormatFor("a/out.png"), ImageFormat::Png);
  EXPECT_EQ(imageFormatFor("OUT.EXR"), ImageFormat::Exr);
  EXPECT_EQ(imageFormatFor("x.Pfm"), ImageFormat::Pfm);
  EXPECT_EQ(imageFormatFor("x.tiff"), ImageFormat::Tiff);
  EXPECT_EQ(imageFormatFor("x.TIF"), ImageFormat::Tiff);
  EXPECT_FALSE(imageFormatFor("x.jpg"));
  EXPECT_FALSE(imageFormatFor("png"));
  EXPECT_EQ(alphaSidecarPath("dir/out.pfm"), fs::path("dir/out.alpha.pfm"));
  EXPECT_THROW(writeImage(scratch("x.jpg"), sample(2, 2)), util::Error);
}

TEST(ImageWriter, PfmPairKeepsPremultipliedRgbaBitForBit) {
  const Image img = sample(7, 5);
  const fs::path file = scratch("pair.pfm");
  const std::vector<fs::path> written = writeImage(file, img);
  ASSERT_EQ(written.size(), 2u);
  EXPECT_EQ(written[1], alphaSidecarPath(file));
  const Image back = readPfmPair(file);
  ASSERT_EQ(back.width, 7);
  ASSERT_EQ(back.height, 5);
  EXPECT_EQ(std::memcmp(back.rgba.data(), img.rgba.data(), img.rgba.size() * sizeof(float)), 0);
}

TEST(ImageWriter, PfmLayoutIsLittleEndianBottomRowFirst) {
  const Image img = sample(3, 2);
  const fs::path file = scratch("layout.pfm");
  writePfm(file, img);
  const std::string bytes = read(file), header = "PF\n3 2\n-1.0\n";
  ASSERT_EQ(bytes.size(), header.size() + 3 * 2 * 3 * 4);
  EXPECT_EQ(bytes.substr(0, header.size()), header);
  // The first float in the file is the red of the bottom-left pixel, little-endian.
  const float expected = img.pixel(0, 1)[0];
  std::uint32_t u;
  std::memcpy(&u, &expected, 4);
  for (int b = 0; b < 4; ++b) EXPECT_EQ(std::uint8_t(bytes[header.size() + b]), (u >> (8 * b)) & 0xffu);
  EXPECT_EQ(read(alphaSidecarPath(file)).substr(0, 12), "Pf\n3 2\n-1.0\n");
}

TEST(ImageWriter, DepthPfmKeepsInfinity) {
  const Image img = sample(4, 3);
  const fs::path file = scratch("depth.pfm");
  writeDepthPfm(file, img);
  const PfmImage depth = readPfm(file);
  ASSERT_EQ(depth.channels, 1);
  EXPECT_EQ(depth.data, img.depth);
  EXPECT_TRUE(std::isinf(depth.data[0]));
}

TEST(ImageWriter, ReadsBigEndianPfm) {
  std::string bytes = "Pf\n2 1\n1.0\n";
  for (float v : {1.5f, -2.0f}) {
    std::uint32_t u;
    std::memcpy(&u, &v, 4);
    for (int b = 3; b >= 0; --b) bytes.push_back(char((u >> (8 * b)) & 0xffu));
  }
  const fs::path file = scratch("big.pfm");
  write(file, bytes);
  const PfmImage pfm = readPfm(file);
  EXPECT_EQ(pfm.width, 2);
  EXPECT_EQ(pfm.height, 1);
  EXPECT_EQ(pfm.data, (std::vector<float>{1.5f, -2.0f}));
}

TEST(ImageWriter, RejectsMalformedPfm) {
  const fs::path file = scratch("bad.pfm");
  for (const std::string& bytes :
       {std::string("P6\n1 1\n255\n..."), std::string("PF\n1 1\n-1.0\n12345678"),
        std::string("Pf\n1 1\n-1.0\n1234XX"), std::string("Pf\n0 1\n-1.0\n"), std::string("Pf\n1 1\n0\n1234"),
        std::string("Pf\n1"), std::string("Pf\n1 x\n-1\n1234")}) {
    write(file, bytes);
    try {
      readPfm(file);
      ADD_FAILURE() << "accepted " << bytes;
    } catch (const util::Error& e) {
      EXPECT_NE(std::string(e.what()).find("bad.pfm"), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(readPfm(scratch("missing.pfm")), util::Error);
}

TEST(ImageWriter, ExrIsFloatRgbaExact) {
  const Image img = sample(9, 4);
  const fs::path file = scratch("frame.exr");
  writeExr(file, img);
  auto in = OIIO::ImageInput::open(file.string());
  ASSERT_TRUE(in) << OIIO::geterror();
  const OIIO::ImageSpec& spec = in->spec();
  EXPECT_EQ(spec.nchannels, 4);
  EXPECT_EQ(spec.format, OIIO::TypeDesc::FLOAT) << "never half";
  for (const OIIO::TypeDesc& t : spec.channelformats) EXPECT_EQ(t, OIIO::TypeDesc::FLOAT);
  EXPECT_EQ(spec.alpha_channel, 3);
  std::vector<float> pixels(img.rgba.size());
  ASSERT_TRUE(in->read_image(0, 0, 0, 4, OIIO::TypeDesc::FLOAT, pixels.data()));
  EXPECT_EQ(std::memcmp(pixels.data(), img.rgba.data(), pixels.size() * sizeof(float)), 0);
}

TEST(ImageWriter, PngCompositesOverTheBackground) {
  Image img(2, 1);
  float* p = img.pixel(0, 0);
  p[0] = 0.25f, p[1] = 0.0f, p[2] = 0.0f, p[3] = 0.5f;  // premultiplied: half-covered red 0.5
  ImageWriteOptions options;
  options.background = {0.0, 0.0, 1.0};
  const std::vector<std::uint8_t> rgb = toRgb8(img, options.background);
  EXPECT_EQ(rgb, (std::vector<std::uint8_t>{64, 0, 128, 0, 0, 255})) << "C + (1 - A) * background";

  const fs::path file = scratch("over.png");
  writePng(file, img, options);
  auto in = OIIO::ImageInput::open(file.string());
  ASSERT_TRUE(in) << OIIO::geterror();
  ASSERT_EQ(in->spec().nchannels, 3);
  std::vector<std::uint8_t> back(6);
  ASSERT_TRUE(in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, back.data()));
  EXPECT_EQ(back, rgb);
}

// A gradient background (the application's 3D view): `background` at the bottom, `backgroundTop` at
// the top, linear over the rows' centres; an opaque pixel hides it.
TEST(ImageWriter, PngCompositesOverAGradientBackground) {
  Image img(1, 4);  // transparent but for the last row's pixel, opaque grey
  float* p = img.pixel(0, 3);
  p[0] = p[1] = p[2] = 0.5f, p[3] = 1.0f;
  ImageWriteOptions options;
  options.background = {0.0, 0.0, 0.0};
  options.backgroundTop = {{0.8, 0.4, 0.0}};
  const std::vector<std::uint8_t> rgb = toRgb8(img, options.background, options.backgroundTop);
  // Row centres at 1/8, 3/8, 5/8 of the height from the top: 7/8, 5/8, 3/8 of the way up.
  EXPECT_EQ(rgb, (std::vector<std::uint8_t>{179, 89, 0, 128, 64, 0, 77, 38, 0, 128, 128, 128}));
  const fs::path file = scratch("gradient.tif");
  writeTiff(file, img, options);
  auto in = OIIO::ImageInput::open(file.string());
  ASSERT_TRUE(in) << OIIO::geterror();
  std::vector<float> back(12);
  ASSERT_TRUE(in->read_image(0, 0, 0, 3, OIIO::TypeDesc::FLOAT, back.data()));
  EXPECT_NEAR(back[0], 0.8 * 7.0 / 8.0, 1e-4);
  EXPECT_NEAR(back[6], 0.8 * 3.0 / 8.0, 1e-4);
  EXPECT_NEAR(back[9], 0.5, 1e-4);
}

TEST(ImageWriter, PngStraightAlphaUnpremultipliesSafely) {
  Image img(4, 1);
  const float values[4][4] = {{0.25f, 0.1f, 0.0f, 0.5f},
                              {0.0f, 0.0f, 0.0f, 0.0f},
                              {1e-30f, 0.0f, 0.0f, 1e-38f},
                              {std::nanf(""), 0.5f, 0.5f, std::nanf("")}};
  for (int x = 0; x < 4; ++x) std::memcpy(img.pixel(x, 0), values[x], sizeof values[x]);
  const std::vector<std::uint8_t> rgba = toStraightRgba8(img);
  EXPECT_EQ(rgba, (std::vector<std::uint8_t>{128, 51, 0, 128, 0, 0, 0, 0, 255, 0, 0, 0, 0, 0, 0, 0}));

  const fs::path file = scratch("straight.png");
  ImageWriteOptions options;
  options.alpha = true;
  writePng(file, img, options);
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);  // read back what is stored, not re-premultiplied
  auto in = OIIO::ImageInput::open(file.string(), &config);
  ASSERT_TRUE(in) << OIIO::geterror();
  ASSERT_EQ(in->spec().nchannels, 4);
  std::vector<std::uint8_t> back(16);
  ASSERT_TRUE(in->read_image(0, 0, 0, 4, OIIO::TypeDesc::UINT8, back.data()));
  EXPECT_EQ(back, rgba);
}

TEST(ImageWriter, ErrorsNameTheFile) {
  const fs::path nowhere = scratch("no-such-folder") / "out";
  for (const char* ext : {".png", ".tif", ".exr", ".pfm"}) {
    const fs::path file = fs::path(nowhere.string() + ext);
    try {
      writeImage(file, sample(2, 2));
      ADD_FAILURE() << "wrote " << file;
    } catch (const util::Error& e) {
      EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(writePng(scratch("empty.png"), Image(), {}), util::Error);
  EXPECT_THROW(writeTiff(scratch("empty.tif"), Image(), {}), util::Error);
}

TEST(ImageWriter, TiffIsSixteenBitOverTheBackground) {
  Image img(2, 1);
  float* p = img.pixel(0, 0);
  p[0] = 0.25f, p[1] = 0.0f, p[2] = 0.0f, p[3] = 0.5f;
  ImageWriteOptions options;
  options.background = {0.0, 0.0, 1.0};
  const std::vector<std::uint16_t> rgb = toRgb16(img, options.background);
  EXPECT_EQ(rgb, (std::vector<std::uint16_t>{16384, 0, 32768, 0, 0, 65535})) << "C + (1 - A) * background";

  const fs::path file = scratch("over.tiff");
  writeImage(file, img, options);
  auto in = OIIO::ImageInput::open(file.string());
  ASSERT_TRUE(in) << OIIO::geterror();
  EXPECT_STREQ(in->format_name(), "tiff");
  ASSERT_EQ(in->spec().nchannels, 3);
  EXPECT_EQ(in->spec().format, OIIO::TypeDesc::UINT16);
  std::vector<std::uint16_t> back(6);
  ASSERT_TRUE(in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT16, back.data()));
  EXPECT_EQ(back, rgb);
}

TEST(ImageWriter, TiffStraightAlphaIsSixteenBitUnassociated) {
  Image img(3, 1);
  const float values[3][4] = {{0.25f, 0.1f, 0.0f, 0.5f}, {0.0f, 0.0f, 0.0f, 0.0f}, {1.0f, 1.0f, 1.0f, 1.0f}};
  for (int x = 0; x < 3; ++x) std::memcpy(img.pixel(x, 0), values[x], sizeof values[x]);
  const std::vector<std::uint16_t> rgba = toStraightRgba16(img);
  EXPECT_EQ(rgba, (std::vector<std::uint16_t>{32768, 13107, 0, 32768, 0, 0, 0, 0, 65535, 65535, 65535, 65535}));

  const fs::path file = scratch("straight.tif");
  ImageWriteOptions options;
  options.alpha = true;
  writeTiff(file, img, options);
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  auto in = OIIO::ImageInput::open(file.string(), &config);
  ASSERT_TRUE(in) << OIIO::geterror();
  ASSERT_EQ(in->spec().nchannels, 4);
  EXPECT_EQ(in->spec().format, OIIO::TypeDesc::UINT16);
  EXPECT_EQ(in->spec().alpha_channel, 3);
  EXPECT_EQ(in->spec().get_int_attribute("tiff:UnassociatedAlpha"), 1) << "marked as straight alpha";
  std::vector<std::uint16_t> back(12);
  ASSERT_TRUE(in->read_image(0, 0, 0, 4, OIIO::TypeDesc::UINT16, back.data()));
  EXPECT_EQ(back, rgba);
}

// What OpenImageIO 2.4 keeps of string attributes: every name in PNG (tEXt) and EXR, only the names
// with a TIFF tag in TIFF (the reason the export maps its keys per format).
TEST(ImageWriter, AttributesReachTheFile) {
  ImageWriteOptions options;
  options.attributes = {{"tessera:test", "{\"a\": 1}"}, {"ImageDescription", "described"}, {"Software", "Tessera x"}};
  for (const char* name : {"meta.png", "meta.tif", "meta.exr"}) {
    const fs::path file = scratch(name);
    writeImage(file, sample(3, 2), options);
    auto in = OIIO::ImageInput::open(file.string());
    ASSERT_TRUE(in) << OIIO::geterror();
    const OIIO::ImageSpec& spec = in->spec();
    EXPECT_EQ(spec.get_string_attribute("ImageDescription"), "described") << name;
    EXPECT_EQ(spec.get_string_attribute("Software"), "Tessera x") << name;
    const bool tiff = std::string(name).ends_with(".tif");
    EXPECT_EQ(spec.get_string_attribute("tessera:test"), tiff ? "" : "{\"a\": 1}") << name;
  }
  EXPECT_THROW(writeImage(scratch("meta.pfm"), sample(2, 2), options), util::Error) << "PFM holds no metadata";
}

}  // namespace
}  // namespace tessera::app
