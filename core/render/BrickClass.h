// SPDX-License-Identifier: MIT
#pragma once
// Brick classes under the current transfer function (composite mode), computed at classification:
//   kBrickTransparent  opacity zero over the brick's whole bin interval - skipped, never projected;
//   kBrickVisible      opacity non-zero over all of it - no node or cell inside can be transparent, so
//                      the kernel skips those tests (exact: they would all answer "visible");
//   kBrickMixed        some of both.
#include <cstdint>

namespace tessera::render {
inline constexpr std::uint8_t kBrickMixed = 0, kBrickTransparent = 1, kBrickVisible = 2;
// Octree leaves, classified once per transfer function (Raycaster::classify): kLeafMixed,
// kLeafVisible, or kLeafTransparent + L where L is the level of the largest transparent node holding
// the leaf (0: the whole brick), so the kernel jumps over it without climbing the octree per ray.
inline constexpr std::uint8_t kLeafMixed = 0;
inline constexpr std::uint8_t kLeafVisible = 1;
inline constexpr std::uint8_t kLeafTransparent = 2;

}  // namespace tessera::render
