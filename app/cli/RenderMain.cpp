// SPDX-License-Identifier: MIT
// tessera-render: renders a scene file (docs/scene-format.md) without a window, with the engine or the
// reference renderer, to PNG / EXR / PFM. Argument parsing and orchestration only: loading is io::Scene,
// rendering render::Raycaster or reference::renderReference, writing app::ImageWriter.
// Exit status: 0 success, 1 an error (util::Error: message on stderr naming the file), 2 bad arguments.
#include <algorithm>
#include <array>
#include <charconv>
#include <chrono>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "app/cli/RenderArguments.h"
#include "app/image/ImageWriter.h"
#include "app/io/VolumeLoader.h"
#include "core/io/NrrdVolumeIO.h"
#include "core/io/Scene.h"
#include "core/render/Raycaster.h"
#include "core/util/Error.h"
#include "tests/reference/ReferenceRenderer.h"

#ifndef TESSERA_VERSION
#define TESSERA_VERSION "unknown"
#endif

namespace tessera::app {
namespace {

namespace fs = std::filesystem;

constexpr int kExitOk = 0;
constexpr int kExitError = 1;
constexpr int kExitUsage = 2;

double msSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

std::string mebibytes(std::size_t bytes) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f MiB", double(bytes) / (1024.0 * 1024.0));
  return text;
}

void printFrameTimes(const std::vector<double>& frames) {
  for (std::size_t i = 0; i < frames.size(); ++i) std::printf("frame %zu: %.3f ms\n", i + 1, frames[i]);
  if (frames.size() > 1) {
    std::vector<double> sorted = frames;
    std::sort(sorted.begin(), sorted.end());
    const std::size_t n = sorted.size();
    const double median = n % 2 ? sorted[n / 2] : 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]);
    std::printf("frames: %zu, median %.3f ms, min %.3f ms, max %.3f ms\n", n, median, sorted.front(),
                sorted.back());
  }
}

void printMemory(const render::MemoryStats& m) {
  std::printf("memory: volume %s, bricks %s, octrees %s, cell cache %s, gradient caches %s, frame %s\n",
              mebibytes(m.volumeBytes).c_str(), mebibytes(m.brickBytes).c_str(),
              mebibytes(m.octreeBytes).c_str(), mebibytes(m.cellCacheBytes).c_str(),
              mebibytes(m.gradientCacheBytes).c_str(), mebibytes(m.frameBytes).c_str());
  std::printf("acceleration structures: %.1f%% of the volume\n", 100.0 * m.accelerationFraction());
}

int run(const RenderArguments& args) {
  const auto loadStart = std::chrono::steady_clock::now();
  io::Scene scene = io::loadScene(args.scene);
  if (args.width) scene.view.width = *args.width;
  if (args.height) scene.view.height = *args.height;
  applyEngineOverrides(args, scene.engine);
  if (args.jitter) scene.appearance.jitter = true;
  const std::shared_ptr<const volume::Volume> volume =
      std::make_shared<const volume::Volume>(io::loadSceneVolume(scene, [&](const io::VolumeSource& s) {
        loaders::LoadedVolume l = loaders::readVolumeSource(s);  // every format the loaders read
        if (args.saveVolume.empty()) loaders::showSingleSliceAsSlab(l);  // --save-volume writes what was read
        for (const std::string& w : l.warnings)  // what the loader corrected or assumed
          std::fprintf(stderr, "tessera-render: warning: %s: %s\n", s.path.string().c_str(), w.c_str());
        return std::move(*l.volume);
      }));
  const double loadMs = msSince(loadStart);
  if (!args.saveVolume.empty()) {
    io::writeNrrd(args.saveVolume, *volume, args.saveVolume.extension() == ".nhdr");
    std::cout << fs::absolute(args.saveVolume).lexically_normal().string() << '\n';
    if (args.output.empty()) return kExitOk;
  }

  if (args.stats) {
    const glm::ivec3 d = volume->dims();
    std::printf("scene: %s\n", fs::absolute(args.scene).lexically_normal().string().c_str());
    std::printf("volume: %dx%dx%d %s, range [%g, %g]\n", d.x, d.y, d.z,
                std::string(volume::voxelTypeName(volume->type())).c_str(), volume->minValue(),
                volume->maxValue());
    std::printf("image: %dx%d, renderer %s\n", scene.view.width, scene.view.height,
                args.reference ? "reference" : "engine");
    std::printf("load: %.3f ms\n", loadMs);
  }

  render::Image image;
  std::vector<double> frames;
  if (args.reference) {
    for (int i = 0; i < args.repeat; ++i) {
      const auto start = std::chrono::steady_clock::now();
      image = reference::renderReference(*volume, scene.transfer, scene.appearance, scene.view,
                                         scene.engine.threads);
      frames.push_back(msSince(start));
    }
    if (args.stats) printFrameTimes(frames);
  } else {
    render::Raycaster raycaster;
    raycaster.setOptions(scene.engine);
    raycaster.setVolume(volume);
    raycaster.setTransferFunction(scene.transfer);
    if (args.stats) {
      std::printf("bricking: %.3f ms\n", raycaster.lastBrickingMs());
      std::printf("classification: %.3f ms\n", raycaster.lastClassificationMs());
    }
    for (int i = 0; i < args.repeat; ++i) {
      const auto start = std::chrono::steady_clock::now();
      image = raycaster.render(scene.appearance, scene.view);
      frames.push_back(msSince(start));
    }
    if (args.stats) {
      printFrameTimes(frames);
      std::printf("last frame:\n%s", raycaster.lastStats().toString().c_str());
      printMemory(raycaster.memory());
    }
  }

  ImageWriteOptions write;
  write.alpha = args.alpha;
  if (args.background) write.background = *args.background;
  std::vector<fs::path> written = writeImage(args.output, image, write);
  if (!args.depth.empty()) {
    writeDepthPfm(args.depth, image);
    written.push_back(args.depth);
  }
  std::fflush(stdout);
  for (const fs::path& file : written) std::cout << fs::absolute(file).lexically_normal().string() << '\n';
  return 0;
}

}  // namespace
}  // namespace tessera::app

int main(int argc, char** argv) {
  using namespace tessera::app;
  RenderArguments args;
  std::string error;
  if (!parseRenderArguments(argc, argv, args, error)) {
    std::cerr << "tessera-render: " << error << "\n\n" << renderUsage();
    return kExitUsage;
  }
  if (args.help) {
    std::cout << renderUsage();
    return 0;
  }
  if (args.version) {
    std::cout << "tessera-render " << TESSERA_VERSION << '\n';
    return 0;
  }
  try {
    return run(args);
  } catch (const tessera::util::Error& e) {
    std::cerr << "tessera-render: " << e.what() << '\n';
  } catch (const std::exception& e) {
    std::cerr << "tessera-render: error: " << e.what() << '\n';
  }
  return kExitError;
}
