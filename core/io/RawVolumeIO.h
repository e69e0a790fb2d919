// SPDX-License-Identifier: MIT
#pragma once
// Headerless ("raw") voxel files and the voxel-reading step shared by every core loader (raw, NRRD).
//
// A raw file is dims.x * dims.y * dims.z voxels of one VoxelType, x fastest, after `offset` header bytes,
// in either byte order. The file size must equal offset + voxels * voxelSize exactly: a shorter file is
// truncated, a longer one almost always means the dims, type or offset are wrong, and both are refused
// with the expected and actual sizes. The size is checked before any memory is allocated, and volumes of
// more than kMaxVoxels voxels are refused outright, so a broken header cannot make a loader allocate
// terabytes. Non-regular files (FIFOs, devices) are refused so that nothing blocks.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>

#include "core/util/Progress.h"
#include "core/volume/Volume.h"

namespace tessera::io {

// 2^36 voxels (64 Gi): far above any CT that fits this machine class, far below an overflow.
inline constexpr std::uint64_t kMaxVoxels = std::uint64_t(1) << 36;

// Progress of a read in [0, 1]; returning false cancels it (util::Error "cancelled").

// Reads a raw file into a volume with the given geometry (dims, spacing, origin, direction). Errors
// are util::Error naming the file.
volume::Volume readRaw(const std::filesystem::path& path, volume::VoxelType type,
                       const volume::Geometry& geometry, bool bigEndian, std::uint64_t offset,
                       const util::Progress& progress = {});

// The shared step: the voxel count of dims, refusing non-positive dims and more than kMaxVoxels voxels
// with util::Error(source, where, ...).
std::uint64_t checkedVoxelCount(const glm::ivec3& dims, const std::string& source, const std::string& where);

// The shared step: reads geometry.voxelCount() voxels from dataFile at byte offset into a new volume,
// byte-swapping when the file's order differs from the host's, and calls updateRange(). When
// offsetFromEnd is true the data are the last bytes of the file (NRRD's "byte skip: -1") and only
// "at least that many bytes" is required. The bytes are read in 16 MiB chunks, reporting progress
// after each. Errors are util::Error(source, where, reason).
volume::Volume readVoxels(const std::filesystem::path& dataFile, std::uint64_t offset, bool offsetFromEnd,
                          volume::VoxelType type, const volume::Geometry& geometry, bool bigEndian,
                          const std::string& source, const std::string& where, const util::Progress& progress = {});

// The byte-count check of readVoxels for a file holding `dataBytes` of voxels at `offset` (or at its
// end): returns the offset the data start at. Errors are util::Error(source, where, reason).
std::uint64_t checkedDataOffset(const std::filesystem::path& dataFile, std::uint64_t offset, bool offsetFromEnd,
                                std::uint64_t dataBytes, std::uint64_t voxels, std::size_t valueSize,
                                const std::string& source, const std::string& where);

// Reverses the byte order of count values of valueSize bytes each, in place.
void swapBytes(std::byte* data, std::size_t count, std::size_t valueSize);

}  // namespace tessera::io
