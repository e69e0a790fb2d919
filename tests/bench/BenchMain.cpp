// SPDX-License-Identifier: MIT
// tessera-bench: frame-level benchmarks of the engine (render::Raycaster) - orbit frame times, first
// frame after load, reclassification latency, memory, thread scaling, an ablation of every acceleration
// and the error against the reference renderer. Arguments and orchestration only: the scenes are in
// BenchScenes, the CSV / markdown output in BenchReport. docs/benchmarks.md explains the tables.
// Progress goes to stderr; the markdown summary to stdout and <out>/summary.md.
// Exit status: 0 success, 1 an error (message on stderr), 2 bad arguments, 3 --check-output found a
// malformed CSV.
#include <algorithm>
#include <array>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <exception>
#include <fstream>
#include <functional>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "BenchBuildInfo.h"  // generated: TESSERA_BENCH_BUILD_COMMIT
#include "core/render/Raycaster.h"
#include "core/util/Error.h"
#include "tests/bench/BenchReport.h"
#include "tests/bench/BenchScenes.h"
#include "tests/reference/ImageMetrics.h"
#include "tests/reference/ReferenceRenderer.h"

#ifndef TESSERA_SOURCE_DIR
#define TESSERA_SOURCE_DIR ""
#endif
#ifndef TESSERA_SAMPLE_DATA_DIR
#define TESSERA_SAMPLE_DATA_DIR "data-cache"
#endif
#ifndef TESSERA_BENCH_BUILD_TYPE
#define TESSERA_BENCH_BUILD_TYPE "unknown"
#endif

namespace tessera::bench {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr int kExitError = 1, kExitUsage = 2, kExitBadOutput = 3;

constexpr const char* kUsage = R"(Usage: tessera-bench [options]
Frame-level benchmarks of the engine (docs/benchmarks.md): orbit frame times, first frame after load,
reclassification, memory, thread scaling, ablation of the accelerations, error against the reference.
Modes:
  --quick                 CT head only, 6 views, 256x256, small sub-experiments (< 2 minutes, 2 cores)
  (default)               head and the 512x512x432 resampled head, 36 views about the vertical axis;
                          thread scaling and ablation on the head; time budgets per orbit (< 10 minutes)
  --full                  also Marschner-Lobb, 4 orbit segments (y, x, z, skew: 144 views), both
                          projections, scaling and ablation on every scene, no time budgets
Selection (override the mode's choice):
  --scene LIST            head, big, ml (comma-separated)
  --views N               views per orbit segment (360/N degrees apart)
  --size N                image N x N (default 512)
  --threads N             worker threads of the main experiments (default: all hardware threads)
  --threads-list LIST     thread counts of the scaling experiment (default 1,2,4,... up to --threads)
  --projection P          perspective (default), parallel or both
  --zoom Z                1: the volume's box fits the image (2% margin); 2: twice as large
  --step F                sample distance as a fraction of the smallest voxel spacing (default 1)
  --budget S              seconds per orbit (one preset, one setting) of the main experiment: views are
                          taken in an order that covers the whole orbit early and the orbit stops once
                          S seconds are spent (default 15; quick 3; full and 0: no limit)
  --sub-budget S          the same for the first run of each preset in the thread-scaling (smallest
                          thread count) and ablation (an unmeasured warm-up pass) experiments; the other
                          thread counts and settings then take exactly the same views (default 3; quick 1)
  --scaling-views N       views of the thread-scaling orbit (default 12; quick: all)
  --scaling-scene LIST    scenes that get thread scaling (default: head if selected, else the first)
  --ablation-views N      views per ablation setting (default 6; quick 3)
  --ablation-scene LIST   scenes that get the ablation (default: head if selected, else the first)
  --accuracy-size N       image size of the accuracy comparison (default 128; quick 64)
  --accuracy-views N      views per preset compared with the reference (default 3; quick 1)
  --first-frame-repeats N fresh engines per preset for the first-frame time (default 1)
  --no-scaling  --no-ablation  --no-accuracy  --no-first-frame  --no-reclassify
Output:
  --out DIR               CSV files and summary.md (default bench-results)
  --data DIR              sample data folder holding ct-head/ct-head.nrrd (default: the build's)
  --check-output          re-read the CSV files after writing and fail (exit 3) if one is malformed
  -h, --help
)";

// ---------------------------------------------------------------------------------------------------
// Arguments

struct Config {
  std::string mode = "default";
  std::vector<std::string> scenes;
  std::vector<std::string> ablationScenes, scalingScenes;
  int views = 36;
  bool allSegments = false;
  int size = 512;
  int threads = 0;
  std::vector<int> threadsList;
  std::vector<bool> projections{false};  // parallel?
  double zoom = 1.0;
  double step = 1.0;
  int scalingViews = 12;  // 0: the whole orbit
  int ablationViews = 6;
  double budget = 15.0, subBudget = 3.0;  // seconds per orbit, 0: no limit
  int accuracySize = 128;
  int accuracyViews = 3;
  int firstFrameRepeats = 1;
  bool scaling = true, ablation = true, accuracy = true, firstFrame = true, reclassify = true;
  fs::path out = "bench-results";
  fs::path dataDir = TESSERA_SAMPLE_DATA_DIR;
  bool checkOutput = false;
  std::string commandLine;
};

std::vector<std::string> splitList(std::string_view s) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= s.size()) {
    const std::size_t comma = std::min(s.find(',', start), s.size());
    if (comma > start) out.emplace_back(s.substr(start, comma - start));
    start = comma + 1;
  }
  return out;
}

bool parseInt(std::string_view s, int& v) {
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  return ec == std::errc() && end == s.data() + s.size();
}

bool parseDouble(std::string_view s, double& v) {
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  return ec == std::errc() && end == s.data() + s.size() && std::isfinite(v);
}

std::string shellQuote(std::string_view a) {
  if (!a.empty() && a.find_first_of(" \t\"'$\\;&|<>*?()") == std::string_view::npos) return std::string(a);
  std::string q = "'";
  for (char c : a) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// Returns an error message, or nothing when the arguments were understood.
std::optional<std::string> parseArguments(int argc, char** argv, Config& cfg, bool& help) {
  std::vector<std::string_view> args(argv + 1, argv + argc);
  cfg.commandLine = shellQuote(argv[0]);
  for (auto a : args) cfg.commandLine += " " + shellQuote(a);
  // The mode first, so that explicit options override what it chose, wherever they stand.
  for (auto a : args) {
    if (a == "--quick") cfg.mode = "quick";
    if (a == "--full") cfg.mode = cfg.mode == "quick" ? "conflict" : "full";
  }
  if (cfg.mode == "conflict") return "--quick and --full exclude each other";
  if (cfg.mode == "quick") {
    cfg.scenes = {"head"};
    cfg.views = 6;
    cfg.size = 256;
    cfg.ablationViews = 3;
    cfg.scalingViews = 0;
    cfg.accuracySize = 64;
    cfg.accuracyViews = 1;
    cfg.budget = 3.0;
    cfg.subBudget = 1.0;
  } else if (cfg.mode == "full") {
    cfg.scenes = {"head", "big", "ml"};
    cfg.ablationScenes = cfg.scalingScenes = cfg.scenes;
    cfg.allSegments = true;
    cfg.projections = {false, true};
    cfg.scalingViews = 0;
    cfg.ablationViews = 12;
    cfg.budget = cfg.subBudget = 0.0;
  } else {
    cfg.scenes = {"head", "big"};
  }
  std::optional<int> scalingViews;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string_view a = args[i];
    auto value = [&](std::string_view& v) {
      if (i + 1 >= args.size()) return false;
      v = args[++i];
      return true;
    };
    auto intOption = [&](int& target, int lo, int hi) -> std::optional<std::string> {
      std::string_view v;
      int n = 0;
      if (!value(v) || !parseInt(v, n) || n < lo || n > hi)
        return std::string(a) + " needs an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) +
               "]";
      target = n;
      return std::nullopt;
    };
    std::optional<std::string> err;
    std::string_view v;
    if (a == "--quick" || a == "--full") {
    } else if (a == "-h" || a == "--help") {
      help = true;
    } else if (a == "--scene" || a == "--ablation-scene" || a == "--scaling-scene") {
      if (!value(v)) return std::string(a) + " needs a list of scenes";
      auto list = splitList(v);
      for (const auto& s : list)
        if (s != "head" && s != "big" && s != "ml") return "unknown scene '" + s + "' (head, big, ml)";
      if (list.empty()) return std::string(a) + " needs a list of scenes";
      (a == "--scene" ? cfg.scenes : a == "--ablation-scene" ? cfg.ablationScenes : cfg.scalingScenes) = list;
    } else if (a == "--views") {
      err = intOption(cfg.views, 1, 3600);
    } else if (a == "--size") {
      err = intOption(cfg.size, 8, 8192);
    } else if (a == "--threads") {
      err = intOption(cfg.threads, 1, 256);
    } else if (a == "--threads-list") {
      if (!value(v)) return "--threads-list needs a list of thread counts";
      cfg.threadsList.clear();
      for (const auto& s : splitList(v)) {
        int n = 0;
        if (!parseInt(s, n) || n < 1 || n > 256) return "--threads-list: '" + s + "' is not in [1, 256]";
        cfg.threadsList.push_back(n);
      }
      if (cfg.threadsList.empty()) return "--threads-list needs a list of thread counts";
    } else if (a == "--projection") {
      if (!value(v)) return "--projection needs perspective, parallel or both";
      if (v == "perspective")
        cfg.projections = {false};
      else if (v == "parallel")
        cfg.projections = {true};
      else if (v == "both")
        cfg.projections = {false, true};
      else
        return "--projection needs perspective, parallel or both";
    } else if (a == "--budget" || a == "--sub-budget") {
      double d = 0.0;
      if (!value(v) || !parseDouble(v, d) || d < 0.0)
        return std::string(a) + " needs a number of seconds >= 0";
      (a == "--budget" ? cfg.budget : cfg.subBudget) = d;
    } else if (a == "--zoom" || a == "--step") {
      double d = 0.0;
      if (!value(v) || !parseDouble(v, d) || d <= 0.0 || d > 100.0)
        return std::string(a) + " needs a number in (0, 100]";
      (a == "--zoom" ? cfg.zoom : cfg.step) = d;
    } else if (a == "--scaling-views") {
      int n = 0;
      err = intOption(n, 1, 3600);
      scalingViews = n;
    } else if (a == "--ablation-views") {
      err = intOption(cfg.ablationViews, 1, 3600);
    } else if (a == "--accuracy-size") {
      err = intOption(cfg.accuracySize, 8, 4096);
    } else if (a == "--accuracy-views") {
      err = intOption(cfg.accuracyViews, 1, 3600);
    } else if (a == "--first-frame-repeats") {
      err = intOption(cfg.firstFrameRepeats, 1, 100);
    } else if (a == "--no-scaling") {
      cfg.scaling = false;
    } else if (a == "--no-ablation") {
      cfg.ablation = false;
    } else if (a == "--no-accuracy") {
      cfg.accuracy = false;
    } else if (a == "--no-first-frame") {
      cfg.firstFrame = false;
    } else if (a == "--no-reclassify") {
      cfg.reclassify = false;
    } else if (a == "--out" || a == "--data") {
      if (!value(v)) return std::string(a) + " needs a folder";
      (a == "--out" ? cfg.out : cfg.dataDir) = fs::path(v);
    } else if (a == "--check-output") {
      cfg.checkOutput = true;
    } else {
      return "unknown argument '" + std::string(a) + "'";
    }
    if (err) return err;
  }
  if (cfg.threads == 0) cfg.threads = int(std::max(1u, std::thread::hardware_concurrency()));
  if (cfg.threadsList.empty()) {
    for (int t = 1; t < cfg.threads; t *= 2) cfg.threadsList.push_back(t);
    cfg.threadsList.push_back(cfg.threads);
  }
  if (scalingViews) cfg.scalingViews = *scalingViews;
  const std::string firstScene = std::find(cfg.scenes.begin(), cfg.scenes.end(), "head") != cfg.scenes.end()
                                     ? "head"
                                     : cfg.scenes.front();
  if (cfg.ablationScenes.empty()) cfg.ablationScenes = {firstScene};
  if (cfg.scalingScenes.empty()) cfg.scalingScenes = {firstScene};
  return std::nullopt;
}

// ---------------------------------------------------------------------------------------------------
// Machine and build

std::string firstLine(const std::string& command) {
  std::string out;
  if (FILE* p = popen(command.c_str(), "r")) {
    char buf[256];
    if (std::fgets(buf, sizeof buf, p)) out = buf;
    pclose(p);
  }
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

std::string cpuModel() {
  std::ifstream f("/proc/cpuinfo");
  std::string line;
  while (std::getline(f, line))
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) return line.substr(line.find_first_not_of(" \t", colon + 1));
    }
  return "unknown CPU";
}

// "built from X", plus HEAD at run time when the tree has moved on since the build.
std::string gitCommit() {
  std::string text = std::string("built from ") + TESSERA_BENCH_BUILD_COMMIT;
  const std::string dir = TESSERA_SOURCE_DIR;
  if (dir.empty()) return text;
  const std::string head = firstLine("git -C " + shellQuote(dir) + " rev-parse HEAD 2>/dev/null");
  if (!head.empty() && std::string_view(TESSERA_BENCH_BUILD_COMMIT).substr(0, head.size()) != head)
    text += "; HEAD is now " + head + " (rebuild to measure it)";
  return text;
}

std::string loadAverage() {
  std::ifstream f("/proc/loadavg");
  std::string one, five, fifteen;
  f >> one >> five >> fifteen;
  return one + " " + five + " " + fifteen;
}

std::string nowText() {
  const std::time_t t = std::time(nullptr);
  char buf[64];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M:%S UTC", std::gmtime(&t));
  return buf;
}

// ---------------------------------------------------------------------------------------------------
// Measurements

// CPU time the whole machine and this process have used so far (/proc/stat, /proc/self/stat, in clock
// ticks of 1/100 s): the difference over an experiment is what other processes took from it. The machine
// the benchmarks run on is shared; this says how much a number was disturbed.
struct CpuSample {
  double machineTicks = 0.0, selfTicks = 0.0;
  Clock::time_point when = Clock::now();
};

CpuSample sampleCpu() {
  CpuSample c;
  {
    std::ifstream f("/proc/stat");
    std::string cpu;
    double user = 0, nice = 0, system = 0, idle = 0, iowait = 0, irq = 0, softirq = 0, steal = 0;
    if (f >> cpu >> user >> nice >> system >> idle >> iowait >> irq >> softirq >> steal)
      c.machineTicks = user + nice + system + irq + softirq + steal;
  }
  {
    std::ifstream f("/proc/self/stat");
    std::string text((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    // Fields after the command name (which may hold spaces) start after the last ')': state is field 3,
    // utime and stime are fields 14 and 15.
    const auto close = text.rfind(')');
    if (close != std::string::npos) {
      std::istringstream rest(text.substr(close + 1));
      std::string field;
      double utime = 0, stime = 0;
      for (int i = 3; i <= 15 && rest >> field; ++i) {
        if (i == 14) utime = std::atof(field.c_str());
        if (i == 15) stime = std::atof(field.c_str());
      }
      c.selfTicks = utime + stime;
    }
  }
  c.when = Clock::now();
  return c;
}

// Cores' worth of CPU other processes used between two samples (0 on an otherwise idle machine).
double otherCores(const CpuSample& a, const CpuSample& b) {
  const double seconds = std::chrono::duration<double>(b.when - a.when).count();
  if (seconds <= 0.0) return 0.0;
  const double others = (b.machineTicks - a.machineTicks) - (b.selfTicks - a.selfTicks);
  return std::max(0.0, others / 100.0 / seconds);
}

double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

std::string projectionName(bool parallel) {
  return parallel ? "parallel" : "perspective";
}

int linearBrickSize(const glm::ivec3& dims, bool& capped) {
  const int largest = std::max({dims.x, dims.y, dims.z});
  int b = 2;
  while (b < largest) b *= 2;
  capped = b > 256;
  return std::min(b, 256);
}

struct Setting {
  std::string name;
  render::EngineOptions options;
};

class Bench {
 public:
  explicit Bench(Config cfg) : cfg_(std::move(cfg)) {}
  int run();

 private:
  void runScene(const BenchVolume& v);
  // Renders the views in coverage order until `budget` seconds are spent (0: all), after setting the
  // preset's transfer function and one warm-up frame unless the caller has already done both.
  RunSummary orbit(render::Raycaster& rc, const BenchVolume& v, const Preset& p,
                   const std::vector<OrbitView>& views, const std::string& experiment,
                   const std::string& setting, bool parallel, double budget, bool prepare = true);
  // orbit() for comparisons: the first call per preset runs within the sub-budget and records which views
  // it took in `measured`; later calls for that preset take exactly those views, without a budget, so
  // every thread count or setting is timed on the same views.
  void sameViewsOrbit(render::Raycaster& rc, const BenchVolume& v, const Preset& p,
                      const std::vector<OrbitView>& views, const std::string& experiment,
                      const std::string& setting, bool parallel, bool prepare,
                      std::map<std::string, std::vector<OrbitView>>& measured);
  void firstFrame(const BenchVolume& v, const std::vector<Preset>& presets, const render::View& view);
  void reclassify(render::Raycaster& rc, const BenchVolume& v, const std::vector<Preset>& presets,
                  const render::View& view);
  void scaling(const BenchVolume& v, const std::vector<Preset>& presets, const std::vector<OrbitView>& views,
               bool parallel);
  void ablation(const BenchVolume& v, const std::vector<Preset>& presets, const std::vector<OrbitView>& views,
                bool parallel);
  void accuracy(const BenchVolume& v, const std::vector<Preset>& presets, bool parallel);
  void recordMemory(const render::Raycaster& rc, const BenchVolume& v, const std::string& preset,
                    const std::string& setting);
  void memoryByBrickSize(const BenchVolume& v, const Preset& p, const render::View& view);
  render::EngineOptions mainOptions() const {
    render::EngineOptions o;
    o.threads = cfg_.threads;
    return o;
  }
  double sampleDistance(const BenchVolume& v) const { return cfg_.step * minSpacing(v.volume->geometry()); }
  std::string summary(double seconds) const;
  void progress(const std::string& s) const { std::cerr << "[bench] " << s << std::endl; }

  Config cfg_;
  std::string machine_, commit_, loadStart_, loadEnd_;
  double otherCores_ = 0.0;
  Results results_;

  CsvTable frames_{"frames",
                   {"experiment",
                    "scene",
                    "preset",
                    "shaded",
                    "blend",
                    "projection",
                    "setting",
                    "brick_size",
                    "segment",
                    "view",
                    "angle",
                    "threads",
                    "width",
                    "height",
                    "frame_ms",
                    "engine_ms",
                    "setup_ms",
                    "entry_points_ms",
                    "traversal_ms",
                    "finish_ms",
                    "rays",
                    "samples",
                    "shaded_samples",
                    "samples_per_s_per_core",
                    "shaded_samples_per_s_per_core",
                    "skipped_entry_point",
                    "skipped_brick",
                    "skipped_node",
                    "skipped_cell_cache",
                    "cells_marked_invisible",
                    "terminated_early",
                    "brick_visits",
                    "bricks_skipped",
                    "gradients_computed",
                    "gradient_cache_hits"}};
  CsvTable setup_{"setup",
                  {"experiment", "scene", "preset", "shaded", "what", "repeat", "threads", "construct_ms",
                   "set_volume_ms", "bricking_ms", "set_tf_ms", "classification_ms", "first_render_ms",
                   "total_ms", "steady_frame_ms"}};
  CsvTable memory_{
      "memory",
      {"scene", "preset", "setting", "brick_size", "threads", "volume_bytes", "brick_bytes", "padding_bytes",
       "octree_bytes", "cell_cache_bytes", "gradient_cache_bytes", "frame_bytes", "acceleration_fraction"}};
  CsvTable accuracy_{"accuracy",
                     {"scene", "preset", "shaded", "blend", "projection", "segment", "view", "angle", "size",
                      "rmse", "max_abs", "psnr", "ssim", "engine_ms", "reference_ms"}};
};

RunSummary Bench::orbit(render::Raycaster& rc, const BenchVolume& v, const Preset& p,
                        const std::vector<OrbitView>& views, const std::string& experiment,
                        const std::string& setting, bool parallel, double budget, bool prepare) {
  if (prepare) {
    rc.setTransferFunction(p.tf);
    rc.render(p.appearance, views.front().view);  // warm-up: brick caches, cell cache, tables
  }
  RunSummary r;
  r.planned = views.size();
  r.experiment = experiment;
  r.scene = v.name;
  r.preset = p.name;
  r.projection = projectionName(parallel);
  r.setting = setting;
  r.shaded = p.shaded();
  r.brickSize = rc.options().brickSize;
  std::vector<double> ms, samples, shaded;
  double seconds = 0.0, allSamples = 0.0, allShaded = 0.0;
  const CpuSample cpu0 = sampleCpu();
  for (const OrbitView& ov : coverageOrder(views)) {
    if (budget > 0.0 && seconds >= budget) break;
    const auto t0 = Clock::now();
    const render::Image img = rc.render(p.appearance, ov.view);
    const double frameMs = msSince(t0);
    const render::FrameStats& s = rc.lastStats();
    const auto& c = s.counters;
    const double perCore = 1.0 / (frameMs / 1000.0) / std::max(s.threads, 1);
    r.threads = s.threads;
    ms.push_back(frameMs);
    samples.push_back(double(c.samples));
    shaded.push_back(double(c.samplesShaded));
    seconds += frameMs / 1000.0;
    allSamples += double(c.samples);
    allShaded += double(c.samplesShaded);
    frames_.add()
        .set("experiment", experiment)
        .set("scene", v.name)
        .set("preset", p.name)
        .set("shaded", p.shaded())
        .set("blend", p.blendName())
        .set("projection", r.projection)
        .set("setting", setting)
        .set("brick_size", r.brickSize)
        .set("segment", ov.segment)
        .set("view", ov.index)
        .set("angle", ov.angle)
        .set("threads", s.threads)
        .set("width", img.width)
        .set("height", img.height)
        .set("frame_ms", frameMs)
        .set("engine_ms", s.timings.totalMs)
        .set("setup_ms", s.timings.setupMs)
        .set("entry_points_ms", s.timings.entryPointsMs)
        .set("traversal_ms", s.timings.traversalMs)
        .set("finish_ms", s.timings.finishMs)
        .set("rays", c.rays)
        .set("samples", c.samples)
        .set("shaded_samples", c.samplesShaded)
        .set("samples_per_s_per_core", double(c.samples) * perCore)
        .set("shaded_samples_per_s_per_core", double(c.samplesShaded) * perCore)
        .set("skipped_entry_point", c.skippedByEntryPoint)
        .set("skipped_brick", c.skippedByBrick)
        .set("skipped_node", c.skippedByNode)
        .set("skipped_cell_cache", c.skippedByCellCache)
        .set("cells_marked_invisible", c.cellsMarkedInvisible)
        .set("terminated_early", c.raysTerminatedEarly)
        .set("brick_visits", c.brickVisits)
        .set("bricks_skipped", c.bricksSkipped)
        .set("gradients_computed", c.gradientsComputed)
        .set("gradient_cache_hits", c.gradientCacheHits);
  }
  r.ms = summarize(ms);
  r.samples = summarize(samples).median;
  r.shadedSamples = summarize(shaded).median;
  r.rate = allSamples / seconds / r.threads;
  r.shadedRate = allShaded / seconds / r.threads;
  r.otherCores = otherCores(cpu0, sampleCpu());
  results_.runs.push_back(r);
  return r;
}

void Bench::recordMemory(const render::Raycaster& rc, const BenchVolume& v, const std::string& preset,
                         const std::string& setting) {
  MemoryRow row;
  row.scene = v.name;
  row.preset = preset;
  row.setting = setting;
  row.brickSize = rc.options().brickSize;
  row.threads = rc.lastStats().threads;
  row.m = rc.memory();
  results_.memory.push_back(row);
  const auto& m = row.m;
  const std::size_t padding = m.brickBytes > m.volumeBytes ? m.brickBytes - m.volumeBytes : 0;
  memory_.add()
      .set("scene", v.name)
      .set("preset", preset)
      .set("setting", setting)
      .set("brick_size", row.brickSize)
      .set("threads", row.threads)
      .set("volume_bytes", std::uint64_t(m.volumeBytes))
      .set("brick_bytes", std::uint64_t(m.brickBytes))
      .set("padding_bytes", std::uint64_t(padding))
      .set("octree_bytes", std::uint64_t(m.octreeBytes))
      .set("cell_cache_bytes", std::uint64_t(m.cellCacheBytes))
      .set("gradient_cache_bytes", std::uint64_t(m.gradientCacheBytes))
      .set("frame_bytes", std::uint64_t(m.frameBytes))
      .set("acceleration_fraction", m.accelerationFraction());
}

// A fresh engine per brick size, one frame of a shaded preset: what each brick size costs in memory,
// free of what earlier frames left allocated (gradient caches keep their largest size).
void Bench::memoryByBrickSize(const BenchVolume& v, const Preset& p, const render::View& view) {
  bool capped = false;
  const int linear = linearBrickSize(v.volume->dims(), capped);
  std::vector<int> sizes{8, 16, 32, 64};
  if (linear > 64) sizes.push_back(linear);
  for (int b : sizes) {
    render::EngineOptions o = mainOptions();
    o.brickSize = b;
    render::Raycaster rc(o);
    rc.setVolume(v.volume);
    rc.setTransferFunction(p.tf);
    rc.render(p.appearance, view);
    recordMemory(rc, v, p.name, "fresh, 1 frame");
  }
}

void Bench::firstFrame(const BenchVolume& v, const std::vector<Preset>& presets, const render::View& view) {
  for (const Preset& p : presets) {
    std::vector<double> total, setVolume, first;
    for (int rep = 0; rep < cfg_.firstFrameRepeats; ++rep) {
      const auto t0 = Clock::now();
      render::Raycaster rc(mainOptions());
      const double constructMs = msSince(t0);
      const auto t1 = Clock::now();
      rc.setVolume(v.volume);
      const double setVolumeMs = msSince(t1);
      const auto t2 = Clock::now();
      rc.setTransferFunction(p.tf);
      const double setTfMs = msSince(t2);
      const auto t3 = Clock::now();
      rc.render(p.appearance, view);
      const double renderMs = msSince(t3);
      const double totalMs = msSince(t0);
      total.push_back(totalMs);
      setVolume.push_back(setVolumeMs);
      first.push_back(renderMs);
      setup_.add()
          .set("experiment", "first_frame")
          .set("scene", v.name)
          .set("preset", p.name)
          .set("shaded", p.shaded())
          .set("what", "fresh Raycaster + setVolume + setTransferFunction + render")
          .set("repeat", rep)
          .set("threads", rc.lastStats().threads)
          .set("construct_ms", constructMs)
          .set("set_volume_ms", setVolumeMs)
          .set("bricking_ms", rc.lastBrickingMs())
          .set("set_tf_ms", setTfMs)
          .set("classification_ms", rc.lastClassificationMs())
          .set("first_render_ms", renderMs)
          .set("total_ms", totalMs);
    }
    results_.firstFrames.push_back(
        {v.name, p.name, summarize(total), summarize(setVolume), summarize(first)});
  }
}

transfer::TransferFunction shifted(transfer::TransferFunction tf, double delta) {
  for (auto& c : tf.color) c.x += delta;
  for (auto& o : tf.opacity) o.x += delta;
  return tf;
}

void Bench::reclassify(render::Raycaster& rc, const BenchVolume& v, const std::vector<Preset>& presets,
                       const render::View& view) {
  // The edits a user makes: moving the first preset's ramp a little (three times), then switching
  // between presets. Each is timed from a steady state of the previous transfer function.
  const double delta = v.name == "ml" ? 0.01 : 20.0;
  struct Edit {
    std::string what;
    transfer::TransferFunction tf;
    const Preset* preset;
  };
  std::vector<Edit> edits;
  for (int k = 1; k <= 3; ++k)
    edits.push_back({presets[0].name + " moved by " + fixed(k * delta, v.name == "ml" ? 2 : 0),
                     shifted(presets[0].tf, k * delta), &presets[0]});
  for (std::size_t i = 1; i < presets.size(); ++i)
    edits.push_back({presets[i - 1].name + " -> " + presets[i].name, presets[i].tf, &presets[i]});
  edits.push_back({presets.back().name + " -> " + presets[0].name, presets[0].tf, &presets[0]});
  rc.setTransferFunction(presets[0].tf);
  rc.render(presets[0].appearance, view);
  rc.render(presets[0].appearance, view);
  for (const Edit& e : edits) {
    const auto t0 = Clock::now();
    rc.setTransferFunction(e.tf);
    const double setTfMs = msSince(t0);
    const double classificationMs = rc.lastClassificationMs();
    const auto t1 = Clock::now();
    rc.render(e.preset->appearance, view);
    const double firstMs = msSince(t1);
    const auto t2 = Clock::now();
    rc.render(e.preset->appearance, view);
    const double steadyMs = msSince(t2);
    results_.reclassifications.push_back({v.name, e.what, setTfMs, classificationMs, firstMs, steadyMs});
    setup_.add()
        .set("experiment", "reclassify")
        .set("scene", v.name)
        .set("preset", e.preset->name)
        .set("shaded", e.preset->shaded())
        .set("what", e.what)
        .set("repeat", 0)
        .set("threads", rc.lastStats().threads)
        .set("set_tf_ms", setTfMs)
        .set("classification_ms", classificationMs)
        .set("first_render_ms", firstMs)
        .set("total_ms", setTfMs + firstMs)
        .set("steady_frame_ms", steadyMs);
  }
}

void Bench::sameViewsOrbit(render::Raycaster& rc, const BenchVolume& v, const Preset& p,
                           const std::vector<OrbitView>& views, const std::string& experiment,
                           const std::string& setting, bool parallel, bool prepare,
                           std::map<std::string, std::vector<OrbitView>>& measured) {
  const auto it = measured.find(p.name);
  if (it != measured.end()) {
    orbit(rc, v, p, it->second, experiment, setting, parallel, 0.0, prepare);
    results_.runs.back().planned = views.size();
    return;
  }
  const RunSummary r = orbit(rc, v, p, views, experiment, setting, parallel, cfg_.subBudget, prepare);
  std::vector<OrbitView> taken = coverageOrder(views);
  taken.resize(r.ms.count);
  measured[p.name] = std::move(taken);
}

void Bench::scaling(const BenchVolume& v, const std::vector<Preset>& presets,
                    const std::vector<OrbitView>& views, bool parallel) {
  render::EngineOptions o = mainOptions();
  o.threads = cfg_.threadsList.front();
  render::Raycaster rc(o);
  rc.setVolume(v.volume);
  // The first (smallest) thread count runs within the time budget; the others take the same views.
  std::map<std::string, std::vector<OrbitView>> measured;
  for (int t : cfg_.threadsList) {
    o.threads = t;
    rc.setOptions(o);
    progress(v.name + ": thread scaling, " + std::to_string(t) + " threads");
    for (const Preset& p : presets)
      sameViewsOrbit(rc, v, p, views, "threads", "all-on", parallel, true, measured);
  }
}

void Bench::ablation(const BenchVolume& v, const std::vector<Preset>& presets,
                     const std::vector<OrbitView>& views, bool parallel) {
  std::vector<Setting> settings;
  const render::EngineOptions on = mainOptions();
  settings.push_back({"all-on", on});
  auto without = [&](const char* name, bool render::EngineOptions::*flag) {
    render::EngineOptions o = on;
    o.*flag = false;
    settings.push_back({name, o});
  };
  without("no-entry-points", &render::EngineOptions::entryPoints);
  without("no-cell-cache", &render::EngineOptions::cellCache);
  without("no-brick-skipping", &render::EngineOptions::brickSkipping);
  without("no-gradient-cache", &render::EngineOptions::gradientCache);
  without("no-early-termination", &render::EngineOptions::earlyTermination);
  render::EngineOptions off = on;
  off.entryPoints = off.cellCache = off.brickSkipping = off.gradientCache = off.earlyTermination = false;
  settings.push_back({"all-off", off});
  for (int b : {8, 16, 64}) {
    render::EngineOptions o = on;
    o.brickSize = b;
    settings.push_back({"brick-" + std::to_string(b), o});
  }
  bool capped = false;
  render::EngineOptions lin = on;
  lin.brickSize = linearBrickSize(v.volume->dims(), capped);
  results_.linearCapped = results_.linearCapped || capped;
  settings.push_back({"linear-" + std::to_string(lin.brickSize) + (capped ? "-capped" : ""), lin});

  // Presets outside, settings inside: the transfer function is set once per preset. Every measured pass
  // follows an unmeasured pass over the same views with the same transfer function and brick size - the
  // previous setting's, or a warm-up pass after the transfer-function change and after each rebrick -
  // so that no setting pays for filling the cell cache and the other per-view state the others reuse.
  // The first warm-up pass of a preset runs within the sub-budget and fixes its views.
  render::Raycaster rc(on);
  rc.setVolume(v.volume);
  for (const Preset& p : presets) {
    progress(v.name + ": ablation, " + p.name);
    rc.setTransferFunction(p.tf);
    std::vector<OrbitView> taken;
    int warmBrickSize = 0;
    for (const Setting& s : settings) {
      rc.setOptions(s.options);
      if (s.options.brickSize != warmBrickSize) {
        double seconds = 0.0;
        const bool first = taken.empty();
        for (const OrbitView& ov : first ? coverageOrder(views) : taken) {
          if (first && cfg_.subBudget > 0.0 && seconds >= cfg_.subBudget) break;
          const auto t0 = Clock::now();
          rc.render(p.appearance, ov.view);
          seconds += msSince(t0) / 1000.0;
          if (first) taken.push_back(ov);
        }
        warmBrickSize = s.options.brickSize;
      }
      orbit(rc, v, p, taken, "ablation", s.name, parallel, 0.0, false);
      results_.runs.back().planned = views.size();
    }
  }
}

void Bench::accuracy(const BenchVolume& v, const std::vector<Preset>& presets, bool parallel) {
  const auto views = spreadViews(
      makeOrbit(v.volume->geometry(), cfg_.views, cfg_.allSegments, parallel, cfg_.accuracySize, cfg_.zoom),
      cfg_.accuracyViews);
  render::Raycaster rc(mainOptions());
  rc.setVolume(v.volume);
  for (const Preset& p : presets) {
    rc.setTransferFunction(p.tf);
    AccuracyRow worst{v.name, p.name, parallel, {0.0, 0.0, std::numeric_limits<double>::infinity(), 1.0}};
    for (const OrbitView& ov : views) {
      const auto t0 = Clock::now();
      const render::Image engine = rc.render(p.appearance, ov.view);
      const double engineMs = msSince(t0);
      const auto t1 = Clock::now();
      const render::Image ref =
          reference::renderReference(*v.volume, p.tf, p.appearance, ov.view, cfg_.threads);
      const double refMs = msSince(t1);
      const reference::ImageError e = reference::compare(engine, ref);
      worst.error.rmse = std::max(worst.error.rmse, e.rmse);
      worst.error.maxAbs = std::max(worst.error.maxAbs, e.maxAbs);
      worst.error.psnr = std::min(worst.error.psnr, e.psnr);
      worst.error.ssim = std::min(worst.error.ssim, e.ssim);
      accuracy_.add()
          .set("scene", v.name)
          .set("preset", p.name)
          .set("shaded", p.shaded())
          .set("blend", p.blendName())
          .set("projection", projectionName(parallel))
          .set("segment", ov.segment)
          .set("view", ov.index)
          .set("angle", ov.angle)
          .set("size", cfg_.accuracySize)
          .set("rmse", e.rmse)
          .set("max_abs", e.maxAbs)
          .set("psnr", std::isinf(e.psnr) ? 999.0 : e.psnr)
          .set("ssim", e.ssim)
          .set("engine_ms", engineMs)
          .set("reference_ms", refMs);
    }
    results_.accuracy.push_back(worst);
  }
}

void Bench::runScene(const BenchVolume& v) {
  const auto presets = presetsFor(v, sampleDistance(v));
  const bool doAblation = cfg_.ablation && std::find(cfg_.ablationScenes.begin(), cfg_.ablationScenes.end(),
                                                     v.name) != cfg_.ablationScenes.end();
  for (bool parallel : cfg_.projections) {
    const auto views =
        makeOrbit(v.volume->geometry(), cfg_.views, cfg_.allSegments, parallel, cfg_.size, cfg_.zoom);
    const std::string proj = projectionName(parallel);
    if (cfg_.firstFrame && !parallel) {
      progress(v.name + ": first frame after load");
      firstFrame(v, presets, views.front().view);
    }
    progress(v.name + ": orbit of " + std::to_string(views.size()) + " views (" + proj + ")");
    {
      render::Raycaster rc(mainOptions());
      rc.setVolume(v.volume);
      for (const Preset& p : presets) {
        const RunSummary r = orbit(rc, v, p, views, "orbit", "all-on", parallel, cfg_.budget);
        progress("  " + p.name + ": median " + fixed(r.ms.median, 1) + " ms over " +
                 std::to_string(r.ms.count) + " views");
        if (!parallel) recordMemory(rc, v, p.name, "all-on");
      }
      if (!parallel) {
        progress(v.name + ": memory by brick size");
        memoryByBrickSize(v, presets.front(), views.front().view);
      }
      if (cfg_.reclassify && !parallel) {
        progress(v.name + ": reclassification");
        reclassify(rc, v, presets, views.front().view);
      }
    }
    const bool doScaling =
        cfg_.scaling && cfg_.threadsList.size() > 1 &&
        std::find(cfg_.scalingScenes.begin(), cfg_.scalingScenes.end(), v.name) != cfg_.scalingScenes.end();
    if (doScaling) scaling(v, presets, spreadViews(views, cfg_.scalingViews), parallel);
    if (doAblation) ablation(v, presets, spreadViews(views, cfg_.ablationViews), parallel);
    if (cfg_.accuracy) {
      progress(v.name + ": accuracy against the reference (" + std::to_string(cfg_.accuracySize) + "^2)");
      accuracy(v, presets, parallel);
    }
  }
}

int Bench::run() {
  const auto start = Clock::now();
  const CpuSample cpuStart = sampleCpu();
  loadStart_ = loadAverage();
  machine_ = cpuModel() + ", " + std::to_string(std::thread::hardware_concurrency()) + " hardware threads";
  commit_ = gitCommit();

  std::optional<BenchVolume> head;
  auto needHead = [&]() -> const BenchVolume& {
    if (!head) {
      progress("reading the CT head from " + cfg_.dataDir.string());
      head = loadHead(cfg_.dataDir);
    }
    return *head;
  };
  // Fail before creating anything when the sample data is missing.
  if (std::any_of(cfg_.scenes.begin(), cfg_.scenes.end(), [](const std::string& n) { return n != "ml"; }))
    needHead();
  fs::create_directories(cfg_.out);
  for (const std::string& name : cfg_.scenes) {
    BenchVolume v;
    if (name == "head") {
      v = needHead();
    } else if (name == "big") {
      const BenchVolume& h = needHead();
      progress("resampling the head to 512x512x432");
      v = resampleVolume(h, glm::ivec3(512, 512, 432), "big", cfg_.threads);
    } else {
      v = marschnerLobb(128);
    }
    setup_.add()
        .set("experiment", "prepare")
        .set("scene", v.name)
        .set("what", v.preparation)
        .set("threads", v.name == "big" ? cfg_.threads : 1)
        .set("total_ms", v.preparationMs);
    runScene(v);
    results_.scenes.push_back({v.name, v.description, v.preparation, v.preparationMs});
  }

  for (const CsvTable* t : {&frames_, &setup_, &memory_, &accuracy_}) t->write(cfg_.out);
  otherCores_ = otherCores(cpuStart, sampleCpu());
  loadEnd_ = loadAverage();
  const std::string md = summary(msSince(start) / 1000.0);
  {
    const fs::path p = cfg_.out / "summary.md";
    std::ofstream f(p);
    f << md;
    if (!f) throw util::Error(p.string(), "", "cannot write the summary");
  }
  std::cout << md << std::flush;

  if (cfg_.checkOutput) {
    std::vector<std::string> problems;
    auto check = [&](const CsvTable& t, std::vector<std::string> numeric) {
      for (auto& p : checkCsv(cfg_.out, t, numeric)) problems.push_back(std::move(p));
    };
    check(frames_, {"frame_ms", "engine_ms", "samples", "shaded_samples", "samples_per_s_per_core", "threads",
                    "view"});
    check(setup_, {"total_ms", "set_volume_ms", "first_render_ms", "set_tf_ms", "classification_ms"});
    check(memory_, {"volume_bytes", "brick_bytes", "acceleration_fraction"});
    check(accuracy_, {"rmse", "max_abs", "psnr", "ssim"});
    // Every experiment that ran must have left rows.
    if (frames_.rowCount() == 0) problems.push_back("frames.csv has no rows");
    if (cfg_.firstFrame && setup_.rowCount() == 0) problems.push_back("setup.csv has no rows");
    if (memory_.rowCount() == 0) problems.push_back("memory.csv has no rows");
    if (cfg_.accuracy && accuracy_.rowCount() == 0) problems.push_back("accuracy.csv has no rows");
    if (!fs::exists(cfg_.out / "summary.md") || fs::file_size(cfg_.out / "summary.md") == 0)
      problems.push_back("summary.md is missing or empty");
    for (const auto& p : problems) std::cerr << "check-output: " << p << "\n";
    if (!problems.empty()) return kExitBadOutput;
    std::cerr << "check-output: "
              << frames_.rowCount() + setup_.rowCount() + memory_.rowCount() + accuracy_.rowCount()
              << " rows in 4 CSV files, all well formed\n";
  }
  return 0;
}

std::string Bench::summary(double seconds) const {
  RunInfo info;
  info.commandLine = cfg_.commandLine;
  info.mode = cfg_.mode;
  info.machine = machine_;
  info.commit = commit_;
  info.build = std::string(TESSERA_BENCH_BUILD_TYPE) + ", compiler " + __VERSION__;
  info.date = nowText();
  info.outDir = cfg_.out.string();
  info.seconds = seconds;
  info.load = "load average " + loadStart_ + " at the start, " + loadEnd_ +
              " at the end; other processes used " + fixed(otherCores_, 2) +
              " cores on average during the run";
  info.size = cfg_.size;
  info.views = cfg_.views;
  info.threads = cfg_.threads;
  info.firstFrameRepeats = cfg_.firstFrameRepeats;
  info.accuracySize = cfg_.accuracySize;
  info.accuracyViews = cfg_.accuracyViews;
  info.allSegments = cfg_.allSegments;
  info.zoom = cfg_.zoom;
  info.step = cfg_.step;
  info.budget = cfg_.budget;
  info.subBudget = cfg_.subBudget;
  info.threadsList = cfg_.threadsList;
  return summaryMarkdown(info, results_);
}

}  // namespace
}  // namespace tessera::bench

int main(int argc, char** argv) {
  using namespace tessera::bench;
  Config cfg;
  bool help = false;
  if (auto err = parseArguments(argc, argv, cfg, help)) {
    std::cerr << "tessera-bench: " << *err << "\n\n" << kUsage;
    return kExitUsage;
  }
  if (help) {
    std::cout << kUsage;
    return 0;
  }
  try {
    Bench bench(std::move(cfg));
    return bench.run();
  } catch (const std::exception& e) {
    std::cerr << "tessera-bench: " << e.what() << "\n";
    return kExitError;
  }
}
