// SPDX-License-Identifier: MIT
// Image stacks (app/io/ImageStackReader.cpp): a folder of 16-bit PNG slices in natural name order, a
// multi-page 8-bit TIFF, and refusals (mixed sizes, colour slices, empty folders).
#include <OpenImageIO/imageio.h>

#include <gtest/gtest.h>

#include <fstream>
#include <vector>

#include "app/io/VolumeLoader.h"
#include "tests/app/io/LoaderChecks.h"

namespace tessera::loaders {
namespace {

namespace fs = std::filesystem;

// Pixel (x, y) of slice z holds x + 10 y + 100 z.
template <typename T>
std::vector<T> slicePixels(int w, int h, int z) {
  std::vector<T> p(std::size_t(w) * h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) p[std::size_t(y) * w + x] = T(x + 10 * y + 100 * z);
  return p;
}

void writeImage(const fs::path& p, int w, int h, int channels, OIIO::TypeDesc type, const void* pixels,
                OIIO::ImageOutput::OpenMode mode = OIIO::ImageOutput::Create, OIIO::ImageOutput* out = nullptr) {
  std::unique_ptr<OIIO::ImageOutput> own;
  if (!out) {
    own = OIIO::ImageOutput::create(p.string());
    out = own.get();
  }
  ASSERT_TRUE(out);
  ASSERT_TRUE(out->open(p.string(), OIIO::ImageSpec(w, h, channels, type), mode)) << out->geterror();
  ASSERT_TRUE(out->write_image(type, pixels)) << out->geterror();
  if (own) out->close();
}

using ImageStack = LoaderTest;

TEST_F(ImageStack, FolderOfSlicesInNaturalOrder) {
  const fs::path folder = dir_ / "slices";
  fs::create_directories(folder);
  // Written out of order with names that sort wrongly as plain strings (s10 < s2).
  for (const int z : {2, 0, 1}) {
    const auto pixels = slicePixels<std::uint16_t>(7, 5, z);
    const std::string name = z == 0 ? "s1.png" : z == 1 ? "s2.png" : "s10.png";
    writeImage(folder / name, 7, 5, 1, OIIO::TypeDesc::UINT16, pixels.data());
  }
  std::ofstream(folder / "notes.txt") << "not a slice";
  std::vector<double> seen;
  const volume::Volume v = readImageStack(folder, {0.5, 0.5, 2.0}, [&](double f) {
    seen.push_back(f);
    return true;
  });
  EXPECT_EQ(v.dims(), glm::ivec3(7, 5, 3));
  EXPECT_EQ(v.type(), volume::VoxelType::UInt16);
  EXPECT_EQ(v.geometry().spacing, glm::dvec3(0.5, 0.5, 2.0));
  for (int z = 0; z < 3; ++z) EXPECT_EQ(v.value(3, 4, z), 3 + 40 + 100 * z) << "slice " << z;
  EXPECT_EQ(seen.size(), 3u);
  EXPECT_DOUBLE_EQ(seen.back(), 1.0);
}

TEST_F(ImageStack, MultiPageTiff) {
  const fs::path p = dir_ / "stack.tif";
  auto out = OIIO::ImageOutput::create(p.string());
  ASSERT_TRUE(out && out->supports("multiimage"));
  for (int z = 0; z < 4; ++z) {
    const auto pixels = slicePixels<std::uint8_t>(6, 4, z % 2);
    writeImage(p, 6, 4, 1, OIIO::TypeDesc::UINT8, pixels.data(),
               z == 0 ? OIIO::ImageOutput::Create : OIIO::ImageOutput::AppendSubimage, out.get());
  }
  out->close();
  const volume::Volume v = readImageStack(p, {1.0, 1.0, 1.0});
  EXPECT_EQ(v.dims(), glm::ivec3(6, 4, 4));
  EXPECT_EQ(v.type(), volume::VoxelType::UInt8);
  EXPECT_EQ(v.value(5, 3, 3), 5 + 30 + 100);
  EXPECT_EQ(v.value(5, 3, 2), 5 + 30);
}

TEST_F(ImageStack, MixedColourAndEmptyStacksAreRefused) {
  const fs::path mixed = dir_ / "mixed";
  fs::create_directories(mixed);
  const auto a = slicePixels<std::uint8_t>(6, 4, 0);
  const auto b = slicePixels<std::uint8_t>(5, 4, 0);
  writeImage(mixed / "a1.png", 6, 4, 1, OIIO::TypeDesc::UINT8, a.data());
  writeImage(mixed / "a2.png", 5, 4, 1, OIIO::TypeDesc::UINT8, b.data());
  const auto load = [](const fs::path& p) { return readImageStack(p, {1.0, 1.0, 1.0}); };
  EXPECT_EQ(load(mixed / "a2.png").dims(), glm::ivec3(5, 4, 1)) << "a single image is a one-slice stack";
  expectRefused(mixed, "the first slice is 6x4", load);

  const fs::path colour = dir_ / "colour";
  fs::create_directories(colour);
  const std::vector<std::uint8_t> rgb(6 * 4 * 3, 7);
  writeImage(colour / "c.png", 6, 4, 3, OIIO::TypeDesc::UINT8, rgb.data());
  expectRefused(colour, "3 channels", load);
  fs::create_directories(dir_ / "empty");
  expectRefused(dir_ / "empty", "no slice images", load);
}

}  // namespace
}  // namespace tessera::loaders
