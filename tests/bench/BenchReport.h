// SPDX-License-Identifier: MIT
#pragma once
// What the benchmark writes: CSV tables (one row per measurement) and a markdown summary, plus the
// small statistics the summary needs (median / min / max over views) and a checker that re-reads a CSV
// from disk (--check-output, used by the CTest smoke test).
//
// CSV dialect: a header line, comma-separated fields, no quoting; text fields have commas, quotes,
// semicolons and line breaks replaced by spaces when set, so every row splits into exactly as many
// fields as the header. Numbers are written with enough digits to round-trip what was measured.
#include <cstdint>
#include <filesystem>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "core/render/Raycaster.h"
#include "tests/reference/ImageMetrics.h"

namespace tessera::bench {

struct Stats {
  std::size_t count = 0;
  double median = 0.0, min = 0.0, max = 0.0, mean = 0.0, sum = 0.0;
  double spread() const { return min > 0.0 ? max / min : 0.0; }  // max / min
};
Stats summarize(std::vector<double> values);

// Fixed-point text with `decimals` digits; "-" for NaN (a value not measured).
// Splits a line at the separator: CSV at commas (the writers never quote: they replace separators in
// text), job specifications at colons.
std::vector<std::string> splitFields(const std::string& line, char separator = ',');
std::string fixed(double v, int decimals);
// Millions with two decimals ("12.34").
std::string millions(double v);

class CsvTable {
 public:
  CsvTable(std::string name, std::vector<std::string> columns);

  // A row under construction: unset cells stay empty. set() throws std::logic_error for an unknown
  // column (a bench bug, not bad input).
  class Row {
   public:
    Row& set(std::string_view column, std::string_view text);
    Row& set(std::string_view column, const char* text) { return set(column, std::string_view(text)); }
    Row& set(std::string_view column, double value);
    Row& set(std::string_view column, std::int64_t value);
    Row& set(std::string_view column, std::uint64_t value);
    Row& set(std::string_view column, int value) { return set(column, std::int64_t(value)); }
    Row& set(std::string_view column, bool value) { return set(column, std::int64_t(value ? 1 : 0)); }

   private:
    friend class CsvTable;
    Row(CsvTable& table, std::size_t index) : table_(&table), index_(index) {}
    CsvTable* table_;
    std::size_t index_;
  };

  Row add();
  const std::string& name() const { return name_; }  // file name without the .csv
  const std::vector<std::string>& columns() const { return columns_; }
  std::size_t rowCount() const { return rows_.size(); }
  // Throws util::Error naming the file when it cannot be written.
  void write(const std::filesystem::path& directory) const;

 private:
  std::size_t column(std::string_view name) const;
  std::string name_;
  std::vector<std::string> columns_;
  std::vector<std::vector<std::string>> rows_;
};

// Re-reads <directory>/<table>.csv and checks it against the table: the header equals the columns, the
// row count matches, every row has exactly the header's field count, and the cells of the listed
// numeric columns parse as finite numbers where they are not empty. Returns the problems found (empty:
// the file is well formed).
std::vector<std::string> checkCsv(const std::filesystem::path& directory, const CsvTable& table,
                                  const std::vector<std::string>& numericColumns);

// A markdown document built piece by piece.
class Markdown {
 public:
  void heading(int level, std::string_view text);
  void paragraph(std::string_view text);
  void code(std::string_view text);  // a fenced block
  // The first `textColumns` columns are left-aligned, the rest (numbers) right-aligned.
  void table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows,
             std::size_t textColumns = 1);
  std::string str() const { return out_.str(); }

 private:
  std::ostringstream out_;
};

// ---------------------------------------------------------------------------------------------------
// What a run measured, as the summary needs it (the CSV files hold every frame), and how it was run.

// One orbit (or part of one) of one preset under one setting.
struct RunSummary {
  std::string experiment, scene, preset, projection, setting;
  bool shaded = false;
  int threads = 1, brickSize = 32;
  Stats ms;                                   // wall-clock frame time over the views
  std::size_t planned = 0;                    // views in the orbit; ms.count were measured within the budget
  double samples = 0.0, shadedSamples = 0.0;  // median per frame
  double rate = 0.0, shadedRate = 0.0;        // all samples of the run / its time / threads
  double otherCores = 0.0;  // CPU other processes used meanwhile, in cores (a shared machine's noise)
};

struct FirstFrame {
  std::string scene, preset;
  Stats totalMs, setVolumeMs, renderMs;
};

struct Reclassify {
  std::string scene, edit;
  double setTfMs = 0.0, classificationMs = 0.0, firstFrameMs = 0.0, steadyMs = 0.0;
};

struct MemoryRow {
  std::string scene, preset, setting;
  int brickSize = 32, threads = 1;
  render::MemoryStats m;
};

struct AccuracyRow {
  std::string scene, preset;
  bool parallel = false;
  reference::ImageError error;
};

struct SceneInfo {
  std::string name, description, preparation;
  double preparationMs = 0.0;
};

struct Results {
  std::vector<SceneInfo> scenes;
  std::vector<RunSummary> runs;  // experiment: orbit, threads, ablation
  std::vector<FirstFrame> firstFrames;
  std::vector<Reclassify> reclassifications;
  std::vector<MemoryRow> memory;
  std::vector<AccuracyRow> accuracy;
  bool linearCapped = false;  // the ablation's "linear" brick hit the engine's 256 limit
};

// What both programs' summaries open with: the command and where and when it ran.
struct RunIdentity {
  std::string commandLine, mode, machine, commit, build, date;
  double seconds = 0.0;  // the whole run
};
// The identity as rows of a two-column table: command, mode, machine, commit, build, date, then
// `extra` (the program's own rows: load, scenes, views ...), then the run time.
std::vector<std::vector<std::string>> runInfoRows(const RunIdentity& id,
                                                  std::vector<std::vector<std::string>> extra);

struct RunInfo : RunIdentity {
  std::string outDir, load;
  int size = 512, views = 36, threads = 1, firstFrameRepeats = 1, accuracySize = 128, accuracyViews = 3;
  bool allSegments = false;
  double zoom = 1.0, step = 1.0, budget = 0.0, subBudget = 0.0;
  std::vector<int> threadsList;
};

// The markdown summary: run information, then one table per experiment, then the targets of issue 2
// (docs/benchmarks.md explains each table).
std::string summaryMarkdown(const RunInfo& info, const Results& results);

}  // namespace tessera::bench
