// SPDX-License-Identifier: MIT
#include "tests/bench/vtk/VtkBenchReport.h"

#include <algorithm>
#include <cmath>

#include "tests/bench/vtk/VtkBenchMappers.h"
#include "tests/bench/vtk/VtkBenchTables.h"

namespace tessera::vtkbench {
namespace {

using Rows = std::vector<std::vector<std::string>>;
constexpr double kPsnrIdentical = 999.0;  // written for identical images, as tessera-bench does

double psnrValue(const testing::ColorError& e) {
  return std::isfinite(e.psnr) ? e.psnr : kPsnrIdentical;
}

void addFrameRows(bench::CsvTable& t, const JobResult& r) {
  for (const auto& row : r.frameRows) {
    auto out = t.add();
    for (const auto& col : frameColumns()) {
      const auto it = row.find(col);
      out.set(col, it == row.end() ? std::string() : it->second);
    }
  }
}

void addSummaryRow(bench::CsvTable& t, const JobResult& r, int accuracySize) {
  const double nan = std::nan("");
  const bench::Stats s = r.ms();
  auto row = t.add();
  row.set("scene", r.job.scene)
      .set("preset", r.job.preset)
      .set("shaded", r.shaded)
      .set("projection", r.job.projection)
      .set("mapper", r.job.mapper)
      .set("status", r.ok ? "ok" : "failed")
      .set("views", int(r.viewMs.size()));
  if (!r.ok) return;
  row.set("median_ms", s.median)
      .set("min_ms", s.min)
      .set("max_ms", s.max)
      .set("first_frame_ms", r.firstMs)
      .set("tf_edit_ms", r.tfEditMs)
      .set("rss_before_mib", r.rssBeforeMiB)
      .set("peak_rss_mib", r.peakRssMiB)
      .set("rss_increase_mib", r.peakRssMiB - r.rssBeforeMiB)
      .set("peak_reset", r.peakReset)
      .set("other_cpu", r.otherCpu)
      .set("accuracy_size", r.error ? accuracySize : 0)
      .set("rmse", r.error ? r.error->rmse : nan)
      .set("max_abs", r.error ? r.error->maxAbs : nan)
      .set("psnr", r.error ? psnrValue(*r.error) : nan)
      .set("pixels_over", r.error ? double(r.error->pixelsOver) : nan)
      .set("reference_ms", r.error ? r.referenceMs : nan)
      .set("sample_distance", r.sampleDistance)
      .set("ssim", r.error ? r.ssim : nan)
      .set("truth_rmse", r.truth ? r.truth->rmse : nan)
      .set("truth_max_abs", r.truth ? r.truth->maxAbs : nan)
      .set("truth_psnr", r.truth ? psnrValue(*r.truth) : nan)
      .set("truth_ssim", r.truth ? r.truthSsim : nan)
      .set("truth_ms", r.truth ? r.truthMs : nan)
      .set("ratio_median_vs_tessera", r.hasRatio ? r.ratioMedian : nan)
      .set("ratio_per_view_min", r.hasRatio ? r.ratioViewMin : nan)
      .set("ratio_per_view_max", r.hasRatio ? r.ratioViewMax : nan);
  if (r.hasRatio && r.job.mapper != "tessera") row.set("tessera_faster_every_view", r.ratioViewMin > 1.0);
}

std::string joined(const std::vector<double>& values) {
  std::string s;
  for (double v : values) s += (s.empty() ? "" : ", ") + bench::fixed(v, 0);
  return s;
}

std::string glRenderers(const std::vector<JobResult>& results) {
  std::string out;
  for (const auto& r : results)
    if (r.ok && r.glRenderer != "unknown" && out.find(r.glRenderer) == std::string::npos)
      out += (out.empty() ? "" : "; ") + r.glRenderer;
  return out.empty() ? "unknown" : out;
}

double maxOtherCpu(const std::vector<JobResult>& results) {
  double m = 0.0;
  for (const auto& r : results)
    if (r.ok) m = std::max(m, r.otherCpu);
  return m;
}

void runSection(bench::Markdown& md, const Config& c, const RunInfo& info,
                const std::vector<JobResult>& results) {
  const int acc = accuracySize(c);
  md.table(
      {"", ""},
      bench::runInfoRows(
          info,
          {{"OpenGL renderer (GPU mapper)", glRenderers(results)},
           {"machine load", "load average " + info.loadStart + " at the start, " + info.loadEnd +
                                " at the end; other processes (Xvfb included) used up to " +
                                bench::fixed(maxOtherCpu(results), 2) + " cores during a job's frames"},
           {"window", std::to_string(c.size) + " x " + std::to_string(c.size) +
                          ", a real render window on Xvfb (tests/plugins/with-xvfb.sh), no multisampling"},
           {"views",
            c.allSegments
                ? std::to_string(4 * c.views) + ": tessera-bench's orbit, " + std::to_string(c.views) +
                      " views about each of y, x, z and a skewed axis (the box fits the image), zoom " +
                      bench::fixed(c.zoom, 2)
                : std::to_string(c.views) + " azimuths " + bench::fixed(360.0 / c.views, 1) +
                      " degrees apart about the vertical axis, view i at elevation number i mod " +
                      std::to_string(c.elevations.size()) + " of (" + joined(c.elevations) +
                      ") degrees; testing::orbitView (the bounding sphere fits the image), zoom " +
                      bench::fixed(c.zoom, 2)},
           {"sampling",
            "sample distance " + bench::fixed(c.sampleDistance, 3) +
                " mm for every mapper and the reference (Tessera's step variants: that times their "
                "factor); opacity unit distance 1 mm; trilinear"},
           {"ground truth", "reference::renderReference at " +
                                bench::fixed(c.sampleDistance * c.truthStep, 3) +
                                " mm; ml: on the exact Marschner-Lobb field sampled " +
                                std::to_string(c.mlExactFactor) + " times finer over the same box"},
           {"threads", std::to_string(c.threads) +
                           " for Tessera, fixed point and the reference; the GPU "
                           "mapper runs on llvmpipe's own threads (LP_NUM_THREADS, default one per core)"},
           {"accuracy", acc > 0 ? "first view of each orbit at " + std::to_string(acc) + " x " +
                                      std::to_string(acc) + ", window capture vs reference::renderReference"
                                : "not measured (--accuracy-size 0)"}}),
      2);
}

void sceneSection(bench::Markdown& md, const std::map<std::string, SceneData>& scenes) {
  Rows rows;
  for (const auto& [name, s] : scenes)
    rows.push_back({name, s.kind, s.description, s.preparation, bench::fixed(s.preparationMs, 1),
                    bench::fixed(s.dataLo, s.kind == "field" ? 3 : 0) + " to " +
                        bench::fixed(s.dataHi, s.kind == "field" ? 3 : 0)});
  md.heading(2, "Scenes");
  md.table({"scene", "kind", "volume", "prepared by", "ms", "data range (X-ray ramp)"}, rows, 4);
}

std::vector<std::string> timesRow(const JobResult& r) {
  const std::string dash = "-";
  std::vector<std::string> row{r.job.scene, r.job.preset, r.job.projection, mapperLabel(r.job.mapper)};
  if (!r.ok) {
    row.push_back("failed");
    row.resize(20, dash);
    return row;
  }
  const bench::Stats s = r.ms(), ray = bench::summarize(r.raycastMs);
  row.insert(row.end(),
             {std::to_string(s.count), bench::fixed(s.median, 1), bench::fixed(s.min, 1),
              bench::fixed(s.max, 1), bench::fixed(ray.median, 1), bench::fixed(r.firstMs, 1),
              bench::fixed(r.tfEditMs, 1), bench::fixed(r.rssBeforeMiB, 0), bench::fixed(r.peakRssMiB, 0),
              bench::fixed(r.peakRssMiB - r.rssBeforeMiB, 0), bench::fixed(r.otherCpu, 2)});
  row.push_back(r.error ? (std::isfinite(r.error->psnr) ? bench::fixed(r.error->psnr, 1) : "identical")
                        : dash);
  row.push_back(r.error ? bench::fixed(r.error->maxAbs * 255.0, 0) : dash);
  row.push_back(r.error ? bench::fixed(r.ssim, 4) : dash);
  row.push_back(r.truth ? (std::isfinite(r.truth->psnr) ? bench::fixed(r.truth->psnr, 1) : "identical")
                        : dash);
  row.push_back(r.truth ? bench::fixed(r.truthSsim, 4) : dash);
  return row;
}

void timesSection(bench::Markdown& md, const std::vector<JobResult>& results) {
  Rows rows;
  for (const auto& r : results) rows.push_back(timesRow(r));
  md.heading(2, "Frame times");
  md.paragraph(
      "Wall clock of window->Render() + WaitForCompletion() per view of the orbit (drawing into the window "
      "and the swap included). raycast: Tessera's own raycast time (GetLastRaycastMs) of the same frames. "
      "First frame: the first Render after SetInput (view 0; the window already existed): Tessera's "
      "bricking, fixed point's gradient and normal encoding, the GPU mapper's shaders and texture upload. "
      "TF edit: the median Render after moving every opacity node by 1% of the scalar range (6 edits, "
      "view 0): Tessera's reclassification, fixed point's table rebuild, the GPU mapper's texture upload. "
      "RSS: VmRSS before the first frame (the vtkImageData copy of the volume and the window), the peak "
      "(VmHWM, reset just before the first frame) and the increase; each job is a process of its own. "
      "PSNR and max abs (8-bit steps): RGB of the window against the reference renderer over black, "
      "first view at the accuracy size; SSIM with OpenCV (tests/bench/BenchSsim.h). truth: the same against "
      "the ground truth (the reference at a finer sample distance; for ml on the exact field sampled finer). "
      "other CPU: cores' worth of CPU time other processes (Xvfb "
      "included) used during the job's frames (/proc/stat): near 1 on 2 cores means the times are inflated.");
  md.table({"scene",      "preset",         "projection",   "mapper",        "views",
            "median ms",  "min ms",         "max ms",       "raycast ms",    "first frame ms",
            "TF edit ms", "RSS before MiB", "peak RSS MiB", "increase MiB",  "other CPU",
            "PSNR dB",    "max abs",        "SSIM",         "truth PSNR dB", "truth SSIM"},
           rows, 4);
}

const JobResult* find(const std::vector<JobResult>& results, const JobResult& like,
                      const std::string& mapper) {
  for (const auto& r : results)
    if (r.sameScene(like) && r.job.mapper == mapper) return &r;
  return nullptr;
}

void addRatioCells(std::vector<std::string>& row, const JobResult* r, std::string& faster) {
  if (!r || !r->ok || !r->hasRatio) {
    row.insert(row.end(), {"-", "-", "-"});
    return;
  }
  row.insert(row.end(), {bench::fixed(r->ms().median, 1), bench::fixed(r->ratioMedian, 2) + "x",
                         bench::fixed(r->ratioViewMin, 2) + "x"});
  faster +=
      (faster.empty() ? "" : ", ") + mapperLabel(r->job.mapper) + (r->ratioViewMin > 1.0 ? " yes" : " no");
}

void ratioSection(bench::Markdown& md, const std::vector<JobResult>& results) {
  Rows rows;
  for (const auto& t : results) {
    if (t.job.mapper != "tessera") continue;
    std::vector<std::string> row{t.job.scene, t.job.preset, t.job.projection,
                                 t.ok ? bench::fixed(t.ms().median, 1) : "failed"};
    std::string faster;
    addRatioCells(row, find(results, t, "fixed-point"), faster);
    addRatioCells(row, find(results, t, "gpu"), faster);
    row.push_back(faster.empty() ? "-" : faster);
    rows.push_back(std::move(row));
  }
  md.heading(2, "Speed ratios");
  md.paragraph(
      "Time ratios to Tessera (above 1: Tessera is faster): of the orbit medians, and the smallest "
      "ratio of any single view (Tessera faster on every view when it is above 1).");
  md.table({"scene", "preset", "projection", "Tessera ms", "FixedPoint ms", "FP / Tessera", "per-view min",
            "GPU ms", "GPU / Tessera", "per-view min", "Tessera faster on every view"},
           rows, 3);
}

void notesSection(bench::Markdown& md, const Config& c, const std::vector<JobResult>& results) {
  md.heading(2, "Presets and mappers");
  std::string text;
  for (const char* kind : {"ct", "field", "scivis"})
    for (const auto& p : c.presets)
      text += "- " + p + " (" + kind + "): " + presetDescription(p, kind) + "\n";
  for (const auto& m : c.mappers) text += "- " + mapperLabel(m) + ": " + mapperSettings(m) + "\n";
  md.paragraph(text);
  std::string failed;
  for (const auto& r : results)
    if (!r.ok) failed += "- " + r.job.id() + ": " + r.problem + "\n";
  if (!failed.empty()) {
    md.heading(2, "Failed jobs");
    md.paragraph(failed);
  }
}

}  // namespace

Tables makeTables(const std::vector<JobResult>& results, int accuracySize) {
  Tables t{bench::CsvTable("frames", frameColumns()), bench::CsvTable("summary", summaryColumns())};
  for (const auto& r : results) {
    addFrameRows(t.frames, r);
    addSummaryRow(t.summary, r, accuracySize);
  }
  return t;
}

std::string summaryMarkdown(const Config& c, const RunInfo& info,
                            const std::map<std::string, SceneData>& scenes,
                            const std::vector<JobResult>& results) {
  bench::Markdown md;
  md.heading(1, "tessera-vtk-bench summary: Tessera, fixed point and GPU volume mappers");
  runSection(md, c, info, results);
  sceneSection(md, scenes);
  timesSection(md, results);
  ratioSection(md, results);
  notesSection(md, c, results);
  return md.str();
}

std::vector<std::string> checkTables(const Config& c, const Tables& t) {
  auto problems = bench::checkCsv(c.out, t.frames, frameNumericColumns());
  const auto more = bench::checkCsv(c.out, t.summary, summaryNumericColumns());
  problems.insert(problems.end(), more.begin(), more.end());
  return problems;
}

}  // namespace tessera::vtkbench
