// SPDX-License-Identifier: MIT
#pragma once
// tessera::render::EntryPointBuffer - per-pixel lower bound of where a ray can first meet a visible
// sample (seed 000, section 5.2).
//
// The min-max octree of every brick that is not transparent is walked; a node that is transparent under
// the transfer table is dropped, a leaf or a node whose 8 children are all visible is projected: its box
// (the positions its cells are sampled at, clipped to the sampling box and padded by 0.01 voxel) goes to
// the image plane as the bounding rectangle of its 8 projected corners, widened by a pixel, and the
// nearest view depth of its corners is written where smaller. View depth is the ray parameter for
// parallel rays and a lower bound of it for perspective rays (unit directions), so a ray starting at its
// pixel's depth (minus one sample, for rounding) skips only samples in transparent nodes: exact. A pixel
// left at +infinity meets no visible node at all. Boxes reaching behind the eye cover the whole image at
// depth 0. Per-worker buffers, reduced by a minimum.
#include <vector>

#include <glm/glm.hpp>

#include "core/render/Camera.h"
#include "core/transfer/TransferTable.h"
#include "core/volume/BrickedVolume.h"

namespace tessera::util {
class ThreadPool;
}

namespace tessera::render {

class EntryPointBuffer {
 public:
  // Render grid of width x height pixels; pixel (i, j) is the ray through full-image position
  // ((i + 0.5) k, (j + 0.5) k) of gen's image. geometry is where the frame places the volume.
  void compute(const volume::BrickedVolume& volume, const volume::Geometry& geometry,
               const transfer::TransferTable& table,
               const std::vector<std::uint8_t>& brickClass, const glm::dvec3& boxLo,
               const glm::dvec3& boxHi, const RayGenerator& gen, int subsample, int width, int height,
               util::ThreadPool& pool);
  float depth(std::size_t pixel) const { return depth_[pixel]; }
  std::size_t nodesProjected() const { return projected_; }
  std::size_t byteSize() const;

 private:
  std::vector<float> depth_;
  std::vector<std::vector<float>> perWorker_;
  std::size_t projected_ = 0;
};

}  // namespace tessera::render
