// SPDX-License-Identifier: MIT
#include "tests/bench/vtk/VtkBenchDriver.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <thread>

#include "core/util/Error.h"
#include "tests/bench/BenchMachine.h"
#include "tests/bench/vtk/VtkBenchProcess.h"
#include "tests/bench/vtk/VtkBenchReport.h"
#include "tests/bench/vtk/VtkBenchResults.h"

#ifndef TESSERA_BENCH_BUILD_TYPE
#define TESSERA_BENCH_BUILD_TYPE "unknown"
#endif

namespace tessera::vtkbench {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> childArgs(const Config& c, const Job& job) {
  std::vector<std::string> args = c.args;
  args.insert(args.end(), {"--out", c.out.string(), "--job", job.spec()});
  return args;
}

std::vector<JobResult> runJobs(const Config& c) {
  const std::vector<Job> jobs = plannedJobs(c);
  std::vector<JobResult> results;
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    std::cerr << "tessera-vtk-bench: [" << i + 1 << "/" << jobs.size() << "] " << jobs[i].id() << "\n";
    const auto t0 = bench::Clock::now();
    const int status = runSelf(childArgs(c, jobs[i]));
    results.push_back(loadJobResult(c.out, jobs[i], status));
    std::cerr << "tessera-vtk-bench:   " << (results.back().ok ? "done" : results.back().problem) << " in "
              << bench::fixed(bench::msSince(t0) / 1000.0, 1) << " s\n";
  }
  return results;
}

std::map<std::string, SceneData> loadScenes(const Config& c) {
  std::map<std::string, SceneData> scenes;
  for (const auto& name : c.scenes)
    scenes.emplace(name, loadScene(name, c.dataDir, c.sharedDataDir, c.threads));
  return scenes;
}

RunInfo startInfo(const Config& c) {
  RunInfo info;
  info.commandLine = c.commandLine;
  info.mode = c.mode;
  info.machine =
      bench::cpuModel() + ", " + std::to_string(std::thread::hardware_concurrency()) + " hardware threads";
  info.commit = bench::gitCommit();
  info.build = std::string(TESSERA_BENCH_BUILD_TYPE) + ", compiler " + __VERSION__;
  info.date = bench::nowText();
  info.loadStart = bench::loadAverage();
  return info;
}

void writeText(const fs::path& p, const std::string& text) {
  std::ofstream f(p, std::ios::binary);
  f << text;
  if (!f) throw util::Error(p.string(), "", "write failed");
}

int failures(const std::vector<JobResult>& results) {
  int n = 0;
  for (const auto& r : results) n += r.ok ? 0 : 1;
  return n;
}

}  // namespace

int runDriver(const Config& c) {
  const auto t0 = bench::Clock::now();
  RunInfo info = startInfo(c);
  if (!std::getenv("DISPLAY"))
    std::cerr << "tessera-vtk-bench: DISPLAY is not set: run it under tests/plugins/with-xvfb.sh\n";
  fs::create_directories(c.out / "images");
  std::vector<JobResult> results = runJobs(c);
  const std::map<std::string, SceneData> scenes = loadScenes(c);
  addRatios(results);
  addAccuracy(c, scenes, results);
  info.loadEnd = bench::loadAverage();
  info.seconds = bench::msSince(t0) / 1000.0;
  const Tables tables = makeTables(results, accuracySize(c));
  tables.frames.write(c.out);
  tables.summary.write(c.out);
  const std::string md = summaryMarkdown(c, info, scenes, results);
  writeText(c.out / "summary.md", md);
  std::cout << md;
  if (c.checkOutput) {
    const auto problems = checkTables(c, tables);
    for (const auto& p : problems) std::cerr << "tessera-vtk-bench: malformed output: " << p << "\n";
    if (!problems.empty()) return kExitBadOutput;
  }
  std::error_code ignored;
  fs::remove_all(c.out / "jobs", ignored);  // frames.csv and summary.csv hold everything the jobs wrote
  if (const int n = failures(results)) {
    std::cerr << "tessera-vtk-bench: " << n << " job(s) failed (see summary.md)\n";
    return kExitJobFailed;
  }
  return 0;
}

}  // namespace tessera::vtkbench
