// SPDX-License-Identifier: MIT
#pragma once
// What the driver knows about each job once its child has finished: the child's files read back, the
// error against the reference renderer and the speed ratios against Tessera on the same scene.
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "tests/bench/BenchReport.h"
#include "tests/bench/vtk/VtkBenchConfig.h"
#include "tests/bench/vtk/VtkBenchScenes.h"
#include "tests/plugins/support/VtkScene.h"

namespace tessera::vtkbench {

struct JobResult {
  Job job;
  int exitStatus = -1;
  bool ok = false;      // the child exited 0 and its files read back
  std::string problem;  // why not ok
  bool shaded = false;
  std::vector<double> viewMs, raycastMs;  // orbit frames by view index
  double firstMs = 0.0, tfEditMs = 0.0, rssBeforeMiB = 0.0, peakRssMiB = 0.0, otherCpu = 0.0;
  bool peakReset = false;
  int brickBuilds = -1;
  std::string glRenderer, image;
  std::vector<std::map<std::string, std::string>> frameRows;  // as the child wrote them
  double sampleDistance = 0.0;                                // this mapper's, world units
  // The first view's capture against the reference at the run's sample distance (error, ssim) and
  // against the ground truth (truth: the reference at truthStep x that distance; for ml the exact field).
  std::optional<testing::ColorError> error, truth;
  double ssim = 0.0, truthSsim = 0.0;  // OpenCV SSIM (tests/bench/BenchSsim.h)
  double referenceMs = 0.0, truthMs = 0.0;
  // Against Tessera on the same scene, preset and projection (time ratios: above 1, Tessera is faster).
  double ratioMedian = 0.0, ratioViewMin = 0.0, ratioViewMax = 0.0;
  bool hasRatio = false;

  bench::Stats ms() const { return bench::summarize(viewMs); }
  bool sameScene(const JobResult& o) const {
    return job.scene == o.job.scene && job.preset == o.job.preset && job.projection == o.job.projection;
  }
};

JobResult loadJobResult(const std::filesystem::path& out, const Job& job, int exitStatus);
// The ratios of every successful non-Tessera job to the Tessera job of its scene (when that succeeded
// with as many views).
void addRatios(std::vector<JobResult>& results);
// One reference image per scene, preset and projection (first view, accuracy size), compared with
// every capture. scenes: the loaded volumes by name.
void addAccuracy(const Config& c, const std::map<std::string, SceneData>& scenes,
                 std::vector<JobResult>& results);

}  // namespace tessera::vtkbench
