// SPDX-License-Identifier: MIT
#pragma once
// The CSV tables of tessera-vtk-bench (the notes of summary.md explain the columns). A child
// writes its job's frames and one job row under <out>/jobs/; the driver reads them back, adds the
// accuracy and the ratios, and writes frames.csv and summary.csv.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace tessera::vtkbench {

// frames: one row per timed Render (frame "first" is the first Render after SetInput, view 0).
const std::vector<std::string>& frameColumns();
const std::vector<std::string>& frameNumericColumns();
// The child's one-row record of its job.
const std::vector<std::string>& jobColumns();
// summary: one row per job.
const std::vector<std::string>& summaryColumns();
const std::vector<std::string>& summaryNumericColumns();

// A CSV file as written by bench::CsvTable (no quoting), rows as column -> text.
struct CsvRows {
  std::vector<std::string> header;
  std::vector<std::map<std::string, std::string>> rows;
};
// Throws util::Error for a missing file or a row whose field count differs from the header's.
CsvRows readCsv(const std::filesystem::path& path);
// The cell as a number; NaN when empty or not a number.
double numberOf(const std::map<std::string, std::string>& row, const std::string& column);

}  // namespace tessera::vtkbench
