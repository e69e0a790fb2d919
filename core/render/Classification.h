// SPDX-License-Identifier: MIT
#pragma once
// tessera::render::Classification - a bricked volume classified under a transfer function (what OSPRay
// calls a volumetric model): the transfer table the kernels sample, each brick's class and each octree
// leaf's class (BrickClass.h). Made once per (bricked volume, transfer function) - a camera move keeps it,
// a transfer-function edit makes a new one without rebricking - and what every skip of the kernels
// rests on; testable without a Raycaster.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "core/transfer/TransferFunction.h"
#include "core/transfer/TransferTable.h"
#include "core/volume/BrickedVolume.h"

namespace tessera::render {

class Classification {
 public:
  Classification(const volume::BrickedVolume& bricked, const transfer::TransferFunction& tf);

  // The table the kernels classify samples through; its step correction is set per frame (setStep).
  transfer::TransferTable& table() { return *table_; }
  const transfer::TransferTable& table() const { return *table_; }
  // Per brick: kBrickTransparent, kBrickVisible or kBrickMixed.
  const std::vector<std::uint8_t>& brickClasses() const { return brickClass_; }
  // Per brick, leafSide()^3 leaves, x fastest: kLeafVisible, kLeafMixed or kLeafTransparent + the level
  // of the largest transparent node holding the leaf (4 bytes of slack at the end: read as words).
  const std::vector<std::uint8_t>& leafClasses() const { return leafClass_; }
  int leafSide() const { return leafSide_; }
  std::size_t byteSize() const { return brickClass_.size() + leafClass_.size(); }
  double ms() const { return ms_; }

 private:
  void classifyLeaves(const volume::BrickedVolume& bricked);

  std::unique_ptr<transfer::TransferTable> table_;
  std::vector<std::uint8_t> brickClass_, leafClass_;
  int leafSide_ = 1;
  double ms_ = 0.0;
};

}  // namespace tessera::render
