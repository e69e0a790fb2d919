// SPDX-License-Identifier: MIT
#pragma once
// What the driver writes: frames.csv (every timed frame of every job), summary.csv (one row per job) and
// summary.md (the run, the scenes, frame times, speed ratios, notes), and the check of the CSV files.
#include <map>
#include <string>
#include <vector>

#include "tests/bench/BenchReport.h"
#include "tests/bench/vtk/VtkBenchConfig.h"
#include "tests/bench/vtk/VtkBenchResults.h"
#include "tests/bench/vtk/VtkBenchScenes.h"

namespace tessera::vtkbench {

struct RunInfo : bench::RunIdentity {
  std::string loadStart, loadEnd;
};

struct Tables {
  bench::CsvTable frames, summary;
};

Tables makeTables(const std::vector<JobResult>& results, int accuracySize);
std::string summaryMarkdown(const Config& c, const RunInfo& info,
                            const std::map<std::string, SceneData>& scenes,
                            const std::vector<JobResult>& results);
// Problems found re-reading <out>/frames.csv and summary.csv (empty: well formed).
std::vector<std::string> checkTables(const Config& c, const Tables& t);

}  // namespace tessera::vtkbench
