// SPDX-License-Identifier: MIT
// crop: row-by-row copy of a box of voxels into a new volume.
#include "core/volume/Crop.h"

#include <cstring>
#include <string>

#include "core/util/Error.h"

namespace tessera::volume {

Volume crop(const Volume& v, const glm::ivec3& lo, const glm::ivec3& hi) {
  const glm::ivec3 d = v.dims();
  for (int a = 0; a < 3; ++a)
    if (!(0 <= lo[a] && lo[a] < hi[a] && hi[a] <= d[a]))
      throw util::Error("<crop>", std::string("axis ") + "xyz"[a],
                        "the box " + std::to_string(lo[a]) + " .. " + std::to_string(hi[a]) +
                            " must lie inside 0 .. " + std::to_string(d[a]) + " and hold at least one voxel");
  Geometry g = v.geometry();
  g.origin = v.geometry().indexToWorld(glm::dvec3(lo));
  g.dims = hi - lo;
  Volume out(v.type(), g, Volume::Uninitialized{});
  const std::size_t size = voxelSize(v.type()), row = std::size_t(g.dims.x) * size;
  for (int k = 0; k < g.dims.z; ++k)
    for (int j = 0; j < g.dims.y; ++j)
      std::memcpy(out.bytes() + out.linearIndex(0, j, k) * size,
                  v.bytes() + v.linearIndex(lo.x, lo.y + j, lo.z + k) * size, row);
  out.updateRange();
  return out;
}

}  // namespace tessera::volume
