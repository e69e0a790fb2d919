// SPDX-License-Identifier: MIT
#include "tests/fuzz/RawSpecPrefix.h"

#include <algorithm>
#include <limits>

namespace tessera::fuzz {
namespace {

// Index 0 is what rawSpecPrefix writes; 4..7 must be refused (Volume checks the spacing).
constexpr std::array<double, 8> kRawSpacings = {1.0,
                                                0.5,
                                                2.5,
                                                1e-3,
                                                0.0,
                                                -1.0,
                                                std::numeric_limits<double>::quiet_NaN(),
                                                std::numeric_limits<double>::infinity()};
constexpr std::array<double, 4> kRawOrigins = {0.0, -120.5, 1e6, -3.25};

}  // namespace

loaders::RawSpec rawSpecFromPrefix(const std::uint8_t* p) {
  loaders::RawSpec spec;
  const bool hugeDims = (p[4] & 2) != 0, hugeOffset = (p[4] & 4) != 0;
  for (int a = 0; a < 3; ++a) spec.dims[a] = ((p[a] & 63) + 1) << (hugeDims ? 14 : 0);
  spec.type = kRawTypeNames[p[3] % kRawTypeNames.size()];
  spec.bigEndian = (p[4] & 1) != 0;
  spec.spacing = glm::dvec3(kRawSpacings[(p[4] >> 3) & 7]);
  spec.headerOffset = std::uint64_t(p[5] | (p[6] << 8)) << (hugeOffset ? 32 : 0);
  spec.origin = glm::dvec3(kRawOrigins[p[7] & 3]);
  return spec;
}

std::array<std::uint8_t, kRawSpecBytes> rawSpecPrefix(const glm::ivec3& dims, const std::string& type,
                                                      bool bigEndian, std::uint16_t offset) {
  std::array<std::uint8_t, kRawSpecBytes> p{};
  for (int a = 0; a < 3; ++a) p[std::size_t(a)] = std::uint8_t(std::clamp(dims[a], 1, 64) - 1);
  const auto it = std::find(kRawTypeNames.begin(), kRawTypeNames.end(), type);
  p[3] = std::uint8_t(it == kRawTypeNames.end() ? 0 : it - kRawTypeNames.begin());
  p[4] = bigEndian ? 1 : 0;
  p[5] = std::uint8_t(offset & 0xFF);
  p[6] = std::uint8_t(offset >> 8);
  return p;
}

}  // namespace tessera::fuzz
