// SPDX-License-Identifier: MIT
#pragma once
// tessera::render::GradientCache - per-worker cache of grid-point gradients for one brick visit
// (seed 000, section 5.1).
//
// One entry per grid point of the brick plus the layer shared with the next brick: (B+1)^3 entries of
// 3 floats (index-space gradient) and a stamp. An entry is valid when its stamp equals the current
// visit's; starting a new brick visit bumps the visit number, so the reset is O(1), not a memset (the
// stamps are cleared only when the 32-bit counter wraps). For B = 32: 33^3 x 16 bytes = 575 KB.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace tessera::render {

class GradientCache {
 public:
  void resize(int brickSize) {
    side_ = brickSize + 1;
    const std::size_t n = std::size_t(side_) * side_ * side_;
    if (entries_.size() != n) {  // a new vector, so a smaller brick size also releases memory
      std::vector<Entry>(n).swap(entries_);
      visit_ = 0;
    }
  }
  void beginBrick() {
    if (++visit_ == 0) {
      for (Entry& e : entries_) e.stamp = 0;
      visit_ = 1;
    }
  }
  int index(int lx, int ly, int lz) const { return lx + side_ * (ly + side_ * lz); }
  bool valid(int i) const { return entries_[i].stamp == visit_; }
  const glm::vec3& get(int i) const { return entries_[i].gradient; }
  void put(int i, const glm::vec3& g) { entries_[i] = {g, visit_}; }
  std::size_t byteSize() const { return entries_.size() * sizeof(Entry); }

 private:
  // Gradient and stamp side by side: one cache line holds both.
  struct Entry {
    glm::vec3 gradient{0.0f};
    std::uint32_t stamp = 0;
  };
  int side_ = 0;
  std::vector<Entry> entries_;
  std::uint32_t visit_ = 0;
};

}  // namespace tessera::render
