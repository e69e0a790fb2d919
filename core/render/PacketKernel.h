// SPDX-License-Identifier: MIT
#pragma once
// tessera::render - the packet kernels: the rays queued at one brick marched 8 (AVX2) or 16 (AVX-512)
// at a time, one ray per lane, in structure-of-arrays form (PacketKernel.cpp, Google Highway).
//
// A lane whose ray leaves the brick, ends or terminates is written back, routed to its next brick and
// refilled from the brick's queue at once, so the lanes stay busy until the queue runs dry. Per lane and
// step: the lattice position, the cell (whether the next sample is still in the brick is one vector
// test of its cell, the same arithmetic as the next step's, so no per-ray exitBrick is needed: a ray
// that crosses a brick in a few samples costs a few vector compares there), the octree leaf and the cell
// invisibility bit (mixed bricks only; a transparent node is jumped over with exitRegion, as in the
// scalar kernel), 8 corner gathers (one 32-bit gather per corner at the voxel's address, masked to the
// voxel's width), trilinear reconstruction, classification through the step-corrected table, the
// gradient from the brick's filled GradientGrid (24 gathers), shading and compositing. Every operation
// is the scalar kernel's (RayKernel.h) in the same order, so images and depths are bit-identical.
//
// Covered: linear interpolation; composite (shaded, unshaded, gradient opacity), maximum and minimum
// blending; every voxel type. Nearest interpolation and average blending use the scalar kernel, as do
// volumes whose inter-brick byte offsets exceed 31 bits.
#include <cstddef>

#include "core/render/Isa.h"
#include "core/render/RenderSettings.h"
#include "core/volume/BrickLayout.h"
#include "core/volume/VoxelType.h"

namespace tessera::render {

struct KernelParams;
struct WorkerState;
struct BrickVisit;
using MarchFn = void (*)(const KernelParams&, WorkerState&, const BrickVisit&, int worker);

// The packet kernel for this frame on `isa` (Avx2 or Avx512, supported by the CPU), or nullptr where
// the packet kernels do not cover the case (the caller uses the scalar kernel).
MarchFn packetKernel(Isa isa, volume::VoxelType type, BlendMode mode, bool gradient,
                     const volume::BrickLayout& layout);

}  // namespace tessera::render
