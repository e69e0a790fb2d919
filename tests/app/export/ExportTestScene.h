// SPDX-License-Identifier: MIT
#pragma once
// Shared by the export tests: a small scene (a sphere or ramp fixture, a fitted camera, a transfer
// function with colour and opacity), its volume, a scratch folder, and reading images back with
// OpenImageIO.
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>
#include <vector>

#include "core/io/Scene.h"
#include "core/volume/Volume.h"

namespace tessera::exporting::testing {

namespace fs = std::filesystem;

struct TestScene {
  io::Scene scene;
  std::shared_ptr<volume::Volume> volume;
};

// A 24^3 fixture; image 40 x 30 (not square, so aspect mistakes show); two worker threads.
inline TestScene makeTestScene(const std::string& fixture = "sphere", bool parallel = false) {
  const std::string text = R"({"volume": {"fixture": ")" + fixture + R"(", "dims": [24, 24, 24]},
    "transfer": {"color": [[0, 0.2, 0.4, 1.0], [255, 1.0, 0.8, 0.3]],
                 "opacity": [[0, 0], [60, 0], [255, 0.9]]},
    "shading": {"enabled": true},
    "sampleDistance": 0.5,
    "camera": {"fit": "anterior", "zoom": 1.3, "azimuth": 20, "elevation": 10, "parallel": )" +
                           std::string(parallel ? "true" : "false") + R"(},
    "image": {"width": 40, "height": 30},
    "engine": {"threads": 2, "subsample": 2}})";
  TestScene t{io::parseScene(text, "<test scene>", "."), nullptr};
  t.volume = std::make_shared<volume::Volume>(io::loadSceneVolume(t.scene));
  return t;
}

// A fresh, empty folder for one test.
inline fs::path scratchFolder(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / "tessera-export-test" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

inline std::vector<fs::path> filesIn(const fs::path& dir) {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

inline std::string fileBytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

struct ReadImage {
  int width = 0, height = 0, channels = 0;
  OIIO::TypeDesc format;
  std::string formatName;
  std::vector<float> pixels;  // as stored (straight alpha stays straight), scaled to [0, 1]
  float at(int x, int y, int c) const { return pixels[(std::size_t(y) * width + x) * channels + c]; }
};

inline ReadImage readImage(const fs::path& file) {
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);  // what is stored, not re-premultiplied
  auto in = OIIO::ImageInput::open(file.string(), &config);
  EXPECT_TRUE(in) << OIIO::geterror();
  ReadImage r;
  if (!in) return r;
  const OIIO::ImageSpec& spec = in->spec();
  r.width = spec.width;
  r.height = spec.height;
  r.channels = spec.nchannels;
  r.format = spec.format;
  r.formatName = in->format_name();
  r.pixels.resize(std::size_t(r.width) * r.height * r.channels);
  EXPECT_TRUE(in->read_image(0, 0, 0, r.channels, OIIO::TypeDesc::FLOAT, r.pixels.data())) << in->geterror();
  return r;
}

}  // namespace tessera::exporting::testing
