// SPDX-License-Identifier: MIT
// loadVolumeFile: the reader for a path (extension, folder or DICOM preamble); readVolumeSource: the
// reader for a scene's volume.
#include "app/io/VolumeLoader.h"

#include <algorithm>
#include <cctype>
#include <fstream>

#include "app/io/Dicom.h"
#include "core/io/RawVolumeIO.h"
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
           {"Patient", &m.patientName}, {"Patient ID", &m.patientId}, {"Study", &m.studyDescription},
           {"Study date", &m.studyDate}, {"Series", &m.seriesDescription}, {"Series number", &m.seriesNumber},
           {"Modality", &m.modality}, {"Body part", &m.bodyPart}, {"SOP class", &m.sopClass}})
    if (!value->empty()) l.details.emplace_back(key, *value);
  l.windows = m.windows;
  l.units = m.units;
  l.warnings = std::move(d.warnings);
  return l;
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

volume::Volume readVolumeSource(const io::VolumeSource& s, const Progress& progress) {
  if (s.format == "nrrd") return readNrrdAnyEncoding(s.path, progress);
  if (s.format == "nifti") return readNifti(s.path, progress);
  if (s.format == "metaimage") return readMetaImage(s.path, progress);
  if (s.format == "stack") return readImageStack(s.path, s.spacing, progress);
  if (s.format == "raw") {
    RawSpec spec;
    spec.dims = s.dims;
    spec.type = s.rawType;  // rawTypeInfo takes the scene's names too
    spec.bigEndian = s.bigEndian;
    spec.headerOffset = s.headerOffset;
    spec.spacing = s.spacing;
    spec.origin = s.origin;
    return readRawFile(s.path, spec, progress);
  }
  if (s.format == "dicom") {
    if (s.series.empty()) return readDicom(s.path, progress).volume;
    const DicomScan scan = scanDicom(s.path);
    for (const DicomSeries& series : scan.series)
      if (series.uid == s.series) return readDicomSeries(series, progress).volume;
    throw util::Error(s.path.string(), "series", "no series with Series Instance UID " + s.series);
  }
  throw util::Error(s.path.string(), "format", "Tessera has no reader for format '" + s.format + "'");
}

}  // namespace tessera::loaders
