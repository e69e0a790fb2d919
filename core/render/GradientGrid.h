// SPDX-License-Identifier: MIT
#pragma once
// tessera::render::GradientGrid - the grid-point gradients of one brick, filled by sub-blocks as rays
// need them.
//
// The packet kernels (PacketKernel.cpp) read a sample's 8 corner gradients with gathers, so they want
// the brick's gradients in place rather than the lazy GradientCache's test-and-compute per corner. The
// brick's (B+1)^3 grid points (its cells' corners, the layer shared with the next brick included) are
// split into sub-blocks of S^3 cells (S = min(8, B)); a sub-block's (S+1)^3 grid points are filled in
// one pass the first time a shaded sample of the brick visit lies in one of its cells: fillSubBlock
// (PacketKernel.cpp, written with Highway per instruction set) copies the sub-block plus a one-sample
// border (clamped at the volume's edges, the contract's replicated border) into a scratch of (S+3)^3
// values, takes the central differences at every scratch index at once, whole vectors over the
// scratch read as one flat array (the offsets +-1, +-(S+3), +-(S+3)^2 are the three axes; indices off
// the grid points are computed and never copied), then copies the (S+1)^3 grid points' rows into the
// grid. Grid points shared by two sub-blocks get the same values from both. The
// values are those of CentralDifferences::atGridPoint bit for bit: the same two samples, the same
// subtraction and the same halving (the kernels are compiled with -ffp-contract=off). For B = 32:
// 3 x 33^3 floats = 431 KB of gradients per worker, 64 sub-blocks.
//
// Measured against filling the whole brick at the visit's first shaded sample (the previous scheme),
// CT head at 512^2, one thread, AVX-512, `tessera-render --stats --repeat 8`, fastest frame: bone
// 74.6 -> 71.3 ms (grid points computed per frame 4.92 M -> 1.31 M), soft tissue 144.3 -> 120.1 ms
// (5.32 M -> 2.04 M); same images. The fill itself, vectorised and with every row's cache line
// requested before the first is read (the rows of a brick not yet read this frame miss the cache):
// 2 threads, fastest of 10, chest (LIDC 0314) bone at 0.8 mm 77.7 -> 63.8 ms, head bone 43.2 -> 40.5 ms,
// head soft tissue 70.1 -> 67.6 ms.
//
// Packed forms (Format), for integer voxels: a grid point's three central differences before the
// halving are integers, so they can be stored as such and decoded (sign-extend, convert, halve) to the
// float values bit for bit - the difference of two integer-valued floats is exact.
//  * Packed10, where every difference lies in [-511, 511] (8-bit voxels; 16-bit ones whose value
//    range is at most 511): 10-bit fields of one 32-bit word (x in bits 0-9, y 10-19, z 20-29), so a
//    corner's whole gradient is one gather element instead of three, and two x neighbours one 64-bit
//    element. 33^3 words: 144 KB.
//  * Packed16, where the value range is at most 32767 (CT): two 32-bit words per grid point, x and y
//    as the halves of the first, z the second, so a corner is one 64-bit element. 287 KB.
//  * Float otherwise (float voxels, 16-bit ones of wider range): three float arrays.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace tessera::render {

class GradientGrid {
 public:
  enum class Format { Float, Packed10, Packed16 };
  // The form a volume's gradients take: see above.
  static Format formatFor(bool integerVoxels, double minValue, double maxValue) {
    if (!integerVoxels) return Format::Float;
    if (maxValue - minValue <= 511.0) return Format::Packed10;
    return maxValue - minValue <= 32767.0 ? Format::Packed16 : Format::Float;
  }

  void resize(int brickSize, Format format) {
    side_ = brickSize + 1;
    format_ = format;
    subShift_ = 0;
    while ((1 << subShift_) < std::min(brickSize, kMaxSubBlock)) ++subShift_;
    subSide_ = brickSize >> subShift_;
    const std::size_t n = std::size_t(side_) * side_ * side_;
    for (auto& c : g_) c.assign(format == Format::Float ? n + kSlack : 0, 0.0f);
    words_.assign(format == Format::Packed10 ? n + kSlack : format == Format::Packed16 ? 2 * n + kSlack : 0, 0u);
    const std::size_t e = std::size_t(1 << subShift_) + 3, cube = e * e * e + kFlatSlack;
    const bool packed = format != Format::Float;
    intValues_.assign(packed ? cube : 0, 0);
    floatValues_.assign(packed ? 0 : cube, 0.0f);
    flatWords_.assign(format == Format::Packed16 ? 2 * cube : format == Format::Packed10 ? cube : 0, 0u);
    flatFloats_.assign(packed ? 0 : 3 * cube, 0.0f);
    filled_.assign(std::size_t(subSide_) * subSide_ * subSide_ + 4, 0);  // + 4: read as 32-bit words
  }
  int side() const { return side_; }
  Format format() const { return format_; }
  int subShift() const { return subShift_; }  // log2 of the sub-block edge in cells
  int subSide() const { return subSide_; }    // sub-blocks per brick axis
  const float* component(int axis) const { return g_[axis].data(); }
  const std::uint32_t* words() const { return words_.data(); }  // the packed forms
  std::size_t byteSize() const {
    return (3 * g_[0].size() + floatValues_.size() + flatFloats_.size()) * sizeof(float) +
           (words_.size() + intValues_.size() + flatWords_.size()) * sizeof(std::uint32_t) + filled_.size();
  }

  // A new brick visit: no sub-block is filled.
  void beginVisit() { std::fill(filled_.begin(), filled_.end(), std::uint8_t(0)); }
  // Per sub-block (x fastest), 1 once filled this visit.
  const std::uint8_t* filled() const { return filled_.data(); }
  void markFilled(int subBlock) { filled_[std::size_t(subBlock)] = 1; }

  float* component(int axis) { return g_[axis].data(); }
  std::uint32_t* words() { return words_.data(); }
  // fillSubBlock's scratch (GradientGrid.h's header comment): the sub-block's values with their border,
  // (S+3)^3 in x-fastest order (int32 for the packed forms, float otherwise), and the differences at
  // every scratch index in the same order (two words, one word or three floats per index).
  std::int32_t* intValues() { return intValues_.data(); }
  float* floatValues() { return floatValues_.data(); }
  std::uint32_t* flatWords() { return flatWords_.data(); }
  float* flatFloats(int axis) { return flatFloats_.data() + std::size_t(axis) * (flatFloats_.size() / 3); }

 private:
  static constexpr std::size_t kSlack = 16;      // gathers never read past the end
  static constexpr std::size_t kFlatSlack = 64;  // whole-vector loads and stores past the scratch's last index
  static constexpr int kMaxSubBlock = 8;
  int side_ = 0, subShift_ = 0, subSide_ = 0;
  Format format_ = Format::Float;
  std::vector<float> g_[3];
  std::vector<std::uint32_t> words_;
  std::vector<std::int32_t> intValues_;
  std::vector<float> floatValues_;
  std::vector<std::uint32_t> flatWords_;
  std::vector<float> flatFloats_;
  std::vector<std::uint8_t> filled_;
};

}  // namespace tessera::render
