// SPDX-License-Identifier: MIT
#pragma once
// The encoding of a loaders::RawSpec in the first bytes of a "raw" fuzz input (the rest of the input
// is the file). A raw file has no header: the spec is what a raw-file dialog asks for, so the fuzzer
// chooses it too, through these bytes:
//
//   byte 0, 1, 2  dims x, y, z: (b & 63) + 1, i.e. 1..64 (times 2^14 with the "huge dims" flag)
//   byte 3        type: kRawTypeNames[b % 9] - the eight types readRawFile knows and one it does not
//   byte 4        flags: bit 0 big endian; bit 1 huge dims; bit 2 huge offset (times 2^32);
//                 bits 3..5 spacing: kRawSpacings[(b >> 3) & 7] (a few of them invalid)
//   byte 5, 6     header offset, little endian (0..65535)
//   byte 7        origin: kRawOrigins[b & 3]
//
// The huge flags claim far more voxels or a far larger offset than a fuzz input holds: readRawFile
// must refuse them from the file size, before it allocates anything.
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>

#include "app/io/VolumeLoader.h"

namespace tessera::fuzz {

inline constexpr std::size_t kRawSpecBytes = 8;
inline constexpr std::array<const char*, 9> kRawTypeNames = {"u8",  "i8",  "u16", "i16", "u32",
                                                             "i32", "f32", "f64", "c64"};

// The spec that the first kRawSpecBytes bytes of p choose.
loaders::RawSpec rawSpecFromPrefix(const std::uint8_t* p);

// The prefix that chooses the given spec, for seeds: dims 1..64 per axis, one of kRawTypeNames, an
// offset below 65536, spacing 1 and origin 0 (spec's spacing and origin are not encoded).
std::array<std::uint8_t, kRawSpecBytes> rawSpecPrefix(const glm::ivec3& dims, const std::string& type,
                                                      bool bigEndian, std::uint16_t offset);

}  // namespace tessera::fuzz
