// SPDX-License-Identifier: MIT
#include "tests/bench/vtk/VtkBenchResults.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <iostream>

#include "core/util/Error.h"
#include "tests/bench/BenchMachine.h"
#include "tests/bench/BenchSsim.h"
#include "tests/bench/vtk/VtkBenchImage.h"
#include "tests/bench/vtk/VtkBenchTables.h"
#include "tests/reference/ReferenceRenderer.h"

namespace tessera::vtkbench {
namespace {

namespace fs = std::filesystem;

void readFrames(const fs::path& file, JobResult& r) {
  for (auto& row : readCsv(file).rows) {
    if (row["frame"] == "orbit") {
      const double view = numberOf(row, "view");
      const std::size_t i = std::isfinite(view) && view >= 0 ? std::size_t(view) : r.viewMs.size();
      if (r.viewMs.size() <= i) {
        r.viewMs.resize(i + 1, std::nan(""));
        r.raycastMs.resize(i + 1, std::nan(""));
      }
      r.viewMs[i] = numberOf(row, "render_ms");
      r.raycastMs[i] = numberOf(row, "tessera_raycast_ms");
    }
    r.frameRows.push_back(std::move(row));
  }
}

void readJob(const fs::path& file, JobResult& r) {
  const CsvRows rows = readCsv(file);
  if (rows.rows.size() != 1) throw util::Error(file.string(), "", "expected one row");
  const auto& row = rows.rows.front();
  r.shaded = numberOf(row, "shaded") == 1.0;
  r.firstMs = numberOf(row, "first_frame_ms");
  r.tfEditMs = numberOf(row, "tf_edit_ms");
  r.rssBeforeMiB = numberOf(row, "rss_before_mib");
  r.peakRssMiB = numberOf(row, "peak_rss_mib");
  r.peakReset = numberOf(row, "peak_reset") == 1.0;
  r.brickBuilds = int(numberOf(row, "brick_builds"));
  r.otherCpu = numberOf(row, "other_cpu");
  r.glRenderer = row.at("gl_renderer");
  r.image = row.at("accuracy_image");
  r.sampleDistance = numberOf(row, "sample_distance");
}

const JobResult* tesseraOf(const std::vector<JobResult>& results, const JobResult& r) {
  for (const auto& t : results)
    if (t.ok && t.job.mapper == "tessera" && t.sameScene(r)) return &t;
  return nullptr;
}

bool hasCapture(const JobResult& r) {
  return r.ok && !r.image.empty();
}

// The reference of the job's scene, preset and projection (view 0 at `size`) rendered from `volume` at
// `sampleDistance`, also written to <out>/images/<scene>-<preset>-<projection>-<what>.ppm; the time in ms.
render::Image referenceImage(const Config& c, const SceneData& scene, const volume::Volume& volume,
                             const Job& job, int size, double sampleDistance, const std::string& what,
                             double& ms) {
  const auto t0 = bench::Clock::now();
  const Preset preset = makePreset(job.preset, scene, sampleDistance);
  const auto view = makeOrbit(volume.geometry(), orbitSpec(c, job, size, 1))[0].view;
  std::cerr << "tessera-vtk-bench: " << what << " " << job.scene << " " << job.preset << " " << job.projection
            << " at " << size << "x" << size << ", sample distance " << sampleDistance << "\n";
  render::Image ref = reference::renderReference(volume, preset.tf, preset.appearance, view, c.threads);
  writePpm(ref,
           c.out / "images" / (job.scene + "-" + job.preset + "-" + job.projection + "-" + what + ".ppm"));
  ms = bench::msSince(t0);
  return ref;
}

}  // namespace

JobResult loadJobResult(const fs::path& out, const Job& job, int exitStatus) {
  JobResult r;
  r.job = job;
  r.exitStatus = exitStatus;
  r.shaded = job.preset != "xray" && job.preset != "mip";  // as makePreset sets it; the child's row says so
  if (exitStatus != 0) {
    r.problem = "child exited with status " + std::to_string(exitStatus);
    return r;
  }
  try {
    readFrames(out / "jobs" / (job.id() + "-frames.csv"), r);
    readJob(out / "jobs" / (job.id() + "-job.csv"), r);
    r.ok = true;
  } catch (const std::exception& e) {
    r.problem = e.what();
  }
  return r;
}

void addRatios(std::vector<JobResult>& results) {
  for (auto& r : results) {
    if (!r.ok) continue;
    const JobResult* t = r.job.mapper == "tessera" ? &r : tesseraOf(results, r);
    if (!t || t->viewMs.size() != r.viewMs.size() || r.viewMs.empty()) continue;
    std::vector<double> perView;
    for (std::size_t i = 0; i < r.viewMs.size(); ++i) perView.push_back(r.viewMs[i] / t->viewMs[i]);
    r.ratioMedian = r.ms().median / t->ms().median;
    r.ratioViewMin = *std::min_element(perView.begin(), perView.end());
    r.ratioViewMax = *std::max_element(perView.begin(), perView.end());
    r.hasRatio = true;
  }
}

void addAccuracy(const Config& c, const std::map<std::string, SceneData>& scenes,
                 std::vector<JobResult>& results) {
  const int size = accuracySize(c);
  if (size <= 0) return;
  std::map<std::string, std::shared_ptr<const volume::Volume>> truths;  // by scene
  for (std::size_t i = 0; i < results.size(); ++i) {
    bool first = true;  // the first job of its scene, preset and projection renders the reference
    for (std::size_t k = 0; k < i; ++k) first = first && !results[k].sameScene(results[i]);
    bool captured = false;  // any capture to compare with
    for (const auto& r : results) captured = captured || (r.sameScene(results[i]) && hasCapture(r));
    if (!first || !captured) continue;
    const SceneData& scene = scenes.at(results[i].job.scene);
    auto& truthVol = truths[scene.name];
    if (!truthVol) truthVol = truthVolume(scene, c.mlExactFactor);
    double refMs = 0.0, truthMs = 0.0;
    const render::Image ref =
        referenceImage(c, scene, *scene.volume, results[i].job, size, c.sampleDistance, "reference", refMs);
    const render::Image truth = referenceImage(c, scene, *truthVol, results[i].job, size,
                                               c.sampleDistance * c.truthStep, "truth", truthMs);
    for (auto& r : results) {
      if (!r.sameScene(results[i]) || !hasCapture(r)) continue;
      const render::Image capture = readPpm(c.out / "images" / r.image);
      r.error = testing::compareColor(capture, ref);
      r.truth = testing::compareColor(capture, truth);
      r.ssim = bench::ssimOpenCv(capture, ref);
      r.truthSsim = bench::ssimOpenCv(capture, truth);
      r.referenceMs = refMs;
      r.truthMs = truthMs;
    }
  }
}

}  // namespace tessera::vtkbench
