// SPDX-License-Identifier: MIT
#include "tests/bench/BenchReport.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <optional>
#include <stdexcept>

#include "core/util/Error.h"
#include "tests/bench/BenchRoofline.h"

namespace tessera::bench {
namespace {

std::string cleanText(std::string_view text) {
  std::string s(text);
  for (char& c : s)
    if (c == ',' || c == '"' || c == ';' || c == '\n' || c == '\r') c = ' ';
  return s;
}

bool parsesAsFiniteNumber(const std::string& s) {
  double v = 0.0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  return ec == std::errc() && end == s.data() + s.size() && std::isfinite(v);
}

// Reference numbers of VTK's vtkFixedPointVolumeRayCastMapper on this machine class (issue 2), per
// 512x512 frame of the 512x512x432 volume fitted to the view. Not measured by this program.
struct VtkReference {
  const char* preset;
  double ms;
};
constexpr std::array<VtkReference, 3> kVtkFixedPoint{
    {{"bone", 96.0}, {"soft-tissue", 188.0}, {"xray", 1169.0}}};
constexpr double kVtkFirstShadedFrameMs = 4800.0;

// Targets of issue 2.
constexpr double kTargetAccelerationFraction = 0.12, kTargetFirstFrameMs = 300.0, kTargetReclassifyMs = 5.0,
                 kTargetTwoThreadSpeedup = 1.9;

std::string mib(std::size_t bytes) {
  return fixed(double(bytes) / (1024.0 * 1024.0), 2);
}
std::string percent(double f) {
  return fixed(100.0 * f, 1) + "%";
}
std::string verdict(bool met) {
  return met ? "met" : "**missed**";
}
std::string projectionName(bool parallel) {
  return parallel ? "parallel" : "perspective";
}

}  // namespace

std::vector<std::string> splitFields(const std::string& line, char separator) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(separator, start);
    out.push_back(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

Stats summarize(std::vector<double> values) {
  Stats s;
  s.count = values.size();
  if (values.empty()) {
    s.median = s.min = s.max = s.mean = std::nan("");
    return s;
  }
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  s.median = n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
  s.min = values.front();
  s.max = values.back();
  for (double v : values) s.sum += v;
  s.mean = s.sum / double(n);
  return s;
}

std::string fixed(double v, int decimals) {
  if (std::isnan(v)) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

std::string millions(double v) {
  return fixed(v / 1e6, 2);
}

CsvTable::CsvTable(std::string name, std::vector<std::string> columns)
    : name_(std::move(name)), columns_(std::move(columns)) {}

std::size_t CsvTable::column(std::string_view name) const {
  const auto it = std::find(columns_.begin(), columns_.end(), name);
  if (it == columns_.end())
    throw std::logic_error("bench: table " + name_ + " has no column " + std::string(name));
  return std::size_t(it - columns_.begin());
}

CsvTable::Row CsvTable::add() {
  rows_.emplace_back(columns_.size());
  return Row(*this, rows_.size() - 1);
}

CsvTable::Row& CsvTable::Row::set(std::string_view column, std::string_view text) {
  table_->rows_[index_][table_->column(column)] = cleanText(text);
  return *this;
}

CsvTable::Row& CsvTable::Row::set(std::string_view column, double value) {
  if (!std::isfinite(value)) return set(column, std::string_view());  // not measured: empty cell
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", value);
  return set(column, std::string_view(buf));
}

CsvTable::Row& CsvTable::Row::set(std::string_view column, std::int64_t value) {
  return set(column, std::string_view(std::to_string(value)));
}

CsvTable::Row& CsvTable::Row::set(std::string_view column, std::uint64_t value) {
  return set(column, std::string_view(std::to_string(value)));
}

void CsvTable::write(const std::filesystem::path& directory) const {
  const std::filesystem::path p = directory / (name_ + ".csv");
  std::ofstream f(p, std::ios::binary);
  if (!f) throw util::Error(p.string(), "", "cannot open for writing");
  for (std::size_t c = 0; c < columns_.size(); ++c) f << (c ? "," : "") << columns_[c];
  f << '\n';
  for (const auto& row : rows_) {
    for (std::size_t c = 0; c < row.size(); ++c) f << (c ? "," : "") << row[c];
    f << '\n';
  }
  f.close();
  if (!f) throw util::Error(p.string(), "", "write failed");
}

std::vector<std::string> checkCsv(const std::filesystem::path& directory, const CsvTable& table,
                                  const std::vector<std::string>& numericColumns) {
  std::vector<std::string> problems;
  const std::filesystem::path p = directory / (table.name() + ".csv");
  std::ifstream f(p, std::ios::binary);
  if (!f) return {p.string() + ": missing"};
  std::string line;
  if (!std::getline(f, line)) return {p.string() + ": empty"};
  const std::vector<std::string> header = splitFields(line);
  if (header != table.columns()) problems.push_back(p.string() + ": header differs from the table's columns");
  std::vector<std::size_t> numeric;
  for (const auto& name : numericColumns) {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end())
      problems.push_back(p.string() + ": no column " + name);
    else
      numeric.push_back(std::size_t(it - header.begin()));
  }
  std::size_t rows = 0;
  while (std::getline(f, line)) {
    ++rows;
    const auto fields = splitFields(line);
    const std::string where = p.string() + ":" + std::to_string(rows + 1);
    if (fields.size() != header.size()) {
      problems.push_back(where + ": " + std::to_string(fields.size()) + " fields, header has " +
                         std::to_string(header.size()));
      continue;
    }
    for (std::size_t c : numeric)
      if (!fields[c].empty() && !parsesAsFiniteNumber(fields[c]))
        problems.push_back(where + ": " + header[c] + " is not a number: '" + fields[c] + "'");
  }
  if (rows != table.rowCount())
    problems.push_back(p.string() + ": " + std::to_string(rows) + " rows, expected " +
                       std::to_string(table.rowCount()));
  return problems;
}

void Markdown::heading(int level, std::string_view text) {
  out_ << std::string(std::size_t(std::clamp(level, 1, 6)), '#') << ' ' << text << "\n\n";
}

void Markdown::paragraph(std::string_view text) {
  out_ << text << "\n\n";
}

void Markdown::code(std::string_view text) {
  out_ << "```\n" << text << (text.ends_with('\n') ? "" : "\n") << "```\n\n";
}

void Markdown::table(const std::vector<std::string>& header,
                     const std::vector<std::vector<std::string>>& rows, std::size_t textColumns) {
  auto line = [&](const std::vector<std::string>& cells) {
    out_ << '|';
    for (std::size_t c = 0; c < header.size(); ++c) out_ << ' ' << (c < cells.size() ? cells[c] : "") << " |";
    out_ << '\n';
  };
  line(header);
  out_ << '|';
  for (std::size_t c = 0; c < header.size(); ++c) out_ << (c < textColumns ? " --- |" : " ---: |");
  out_ << '\n';
  for (const auto& r : rows) line(r);
  out_ << '\n';
}

std::vector<std::vector<std::string>> runInfoRows(const RunIdentity& id,
                                                  std::vector<std::vector<std::string>> extra) {
  std::vector<std::vector<std::string>> rows{{"command", "`" + id.commandLine + "`"},
                                             {"mode", id.mode},
                                             {"machine", id.machine},
                                             {"commit", id.commit},
                                             {"build", id.build},
                                             {"date", id.date}};
  for (auto& row : extra) rows.push_back(std::move(row));
  rows.push_back({"run time", fixed(id.seconds, 1) + " s"});
  return rows;
}

std::string summaryMarkdown(const RunInfo& info, const Results& results) {
  Markdown md;
  md.heading(1, "tessera-bench summary");
  md.table(
      {"", ""},
      runInfoRows(
          info,
          {{"machine load", info.load},
           {"image", std::to_string(info.size) + " x " + std::to_string(info.size) + ", zoom " +
                         fixed(info.zoom, 2) +
                         " (the volume's box fits the image with a 2% margin at zoom 1)"},
           {"views", std::to_string(info.views) + " per orbit segment (" + fixed(360.0 / info.views, 1) +
                         " degrees apart), segments " + (info.allSegments ? "y, x, z, skew" : "y only")},
           {"sampling", "sample distance " + fixed(info.step, 2) +
                            " x the smallest voxel spacing, opacity unit distance 1 mm, trilinear, "
                            "termination at alpha 0.99"},
           {"threads", std::to_string(info.threads) + " (main experiments); scaling " +
                           [&] {
                             std::string t;
                             for (int n : info.threadsList) t += (t.empty() ? "" : ", ") + std::to_string(n);
                             return t;
                           }()},
           {"time budget", info.budget > 0.0 || info.subBudget > 0.0
                               ? fixed(info.budget, 0) + " s per main orbit, " + fixed(info.subBudget, 0) +
                                     " s per scaling / ablation orbit (0: none); views in coverage order"
                               : "none"}}),
      2);

  md.heading(2, "Scenes");
  {
    std::vector<std::vector<std::string>> rows;
    for (const auto& s : results.scenes)
      rows.push_back({s.name, s.description, s.preparation, fixed(s.preparationMs, 1)});
    md.table({"scene", "volume", "prepared by", "ms"}, rows, 3);
  }

  auto viewsText = [](const RunSummary& r) {
    std::string t = std::to_string(r.ms.count);
    if (r.ms.count < r.planned) t.append("/").append(std::to_string(r.planned));
    return t;
  };
  auto runsOf = [&](const std::string& experiment) {
    std::vector<const RunSummary*> out;
    for (const auto& r : results.runs)
      if (r.experiment == experiment) out.push_back(&r);
    return out;
  };
  auto vtkFor = [&](const RunSummary& r) -> std::optional<double> {
    if (r.scene != "big" || info.size != 512 || r.projection != "perspective") return std::nullopt;
    for (const auto& v : kVtkFixedPoint)
      if (r.preset == v.preset) return v.ms;
    return std::nullopt;
  };

  md.heading(2, "Orbit frame times");
  md.paragraph(
      "Wall-clock time of Raycaster::render per frame over the orbit's views, after one warm-up frame. "
      "Msamples: median samples per frame (shaded: those that needed a gradient). "
      "Rate: all samples of the orbit / its time / threads. views: measured (/planned, where the "
      "time budget stopped the orbit early). other CPU: cores' worth of CPU time other processes "
      "used during the orbit (0 on a quiet machine; near 1 or more on 2 cores means the times are "
      "inflated). VTK: vtkFixedPointVolumeRayCastMapper "
      "reference per 512x512 frame of the 512x512x432 volume (issue 2, not measured here).");
  {
    std::vector<std::vector<std::string>> rows;
    for (const RunSummary* r : runsOf("orbit")) {
      const auto vtk = vtkFor(*r);
      rows.push_back({r->scene, r->preset, r->shaded ? "yes" : "no", r->projection,
                      std::to_string(r->threads), viewsText(*r), fixed(r->ms.median, 1), fixed(r->ms.min, 1),
                      fixed(r->ms.max, 1), fixed(r->ms.spread(), 2), millions(r->samples),
                      millions(r->shadedSamples), millions(r->rate), millions(r->shadedRate),
                      fixed(r->otherCores, 2),
                      vtk ? fixed(*vtk, 0) + " (" + fixed(*vtk / r->ms.median, 2) + "x)" : "-"});
    }
    md.table({"scene", "preset", "shaded", "projection", "threads", "views", "median ms", "min ms", "max ms",
              "max/min", "Msamples", "shaded Msamples", "Msamples/s/core", "shaded Msamples/s/core",
              "other CPU", "VTK ms (speed-up)"},
             rows, 4);
  }

  if (!results.firstFrames.empty()) {
    md.heading(2, "First frame after load");
    md.paragraph(
        "A fresh Raycaster: construction (threads) + setVolume (bricking + min-max octrees) + "
        "setTransferFunction + the first render of view 0; median of " +
        std::to_string(info.firstFrameRepeats) + " fresh engine(s). VTK's first shaded frame: " +
        fixed(kVtkFirstShadedFrameMs / 1000.0, 1) + " s (reference, not measured).");
    std::vector<std::vector<std::string>> rows;
    for (const auto& f : results.firstFrames)
      rows.push_back({f.scene, f.preset, fixed(f.setVolumeMs.median, 1), fixed(f.renderMs.median, 1),
                      fixed(f.totalMs.median, 1), fixed(f.totalMs.max, 1)});
    md.table({"scene", "preset", "setVolume ms", "first render ms", "total ms (median)", "total ms (max)"},
             rows, 2);
  }

  if (!results.reclassifications.empty()) {
    md.heading(2, "Reclassification (transfer-function edit)");
    md.paragraph(
        "setTransferFunction timed by the wall clock and by the engine (lastClassificationMs), then the "
        "first frame after the edit (view 0; the cell cache refills) and a steady frame of the same view.");
    std::vector<std::vector<std::string>> rows;
    for (const auto& r : results.reclassifications)
      rows.push_back({r.scene, r.edit, fixed(r.setTfMs, 3), fixed(r.classificationMs, 3),
                      fixed(r.firstFrameMs, 1), fixed(r.steadyMs, 1), fixed(r.setTfMs + r.firstFrameMs, 1)});
    md.table({"scene", "edit", "setTransferFunction ms", "engine classification ms", "first frame ms",
              "steady frame ms", "latency ms"},
             rows, 2);
  }

  if (!results.memory.empty()) {
    md.heading(2, "Memory");
    md.paragraph(
        "Raycaster::memory(). The cell cache grows with the bricks rays reached, gradient caches "
        "exist once a shaded frame ran (memory.csv has every preset). Acceleration = (padding + octrees + "
        "cell cache + gradient caches) / volume bytes (accelerationFraction); frame buffers (ray "
        "states, queues, entry-point buffer) are listed apart and not counted. MiB. all-on: brick 32, "
        "after the main orbit (largest preset); fresh: a new engine per brick size after one frame "
        "of the first (shaded) preset.");
    std::vector<const MemoryRow*> largest;
    for (const auto& r : results.memory) {
      auto it = std::find_if(largest.begin(), largest.end(), [&](const MemoryRow* l) {
        return l->scene == r.scene && l->setting == r.setting && l->brickSize == r.brickSize;
      });
      if (it == largest.end())
        largest.push_back(&r);
      else if (r.m.accelerationFraction() > (*it)->m.accelerationFraction())
        *it = &r;
    }
    std::vector<std::vector<std::string>> rows;
    for (const MemoryRow* rp : largest) {
      const MemoryRow& r = *rp;
      const auto& m = r.m;
      const std::size_t padding = m.brickBytes > m.volumeBytes ? m.brickBytes - m.volumeBytes : 0;
      rows.push_back({r.scene, r.setting, r.preset, std::to_string(r.brickSize), mib(m.volumeBytes),
                      mib(padding), mib(m.octreeBytes), mib(m.cellCacheBytes), mib(m.gradientCacheBytes),
                      mib(m.frameBytes), percent(m.accelerationFraction())});
    }
    md.table({"scene", "setting", "preset", "brick", "volume", "padding", "octrees", "cell cache",
              "gradient caches", "frame", "acceleration"},
             rows, 3);
  }

  const auto scalingRuns = runsOf("threads");
  if (!scalingRuns.empty()) {
    md.heading(2, "Thread scaling");
    md.paragraph(
        "The same views and presets with each thread count; speed-up = median frame time at the "
        "smallest thread count / median at this one; efficiency = speed-up / thread ratio.");
    std::vector<std::vector<std::string>> rows;
    for (const RunSummary* r : scalingRuns) {
      const RunSummary* base = nullptr;
      for (const RunSummary* b : scalingRuns)
        if (b->scene == r->scene && b->preset == r->preset && b->projection == r->projection && !base)
          base = b;
      const double speedup = base->ms.median / r->ms.median;
      const double ratio = double(r->threads) / double(base->threads);
      rows.push_back({r->scene, r->preset, r->projection, std::to_string(r->threads), viewsText(*r),
                      fixed(r->ms.median, 1), fixed(speedup, 2), percent(speedup / ratio), millions(r->rate),
                      fixed(r->otherCores, 2)});
    }
    md.table({"scene", "preset", "projection", "threads", "views", "median ms", "speed-up", "efficiency",
              "Msamples/s/core", "other CPU"},
             rows, 3);
  }

  const auto ablationRuns = runsOf("ablation");
  if (!ablationRuns.empty()) {
    md.heading(2, "Ablation");
    md.paragraph(
        "Per cell: median frame time in ms (median Msamples per frame) and the time relative to "
        "all-on (above 1: slower without it). One acceleration off at a time, then all off, then other "
        "brick sizes with everything on. Per preset, an unmeasured warm-up pass within the time budget "
        "chose the views (the count is in the header); every setting was then timed on exactly those "
        "views, each right after an unmeasured pass over them with the same transfer function and brick "
        "size (the previous setting's, or a warm-up pass after a rebrick). linear-N: one brick as large as "
        "the volume (the next power of two of its largest dimension" +
        std::string(results.linearCapped
                        ? "; capped at the engine's limit of 256, so the 512-voxel volume is "
                          "2x2x2 bricks, not truly linear"
                        : "") +
        "). Brick sizes other than 32 rebrick the volume first (not timed).");
    std::vector<std::pair<std::string, std::string>> sceneProj;
    for (const RunSummary* r : ablationRuns) {
      const auto sp = std::make_pair(r->scene, r->projection);
      if (std::find(sceneProj.begin(), sceneProj.end(), sp) == sceneProj.end()) sceneProj.push_back(sp);
    }
    for (const auto& [scene, proj] : sceneProj) {
      // Presets and settings of this scene, in the order they ran (the ml scene has its own).
      std::vector<std::string> presets, settings;
      for (const RunSummary* r : ablationRuns) {
        if (r->scene != scene || r->projection != proj) continue;
        if (std::find(presets.begin(), presets.end(), r->preset) == presets.end())
          presets.push_back(r->preset);
        if (std::find(settings.begin(), settings.end(), r->setting) == settings.end())
          settings.push_back(r->setting);
      }
      auto find = [&](const std::string& setting, const std::string& preset) -> const RunSummary* {
        for (const RunSummary* r : ablationRuns)
          if (r->scene == scene && r->projection == proj && r->setting == setting && r->preset == preset)
            return r;
        return nullptr;
      };
      std::vector<std::string> header{"setting"};
      int threads = 0;
      for (const auto& p : presets) {
        const RunSummary* base = find(settings.front(), p);
        header.push_back(p + (base ? " (" + std::to_string(base->ms.count) + " views)" : ""));
        if (base) threads = base->threads;
      }
      std::vector<std::vector<std::string>> rows;
      for (const auto& s : settings) {
        std::vector<std::string> row{s};
        for (const auto& p : presets) {
          const RunSummary* r = find(s, p);
          const RunSummary* base = find(settings.front(), p);
          row.push_back(!r ? "-"
                           : fixed(r->ms.median, 1) + " (" + millions(r->samples) + ") " +
                                 (base ? fixed(r->ms.median / base->ms.median, 2) + "x" : ""));
        }
        rows.push_back(row);
      }
      md.paragraph("**" + scene + "**, " + proj + ", " + std::to_string(threads) + " threads:");
      md.table(header, rows);
    }
  }

  if (!results.accuracy.empty()) {
    md.heading(2, "Accuracy against the reference renderer");
    md.paragraph("Engine (all accelerations on) vs reference::renderReference at the same settings, at " +
                 std::to_string(info.accuracySize) + " x " + std::to_string(info.accuracySize) +
                 " pixels (smaller than the timed frames to keep the reference affordable), " +
                 std::to_string(info.accuracyViews) +
                 " view(s) spread over the orbit; worst view per preset (largest RMSE / max abs, "
                 "lowest PSNR / SSIM) on premultiplied RGBA.");
    std::vector<std::vector<std::string>> rows;
    for (const auto& a : results.accuracy)
      rows.push_back({a.scene, a.preset, projectionName(a.parallel), fixed(a.error.rmse * 1e3, 4),
                      fixed(a.error.maxAbs * 1e3, 3),
                      std::isinf(a.error.psnr) ? "inf" : fixed(a.error.psnr, 1), fixed(a.error.ssim, 5)});
    md.table({"scene", "preset", "projection", "RMSE x1e-3", "max abs x1e-3", "PSNR dB", "SSIM"}, rows, 3);
  }

  rooflineSection(md, results);

  md.heading(2, "Targets (issue 2)");
  {
    std::vector<std::vector<std::string>> rows = rooflineTargets(results);
    // Acceleration structures, at the default brick size, the largest over presets per scene.
    for (const auto& s : results.scenes) {
      double worst = -1.0;
      for (const auto& r : results.memory)
        if (r.scene == s.name && r.brickSize == 32) worst = std::max(worst, r.m.accelerationFraction());
      if (worst >= 0.0)
        rows.push_back({"acceleration structures <= 12% of the volume (" + s.name + ")", percent(worst),
                        verdict(worst <= kTargetAccelerationFraction)});
    }
    for (const auto& s : results.scenes) {
      if (s.name != "big") continue;
      const std::string image = std::to_string(info.size) + "^2 image";
      const FirstFrame* slowest = nullptr;
      for (const auto& f : results.firstFrames) {
        if (f.scene != s.name) continue;
        if (!slowest || f.totalMs.median > slowest->totalMs.median) slowest = &f;
        if (f.preset == "bone") {
          rows.push_back(
              {"first frame <= 0.3 s on 512x512x432, " + image + ", bone (shaded; setVolume alone " +
                   fixed(f.setVolumeMs.median / 1000.0, 3) + " s)",
               fixed(f.totalMs.median / 1000.0, 3) + " s", verdict(f.totalMs.median <= kTargetFirstFrameMs)});
          if (info.size == 512)
            rows.push_back({"first shaded frame faster than VTK fixed-point (" +
                                fixed(kVtkFirstShadedFrameMs / 1000.0, 1) + " s), bone",
                            fixed(f.totalMs.median / 1000.0, 3) + " s",
                            verdict(f.totalMs.median < kVtkFirstShadedFrameMs)});
        }
      }
      if (slowest)
        rows.push_back(
            {"first frame <= 0.3 s on 512x512x432, " + image + ", slowest preset (" + slowest->preset + ")",
             fixed(slowest->totalMs.median / 1000.0, 3) + " s",
             verdict(slowest->totalMs.median <= kTargetFirstFrameMs)});
    }
    if (std::none_of(results.scenes.begin(), results.scenes.end(),
                     [](const SceneInfo& s) { return s.name == "big"; }))
      rows.push_back({"first frame <= 0.3 s on 512x512x432", "not run (no big scene)", "-"});
    if (!results.reclassifications.empty()) {
      double worst = 0.0;
      for (const auto& r : results.reclassifications) worst = std::max(worst, r.setTfMs);
      rows.push_back({"reclassification <= 5 ms (slowest setTransferFunction)", fixed(worst, 3) + " ms",
                      verdict(worst <= kTargetReclassifyMs)});
    }
    // Two threads against one: per scene, the smallest speed-up over presets (and the largest, for scale).
    for (const auto& s : results.scenes) {
      double worst = std::numeric_limits<double>::infinity(), best = 0.0;
      std::string worstPreset, bestPreset;
      for (const RunSummary* one : scalingRuns) {
        if (one->scene != s.name || one->threads != 1) continue;
        for (const RunSummary* two : scalingRuns)
          if (two->scene == s.name && two->threads == 2 && two->preset == one->preset &&
              two->projection == one->projection) {
            const double sp = one->ms.median / two->ms.median;
            if (sp < worst) {
              worst = sp;
              worstPreset = one->preset + " " + one->projection;
            }
            if (sp > best) {
              best = sp;
              bestPreset = one->preset + " " + one->projection;
            }
          }
      }
      if (std::isfinite(worst))
        rows.push_back({"2 threads >= 1.9x one thread (" + s.name + ", worst preset: " + worstPreset +
                            "; best: " + bestPreset + " " + fixed(best, 2) + "x)",
                        fixed(worst, 2) + "x", verdict(worst >= kTargetTwoThreadSpeedup)});
    }
    for (const RunSummary* r : runsOf("orbit")) {
      const auto vtk = vtkFor(*r);
      if (vtk)
        rows.push_back({"faster than VTK fixed-point (" + r->preset + ", " + fixed(*vtk, 0) + " ms)",
                        fixed(r->ms.median, 1) + " ms", verdict(r->ms.median < *vtk)});
    }
    md.table({"target", "measured", "status"}, rows);
  }
  md.paragraph("CSV files in " + info.outDir +
               ": frames.csv (every timed frame), setup.csv (preparation, first frames, reclassification), "
               "memory.csv, accuracy.csv.");
  return md.str();
}

}  // namespace tessera::bench
