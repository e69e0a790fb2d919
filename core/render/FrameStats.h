// SPDX-License-Identifier: MIT
#pragma once
// Per-frame timers and counters of the engine (pbrt's STAT_COUNTER spirit): what each stage cost and
// how much work each skipping mechanism saved. Counters are summed over worker threads.
#include <cstdint>
#include <string>

namespace tessera::render {

struct FrameCounters {
  std::uint64_t rays = 0;               // rays that intersect the sampling box (and, with entry points,
                                        // whose pixel a visible octree node covers)
  std::uint64_t entryNodesProjected = 0;  // octree nodes drawn into the entry-point buffer
  std::uint64_t samples = 0;            // samples reconstructed and classified
  std::uint64_t samplesShaded = 0;      // samples that needed a gradient
  std::uint64_t skippedByEntryPoint = 0;  // lattice samples before the entry point (of the rays above)
  std::uint64_t skippedByBrick = 0;       // lattice samples inside skipped (transparent) bricks
  std::uint64_t skippedByNode = 0;        // lattice samples inside transparent octree nodes
  std::uint64_t skippedByCellCache = 0;   // samples in cells known invisible
  std::uint64_t cellsMarkedInvisible = 0;
  std::uint64_t raysTerminatedEarly = 0;
  std::uint64_t brickVisits = 0;          // (brick, worker) ray batches processed
  std::uint64_t bricksSkipped = 0;        // ray passages through a skipped brick
  std::uint64_t gradientsComputed = 0;    // grid-point gradients evaluated
  std::uint64_t gradientCacheHits = 0;
  std::uint64_t rayPasses = 0;     // rays taken into a brick visit (one per ray and brick it samples in)
  std::uint64_t nodeJumps = 0;     // transparent octree nodes jumped over (exitRegion calls)
  std::uint64_t packetSteps = 0;   // packet kernels: vector iterations
  std::uint64_t laneSteps = 0;     // packet kernels: active lanes summed over the iterations

  FrameCounters& operator+=(const FrameCounters& o);
};

struct FrameTimings {
  double setupMs = 0;       // ray setup (camera, box clipping, queueing)
  double entryPointsMs = 0; // octree projection into the entry-point buffer
  double traversalMs = 0;   // block-wise traversal
  double finishMs = 0;      // writing the image (and upsampling when subsampled)
  double totalMs = 0;
};

struct FrameStats {
  FrameTimings timings;
  FrameCounters counters;
  int threads = 1;
  int subsample = 1;
  std::string isa = "scalar";  // the kernel path that ran (Isa.h)
  bool aborted = false;  // the frame was stopped by the abort check: the image is incomplete
  std::string toString() const;
};

}  // namespace tessera::render
