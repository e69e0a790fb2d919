// SPDX-License-Identifier: MIT
#include "tests/bench/vtk/VtkBenchTables.h"

#include <charconv>
#include <cmath>
#include <fstream>

#include "core/util/Error.h"
#include "tests/bench/BenchReport.h"

namespace tessera::vtkbench {

const std::vector<std::string>& frameColumns() {
  static const std::vector<std::string> c{"scene", "preset", "shaded",    "projection",        "mapper",
                                          "frame", "view",   "segment",   "azimuth",           "elevation",
                                          "width", "height", "render_ms", "tessera_raycast_ms"};
  return c;
}

const std::vector<std::string>& frameNumericColumns() {
  static const std::vector<std::string> c{"shaded", "view",   "azimuth",   "elevation",
                                          "width",  "height", "render_ms", "tessera_raycast_ms"};
  return c;
}

const std::vector<std::string>& jobColumns() {
  static const std::vector<std::string> c{
      "scene",          "preset",         "shaded",         "projection",      "mapper",
      "first_frame_ms", "rss_before_mib", "peak_rss_mib",   "peak_reset",      "brick_builds",
      "other_cpu",      "gl_renderer",    "accuracy_image", "sample_distance", "tf_edit_ms"};
  return c;
}

const std::vector<std::string>& summaryColumns() {
  static const std::vector<std::string> c{"scene",
                                          "preset",
                                          "shaded",
                                          "projection",
                                          "mapper",
                                          "status",
                                          "views",
                                          "median_ms",
                                          "min_ms",
                                          "max_ms",
                                          "first_frame_ms",
                                          "tf_edit_ms",
                                          "rss_before_mib",
                                          "peak_rss_mib",
                                          "rss_increase_mib",
                                          "peak_reset",
                                          "other_cpu",
                                          "accuracy_size",
                                          "rmse",
                                          "max_abs",
                                          "psnr",
                                          "pixels_over",
                                          "reference_ms",
                                          "sample_distance",
                                          "ssim",
                                          "truth_rmse",
                                          "truth_max_abs",
                                          "truth_psnr",
                                          "truth_ssim",
                                          "truth_ms",
                                          "ratio_median_vs_tessera",
                                          "ratio_per_view_min",
                                          "ratio_per_view_max",
                                          "tessera_faster_every_view"};
  return c;
}

const std::vector<std::string>& summaryNumericColumns() {
  // Every summary column but the text ones that name the job.
  static const std::vector<std::string> c = [] {
    std::vector<std::string> out;
    for (const std::string& name : summaryColumns())
      if (name != "scene" && name != "preset" && name != "projection" && name != "mapper" && name != "status")
        out.push_back(name);
    return out;
  }();
  return c;
}

CsvRows readCsv(const std::filesystem::path& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw util::Error(path.string(), "", "missing");
  CsvRows out;
  std::string line;
  if (!std::getline(f, line)) throw util::Error(path.string(), "", "empty");
  out.header = bench::splitFields(line);
  for (int n = 2; std::getline(f, line); ++n) {
    const auto cells = bench::splitFields(line);
    if (cells.size() != out.header.size())
      throw util::Error(path.string(), "line " + std::to_string(n), "field count differs from the header's");
    std::map<std::string, std::string> row;
    for (std::size_t c = 0; c < cells.size(); ++c) row[out.header[c]] = cells[c];
    out.rows.push_back(std::move(row));
  }
  return out;
}

double numberOf(const std::map<std::string, std::string>& row, const std::string& column) {
  const auto it = row.find(column);
  if (it == row.end() || it->second.empty()) return std::nan("");
  double v = 0.0;
  const std::string& s = it->second;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  return ec == std::errc() && end == s.data() + s.size() ? v : std::nan("");
}

}  // namespace tessera::vtkbench
