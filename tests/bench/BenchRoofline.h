// SPDX-License-Identifier: MIT
#pragma once
// The in-cache roofline (issue 6): the same kernel - the real render::Raycaster, all accelerations on - on
// a volume small enough to sit in the L2 cache, so that its samples/s/core is what the kernel manages when
// memory is no limit; the real runs are then reported as a fraction of it.
//
// The volume is a 32^3 int16 block cut from the inside of the CT head (brain and soft tissue, no air: 64 KiB
// of voxels, one 32^3 brick plus its padding layer), rendered with the presets whose every sample counts -
// the X-ray ramp shaded and unshaded (no empty space to skip, no early termination at opacity 0.05) and the
// maximum intensity projection - on one thread (the block is one brick, which block-wise traversal gives to
// one worker at a time) over the main orbit's views at the run's image size, at 1/8 of the run's
// sample distance: a 32-voxel ray then takes about as many samples as a ray through the real volumes
// (250-450), so per-ray set-up weighs on both alike and the comparison is of the per-sample cost.
#include <string>
#include <vector>

#include "tests/bench/BenchReport.h"
#include "tests/bench/BenchScenes.h"

namespace tessera::bench {

inline constexpr int kRooflineEdge = 32;
inline constexpr double kRooflineStepDivisor = 8.0;

// The block of kRooflineEdge^3 voxels about the centre of the head.
BenchVolume rooflineVolume(const BenchVolume& head);
// The presets of the roofline (xray, xray-unshaded, mip).
bool isRooflinePreset(const std::string& name);
// The roofline run a real run is measured against: same shading and blend.
const RunSummary* rooflineFor(const std::vector<RunSummary>& runs, const RunSummary& real);

// The "In-cache roofline" section of the summary (nothing when the roofline did not run) and the rows of
// its target (samples/s/core of the real runs >= half of the roofline) for the targets table.
void rooflineSection(Markdown& md, const Results& results);
std::vector<std::vector<std::string>> rooflineTargets(const Results& results);

}  // namespace tessera::bench
