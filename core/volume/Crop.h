// SPDX-License-Identifier: MIT
#pragma once
// Cropping a volume to a box of voxels, keeping every voxel where it was in the world: the result's
// origin is the world position of the box's first voxel; spacing and direction are unchanged.
#include <glm/glm.hpp>

#include "core/volume/Volume.h"

namespace tessera::volume {

// Voxels lo .. hi - 1 on each axis (hi exclusive). Throws util::Error("<crop>", ...) unless
// 0 <= lo < hi <= dims on every axis.
Volume crop(const Volume& volume, const glm::ivec3& lo, const glm::ivec3& hi);

}  // namespace tessera::volume
