// SPDX-License-Identifier: MIT
#pragma once
// tessera::io::VolumeFormat - the one registry of the volume formats Tessera reads: for each, the word
// a scene file names it by, a description, the file-name suffixes and MIME type that announce it,
// whether a folder may hold it, and whether its file alone says enough to read it (raw files and image
// stacks need dimensions or spacing). The scene parser, the loaders (app/io: one reader per format),
// the open dialog's filters, drag and drop and the command lines all ask it.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace tessera::io {

enum class VolumeFormat { Nrrd, Raw, Nifti, MetaImage, Dicom, Stack, Fixture };

struct VolumeFormatInfo {
  VolumeFormat format;
  std::string_view name;         // the scene file's word: "nrrd", ...
  std::string_view description;  // for people: "NRRD", "NIfTI-1", ...
  // Lower-case endings of a file name that announce the format (".nii.gz"), or whole names ("dicomdir").
  std::vector<std::string_view> suffixes;
  std::string_view mime;  // "" where none is registered
  bool folder = false;    // a folder may be one (a DICOM series, an image stack)
  bool byNameAlone = true;  // its files say everything needed to read them
};

// Every format, fixtures last (procedural, no file).
const std::vector<VolumeFormatInfo>& volumeFormats();
const VolumeFormatInfo& formatInfo(VolumeFormat format);
std::string_view formatName(VolumeFormat format);
// The format a scene file's word names ("nrrd", ...), nullopt for any other word.
std::optional<VolumeFormat> formatNamed(std::string_view name);

// What a path holds: a folder is DICOM; a file by its name's ending, else by its first bytes (the DICOM
// preamble, NRRD's magic, NIfTI-1's magic at byte 344, a MetaImage header's first key). nullopt when
// neither tells (a file that cannot be opened included).
std::optional<VolumeFormat> detectFormat(const std::filesystem::path& path);

// "*.nrrd *.nhdr ... DICOMDIR": the name patterns of the formats that open by name alone, for file
// dialogs.
std::string nameFilters();

}  // namespace tessera::io
