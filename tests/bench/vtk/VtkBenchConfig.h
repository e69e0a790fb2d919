// SPDX-License-Identifier: MIT
#pragma once
// The settings of one tessera-vtk-bench run (VtkBenchOptions.cpp parses them) and the jobs they plan:
// one job is one scene x preset x projection x mapper, run in a child process of its own so that its
// peak RSS and its first frame belong to that mapper alone.
#include <filesystem>
#include <string>
#include <vector>

#ifndef TESSERA_SAMPLE_DATA_DIR
#define TESSERA_SAMPLE_DATA_DIR "data-cache"
#endif

namespace tessera::vtkbench {

struct Config {
  std::string mode = "default";
  std::vector<std::string> scenes{"head", "big"};
  std::vector<std::string> presets{"bone", "soft-tissue", "xray"};
  std::vector<std::string> mappers{"tessera", "fixed-point", "gpu"};
  std::vector<std::string> projections{"perspective", "parallel"};
  int views = 36;
  std::vector<double> elevations{0.0, 20.0, -20.0};  // degrees, view i uses elevations[i % size]
  int size = 512;
  int accuracySize = 512;       // image size of the accuracy view (at most size); 0: no accuracy
  double sampleDistance = 1.0;  // world units (mm), every mapper and the reference
  int threads = 0;              // resolved to the hardware threads when 0
  std::filesystem::path out;
  std::filesystem::path dataDir = TESSERA_SAMPLE_DATA_DIR;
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

}  // namespace tessera::vtkbench
