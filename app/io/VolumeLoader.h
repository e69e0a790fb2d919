// SPDX-License-Identifier: MIT
#pragma once
// tessera::loaders - application-level volume loaders: the formats and encodings that need libraries
// core/ may not link (zlib here; VTK readers and a DICOM toolkit to come, issue 4).
//
// loadVolumeFile picks the reader through the registry (core/io/VolumeFormat.h: the name's ending, a
// folder, or the file's first bytes):
//   .nrrd / .nhdr   NRRD with raw (core's reader) or gzip encoding (zlib, streamed with progress)
//   .nii / .nii.gz  NIfTI-1 through VTK's reader: sform or qform to LPS, rescale slope / intercept
//   .mha / .mhd     MetaImage (own header parser; raw or zlib-compressed voxels)
//   a folder, DICOMDIR, .dcm or any file with the DICOM preamble: DICOM (GDCM; Dicom.h), the
//                   default series (the largest CT / MR)
//   files without a known ending by their magic (NRRD, NIfTI-1, MetaImage)
// readVolumeSource reads what a scene file names (every format above, raw files and image stacks).
// Every failure is a util::Error naming the file and the reason (what was expected, what was found);
// nothing is returned half-loaded, and a cancelled load throws util::Error("cancelled").
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/io/Scene.h"
#include "core/util/Progress.h"
#include "core/volume/Volume.h"

namespace tessera::loaders {

// Progress in [0, 1]; returning false cancels the load (util::Progress, the one progress type).
using util::Progress;

struct WindowPreset {
  double centre = 0.0, width = 0.0;
  std::string name;  // DICOM's Window Center & Width Explanation, or "" when the file names none
};

struct LoadedVolume {
  std::shared_ptr<volume::Volume> volume;
  io::VolumeFormat kind = io::VolumeFormat::Nrrd;  // the reader's format
  std::string format;  // for people: "nrrd (raw)", "nrrd (gzip)", "nifti", "metaimage", "dicom (JPEG 2000 lossless)"
  std::vector<std::pair<std::string, std::string>> details;  // what a viewer shows: ("Patient", "Doe^J"), ...
  std::vector<WindowPreset> windows;                          // presets the file suggests
  std::string units;                                          // "HU", ...; "" when unknown
  std::vector<std::string> warnings;                          // what the loader corrected or assumed
};

LoadedVolume loadVolumeFile(const std::filesystem::path& path, const Progress& progress = {});

// A volume with a single voxel along some axis (one CT slice, a scout) renders as nothing: the
// sampling box of voxel centres has no thickness. The viewers call this after a load: such a volume
// becomes a slab of its slice thickness (core/volume/Slab.h: the slice twice, centred on it, values
// unchanged), with a warning that says so. Other volumes are left as they are.
void showSingleSliceAsSlab(LoadedVolume& loaded);

// The volume a scene names (io::VolumeSource: any format; the DICOM series by UID when given), with
// what loadVolumeFile reports (details, windows, units, warnings).
LoadedVolume readVolumeSource(const io::VolumeSource& source, const Progress& progress = {});

// NRRD in any encoding Tessera reads (raw, gzip); `encoding`, when given, receives the header's.
volume::Volume readNrrdAnyEncoding(const std::filesystem::path& path, const Progress& progress = {},
                                   std::string* encoding = nullptr);

// A headerless voxel file: what a raw-file dialog asks for. The file size must be headerOffset +
// voxels x type size exactly (refused with both sizes otherwise). Types: u8, i8, u16, i16, u32, i32,
// f32, f64 (i8 is stored as i16, u32 / i32 / f64 as f32).
struct RawSpec {
  glm::ivec3 dims{1, 1, 1};
  std::string type = "i16";
  bool bigEndian = false;
  std::uint64_t headerOffset = 0;
  glm::dvec3 spacing{1.0};
  glm::dvec3 origin{0.0};
};
volume::Volume readRawFile(const std::filesystem::path& path, const RawSpec& spec, const Progress& progress = {});

// What a raw type name means: its size in the file, the engine type it becomes, and whether that is
// the same type (stored as it is). Unknown names are util::Error(source, "type", ...).
struct RawTypeInfo {
  const char* name;  // "u8", ...
  std::size_t size;
  volume::VoxelType target;
  bool native;
  const char* sceneName;  // the scene file's name: "uint8", ... (rawTypeInfo accepts either)
};
const RawTypeInfo& rawTypeInfo(const std::string& name, const std::string& source);

// An image stack: a folder of greyscale slices (natural name order: slice2 before slice10) or one
// multi-page TIFF. Slices must share size and pixel type; spacing is the caller's.
volume::Volume readImageStack(const std::filesystem::path& path, const glm::dvec3& spacing,
                              const Progress& progress = {});

// MetaImage (.mha / .mhd): every element type, either byte order, zlib-compressed data for the
// engine's own types; TransformMatrix rows are the index axes' directions (ITK's convention).
volume::Volume readMetaImage(const std::filesystem::path& path, const Progress& progress = {});

// NIfTI-1 (.nii, .nii.gz). Time series, vector and RGB images are refused naming what they are.
volume::Volume readNifti(const std::filesystem::path& path, const Progress& progress = {});

}  // namespace tessera::loaders
