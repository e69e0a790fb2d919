// SPDX-License-Identifier: MIT
#include "tests/bench/vtk/VtkBenchOptions.h"

#include <algorithm>
#include <charconv>
#include <ctime>
#include <stdexcept>
#include <thread>

#include "tests/bench/BenchMachine.h"
#include "tests/bench/vtk/VtkBenchMappers.h"
#include "tests/bench/vtk/VtkBenchScenes.h"

namespace tessera::vtkbench {
namespace {

const std::vector<std::string> kPresets{"bone", "soft-tissue", "xray", "mip"};

std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = text.find(',', start);
    const std::string item =
        text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (!item.empty()) out.push_back(item);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

template <typename Valid>
std::vector<std::string> namesFrom(const std::string& option, const std::string& text, Valid valid) {
  const std::vector<std::string> names = splitList(text);
  if (names.empty()) throw std::invalid_argument(option + " needs at least one name");
  for (const auto& n : names)
    if (!valid(n)) throw std::invalid_argument(option + ": unknown name '" + n + "'");
  return names;
}

bool knownPreset(const std::string& n) {
  return std::find(kPresets.begin(), kPresets.end(), n) != kPresets.end();
}

bool knownMapper(const std::string& n) {
  try {
    mapperSpec(n);
    return true;
  } catch (const std::invalid_argument&) {
    return false;
  }
}

double number(const std::string& option, const std::string& text) {
  double v = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size())
    throw std::invalid_argument(option + " wants a number, got '" + text + "'");
  return v;
}

int count(const std::string& option, const std::string& text, int lo) {
  const double v = number(option, text);
  if (v != double(int(v)) || int(v) < lo)
    throw std::invalid_argument(option + " wants an integer >= " + std::to_string(lo));
  return int(v);
}

std::vector<std::string> projectionsFrom(const std::string& text) {
  if (text == "both") return {"perspective", "parallel"};
  if (text == "perspective" || text == "parallel") return {text};
  throw std::invalid_argument("--projection wants perspective, parallel or both");
}

std::string today() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%d", std::gmtime(&t));
  return buf;
}

void applyQuick(Config& c) {
  c.mode = "quick";
  c.scenes = {"head", "ml"};
  c.presets = {"bone", "mip"};
  c.mappers = {"tessera", "tessera-step2", "fixed-point", "gpu"};
  c.views = 4;
  c.size = 128;
  c.mlExactFactor = 2;
}

// The long orbits: Tessera and fixed point (the targets' peer) on the CT scenes up to 1 GiB, the opaque
// and the fully translucent preset, both projections, 104 views (about 30-40 minutes on 2 cores). The
// default run holds the other scenes, presets, settings and the GPU mapper.
void applyFull(Config& c) {
  c.mode = "full";
  c.scenes = {"head", "chest", "chest-big"};
  c.presets = {"bone", "xray"};
  c.mappers = {"tessera", "fixed-point"};
  c.projections = {"perspective", "parallel"};
  c.views = 26;  // per segment: 104 views
  c.allSegments = true;
  c.accuracySize = 256;
}

// One option (and its value, when it takes one) at args[i]; advances i past what it used.
void applyOption(Config& c, const std::vector<std::string>& args, std::size_t& i, bool& help) {
  const std::string& a = args[i];
  if (a == "--help" || a == "-h") {
    help = true;
    return;
  }
  if (a == "--quick" || a == "--full") return;  // applied first
  if (a == "--check-output") {
    c.checkOutput = true;
    return;
  }
  if (i + 1 >= args.size()) throw std::invalid_argument("unknown option or missing value: " + a);
  const std::string& v = args[++i];
  if (a == "--scene")
    c.scenes = namesFrom(a, v, knownScene);
  else if (a == "--preset")
    c.presets = namesFrom(a, v, knownPreset);
  else if (a == "--mapper" || a == "--only-mapper")
    c.mappers = namesFrom(a, v, knownMapper);
  else if (a == "--segments") {
    if (v != "y" && v != "all") throw std::invalid_argument("--segments wants y or all");
    c.allSegments = v == "all";
  } else if (a == "--zoom") {
    c.zoom = number(a, v);
    if (!(c.zoom > 0.0 && c.zoom <= 100.0)) throw std::invalid_argument("--zoom wants a number in (0, 100]");
  } else if (a == "--truth-step") {
    c.truthStep = number(a, v);
    if (!(c.truthStep > 0.0 && c.truthStep <= 1.0))
      throw std::invalid_argument("--truth-step wants a number in (0, 1]");
  } else if (a == "--ml-exact-factor")
    c.mlExactFactor = count(a, v, 1);
  else if (a == "--shared-data")
    c.sharedDataDir = v;
  else if (a == "--projection")
    c.projections = projectionsFrom(v);
  else if (a == "--views")
    c.views = count(a, v, 1);
  else if (a == "--size")
    c.size = count(a, v, 16);
  else if (a == "--accuracy-size")
    c.accuracySize = count(a, v, 0);
  else if (a == "--threads")
    c.threads = count(a, v, 0);
  else if (a == "--out")
    c.out = v;
  else if (a == "--data")
    c.dataDir = v;
  else if (a == "--job")
    c.job = v;
  else if (a == "--sample-distance") {
    c.sampleDistance = number(a, v);
    if (!(c.sampleDistance > 0.0)) throw std::invalid_argument("--sample-distance must be positive");
  } else if (a == "--elevations") {
    c.elevations.clear();
    for (const auto& e : splitList(v)) c.elevations.push_back(number(a, e));
    if (c.elevations.empty()) throw std::invalid_argument("--elevations needs at least one angle");
  } else {
    throw std::invalid_argument("unknown option: " + a);
  }
}

}  // namespace

const char* const kUsage = R"(Usage: tessera-vtk-bench [options]
Renders the same scenes through vtkTesseraVolumeMapper, vtkFixedPointVolumeRayCastMapper and
vtkGPUVolumeRayCastMapper in real render windows (run it under a display: tests/plugins/with-xvfb.sh)
and reports frame times over an orbit, the first frame, peak RSS and the error against the reference
renderer. Every scene x preset x projection x mapper runs in a child process of its own.
Modes:
  (default)               every scene but chest-big, bone, soft tissue, X-ray ramp and MIP, perspective,
                          12 views about the vertical axis, 512x512; Tessera at 1, 0.5 and 2 x the sample
                          distance, fixed point and GPU at 1 x
  --quick                 head and ml, bone and mip, Tessera at 1 and 2 x, 4 views, 128x128 (CI smoke)
  --full                  the long orbits: head, chest and chest-big (the chest resampled to 1024x1024x512
                          int16, 1 GiB), bone and X-ray ramp, Tessera and fixed point, both projections,
                          orbits about y, x, z and a skewed axis (26 views each: 104), accuracy at 256x256
                          (30-40 min on 2 cores; scripts/bench.sh --full adds the default run)
Options (override the mode):
  --scene LIST            head, big, chest, chest-big, ml, bonsai, engine, heptane, fuel
  --preset LIST           bone, soft-tissue, xray, mip (xray and mip are unshaded; the non-CT scenes
                          have their own transfer functions under these names, see the summary)
  --mapper LIST           tessera, tessera-stepF (F x the sample distance), tessera-noaccel, fixed-point,
                          gpu (alias --only-mapper)
  --projection P          perspective, parallel or both (default perspective)
  --views N               views per orbit segment (default 12)
  --segments y|all        y: azimuths 360/N apart at the elevations below (the bounding sphere fits the
                          image); all: tessera-bench's orbit about y, x, z and a skewed axis (the box fits)
  --elevations LIST       elevations in degrees, view i takes the (i mod count)-th (default 0,20,-20)
  --zoom Z                zoom of every view (default 1)
  --size N                window N x N (default 512)
  --sample-distance D     sample distance in world units (mm) for every mapper (default 1)
  --truth-step F          the ground truth is the reference at F x the sample distance (default 0.25)
  --ml-exact-factor N     ml's ground truth samples the exact field N times finer (default 3)
  --accuracy-size N       image size of the comparison with the reference on the first view of the
                          orbit (default 512, at most --size; 0: no comparison)
  --threads N             threads of Tessera, fixed point and the reference (default: all hardware threads)
  --out DIR               output folder (default bench-results/vtk-<date>)
  --data DIR              sample data folder (default: the source tree's data-cache)
  --shared-data DIR       the shared data (chest series, scivis volumes; default ../shared/data)
  --check-output          re-read the CSV files written and exit 3 if one is malformed
Exit status: 0 success, 1 error, 2 bad arguments, 3 malformed output, 4 a job failed (the rest is
still reported).
)";

Config parseOptions(int argc, char** argv, bool& help) {
  Config c;
  help = false;
  for (int i = 1; i < argc; ++i) c.args.emplace_back(argv[i]);
  c.commandLine = bench::shellQuote(argc > 0 ? argv[0] : "tessera-vtk-bench");
  for (const auto& a : c.args) c.commandLine.append(" ").append(bench::shellQuote(a));
  if (std::find(c.args.begin(), c.args.end(), "--quick") != c.args.end()) applyQuick(c);
  if (std::find(c.args.begin(), c.args.end(), "--full") != c.args.end()) applyFull(c);
  for (std::size_t i = 0; i < c.args.size(); ++i) applyOption(c, c.args, i, help);
  if (c.threads == 0) c.threads = int(std::max(1u, std::thread::hardware_concurrency()));
  if (c.out.empty()) c.out = std::filesystem::path("bench-results") / std::string("vtk-").append(today());
  return c;
}

}  // namespace tessera::vtkbench
