// SPDX-License-Identifier: MIT
#include "core/io/VolumeFormat.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <fstream>

namespace tessera::io {
namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return s;
}

bool endsWith(const std::string& s, std::string_view end) {
  return s.size() >= end.size() && s.compare(s.size() - end.size(), end.size(), end) == 0;
}

// The first 348 bytes (NIfTI-1's header), fewer for a shorter file.
std::string head(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::string bytes(348, '\0');
  in.read(bytes.data(), std::streamsize(bytes.size()));
  bytes.resize(std::size_t(std::max<std::streamsize>(0, in.gcount())));
  return bytes;
}

}  // namespace

const std::vector<VolumeFormatInfo>& volumeFormats() {
  static const std::vector<VolumeFormatInfo> formats = {
      {VolumeFormat::Nrrd, "nrrd", "NRRD", {".nrrd", ".nhdr"}, "", false, true},
      {VolumeFormat::Raw, "raw", "raw voxels", {".raw"}, "", false, false},
      {VolumeFormat::Nifti, "nifti", "NIfTI-1", {".nii", ".nii.gz"}, "", false, true},
      {VolumeFormat::MetaImage, "metaimage", "MetaImage", {".mha", ".mhd"}, "", false, true},
      {VolumeFormat::Dicom, "dicom", "DICOM", {".dcm", "dicomdir"}, "application/dicom", true, true},
      {VolumeFormat::Stack, "stack", "image stack (TIFF pages or a folder of slices)", {}, "", true, false},
      {VolumeFormat::Fixture, "fixture", "procedural test volume", {}, "", false, false},
  };
  return formats;
}

const VolumeFormatInfo& formatInfo(VolumeFormat format) {
  for (const VolumeFormatInfo& f : volumeFormats())
    if (f.format == format) return f;
  return volumeFormats().back();
}

std::string_view formatName(VolumeFormat format) {
  return formatInfo(format).name;
}

std::optional<VolumeFormat> formatNamed(std::string_view name) {
  for (const VolumeFormatInfo& f : volumeFormats())
    if (f.name == name) return f.format;
  return std::nullopt;
}

std::optional<VolumeFormat> detectFormat(const std::filesystem::path& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) return VolumeFormat::Dicom;
  const std::string name = lower(path.filename().string());
  for (const VolumeFormatInfo& f : volumeFormats())
    for (std::string_view s : f.suffixes)
      if (s.front() == '.' ? endsWith(name, s) : name == s) return f.format;
  // Only a regular file is read (a FIFO or a device could block or never end).
  if (!std::filesystem::is_regular_file(path, ec)) return std::nullopt;
  const std::string bytes = head(path);
  if (bytes.size() >= 132 && bytes.compare(128, 4, "DICM") == 0) return VolumeFormat::Dicom;
  if (bytes.rfind("NRRD000", 0) == 0) return VolumeFormat::Nrrd;
  if (bytes.size() >= 348 && (bytes.compare(344, 4, std::string("n+1\0", 4)) == 0 ||
                              bytes.compare(344, 4, std::string("ni1\0", 4)) == 0))
    return VolumeFormat::Nifti;
  if (bytes.rfind("ObjectType", 0) == 0 || bytes.rfind("NDims", 0) == 0) return VolumeFormat::MetaImage;
  return std::nullopt;
}

std::string nameFilters() {
  std::string out;
  for (const VolumeFormatInfo& f : volumeFormats()) {
    if (!f.byNameAlone) continue;
    for (std::string_view s : f.suffixes) {
      if (!out.empty()) out += ' ';
      if (s.front() == '.') {
        out += '*';
        out.append(s);
      } else {
        for (const char c : s) out += char(std::toupper(static_cast<unsigned char>(c)));
      }
    }
  }
  return out;
}

}  // namespace tessera::io
