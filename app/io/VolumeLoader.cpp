// SPDX-License-Identifier: MIT
// loadVolumeFile: the reader for a path (extension, folder or DICOM preamble); readVolumeSource: the
// reader for a scene's volume.
#include "app/io/VolumeLoader.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <fstream>

#include "app/io/Dicom.h"
#include "core/io/RawVolumeIO.h"
#include "core/volume/Slab.h"
#include "core/util/Error.h"

namespace tessera::loaders {
namespace fs = std::filesystem;
namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return s;
}

// Part 10 files carry "DICM" after a 128-byte preamble.
bool hasDicomPreamble(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  char magic[4] = {};
  return in.seekg(128) && in.read(magic, 4) && std::string(magic, 4) == "DICM";
}

}  // namespace

LoadedVolume loadedFromDicom(DicomVolume d) {
  LoadedVolume l;
  l.volume = std::make_shared<volume::Volume>(std::move(d.volume));
  const DicomMetadata& m = d.meta;
  l.format = "dicom (" + m.transferSyntax + ")";
  for (const auto& [key, value] : std::initializer_list<std::pair<const char*, const std::string*>>{
           {"Patient", &m.patientName}, {"Patient ID", &m.patientId}, {"Birth date", &m.patientBirthDate},
           {"Study", &m.studyDescription},
           {"Study date", &m.studyDate}, {"Series", &m.seriesDescription}, {"Series number", &m.seriesNumber},
           {"Modality", &m.modality}, {"Body part", &m.bodyPart}, {"SOP class", &m.sopClass}})
    if (!value->empty()) l.details.emplace_back(key, *value);
  l.windows = m.windows;
  l.units = m.units;
  l.warnings = std::move(d.warnings);
  return l;
}

void showSingleSliceAsSlab(LoadedVolume& l) {
  if (!l.volume || !volume::hasSingleVoxelAxis(l.volume->geometry())) return;
  const volume::Geometry& g = l.volume->geometry();
  const int axis = g.dims.z == 1 ? 2 : g.dims.y == 1 ? 1 : 0;
  char thickness[32];
  std::snprintf(thickness, sizeof thickness, "%.3g mm", g.spacing[axis]);
  l.volume = std::make_shared<volume::Volume>(volume::asSlab(*l.volume));
  l.warnings.push_back(std::string("a single slice: shown as a slab of ") + thickness +
                       " (its slice thickness), the slice repeated at both faces");
}

LoadedVolume loadVolumeFile(const fs::path& path, const Progress& progress) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) return loadedFromDicom(readDicom(path, progress));
  const std::string ext = lower(path.extension().string()), name = lower(path.filename().string());
  if (ext == ".nrrd" || ext == ".nhdr") {
    std::string encoding;
    auto v = std::make_shared<volume::Volume>(readNrrdAnyEncoding(path, progress, &encoding));
    return {std::move(v), "nrrd (" + encoding + ")", {}, {}, {}, {}};
  }
  if (ext == ".nii" || (ext == ".gz" && name.size() > 7 && name.compare(name.size() - 7, 7, ".nii.gz") == 0))
    return {std::make_shared<volume::Volume>(readNifti(path, progress)), "nifti", {}, {}, {}, {}};
  if (ext == ".mha" || ext == ".mhd")
    return {std::make_shared<volume::Volume>(readMetaImage(path, progress)), "metaimage", {}, {}, {}, {}};
  if (ext == ".dcm" || name == "dicomdir" || hasDicomPreamble(path)) return loadedFromDicom(readDicom(path, progress));
  if (!fs::exists(path, ec)) throw util::Error(path.string(), "", "no such file or folder");
  throw util::Error(path.string(), "",
                    "unknown file type '" + ext +
                        "' (Tessera loads .nrrd, .nhdr, .nii, .nii.gz, .mha, .mhd and DICOM files or folders here; "
                        "raw files and image stacks need their dimensions or spacing)");
}

LoadedVolume readVolumeSource(const io::VolumeSource& s, const Progress& progress) {
  const auto plain = [](volume::Volume v, std::string format) {
    LoadedVolume l;
    l.volume = std::make_shared<volume::Volume>(std::move(v));
    l.format = std::move(format);
    return l;
  };
  if (s.format == "nrrd") {
    std::string encoding;
    volume::Volume v = readNrrdAnyEncoding(s.path, progress, &encoding);
    return plain(std::move(v), "nrrd (" + encoding + ")");
  }
  if (s.format == "nifti") return plain(readNifti(s.path, progress), "nifti");
  if (s.format == "metaimage") return plain(readMetaImage(s.path, progress), "metaimage");
  if (s.format == "stack") return plain(readImageStack(s.path, s.spacing, progress), "stack");
  if (s.format == "raw") {
    RawSpec spec;
    spec.dims = s.dims;
    spec.type = s.rawType;  // rawTypeInfo takes the scene's names too
    spec.bigEndian = s.bigEndian;
    spec.headerOffset = s.headerOffset;
    spec.spacing = s.spacing;
    spec.origin = s.origin;
    return plain(readRawFile(s.path, spec, progress), "raw");
  }
  if (s.format == "dicom") {
    if (s.series.empty()) return loadedFromDicom(readDicom(s.path, progress));
    const auto part = [&](double lo, double hi) -> Progress {
      if (!progress) return {};
      return [=](double f) { return progress(lo + (hi - lo) * f); };
    };
    const DicomScan scan = scanDicom(s.path, part(0.0, 0.1));
    for (const DicomSeries& series : scan.series) {
      if (series.uid != s.series) continue;
      LoadedVolume l = loadedFromDicom(readDicomSeries(series, part(0.1, 1.0)));
      l.warnings.insert(l.warnings.begin(), scan.warnings.begin(), scan.warnings.end());
      return l;
    }
    if (const auto skipped = scan.skippedSeries.find(s.series); skipped != scan.skippedSeries.end())
      throw util::Error(s.path.string(), "series",
                        "the series with Series Instance UID " + s.series + " is not a volume: " + skipped->second);
    throw util::Error(s.path.string(), "series",
                      "no series with Series Instance UID " + s.series + " (" + std::to_string(scan.series.size()) +
                          " series found there)");
  }
  throw util::Error(s.path.string(), "format", "Tessera has no reader for format '" + s.format + "'");
}

}  // namespace tessera::loaders
