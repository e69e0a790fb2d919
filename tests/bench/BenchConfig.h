// SPDX-License-Identifier: MIT
#pragma once
// The settings of one tessera-bench run: what the mode (--quick, default, --full) chose, overridden by
// the explicit options. BenchMain.cpp parses the command line into it; the experiments read it.
#include <filesystem>
#include <string>
#include <vector>

#ifndef TESSERA_SAMPLE_DATA_DIR
#define TESSERA_SAMPLE_DATA_DIR "data-cache"
#endif
#ifndef TESSERA_SHARED_DATA_DIR
#define TESSERA_SHARED_DATA_DIR "../shared/data"
#endif

namespace tessera::bench {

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
  bool scaling = true, ablation = true, accuracy = true, firstFrame = true, reclassify = true,
       roofline = true;
  std::filesystem::path out = "bench-results";
  std::filesystem::path dataDir = TESSERA_SAMPLE_DATA_DIR;
  std::filesystem::path sharedDataDir = TESSERA_SHARED_DATA_DIR;  // the chest series (BenchSharedData.h)
  bool checkOutput = false;
  std::string commandLine;
};

}  // namespace tessera::bench
