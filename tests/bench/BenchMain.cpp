// SPDX-License-Identifier: MIT
// tessera-bench: frame-level benchmarks of the engine (render::Raycaster) - orbit frame times, first
// frame after load, reclassification latency, memory, thread scaling, an ablation of every acceleration
// and the error against the reference renderer. Arguments and orchestration only: the settings are in
// BenchConfig, the experiments in BenchExperiments, the scenes in BenchScenes, the machine and build
// information in BenchMachine, the CSV / markdown output in BenchReport. docs/benchmarks.md explains the
// tables.
// Progress goes to stderr; the markdown summary to stdout and <out>/summary.md.
// Exit status: 0 success, 1 an error (message on stderr), 2 bad arguments, 3 --check-output found a
// malformed CSV.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <exception>
#include <fstream>
#include <iostream>
#include <iterator>
#include <optional>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "core/util/Error.h"
#include "tests/bench/BenchConfig.h"
#include "tests/bench/BenchExperiments.h"
#include "tests/bench/BenchMachine.h"
#include "tests/bench/BenchReport.h"
#include "tests/bench/BenchScenes.h"
#include "tests/bench/BenchSharedData.h"

#ifndef TESSERA_BENCH_BUILD_TYPE
#define TESSERA_BENCH_BUILD_TYPE "unknown"
#endif
#ifndef TESSERA_VERSION
#define TESSERA_VERSION "unknown"
#endif

namespace tessera::bench {
namespace {

namespace fs = std::filesystem;

constexpr int kExitError = 1, kExitUsage = 2, kExitBadOutput = 3;

constexpr const char* kUsage = R"(Usage: tessera-bench [options]
Frame-level benchmarks of the engine (docs/benchmarks.md): orbit frame times, first frame after load,
reclassification, memory, thread scaling, ablation of the accelerations, error against the reference.
Modes:
  --quick                 CT head only, 6 views, 256x256, small sub-experiments (< 2 minutes, 2 cores)
  (default)               head, the 512x512x432 resampled head and the chest series, 36 views about the vertical axis;
                          thread scaling and ablation on the head; time budgets per orbit (< 10 minutes)
  --full                  also the 1 GiB chest and Marschner-Lobb, 4 orbit segments (y, x, z, skew: 104 views, taken
                          in coverage order, 8 s per orbit, 2 s sub-budget), both projections (~20-25 minutes)
Selection (override the mode's choice):
  --scene LIST            head, big, chest, chest-big, ml (comma-separated); chest: the LIDC chest CT series,
                          chest-big: the chest resampled to 1024x1024x512 int16 (1 GiB)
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
  --no-roofline           skip the in-cache roofline (the kernel on a 32^3 block of the head, in L2)
Output:
  --out DIR               CSV files and summary.md (default bench-results)
  --data DIR              sample data folder holding ct-head/ct-head.nrrd (default: the build's)
  --shared-data DIR       the shared data holding ct-chest-lidc0314/ (default: ../shared/data)
  --check-output          re-read the CSV files after writing and fail (exit 3) if one is malformed
  -h, --help              this text
  --version               the program's version
)";

// ---------------------------------------------------------------------------------------------------
// Arguments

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

// The options that take one integer in [lo, hi].
struct IntOption {
  std::string_view name;
  int Config::*field;
  int lo, hi;
};
constexpr IntOption kIntOptions[] = {
    {"--views", &Config::views, 1, 3600},
    {"--size", &Config::size, 8, 8192},
    {"--threads", &Config::threads, 1, 256},
    {"--scaling-views", &Config::scalingViews, 1, 3600},
    {"--ablation-views", &Config::ablationViews, 1, 3600},
    {"--accuracy-size", &Config::accuracySize, 8, 4096},
    {"--accuracy-views", &Config::accuracyViews, 1, 3600},
    {"--first-frame-repeats", &Config::firstFrameRepeats, 1, 100},
};

// Returns an error message, or nothing when the arguments were understood.
std::optional<std::string> parseArguments(int argc, char** argv, Config& cfg, bool& help, bool& version) {
  std::vector<std::string_view> args(argv + 1, argv + argc);
  cfg.commandLine = shellQuote(argv[0]);
  for (auto a : args) cfg.commandLine.append(" ").append(shellQuote(a));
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
    // About 20-25 minutes on 2 cores: every scene and both projections under time budgets (the
    // 104-view orbits that time every view are tessera-vtk-bench --full's, beside fixed point).
    cfg.scenes = {"head", "big", "chest", "chest-big", "ml"};
    cfg.allSegments = true;
    cfg.views = 26;
    cfg.projections = {false, true};
    cfg.budget = 8.0;
    cfg.subBudget = 2.0;
  } else {
    cfg.scenes = {"head", "big", "chest"};
  }
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string_view a = args[i];
    auto value = [&](std::string_view& v) {
      if (i + 1 >= args.size()) return false;
      v = args[++i];
      return true;
    };
    const auto intOption = std::find_if(std::begin(kIntOptions), std::end(kIntOptions),
                                        [&](const IntOption& o) { return o.name == a; });
    std::string_view v;
    if (intOption != std::end(kIntOptions)) {
      int n = 0;
      if (!value(v) || !parseInt(v, n) || n < intOption->lo || n > intOption->hi)
        return std::string(a) + " needs an integer in [" + std::to_string(intOption->lo) + ", " +
               std::to_string(intOption->hi) + "]";
      cfg.*intOption->field = n;
    } else if (a == "--quick" || a == "--full") {
    } else if (a == "-h" || a == "--help") {
      help = true;
    } else if (a == "--version") {
      version = true;
    } else if (a == "--scene" || a == "--ablation-scene" || a == "--scaling-scene") {
      if (!value(v)) return std::string(a) + " needs a list of scenes";
      auto list = splitList(v);
      for (const auto& s : list)
        if (s != "head" && s != "big" && s != "chest" && s != "chest-big" && s != "ml")
          return "unknown scene '" + s + "' (head, big, chest, chest-big, ml)";
      if (list.empty()) return std::string(a) + " needs a list of scenes";
      (a == "--scene" ? cfg.scenes : a == "--ablation-scene" ? cfg.ablationScenes : cfg.scalingScenes) = list;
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
    } else if (a == "--no-roofline") {
      cfg.roofline = false;
    } else if (a == "--out" || a == "--data" || a == "--shared-data") {
      if (!value(v)) return std::string(a) + " needs a folder";
      (a == "--out" ? cfg.out : a == "--data" ? cfg.dataDir : cfg.sharedDataDir) = fs::path(v);
    } else if (a == "--check-output") {
      cfg.checkOutput = true;
    } else {
      return "unknown argument '" + std::string(a) + "'";
    }
  }
  if (cfg.threads == 0) cfg.threads = int(std::max(1u, std::thread::hardware_concurrency()));
  if (cfg.threadsList.empty()) {
    for (int t = 1; t < cfg.threads; t *= 2) cfg.threadsList.push_back(t);
    cfg.threadsList.push_back(cfg.threads);
  }
  const std::string firstScene = std::find(cfg.scenes.begin(), cfg.scenes.end(), "head") != cfg.scenes.end()
                                     ? "head"
                                     : cfg.scenes.front();
  if (cfg.ablationScenes.empty()) cfg.ablationScenes = {firstScene};
  if (cfg.scalingScenes.empty()) cfg.scalingScenes = {firstScene};
  return std::nullopt;
}

}  // namespace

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
  if (std::any_of(cfg_.scenes.begin(), cfg_.scenes.end(),
                  [](const std::string& n) { return n == "head" || n == "big"; }))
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
    } else if (name == "chest" || name == "chest-big") {
      progress("reading the chest series from " + cfg_.sharedDataDir.string());
      v = loadSharedScene("chest", cfg_.sharedDataDir);
      if (name == "chest-big") {
        progress("resampling the chest to 1024x1024x512");
        v = resampleVolume(v, glm::ivec3(1024, 1024, 512), "chest-big", cfg_.threads);
      }
    } else {
      v = marschnerLobb(128);
    }
    setup_.add()
        .set("experiment", "prepare")
        .set("scene", v.name)
        .set("what", v.preparation)
        .set("threads", v.name == "big" || v.name == "chest-big" ? cfg_.threads : 1)
        .set("total_ms", v.preparationMs);
    runScene(v);
    results_.scenes.push_back({v.name, v.description, v.preparation, v.preparationMs});
  }

  if (cfg_.roofline && head) {
    progress("in-cache roofline: the kernel on a 32^3 block of the head");
    roofline(*head);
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

}  // namespace tessera::bench

int main(int argc, char** argv) {
  using namespace tessera::bench;
  Config cfg;
  bool help = false, version = false;
  if (auto err = parseArguments(argc, argv, cfg, help, version)) {
    std::cerr << "tessera-bench: " << *err << "\n\n" << kUsage;
    return kExitUsage;
  }
  if (help) {
    std::cout << kUsage;
    return 0;
  }
  if (version) {
    std::cout << "tessera-bench " << TESSERA_VERSION << '\n';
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
