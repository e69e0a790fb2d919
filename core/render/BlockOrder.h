// SPDX-License-Identifier: MIT
#pragma once
// tessera::render::BlockOrder - front-to-back block lists for block-wise traversal (seed 000, 3.3).
//
// Bricks are grouped into lists such that no ray passes through two bricks of one list: a ray that
// leaves brick b only ever enters bricks of a later list. Lists are processed in order; the bricks of
// one list can be processed in parallel, one worker per brick.
//  * Parallel projection: with the view direction's octant fixed, key(b) = sum over axes of b_a (axes
//    with a positive direction component) or (n_a - 1 - b_a) (negative). Along a ray every axis's brick
//    coordinate moves only in the direction's sign, so the key strictly grows at each brick change.
//    There are 8 orders, one per octant.
//  * Perspective: key(b) = L1 distance in brick coordinates from the eye's brick (clamped into the
//    grid); a ray from the eye moves away from it along every axis, so the key strictly grows too.
// The caller must compute the eye's brick with the same arithmetic as the samples' bricks.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace tessera::render {

class BlockOrder {
 public:
  static BlockOrder forParallel(const glm::ivec3& bricks, const glm::vec3& direction);
  static BlockOrder forPerspective(const glm::ivec3& bricks, const glm::ivec3& eyeBrick);

  int listCount() const { return int(listStart_.size()) - 1; }
  // Bricks of list l: bricks()[listStart(l) .. listStart(l+1)).
  std::size_t listStart(int l) const { return listStart_[l]; }
  const std::vector<std::uint32_t>& bricks() const { return bricks_; }
  // Key of a brick (its list), for tests.
  int key(std::size_t brick) const { return keys_[brick]; }
  bool sameAs(int kind, const glm::ivec3& config, const glm::ivec3& grid) const {
    return kind == kind_ && config == config_ && grid == grid_;
  }

 private:
  template <typename KeyFn>
  static BlockOrder build(const glm::ivec3& bricks, KeyFn key);
  std::vector<std::uint32_t> bricks_;
  std::vector<std::size_t> listStart_;
  std::vector<int> keys_;
  int kind_ = -1;  // 0 parallel, 1 perspective
  glm::ivec3 config_{0}, grid_{0};  // octant signs or eye brick
};

}  // namespace tessera::render
