// SPDX-License-Identifier: MIT
// Raw voxel files of any of the types a raw dialog offers. The engine's own types (u8, i16, u16, f32)
// go through core's reader as they are; i8 becomes i16, u32 / i32 / f64 become f32 (values beyond
// float's 24-bit mantissa round), converted chunk by chunk so the file is never held twice.
#include <algorithm>
#include <bit>
#include <cstring>
#include <fstream>
#include <vector>

#include "app/io/VolumeLoader.h"
#include "core/io/RawVolumeIO.h"
#include "core/util/Error.h"

namespace tessera::loaders {
namespace {

constexpr RawTypeInfo kTypes[] = {
    {"u8", 1, volume::VoxelType::UInt8, true, "uint8"},        {"i8", 1, volume::VoxelType::Int16, false, "int8"},
    {"u16", 2, volume::VoxelType::UInt16, true, "uint16"},     {"i16", 2, volume::VoxelType::Int16, true, "int16"},
    {"u32", 4, volume::VoxelType::Float32, false, "uint32"},   {"i32", 4, volume::VoxelType::Float32, false, "int32"},
    {"f32", 4, volume::VoxelType::Float32, true, "float32"},   {"f64", 8, volume::VoxelType::Float32, false, "float64"},
};

template <typename Src, typename Dst>
void convert(const std::byte* in, std::size_t n, Dst* out) {
  for (std::size_t i = 0; i < n; ++i) {
    Src v;
    std::memcpy(&v, in + i * sizeof(Src), sizeof(Src));
    out[i] = Dst(v);
  }
}

void convertChunk(const RawTypeInfo& t, const std::byte* in, std::size_t n, volume::Volume& v, std::size_t first) {
  const std::string name = t.name;
  if (name == "i8") convert<std::int8_t>(in, n, v.data<std::int16_t>() + first);
  else if (name == "u32") convert<std::uint32_t>(in, n, v.data<float>() + first);
  else if (name == "i32") convert<std::int32_t>(in, n, v.data<float>() + first);
  else convert<double>(in, n, v.data<float>() + first);
}

}  // namespace

const RawTypeInfo& rawTypeInfo(const std::string& name, const std::string& source) {
  for (const RawTypeInfo& t : kTypes)
    if (name == t.name || name == t.sceneName) return t;
  throw util::Error(source, "type", "unknown voxel type '" + name + "' (u8, i8, u16, i16, u32, i32, f32, f64)");
}

volume::Volume readRawFile(const std::filesystem::path& path, const RawSpec& spec, const Progress& progress) {
  const std::string source = path.string();
  const RawTypeInfo& t = rawTypeInfo(spec.type, source);
  volume::Geometry g;
  g.dims = spec.dims;
  g.spacing = spec.spacing;
  g.origin = spec.origin;
  if (t.native) return io::readRaw(path, t.target, g, spec.bigEndian, spec.headerOffset, progress);

  const std::uint64_t voxels = io::checkedVoxelCount(g.dims, source, "dims");
  const std::uint64_t offset = io::checkedDataOffset(path, spec.headerOffset, false, voxels * t.size, voxels, t.size,
                                                     source, "");
  volume::Volume v(t.target, g, volume::Volume::Uninitialized{});
  std::ifstream in(path, std::ios::binary);
  if (!in) throw util::Error(source, "", "cannot open the file");
  in.seekg(std::streamoff(offset));
  const std::size_t chunkVoxels = (std::size_t(8) << 20) / t.size;
  std::vector<std::byte> buffer(chunkVoxels * t.size);
  const bool swap = spec.bigEndian != (std::endian::native == std::endian::big);
  for (std::uint64_t done = 0; done < voxels;) {
    const std::size_t n = std::size_t(std::min<std::uint64_t>(chunkVoxels, voxels - done));
    in.read(reinterpret_cast<char*>(buffer.data()), std::streamsize(n * t.size));
    if (!in) throw util::Error(source, "", "read error (the file changed while reading?)");
    if (swap) io::swapBytes(buffer.data(), n, t.size);
    convertChunk(t, buffer.data(), n, v, std::size_t(done));
    done += n;
    if (progress && !progress(double(done) / double(voxels))) throw util::Error(source, "", "cancelled");
  }
  v.updateRange();
  return v;
}

}  // namespace tessera::loaders
