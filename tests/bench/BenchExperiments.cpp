// SPDX-License-Identifier: MIT
// The experiments of tessera-bench (BenchExperiments.h): the timed orbit every experiment is built from,
// memory, first frame, reclassification, thread scaling, ablation, accuracy, and runScene(), which runs
// the selected ones for one scene.
#include "tests/bench/BenchExperiments.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "tests/bench/BenchMachine.h"
#include "tests/bench/BenchRoofline.h"
#include "tests/bench/BenchSsim.h"
#include "tests/reference/ImageMetrics.h"
#include "tests/reference/ReferenceRenderer.h"

namespace tessera::bench {
namespace {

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

transfer::TransferFunction shifted(transfer::TransferFunction tf, double delta) {
  for (auto& c : tf.color) c.x += delta;
  for (auto& o : tf.opacity) o.x += delta;
  return tf;
}

}  // namespace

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
      reference::ImageError e = reference::compare(engine, ref);
      e.ssim = ssimOpenCv(engine, ref);  // OpenCV's (reference::ssim agrees to about 1e-3, BenchSsim.h)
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

void Bench::roofline(const BenchVolume& head) {
  const BenchVolume block = rooflineVolume(head);
  results_.scenes.push_back({block.name, block.description, block.preparation, block.preparationMs});
  for (bool parallel : cfg_.projections) {
    const auto views =
        makeOrbit(block.volume->geometry(), cfg_.views, cfg_.allSegments, parallel, cfg_.size, cfg_.zoom);
    // One worker: the block is a single brick, and block-wise traversal gives a brick to one worker at a
    // time, so a second thread idles much of the frame and lowers samples / time / threads (by 20-50% here).
    // One thread on data in L2 is the per-core ceiling the real runs (samples / time / their threads) are
    // measured against.
    render::EngineOptions o = mainOptions();
    o.threads = 1;
    render::Raycaster rc(o);
    rc.setVolume(block.volume);
    // Finer steps keep the rays in the block long (~250-450 samples), so that per-ray set-up does not
    // hide the per-sample cost the real runs are compared with.
    for (const Preset& p : presetsFor(block, sampleDistance(block) / kRooflineStepDivisor)) {
      if (!isRooflinePreset(p.name)) continue;
      const RunSummary r = orbit(rc, block, p, views, "roofline", "in-cache", parallel, cfg_.subBudget);
      progress("  roofline " + p.name + ": " + millions(r.rate) + " Msamples/s/core");
    }
  }
}

}  // namespace tessera::bench
