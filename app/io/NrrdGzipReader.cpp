// SPDX-License-Identifier: MIT
// NRRD with gzip encoding: core's header parser (io::readNrrdHeader) plus zlib, streamed in chunks
// straight into the volume (no second copy of the decoded data), with progress over the compressed
// bytes and an exact size check of the decoded data.
#include <zlib.h>

#include <algorithm>
#include <bit>
#include <fstream>
#include <vector>

#include "app/io/VolumeLoader.h"
#include "core/io/NrrdVolumeIO.h"
#include "core/io/RawVolumeIO.h"
#include "core/util/Error.h"

namespace tessera::loaders {
namespace {

constexpr std::size_t kChunk = std::size_t(1) << 20;

struct Inflater {
  z_stream z{};
  explicit Inflater(const std::string& source) {
    // 15 + 32: a zlib or gzip stream, detected from its header.
    if (inflateInit2(&z, 15 + 32) != Z_OK) throw util::Error(source, "data", "cannot initialise zlib");
  }
  ~Inflater() { inflateEnd(&z); }
  Inflater(const Inflater&) = delete;
  Inflater& operator=(const Inflater&) = delete;
};

// Decodes the whole gzip stream from `in`, skipping the first `skip` decoded bytes and writing the
// next out.size() bytes to out. Returns the number of decoded bytes after the skip (all of them, so
// that too much data is detected).
std::uint64_t inflateInto(std::ifstream& in, std::uint64_t compressedBytes, std::uint64_t skip, std::byte* out,
                          std::size_t outSize, const std::string& source, const std::string& where,
                          const Progress& progress) {
  Inflater inf(source);
  std::vector<unsigned char> input(kChunk), scratch(kChunk);
  std::uint64_t decoded = 0, consumed = 0;  // decoded counts every byte, skip included
  int status = Z_OK;
  while (status != Z_STREAM_END) {
    if (inf.z.avail_in == 0) {
      in.read(reinterpret_cast<char*>(input.data()), std::streamsize(input.size()));
      const std::streamsize got = in.gcount();
      if (got <= 0)
        throw util::Error(source, where,
                          "the gzip stream ends early (truncated file?): " + std::to_string(decoded) +
                              " bytes decoded");
      consumed += std::uint64_t(got);
      inf.z.next_in = input.data();
      inf.z.avail_in = unsigned(got);
      if (progress && !progress(std::min(1.0, double(consumed) / double(std::max<std::uint64_t>(compressedBytes, 1)))))
        throw util::Error(source, "", "cancelled");
    }
    // Decode into the volume when the bytes belong there, into scratch otherwise (skip, excess).
    const std::uint64_t inVolume = decoded >= skip ? decoded - skip : 0;
    if (decoded >= skip && inVolume < outSize) {
      inf.z.next_out = reinterpret_cast<unsigned char*>(out + inVolume);
      inf.z.avail_out = unsigned(std::min<std::uint64_t>(outSize - inVolume, kChunk));
    } else {
      inf.z.next_out = scratch.data();
      const std::uint64_t room = decoded < skip ? std::min<std::uint64_t>(skip - decoded, kChunk) : kChunk;
      inf.z.avail_out = unsigned(room);
    }
    const unsigned before = inf.z.avail_out;
    status = inflate(&inf.z, Z_NO_FLUSH);
    if (status == Z_NEED_DICT || status == Z_DATA_ERROR || status == Z_MEM_ERROR || status == Z_STREAM_ERROR)
      throw util::Error(source, where,
                        std::string("the gzip data are corrupt (zlib: ") + (inf.z.msg ? inf.z.msg : "error") + ")");
    decoded += before - inf.z.avail_out;
    if (status == Z_BUF_ERROR && inf.z.avail_in != 0)
      throw util::Error(source, where, "the gzip data are corrupt (zlib made no progress)");
  }
  return decoded >= skip ? decoded - skip : 0;
}

}  // namespace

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

  volume::Volume v(l.type, l.geometry, volume::Volume::Uninitialized{});
  const std::uint64_t got = inflateInto(in, fileSize - l.offset, std::uint64_t(std::max(0LL, l.byteSkip)), v.bytes(),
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

LoadedVolume loadVolumeFile(const std::filesystem::path& path, const Progress& progress) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  if (ext == ".nrrd" || ext == ".nhdr") {
    std::string encoding;
    auto v = std::make_shared<volume::Volume>(readNrrdAnyEncoding(path, progress, &encoding));
    return {std::move(v), "nrrd (" + encoding + ")"};
  }
  const std::string name = path.filename().string();
  if (ext == ".nii" || (ext == ".gz" && name.size() > 7 && name.compare(name.size() - 7, 7, ".nii.gz") == 0))
    return {std::make_shared<volume::Volume>(readNifti(path, progress)), "nifti"};
  throw util::Error(path.string(), "",
                    "unknown file type '" + ext + "' (Tessera loads .nrrd, .nhdr, .nii and .nii.gz here)");
}

}  // namespace tessera::loaders
