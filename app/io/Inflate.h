// SPDX-License-Identifier: MIT
#pragma once
// Streamed zlib / gzip decoding (the format is detected from the stream's header) straight into a
// caller's buffer, for the loaders of compressed formats (NRRD gzip, MetaImage CompressedData).
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>

#include "app/io/VolumeLoader.h"

namespace tessera::loaders {

// Decodes the whole stream from `in` (compressedBytes long at most, for progress), skipping the first
// `skip` decoded bytes and writing the next outSize bytes to out. Returns the number of decoded bytes
// after the skip - all of them, so that too much data can be detected. Truncated or corrupt streams
// and a cancel are util::Error(source, where, ...).
std::uint64_t inflateInto(std::ifstream& in, std::uint64_t compressedBytes, std::uint64_t skip, std::byte* out,
                          std::size_t outSize, const std::string& source, const std::string& where,
                          const Progress& progress);

// Deflate expands at most 1032:1, so compressedBytes can never decode to more than about 1032 times as
// many bytes. Call before allocating decodedBytes for a header's claim: a 100-byte file whose header
// announces 2 GiB of voxels is refused here (util::Error(source, where, ...)) instead of allocating.
void checkInflatable(std::uint64_t compressedBytes, std::uint64_t decodedBytes, const std::string& source,
                     const std::string& where);

}  // namespace tessera::loaders
