// SPDX-License-Identifier: MIT
#include "core/render/FrameStats.h"

#include <sstream>

namespace tessera::render {

FrameCounters& FrameCounters::operator+=(const FrameCounters& o) {
  rays += o.rays;
  entryNodesProjected += o.entryNodesProjected;
  samples += o.samples;
  samplesShaded += o.samplesShaded;
  skippedByEntryPoint += o.skippedByEntryPoint;
  skippedByBrick += o.skippedByBrick;
  skippedByNode += o.skippedByNode;
  skippedByCellCache += o.skippedByCellCache;
  cellsMarkedInvisible += o.cellsMarkedInvisible;
  raysTerminatedEarly += o.raysTerminatedEarly;
  brickVisits += o.brickVisits;
  bricksSkipped += o.bricksSkipped;
  gradientsComputed += o.gradientsComputed;
  gradientCacheHits += o.gradientCacheHits;
  rayPasses += o.rayPasses;
  nodeJumps += o.nodeJumps;
  packetSteps += o.packetSteps;
  laneSteps += o.laneSteps;
  return *this;
}

std::string FrameStats::toString() const {
  std::ostringstream s;
  const auto& t = timings;
  const auto& c = counters;
  s << "time ms: total " << t.totalMs << " (setup " << t.setupMs << ", entry points " << t.entryPointsMs
    << ", traversal " << t.traversalMs << ", finish " << t.finishMs << ")\n"
    << "threads " << threads << ", subsample " << subsample << ", kernel " << isa << "\n"
     << "rays " << c.rays << ", entry-point nodes projected " << c.entryNodesProjected << ", samples " << c.samples << " (shaded " << c.samplesShaded << ")\n"
    << "skipped samples: entry point " << c.skippedByEntryPoint << ", bricks " << c.skippedByBrick << ", octree nodes " << c.skippedByNode
    << ", cell cache " << c.skippedByCellCache << "\n"
    << "cells marked invisible " << c.cellsMarkedInvisible << ", rays terminated early "
    << c.raysTerminatedEarly << "\n"
    << "brick visits " << c.brickVisits << ", brick passages skipped " << c.bricksSkipped << "\n"
    << "gradients computed " << c.gradientsComputed << ", gradient cache hits " << c.gradientCacheHits
    << "\n"
    << "ray passes " << c.rayPasses << ", octree node jumps " << c.nodeJumps << ", packet steps " << c.packetSteps
    << " (active lanes " << c.laneSteps << ")\n";
  return s.str();
}

}  // namespace tessera::render
