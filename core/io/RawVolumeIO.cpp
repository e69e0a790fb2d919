// SPDX-License-Identifier: MIT
#include "core/io/RawVolumeIO.h"

#include <algorithm>
#include <bit>
#include <fstream>
#include <system_error>

#include "core/util/Error.h"

namespace tessera::io {
namespace {
std::string dimsText(const glm::ivec3& d) {
  return std::to_string(d.x) + "x" + std::to_string(d.y) + "x" + std::to_string(d.z);
}
}  // namespace

std::uint64_t checkedVoxelCount(const glm::ivec3& dims, const std::string& source, const std::string& where) {
  if (dims.x <= 0 || dims.y <= 0 || dims.z <= 0)
    throw util::Error(source, where, "dimensions must be positive, got " + dimsText(dims));
  // Each factor is below 2^31, so the full product could overflow 64 bits: check after two factors.
  const std::uint64_t xy = std::uint64_t(dims.x) * std::uint64_t(dims.y);
  if (xy > kMaxVoxels || xy * std::uint64_t(dims.z) > kMaxVoxels)
    throw util::Error(source, where,
                      "a volume of " + dimsText(dims) + " voxels exceeds the limit of 2^36 voxels");
  return xy * std::uint64_t(dims.z);
}

void swapBytes(std::byte* data, std::size_t count, std::size_t valueSize) {
  if (valueSize < 2) return;
  for (std::size_t i = 0; i < count; ++i) std::reverse(data + i * valueSize, data + (i + 1) * valueSize);
}

std::uint64_t checkedDataOffset(const std::filesystem::path& dataFile, std::uint64_t offset, bool offsetFromEnd,
                                std::uint64_t dataBytes, std::uint64_t voxels, std::size_t valueSize,
                                const std::string& source, const std::string& where) {
  std::error_code ec;
  const auto status = std::filesystem::status(dataFile, ec);
  if (ec || !std::filesystem::exists(status))
    throw util::Error(source, where, "file not found: " + dataFile.string());
  if (!std::filesystem::is_regular_file(status))
    throw util::Error(source, where, "not a regular file: " + dataFile.string());
  const std::uint64_t fileBytes = std::filesystem::file_size(dataFile, ec);
  if (ec)
    throw util::Error(source, where, "cannot read the size of " + dataFile.string() + ": " + ec.message());

  if (offsetFromEnd) {
    if (fileBytes < dataBytes)
      throw util::Error(source, where,
                        "expected at least " + std::to_string(dataBytes) + " bytes of voxel data (" +
                            std::to_string(voxels) + " voxels x " + std::to_string(valueSize) +
                            " bytes), the file has " + std::to_string(fileBytes));
    return fileBytes - dataBytes;
  }
  if (offset > fileBytes || fileBytes - offset != dataBytes)
    throw util::Error(source, where,
                      "expected " + std::to_string(offset + dataBytes) + " bytes (offset " + std::to_string(offset) +
                          " + " + std::to_string(voxels) + " voxels x " + std::to_string(valueSize) +
                          " bytes), the file has " + std::to_string(fileBytes) + " bytes");
  return offset;
}

volume::Volume readVoxels(const std::filesystem::path& dataFile, std::uint64_t offset, bool offsetFromEnd,
                          volume::VoxelType type, const volume::Geometry& geometry, bool bigEndian,
                          const std::string& source, const std::string& where, const util::Progress& progress) {
  const std::uint64_t voxels = checkedVoxelCount(geometry.dims, source, where);
  const std::uint64_t dataBytes = voxels * volume::voxelSize(type);
  offset = checkedDataOffset(dataFile, offset, offsetFromEnd, dataBytes, voxels, volume::voxelSize(type), source,
                             where);

  // Every byte is read below: no zero-filling first (first touch of a big volume is costly).
  volume::Volume vol(type, geometry, volume::Volume::Uninitialized{});
  std::ifstream in(dataFile, std::ios::binary);
  if (!in) throw util::Error(source, where, "cannot open " + dataFile.string());
  in.seekg(std::streamoff(offset));
  constexpr std::uint64_t kChunk = std::uint64_t(16) << 20;
  for (std::uint64_t done = 0; done < dataBytes;) {
    const std::uint64_t n = std::min(kChunk, dataBytes - done);
    in.read(reinterpret_cast<char*>(vol.bytes() + done), std::streamsize(n));
    if (!in || std::uint64_t(in.gcount()) != n)
      throw util::Error(source, where, "read error in " + dataFile.string() + " (the file changed while reading?)");
    done += n;
    if (progress && !progress(double(done) / double(dataBytes))) throw util::Error(source, "", "cancelled");
  }
  if (bigEndian != (std::endian::native == std::endian::big))
    swapBytes(vol.bytes(), std::size_t(voxels), volume::voxelSize(type));
  vol.updateRange();
  return vol;
}

volume::Volume readRaw(const std::filesystem::path& path, volume::VoxelType type,
                       const volume::Geometry& geometry, bool bigEndian, std::uint64_t offset,
                       const util::Progress& progress) {
  return readVoxels(path, offset, false, type, geometry, bigEndian, path.string(), "", progress);
}

}  // namespace tessera::io
