// SPDX-License-Identifier: MIT
#pragma once
// tessera::render::CellCache - the cell invisibility cache (seed 000, section 5.3).
//
// One bit per cell of each brick: "this cell contributes nothing under the current transfer function".
// Set by rays as they go (after the exact test: the opacity is zero over the bin interval of the cell's
// 8 corners), read as a single bit test afterwards. Bits of a brick are allocated the first time one is
// set, so bricks no ray reached cost nothing. invalidate() (a transfer-function change) bumps an epoch;
// a brick whose epoch is stale reads as all-visible and is cleared on its next write - O(1) reset.
// Only the one worker processing a brick touches its bits (block lists guarantee it), so no locks.
#include <cstdint>
#include <cstring>
#include <memory>
#include <vector>

namespace tessera::render {

class CellCache {
 public:
  void reset(std::size_t brickCount, int brickSize) {
    words_ = (std::size_t(brickSize) * brickSize * brickSize + 63) / 64;
    bits_.clear();
    bits_.resize(brickCount);
    epochs_.assign(brickCount, 0u);
    epoch_ = 1;
  }
  void invalidate() { ++epoch_; }

  // The brick's bits for reading, or nullptr when none are valid.
  const std::uint64_t* read(std::size_t brick) const {
    return epochs_[brick] == epoch_ ? bits_[brick].get() : nullptr;
  }
  // The brick's bits for writing (allocated / cleared as needed).
  std::uint64_t* write(std::size_t brick) {
    if (!bits_[brick]) bits_[brick] = std::make_unique<std::uint64_t[]>(words_);
    if (epochs_[brick] != epoch_) {
      std::memset(bits_[brick].get(), 0, words_ * sizeof(std::uint64_t));
      epochs_[brick] = epoch_;
    }
    return bits_[brick].get();
  }
  static bool test(const std::uint64_t* bits, int cell) { return (bits[cell >> 6] >> (cell & 63)) & 1u; }
  static void set(std::uint64_t* bits, int cell) { bits[cell >> 6] |= std::uint64_t(1) << (cell & 63); }

  std::size_t byteSize() const {
    std::size_t n = epochs_.size() * sizeof(std::uint32_t) + bits_.size() * sizeof(void*);
    for (const auto& b : bits_)
      if (b) n += words_ * sizeof(std::uint64_t);
    return n;
  }

 private:
  std::size_t words_ = 0;
  std::vector<std::unique_ptr<std::uint64_t[]>> bits_;
  std::vector<std::uint32_t> epochs_;
  std::uint32_t epoch_ = 1;
};

}  // namespace tessera::render
