// SPDX-License-Identifier: MIT
// asSlab: single-voxel axes doubled into a slab of one spacing (Slab.h).
#include "core/volume/Slab.h"

#include <algorithm>
#include <cstring>

namespace tessera::volume {

bool hasSingleVoxelAxis(const Geometry& g) { return g.dims.x == 1 || g.dims.y == 1 || g.dims.z == 1; }

Volume asSlab(const Volume& v) {
  const Geometry& g = v.geometry();
  Geometry s = g;
  for (int a = 0; a < 3; ++a) {
    if (g.dims[a] != 1) continue;
    s.dims[a] = 2;
    s.origin -= g.direction[a] * (0.5 * g.spacing[a]);  // the two layers straddle the slice's centre
  }
  Volume out(v.type(), s, Volume::Uninitialized{});
  const std::size_t size = voxelSize(v.type());
  const std::byte* src = v.bytes();
  std::byte* dst = out.bytes();
  for (int k = 0; k < s.dims.z; ++k)
    for (int j = 0; j < s.dims.y; ++j) {
      const std::byte* row = src + v.linearIndex(0, std::min(j, g.dims.y - 1), std::min(k, g.dims.z - 1)) * size;
      std::byte* to = dst + out.linearIndex(0, j, k) * size;
      if (g.dims.x == s.dims.x) {
        std::memcpy(to, row, std::size_t(s.dims.x) * size);
      } else {  // one voxel along x, twice
        std::memcpy(to, row, size);
        std::memcpy(to + size, row, size);
      }
    }
  out.updateRange();
  return out;
}

}  // namespace tessera::volume
