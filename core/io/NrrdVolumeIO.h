// SPDX-License-Identifier: MIT
#pragma once
// NRRD volumes (teem.sourceforge.net/nrrd/format.html) read and written without any library.
//
// Reads: magic NRRD0001..NRRD0005; attached data (after the header's blank line) or detached data
// ("data file: NAME", relative to the header's folder; single files only, not LIST or patterns);
// "encoding: raw" only - gzip, bzip2, ascii and hex are refused with a clear message (an app-level
// loader adds them); dimension 3; types uint8, int16, uint16 and float (int8, 32/64-bit integers,
// double and block are refused, naming the type); "endian" (required for multi-byte types), "sizes",
// "spacings" or "space directions" + "space origin", "space" left-posterior-superior / LPS or
// right-anterior-superior / RAS (converted to LPS by negating x and y) or absent (taken as LPS),
// "byte skip" (including -1: data at the end of the file) and "line skip". Other fields (kinds,
// content, units, key:=value pairs, comments) are ignored.
// Limits: the header may be at most 1 MiB; at most 2^36 voxels; the data size must match exactly
// (the message gives expected and actual bytes). Every problem is util::Error naming the file.
// Writes: NRRD0004, raw little-endian, "space: left-posterior-superior", space directions and origin
// in shortest round-trip decimal, attached; or, with detached, the header at path and the voxels in
// the same name with extension ".raw".
#include <cstdint>
#include <filesystem>
#include <string>

#include "core/io/RawVolumeIO.h"
#include "core/volume/Volume.h"

namespace tessera::io {

// What a NRRD header says about its voxels, for readers that add encodings (gzip lives in app/io: core
// links no zlib). Every check of readNrrd's list is made except the encoding's.
struct NrrdLayout {
  volume::VoxelType type = volume::VoxelType::UInt8;
  volume::Geometry geometry;
  bool bigEndian = false;
  std::string encoding;  // "raw", "gzip" ("gz" is reported as "gzip"), "bzip2", "ascii", ...
  int encodingLine = 0;
  std::filesystem::path dataFile;  // the file holding the data (the header's own for attached data)
  std::string where;               // "data" or "data file NAME", for messages
  std::uint64_t offset = 0;        // where the (encoded) data start in dataFile, line skip applied
  long long byteSkip = 0;          // bytes of the decoded data to skip; -1: raw data at the file's end
};

NrrdLayout readNrrdHeader(const std::filesystem::path& path);

volume::Volume readNrrd(const std::filesystem::path& path);

// Writes in 16 MiB chunks with progress (false cancels: util::Error "cancelled"); each file goes to a
// temporary name first and is renamed into place when complete, so a failed or cancelled write leaves
// an existing file untouched and nothing half-written.
void writeNrrd(const std::filesystem::path& path, const volume::Volume& volume, bool detached = false,
               const util::Progress& progress = {});

}  // namespace tessera::io
