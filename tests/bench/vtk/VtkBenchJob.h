// SPDX-License-Identifier: MIT
#pragma once
// One job in its own process: one scene, preset, projection and mapper in a real render window.
//
// The window and its GL context are made first (one Render with the volume hidden), so the timed first
// frame is the mapper's own first Render after SetInput: Tessera's bricking, fixed point's gradient
// and normal encoding, the GPU mapper's shader build and texture upload. Then every view of the orbit
// is timed the same way: window->Render() and WaitForCompletion() (glFinish) by the wall clock, which
// includes drawing into the window and the swap. Peak RSS counts from just before the first frame
// (resetPeakRss), and RSS before it (the VTK image, the window) is reported beside it. Last, the first
// view is rendered again at the accuracy size and the window captured for the driver's comparison with
// the reference renderer.
//
// Writes <out>/jobs/<id>-frames.csv, <out>/jobs/<id>-job.csv and <out>/images/<id>.ppm.
#include "tests/bench/vtk/VtkBenchConfig.h"

namespace tessera::vtkbench {

// Throws util::Error (or std exceptions) on failure; returns 0.
int runJob(const Config& c, const Job& job);

}  // namespace tessera::vtkbench
