// SPDX-License-Identifier: MIT
// What both sides of the DICOM worker know about a scanned series (Dicom.h): the name its messages
// give and which series a viewer opens first.
#include <filesystem>
#include <utility>

#include "app/io/Dicom.h"

namespace tessera::loaders {
namespace fs = std::filesystem;

std::string seriesSource(const DicomSeries& s) {
  if (s.frames.empty()) return "<dicom series>";
  const fs::path first = s.frames.front().file;
  return s.frames.size() == 1 || s.frames.back().file == first ? first.string() : first.parent_path().string();
}

int defaultSeries(const DicomScan& scan) {
  int best = -1;
  auto rank = [](const DicomSeries& s) {
    const bool ctmr = s.meta.modality == "CT" || s.meta.modality == "MR";
    return std::make_pair(int(ctmr) * 2 + int(!s.secondaryCapture), s.voxels());
  };
  for (std::size_t i = 0; i < scan.series.size(); ++i) {
    if (!scan.series[i].notLoadable.empty()) continue;
    if (best < 0 || rank(scan.series[i]) > rank(scan.series[std::size_t(best)])) best = int(i);
  }
  return best;
}

}  // namespace tessera::loaders
