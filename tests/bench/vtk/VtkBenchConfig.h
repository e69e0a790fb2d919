// SPDX-License-Identifier: MIT
#pragma once
// The settings of one tessera-vtk-bench run (VtkBenchOptions.cpp parses them) and the jobs they plan:
// one job is one scene x preset x projection x mapper, run in a child process of its own so that its
// peak RSS and its first frame belong to that mapper alone. Zoom, sample distance and orbit are the
// run's (a child gets the same arguments again); bench.sh runs the program once per zoom.
#include <filesystem>
#include <string>
#include <vector>

#include "tests/bench/vtk/VtkBenchScenes.h"

#ifndef TESSERA_SAMPLE_DATA_DIR
#define TESSERA_SAMPLE_DATA_DIR "data-cache"
#endif
#ifndef TESSERA_SHARED_DATA_DIR
#define TESSERA_SHARED_DATA_DIR "../shared/data"
#endif

namespace tessera::vtkbench {

struct Config {
  std::string mode = "default";
  std::vector<std::string> scenes{"head", "big", "chest", "ml", "bonsai", "engine", "heptane", "fuel"};
  std::vector<std::string> presets{"bone", "soft-tissue", "xray", "mip"};
  // Tessera at three sample distances (the Pareto curve) and the two peers at the base distance.
  std::vector<std::string> mappers{"tessera", "tessera-step0.5", "tessera-step2", "fixed-point", "gpu"};
  std::vector<std::string> projections{"perspective"};
  int views = 12;
  std::vector<double> elevations{0.0, 20.0, -20.0};  // degrees, view i uses elevations[i % size]
  bool allSegments = false;  // orbit about y, x, z and a skewed axis (tessera-bench's) instead of y only
  double zoom = 1.0;
  int size = 512;
  int accuracySize = 512;       // image size of the accuracy view (at most size); 0: no accuracy
  double sampleDistance = 1.0;  // world units (mm), every mapper and the reference
  // The ground truth of the error columns: the reference renderer at sampleDistance x truthStep (and,
  // for Marschner-Lobb, on the exact field sampled mlExactFactor times finer).
  double truthStep = 0.25;
  int mlExactFactor = 3;
  int threads = 0;  // resolved to the hardware threads when 0
  std::filesystem::path out;
  std::filesystem::path dataDir = TESSERA_SAMPLE_DATA_DIR;
  std::filesystem::path sharedDataDir = TESSERA_SHARED_DATA_DIR;
  bool checkOutput = false;
  std::string job;                // child mode: the job to run ("scene:preset:projection:mapper")
  std::vector<std::string> args;  // the arguments as given (children get them again)
  std::string commandLine;
};

struct Job {
  std::string scene, preset, projection, mapper;
  std::string id() const { return scene + "-" + preset + "-" + projection + "-" + mapper; }
  std::string spec() const { return scene + ":" + preset + ":" + projection + ":" + mapper; }
  bool parallel() const { return projection == "parallel"; }
};

// Throws std::invalid_argument unless the text is four names separated by ':'.
Job parseJob(const std::string& spec);
// Scene by scene, preset by preset, projection by projection, the mappers one after the other (so
// that a change of the machine's load touches the mappers of a scene alike).
std::vector<Job> plannedJobs(const Config& c);
int accuracySize(const Config& c);  // 0 or min(accuracySize, size)
// The run's orbit for a job's projection at an image size (views: 1 for the accuracy view alone).
OrbitSpec orbitSpec(const Config& c, const Job& job, int size, int views);

}  // namespace tessera::vtkbench
