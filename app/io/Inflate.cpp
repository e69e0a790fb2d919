// SPDX-License-Identifier: MIT
#include "app/io/Inflate.h"

#include <zlib.h>

#include <algorithm>
#include <vector>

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

}  // namespace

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
                          "the compressed stream ends early (truncated file?): " + std::to_string(decoded) +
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
                        std::string("the compressed data are corrupt (zlib: ") + (inf.z.msg ? inf.z.msg : "error") + ")");
    decoded += before - inf.z.avail_out;
    if (status == Z_BUF_ERROR && inf.z.avail_in != 0)
      throw util::Error(source, where, "the compressed data are corrupt (zlib made no progress)");
  }
  return decoded >= skip ? decoded - skip : 0;
}

void checkInflatable(std::uint64_t compressedBytes, std::uint64_t decodedBytes, const std::string& source,
                     const std::string& where) {
  constexpr std::uint64_t kMaxRatio = 1032;  // deflate's limit (zlib's technical notes)
  if (decodedBytes / kMaxRatio > compressedBytes)
    throw util::Error(source, where,
                      "expected " + std::to_string(decodedBytes) + " bytes after decoding, but " +
                          std::to_string(compressedBytes) + " compressed bytes cannot hold that many " +
                          "(truncated file, or wrong sizes in the header?)");
}

}  // namespace tessera::loaders
