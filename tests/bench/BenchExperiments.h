// SPDX-License-Identifier: MIT
#pragma once
// The benchmark's experiments (docs/benchmarks.md): per scene and projection the orbit frame times and
// memory, the first frame after load, reclassification latency, thread scaling, the ablation of every
// acceleration and the error against the reference renderer. Bench runs them and holds what they
// measured: the CSV tables and the results the summary is made of. Bench::run() and the summary
// (orchestration) are in BenchMain.cpp, the experiments in BenchExperiments.cpp.
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "core/render/Raycaster.h"
#include "tests/bench/BenchConfig.h"
#include "tests/bench/BenchReport.h"
#include "tests/bench/BenchScenes.h"

namespace tessera::bench {

class Bench {
 public:
  explicit Bench(Config cfg) : cfg_(std::move(cfg)) {}
  // Runs the selected experiments on every selected scene, writes the CSV files and summary.md and
  // returns the exit status.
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
  // The in-cache roofline (BenchRoofline.h): the kernel on a 32^3 block of the head, per projection.
  void roofline(const BenchVolume& head);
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

}  // namespace tessera::bench
