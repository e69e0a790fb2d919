// SPDX-License-Identifier: MIT
// readDicom (Dicom.h): scan, choose the default series, read it; when nothing loads, say why. The
// work itself runs in the worker process (DicomWorker.cpp).
#include <filesystem>

#include "app/io/Dicom.h"
#include "core/util/Error.h"

namespace tessera::loaders {
namespace fs = std::filesystem;

DicomVolume readDicom(const fs::path& path, const Progress& progress) {
  const auto part = [&](double lo, double hi) -> Progress {
    if (!progress) return {};
    return [=](double f) { return progress(lo + (hi - lo) * f); };
  };
  const DicomScan scan = scanDicom(path, part(0.0, 0.1));
  const int chosen = defaultSeries(scan);
  if (chosen < 0) {
    std::vector<std::string> reasons;
    for (const DicomSeries& s : scan.series) reasons.push_back(s.label + " is " + s.notLoadable);
    for (const std::string& s : scan.skipped) reasons.push_back(s);
    if (fs::is_regular_file(path) && scan.series.empty() && scan.skipped.size() == 1) {
      const std::string& only = scan.skipped.front();
      throw util::Error(path.string(), "", only.substr(only.find(": ") + 2));
    }
    if (fs::is_regular_file(path) && scan.series.size() == 1 && scan.skipped.empty())
      throw util::Error(path.string(), "", "not a scalar volume: " + scan.series.front().notLoadable);
    std::string why = "no DICOM series that loads as a volume";
    if (reasons.empty()) why += " (no files found)";
    for (std::size_t i = 0; i < reasons.size() && i < 6; ++i) why += (i ? "; " : ": ") + reasons[i];
    if (reasons.size() > 6) why += "; and " + std::to_string(reasons.size() - 6) + " more";
    throw util::Error(path.string(), "", why);
  }
  DicomVolume v = readDicomSeries(scan.series[std::size_t(chosen)], part(0.1, 1.0));
  v.warnings.insert(v.warnings.begin(), scan.warnings.begin(), scan.warnings.end());
  return v;
}

}  // namespace tessera::loaders
