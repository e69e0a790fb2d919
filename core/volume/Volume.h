// SPDX-License-Identifier: MIT
#pragma once
// tessera::volume::Volume - a scalar volume in linear layout (x fastest, then y, then z).
//
// Holds one of the VoxelType scalars with its Geometry. The storage is owned and contiguous; the
// renderer does not read it per frame (it reads the BrickedVolume built from it), loaders write it.
// The scalar range ignores NaN and infinities; hasNonFinite() says whether any were present.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>
#include <vector>

#include "core/util/LargeBuffer.h"
#include "core/volume/Geometry.h"
#include "core/volume/VoxelType.h"

namespace tessera::volume {

class Volume {
 public:
  Volume() = default;
  // Allocates dims' voxels of the given type, all zero. Throws util::Error on non-positive dims.
  // The storage is a LargeBuffer (huge pages): first touch of hundreds of MiB in 4 KiB pages costs
  // more than the copy into it (725 ms vs 16 ms for 216 MiB on the 2-core VM).
  Volume(VoxelType type, const Geometry& geometry);
  // The same without zeroing, for callers that write every voxel at once (loaders, converters).
  struct Uninitialized {};
  Volume(VoxelType type, const Geometry& geometry, Uninitialized);
  // Wraps voxels owned elsewhere (a VTK array, a memory map) without copying; `owner` keeps them
  // alive. The bytes must hold dims' voxels of the type and must not change while the volume is used.
  static Volume wrap(VoxelType type, const Geometry& geometry, std::shared_ptr<void> owner, std::byte* data);
  // The same voxels placed by another geometry of the same dims, without copying; the range is kept.
  // Throws util::Error when the dims differ.
  static Volume placedAs(const std::shared_ptr<const Volume>& source, const Geometry& geometry);
  bool wrapsExternalMemory() const { return external_ != nullptr; }
  // Copies are deep (a copy of a wrapped volume owns its voxels).
  Volume(const Volume& other);
  Volume& operator=(const Volume& other);
  Volume(Volume&&) noexcept = default;
  Volume& operator=(Volume&&) noexcept = default;

  VoxelType type() const { return type_; }
  const Geometry& geometry() const { return geometry_; }
  Geometry& geometry() { return geometry_; }
  const glm::ivec3& dims() const { return geometry_.dims; }
  std::size_t voxelCount() const { return geometry_.voxelCount(); }
  std::size_t byteSize() const { return size_; }

  std::byte* bytes() { return external_ ? external_ : bytes_.data(); }
  const std::byte* bytes() const { return external_ ? external_ : bytes_.data(); }
  template <typename T>
  T* data() {
    return reinterpret_cast<T*>(bytes());
  }
  template <typename T>
  const T* data() const {
    return reinterpret_cast<const T*>(bytes());
  }

  std::size_t linearIndex(int i, int j, int k) const {
    return std::size_t(i) + std::size_t(geometry_.dims.x) * (std::size_t(j) + std::size_t(geometry_.dims.y) * std::size_t(k));
  }
  // The voxel as a double (slow path: tests, the reference renderer, loaders).
  double value(int i, int j, int k) const;
  void setValue(int i, int j, int k, double v);

  // Recomputes the finite scalar range; call after writing voxels through data()/bytes().
  void updateRange();
  double minValue() const { return min_; }
  double maxValue() const { return max_; }
  bool hasNonFinite() const { return nonFinite_; }

 private:
  VoxelType type_ = VoxelType::UInt8;
  Geometry geometry_;
  util::LargeBuffer bytes_;
  std::shared_ptr<void> owner_;      // keeps wrapped memory alive
  std::byte* external_ = nullptr;    // wrapped memory, or null when bytes_ holds the voxels
  std::size_t size_ = 0;
  double min_ = 0.0, max_ = 0.0;
  bool nonFinite_ = false;
};

}  // namespace tessera::volume
