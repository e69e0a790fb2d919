// SPDX-License-Identifier: MIT
// NRRD with gzip encoding: core's header parser (io::readNrrdHeader) plus the streamed inflater
// (Inflate.h), with an exact size check of the decoded data.
#include <algorithm>
#include <bit>
#include <fstream>
#include <vector>

#include "app/io/Inflate.h"
#include "app/io/VolumeLoader.h"
#include "core/io/NrrdVolumeIO.h"
#include "core/io/RawVolumeIO.h"
#include "core/util/Error.h"

namespace tessera::loaders {

volume::Volume readNrrdAnyEncoding(const std::filesystem::path& path, const Progress& progress, std::string* encoding) {
  const io::NrrdLayout l = io::readNrrdHeader(path);
  if (encoding) *encoding = l.encoding;
  if (l.encoding == "raw") {
    volume::Volume v = io::readNrrd(path);
    if (progress && !progress(1.0)) throw util::Error(path.string(), "", "cancelled");
    return v;
  }
  if (l.encoding != "gzip")
    throw util::Error(path.string(), "line " + std::to_string(l.encodingLine),
                      "encoding '" + l.encoding + "' is not supported (Tessera reads raw and gzip)");
  const std::string source = path.string();
  std::ifstream in(l.dataFile, std::ios::binary);
  if (!in) throw util::Error(source, l.where, "cannot open the data");
  in.seekg(0, std::ios::end);
  const std::uint64_t fileSize = std::uint64_t(in.tellg());
  if (l.offset > fileSize) throw util::Error(source, l.where, "the data start beyond the end of the file");
  in.seekg(std::streamoff(l.offset));

  const std::uint64_t skip = std::uint64_t(std::max(0LL, l.byteSkip));
  checkInflatable(fileSize - l.offset, skip + l.geometry.voxelCount() * volume::voxelSize(l.type), source,
                  l.where);
  volume::Volume v(l.type, l.geometry, volume::Volume::Uninitialized{});
  const std::uint64_t got = inflateInto(in, fileSize - l.offset, skip, v.bytes(),
                                        v.byteSize(), source, l.where, progress);
  if (got != v.byteSize())
    throw util::Error(source, l.where,
                      "expected " + std::to_string(v.byteSize()) + " bytes of voxels after decoding, found " +
                          std::to_string(got) + (got < v.byteSize() ? " (truncated)" : " (too many)"));
  if (l.bigEndian != (std::endian::native == std::endian::big))
    io::swapBytes(v.bytes(), v.voxelCount(), volume::voxelSize(v.type()));
  v.updateRange();
  return v;
}

}  // namespace tessera::loaders
