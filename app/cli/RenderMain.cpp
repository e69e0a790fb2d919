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

constexpr const char* kUsage = R"(Usage: tessera-render SCENE.json -o OUTPUT [options]
       tessera-render SCENE.json --save-volume VOLUME.nrrd
Renders a scene file (docs/scene-format.md) without a window, or converts its volume (any format the
scene may name: DICOM, NIfTI, MetaImage, NRRD, raw, image stacks) to NRRD.

Output (the format follows the extension):
  -o, --output FILE       .png  8-bit RGB, the image composited over the background
                                (straight-alpha RGBA with --alpha)
                          .tif  16-bit RGB the same way (RGBA with --alpha)
                          .exr  float32 RGBA, premultiplied, exact
                          .pfm  float32 premultiplied RGB, plus FILE's .alpha.pfm with alpha
  --depth FILE.pfm        also write the depth (ray distance of the first contribution; +inf: none)
  --background R,G,B      PNG / TIFF background, each in [0, 1] (default 0,0,0)
  --alpha                 PNG / TIFF with straight alpha instead of compositing over the background
  --save-volume FILE      also (or, without -o, only) write the loaded volume as NRRD: .nrrd attached,
                          .nhdr with the voxels in FILE's .raw; the geometry is kept (LPS)
Rendering:
  --renderer NAME         engine (default: the bricked raycaster) or reference (the plain ground truth)
  --threads N             worker threads, 0 = one per hardware thread (overrides the scene)
  --size WxH              image size (overrides the scene's "image")
  --jitter                each ray's samples at a fixed per-pixel offset: noise instead of rings
                          (the scene's "jitter"; both renderers)
  --repeat N              render N frames (timing); the last one is written
  --stats                 print timings (load, bricking, classification, every frame), the engine's
                          counters and its memory
Engine options (override the scene's "engine"; the reference renderer ignores them):
  --brick-size N          brick edge, a power of two in [2, 256]
  --subsample K           render every K-th pixel in x and y and upsample, K in [1, 16]
  --isa NAME              kernel instruction set: auto (default: the best this CPU has, or $TESSERA_ISA),
                          scalar, avx2 or avx512; every one gives the same image
  --no-entry-points  --no-cell-cache  --no-brick-skipping  --no-gradient-cache  --no-early-termination
Other:
  -h, --help              this text
  --version               the program's version
Exit status: 0 success, 1 error (the message names the file and the reason), 2 bad arguments.
)";

struct Arguments {
  fs::path scene, output, depth, saveVolume;
  bool reference = false;
  bool stats = false;
  bool alpha = false;
  bool jitter = false;
  std::optional<std::array<double, 3>> background;
  std::optional<int> threads, brickSize, subsample, width, height;
  std::optional<render::Isa> isa;
  bool noEntryPoints = false, noCellCache = false, noBrickSkipping = false, noGradientCache = false,
       noEarlyTermination = false;
  int repeat = 1;
  bool help = false, version = false;
};

bool parseInt(std::string_view s, int& v) {
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  return ec == std::errc() && end == s.data() + s.size() && !s.empty();
}

bool parseUnit(std::string_view s, double& v) {
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  return ec == std::errc() && end == s.data() + s.size() && !s.empty() && v >= 0.0 && v <= 1.0;
}

bool parseSize(std::string_view s, int& w, int& h) {
  const std::size_t x = s.find_first_of("xX");
  return x != std::string_view::npos && parseInt(s.substr(0, x), w) && parseInt(s.substr(x + 1), h);
}

bool parseColour(std::string_view s, std::array<double, 3>& rgb) {
  for (int c = 0; c < 3; ++c) {
    const std::size_t comma = c < 2 ? s.find(',') : s.size();
    if (comma == std::string_view::npos || !parseUnit(s.substr(0, comma), rgb[c])) return false;
    s = c < 2 ? s.substr(comma + 1) : std::string_view();
  }
  return true;
}

void applyEngineOverrides(const Arguments& a, render::EngineOptions& e) {
  if (a.threads) e.threads = *a.threads;
  if (a.isa) e.isa = *a.isa;
  if (a.brickSize) e.brickSize = *a.brickSize;
  if (a.subsample) e.subsample = *a.subsample;
  if (a.noEntryPoints) e.entryPoints = false;
  if (a.noCellCache) e.cellCache = false;
  if (a.noBrickSkipping) e.brickSkipping = false;
  if (a.noGradientCache) e.gradientCache = false;
  if (a.noEarlyTermination) e.earlyTermination = false;
}

// Fills args from argv; on a bad argument returns false with the reason in error.
bool parseArguments(int argc, char** argv, Arguments& args, std::string& error) {
  std::vector<std::string> scenes;
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i];
    std::optional<std::string> inlineValue;  // --name=value
    if (arg.rfind("--", 0) == 0 && arg.find('=') != std::string::npos) {
      inlineValue = arg.substr(arg.find('=') + 1);
      arg = arg.substr(0, arg.find('='));
    }
    auto value = [&](std::string& out) {
      if (inlineValue) {
        out = *inlineValue;
        return true;
      }
      if (i + 1 >= argc) {
        error = arg + " needs a value";
        return false;
      }
      out = argv[++i];
      return true;
    };
    auto integer = [&](std::optional<int>& out, int lo, int hi) {
      std::string v;
      if (!value(v)) return false;
      int n = 0;
      if (!parseInt(v, n) || n < lo || n > hi) {
        error = arg + ": expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                "], got '" + v + "'";
        return false;
      }
      out = n;
      return true;
    };
    auto flag = [&](bool& out) {
      if (inlineValue) {
        error = arg + " takes no value";
        return false;
      }
      out = true;
      return true;
    };
    std::string v;
    bool ok = true;
    if (arg == "-h" || arg == "--help") {
      ok = flag(args.help);
    } else if (arg == "--version") {
      ok = flag(args.version);
    } else if (arg == "-o" || arg == "--output") {
      ok = value(v);
      args.output = v;
    } else if (arg == "--depth") {
      ok = value(v);
      args.depth = v;
    } else if (arg == "--save-volume") {
      ok = value(v);
      args.saveVolume = v;
      const std::string ext = args.saveVolume.extension().string();
      if (ok && ext != ".nrrd" && ext != ".nhdr") {
        error = "--save-volume: the file must end in .nrrd or .nhdr, got '" + v + "'";
        ok = false;
      }
    } else if (arg == "--renderer") {
      ok = value(v);
      if (ok && v != "engine" && v != "reference") {
        error = "--renderer: expected engine or reference, got '" + v + "'";
        ok = false;
      }
      args.reference = v == "reference";
    } else if (arg == "--stats") {
      ok = flag(args.stats);
    } else if (arg == "--alpha") {
      ok = flag(args.alpha);
    } else if (arg == "--background") {
      std::array<double, 3> rgb{};
      ok = value(v);
      if (ok && !parseColour(v, rgb)) {
        error = "--background: expected R,G,B with each in [0, 1], got '" + v + "'";
        ok = false;
      }
      args.background = rgb;
    } else if (arg == "--size") {
      int w = 0, h = 0;
      ok = value(v);
      if (ok && (!parseSize(v, w, h) || w < 1 || h < 1 || w > 16384 || h > 16384)) {
        error = "--size: expected WxH with both in [1, 16384], got '" + v + "'";
        ok = false;
      }
      args.width = w;
      args.height = h;
    } else if (arg == "--threads") {
      ok = integer(args.threads, 0, 256);
    } else if (arg == "--brick-size") {
      ok = integer(args.brickSize, 2, 256);
    } else if (arg == "--subsample") {
      ok = integer(args.subsample, 1, 16);
    } else if (arg == "--isa") {
      ok = value(v);
      if (ok) {
        try {
          args.isa = render::parseIsa(v, "--isa");
        } catch (const util::Error&) {
          error = "--isa: expected auto, scalar, avx2 or avx512, got '" + v + "'";
          ok = false;
        }
      }
    } else if (arg == "--repeat") {
      std::optional<int> n;
      ok = integer(n, 1, 100000);
      if (ok) args.repeat = *n;
    } else if (arg == "--no-entry-points") {
      ok = flag(args.noEntryPoints);
    } else if (arg == "--no-cell-cache") {
      ok = flag(args.noCellCache);
    } else if (arg == "--no-brick-skipping") {
      ok = flag(args.noBrickSkipping);
    } else if (arg == "--no-gradient-cache") {
      ok = flag(args.noGradientCache);
    } else if (arg == "--no-early-termination") {
      ok = flag(args.noEarlyTermination);
    } else if (arg == "--jitter") {
      ok = flag(args.jitter);
    } else if (arg.size() > 1 && arg[0] == '-') {
      error = "unknown option " + arg;
      ok = false;
    } else {
      scenes.push_back(arg);
    }
    if (!ok) return false;
  }
  if (args.help || args.version) return true;

  if (scenes.size() != 1) {
    error = scenes.empty() ? "missing the scene file"
                           : "expected one scene file, got " + std::to_string(scenes.size());
    return false;
  }
  args.scene = scenes.front();
  if (args.output.empty() && !args.saveVolume.empty()) return true;  // conversion only
  if (args.output.empty()) {
    error = "missing the output file (-o out.png, out.tif, out.exr or out.pfm)";
    return false;
  }
  const std::optional<ImageFormat> format = imageFormatFor(args.output);
  if (!format) {
    error = "-o: the output must end in .png, .tif, .tiff, .exr or .pfm, got '" + args.output.string() + "'";
    return false;
  }
  if (*format != ImageFormat::Png && *format != ImageFormat::Tiff && (args.alpha || args.background)) {
    error = "--alpha and --background apply to .png and .tif output only (.exr and .pfm keep premultiplied RGBA)";
    return false;
  }
  if (!args.depth.empty() && imageFormatFor(args.depth) != ImageFormat::Pfm) {
    error = "--depth: the depth file must end in .pfm, got '" + args.depth.string() + "'";
    return false;
  }
  // The engine options' own rules (e.g. brick size a power of two) are argument errors here.
  render::EngineOptions check;
  applyEngineOverrides(args, check);
  try {
    check.validate();
  } catch (const util::Error& e) {
    error = "engine option " + e.where() + ": " + e.reason();
    return false;
  }
  return true;
}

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

int run(const Arguments& args) {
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
  Arguments args;
  std::string error;
  if (!parseArguments(argc, argv, args, error)) {
    std::cerr << "tessera-render: " << error << "\n\n" << kUsage;
    return kExitUsage;
  }
  if (args.help) {
    std::cout << kUsage;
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
