// SPDX-License-Identifier: MIT
#include "app/cli/RenderArguments.h"

#include <charconv>
#include <functional>
#include <string_view>
#include <system_error>
#include <vector>

#include "app/image/ImageWriter.h"
#include "core/util/Error.h"

namespace tessera::app {
namespace {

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
    if (comma == std::string_view::npos || !parseUnit(s.substr(0, comma), rgb[std::size_t(c)])) return false;
    s = c < 2 ? s.substr(comma + 1) : std::string_view();
  }
  return true;
}

using A = RenderArguments;
// Applies an option's value (empty for a flag); returns "" or the reason it is refused.
using Apply = std::function<std::string(A&, const std::string& value)>;

struct Option {
  std::vector<std::string_view> names;  // short first
  const char* value;                    // the value's name in the usage; nullptr: a flag
  const char* group;
  const char* help;  // '\n' continues the help on the next line
  Apply apply;
};

Apply flag(bool A::*member) {
  return [member](A& a, const std::string&) {
    a.*member = true;
    return std::string();
  };
}

Apply path(std::filesystem::path A::*member) {
  return [member](A& a, const std::string& v) {
    a.*member = v;
    return std::string();
  };
}

// An integer in [lo, hi] into an optional or a plain int.
template <typename Member>
Apply integer(Member A::*member, int lo, int hi) {
  return [=](A& a, const std::string& v) {
    int n = 0;
    if (!parseInt(v, n) || n < lo || n > hi)
      return "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got '" + v + "'";
    a.*member = n;
    return std::string();
  };
}

constexpr const char* kOutput = "Output (the format follows the extension):";
constexpr const char* kRendering = "Rendering:";
constexpr const char* kEngine = "Engine options (override the scene's \"engine\"; the reference renderer ignores them):";
constexpr const char* kOther = "Other:";

const std::vector<Option>& options() {
  static const std::vector<Option> table = {
      {{"-o", "--output"}, "FILE", kOutput,
       ".png  8-bit RGB, the image composited over the background\n      (straight-alpha RGBA with --alpha)\n"
       ".tif  16-bit RGB the same way (RGBA with --alpha)\n.exr  float32 RGBA, premultiplied, exact\n"
       ".pfm  float32 premultiplied RGB, plus FILE's .alpha.pfm with alpha",
       path(&A::output)},
      {{"--depth"}, "FILE.pfm", kOutput, "also write the depth (ray distance of the first contribution; +inf: none)",
       path(&A::depth)},
      {{"--background"}, "R,G,B", kOutput, "PNG / TIFF background, each in [0, 1] (default 0,0,0)",
       [](A& a, const std::string& v) {
         std::array<double, 3> rgb{};
         if (!parseColour(v, rgb)) return "expected R,G,B with each in [0, 1], got '" + v + "'";
         a.background = rgb;
         return std::string();
       }},
      {{"--alpha"}, nullptr, kOutput, "PNG / TIFF with straight alpha instead of compositing over the background",
       flag(&A::alpha)},
      {{"--save-volume"}, "FILE", kOutput,
       "also (or, without -o, only) write the loaded volume as NRRD: .nrrd attached,\n.nhdr with the voxels in "
       "FILE's .raw; the geometry is kept (LPS)",
       [](A& a, const std::string& v) {
         a.saveVolume = v;
         const std::string ext = a.saveVolume.extension().string();
         return ext == ".nrrd" || ext == ".nhdr" ? std::string() : "the file must end in .nrrd or .nhdr, got '" + v + "'";
       }},
      {{"--renderer"}, "NAME", kRendering,
       "engine (default: the bricked raycaster) or reference (the plain ground truth)",
       [](A& a, const std::string& v) {
         if (v != "engine" && v != "reference") return "expected engine or reference, got '" + v + "'";
         a.reference = v == "reference";
         return std::string();
       }},
      {{"--threads"}, "N", kRendering, "worker threads, 0 = one per hardware thread (overrides the scene)",
       integer(&A::threads, 0, 256)},
      {{"--size"}, "WxH", kRendering, "image size (overrides the scene's \"image\")",
       [](A& a, const std::string& v) {
         int w = 0, h = 0;
         if (!parseSize(v, w, h) || w < 1 || h < 1 || w > 16384 || h > 16384)
           return "expected WxH with both in [1, 16384], got '" + v + "'";
         a.width = w;
         a.height = h;
         return std::string();
       }},
      {{"--jitter"}, nullptr, kRendering,
       "each ray's samples at a fixed per-pixel offset: noise instead of rings\n(the scene's \"jitter\"; both renderers)",
       flag(&A::jitter)},
      {{"--repeat"}, "N", kRendering, "render N frames (timing); the last one is written",
       integer(&A::repeat, 1, 100000)},
      {{"--stats"}, nullptr, kRendering,
       "print timings (load, bricking, classification, every frame), the engine's\ncounters and its memory",
       flag(&A::stats)},
      {{"--brick-size"}, "N", kEngine, "brick edge, a power of two in [2, 256]", integer(&A::brickSize, 2, 256)},
      {{"--subsample"}, "K", kEngine, "render every K-th pixel in x and y and upsample, K in [1, 16]",
       integer(&A::subsample, 1, 16)},
      {{"--isa"}, "NAME", kEngine,
       "kernel instruction set: auto (default: the best this CPU has, or $TESSERA_ISA),\nscalar, avx2 or avx512; "
       "every one gives the same image",
       [](A& a, const std::string& v) {
         try {
           a.isa = render::parseIsa(v, "--isa");
         } catch (const util::Error&) {
           return "expected auto, scalar, avx2 or avx512, got '" + v + "'";
         }
         return std::string();
       }},
      {{"--no-entry-points"}, nullptr, kEngine, "start every ray at the volume (no entry-point buffer)",
       flag(&A::noEntryPoints)},
      {{"--no-cell-cache"}, nullptr, kEngine, "no cell invisibility cache", flag(&A::noCellCache)},
      {{"--no-brick-skipping"}, nullptr, kEngine, "no skipping of transparent bricks and octree nodes",
       flag(&A::noBrickSkipping)},
      {{"--no-gradient-cache"}, nullptr, kEngine, "gradients computed per sample", flag(&A::noGradientCache)},
      {{"--no-early-termination"}, nullptr, kEngine, "march every ray to its end", flag(&A::noEarlyTermination)},
      {{"-h", "--help"}, nullptr, kOther, "this text", flag(&A::help)},
      {{"--version"}, nullptr, kOther, "the program's version", flag(&A::version)},
  };
  return table;
}

const Option* find(std::string_view name) {
  for (const Option& o : options())
    for (std::string_view n : o.names)
      if (n == name) return &o;
  return nullptr;
}

}  // namespace

std::string renderUsage() {
  std::string text =
      "Usage: tessera-render SCENE.json -o OUTPUT [options]\n"
      "       tessera-render SCENE.json --save-volume VOLUME.nrrd\n"
      "Renders a scene file (docs/scene-format.md) without a window, or converts its volume (any format the\n"
      "scene may name: DICOM, NIfTI, MetaImage, NRRD, raw, image stacks) to NRRD.\n\n";
  constexpr std::size_t kColumn = 26;
  const char* group = nullptr;
  for (const Option& o : options()) {
    if (group != o.group) {
      group = o.group;
      text += std::string(group) + "\n";
    }
    std::string left = "  ";
    for (std::size_t i = 0; i < o.names.size(); ++i) left += std::string(i ? ", " : "") + std::string(o.names[i]);
    if (o.value) left += std::string(" ") + o.value;
    left += left.size() + 1 < kColumn ? std::string(kColumn - left.size(), ' ') : std::string("\n") + std::string(kColumn, ' ');
    text += left;
    for (const char* h = o.help; *h; ++h) {
      text += *h;
      if (*h == '\n') text += std::string(kColumn, ' ');
    }
    text += '\n';
  }
  text += "Exit status: 0 success, 1 error (the message names the file and the reason), 2 bad arguments.\n";
  return text;
}

void applyEngineOverrides(const RenderArguments& a, render::EngineOptions& e) {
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

bool parseRenderArguments(int argc, char** argv, RenderArguments& args, std::string& error) {
  std::vector<std::string> scenes;
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i];
    std::optional<std::string> inlineValue;  // --name=value
    if (arg.rfind("--", 0) == 0 && arg.find('=') != std::string::npos) {
      inlineValue = arg.substr(arg.find('=') + 1);
      arg = arg.substr(0, arg.find('='));
    }
    const Option* option = find(arg);
    if (!option) {
      if (arg.size() > 1 && arg[0] == '-') {
        error = "unknown option " + arg;
        return false;
      }
      scenes.push_back(arg);
      continue;
    }
    std::string value;
    if (!option->value) {
      if (inlineValue) {
        error = arg + " takes no value";
        return false;
      }
    } else if (inlineValue) {
      value = *inlineValue;
    } else if (i + 1 < argc) {
      value = argv[++i];
    } else {
      error = arg + " needs a value";
      return false;
    }
    if (const std::string reason = option->apply(args, value); !reason.empty()) {
      error = arg + ": " + reason;
      return false;
    }
  }
  if (args.help || args.version) return true;

  if (scenes.size() != 1) {
    error = scenes.empty() ? "missing the scene file" : "expected one scene file, got " + std::to_string(scenes.size());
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

}  // namespace tessera::app
