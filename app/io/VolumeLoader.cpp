// SPDX-License-Identifier: MIT
// readVolumeSource: one reader per format (io::VolumeFormat); loadVolumeFile: the registry's format for
// a path (name, folder or first bytes), then the same readers.
#include "app/io/VolumeLoader.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <optional>

#include "app/io/Dicom.h"
#include "core/io/RawVolumeIO.h"
#include "core/io/VolumeFormat.h"
#include "core/volume/Fixtures.h"
#include "core/volume/Slab.h"
#include "core/util/Error.h"

namespace tessera::loaders {
namespace fs = std::filesystem;
namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return s;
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

namespace {

// DICOM: the default series, or the one the source names by UID.
LoadedVolume readDicomSource(const io::VolumeSource& s, const Progress& progress) {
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

// One reader per format (VolumeFormat.h).
LoadedVolume readOne(const io::VolumeSource& s, const Progress& progress) {
  const auto plain = [](volume::Volume v, std::string format) {
    LoadedVolume l;
    l.volume = std::make_shared<volume::Volume>(std::move(v));
    l.format = std::move(format);
    return l;
  };
  switch (s.format) {
    case io::VolumeFormat::Nrrd: {
      std::string encoding;
      volume::Volume v = readNrrdAnyEncoding(s.path, progress, &encoding);
      return plain(std::move(v), "nrrd (" + encoding + ")");
    }
    case io::VolumeFormat::Nifti: return plain(readNifti(s.path, progress), "nifti");
    case io::VolumeFormat::MetaImage: return plain(readMetaImage(s.path, progress), "metaimage");
    case io::VolumeFormat::Stack: return plain(readImageStack(s.path, s.spacing, progress), "stack");
    case io::VolumeFormat::Raw: {
      RawSpec spec;
      spec.dims = s.dims;
      spec.type = s.rawType;  // rawTypeInfo takes the scene's names too
      spec.bigEndian = s.bigEndian;
      spec.headerOffset = s.headerOffset;
      spec.spacing = s.spacing;
      spec.origin = s.origin;
      return plain(readRawFile(s.path, spec, progress), "raw");
    }
    case io::VolumeFormat::Dicom: return readDicomSource(s, progress);
    case io::VolumeFormat::Fixture: return plain(volume::makeFixture(s.fixture), "fixture");
  }
  throw util::Error(s.path.string(), "format", "Tessera has no reader for this format");
}

}  // namespace

LoadedVolume loadVolumeFile(const fs::path& path, const Progress& progress) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw util::Error(path.string(), "", "no such file or folder");
  const std::optional<io::VolumeFormat> format = io::detectFormat(path);
  if (!format)
    throw util::Error(path.string(), "",
                      "unknown file type '" + lower(path.extension().string()) + "' (Tessera loads " + io::nameFilters() +
                          " and DICOM folders here, or any file whose first bytes are DICOM, NRRD, NIfTI-1 or "
                          "MetaImage; raw files and image stacks need their dimensions or spacing)");
  if (!io::formatInfo(*format).byNameAlone)
    throw util::Error(path.string(), "",
                      std::string(io::formatInfo(*format).description) +
                          " files need their dimensions or spacing: open them as raw data or as an image stack");
  io::VolumeSource source;
  source.path = path;
  source.format = *format;
  return readVolumeSource(source, progress);
}

LoadedVolume readVolumeSource(const io::VolumeSource& s, const Progress& progress) {
  LoadedVolume l = readOne(s, progress);
  l.kind = s.format;
  return l;
}

}  // namespace tessera::loaders
