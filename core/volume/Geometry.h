// SPDX-License-Identifier: MIT
#pragma once
// Where a volume sits in the world (patient coordinates, LPS, millimetres).
//
// world = origin + direction * (spacing * index), index measured in voxels from the first voxel's
// centre. direction's columns are the unit vectors of the i, j, k axes (DICOM ImageOrientationPatient
// and the slice normal); it is expected orthonormal but only needs to be invertible.
#include <glm/glm.hpp>

#include <cstddef>

namespace tessera::volume {

struct Geometry {
  glm::ivec3 dims{1, 1, 1};
  glm::dvec3 spacing{1.0, 1.0, 1.0};
  glm::dvec3 origin{0.0, 0.0, 0.0};
  glm::dmat3 direction{1.0};

  std::size_t voxelCount() const {
    return std::size_t(dims.x) * std::size_t(dims.y) * std::size_t(dims.z);
  }
  // index -> world linear part (direction * diag(spacing)).
  glm::dmat3 indexToWorldMatrix() const {
    return glm::dmat3(direction[0] * spacing.x, direction[1] * spacing.y, direction[2] * spacing.z);
  }
  glm::dvec3 indexToWorld(const glm::dvec3& ijk) const { return origin + indexToWorldMatrix() * ijk; }
  glm::dvec3 worldToIndex(const glm::dvec3& p) const {
    return glm::inverse(indexToWorldMatrix()) * (p - origin);
  }
  // Centre of the box spanned by the voxel centres, in world coordinates.
  glm::dvec3 centre() const { return indexToWorld(0.5 * glm::dvec3(dims - 1)); }
  // Length of the box diagonal in world units.
  double diagonal() const { return glm::length(indexToWorldMatrix() * glm::dvec3(dims - 1)); }
};

}  // namespace tessera::volume
