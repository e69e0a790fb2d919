// SPDX-License-Identifier: MIT
#pragma once
// The benchmark's scenes: volumes, transfer-function presets and the orbit of views
// (docs/benchmarks.md describes them; shared/DESIGN.md, "How speed and accuracy are measured").
//
// Volumes:
//   head  the CT head of the sample data (256x256x108 int16 HU), read from <data>/ct-head/ct-head.nrrd;
//   big   the head resampled trilinearly to 512x512x432 in memory: index i of the new grid maps to
//         i * (n - 1) / (m - 1) of the old one per axis, so the voxel-centre box (the rendered box) and the
//         corner voxels are exactly the head's and the spacing shrinks by (n - 1) / (m - 1);
//   ml    the Marschner-Lobb signal, float32 128^3, unit spacing (core/volume/Fixtures.h).
// Presets: CT scenes use the test presets (tests/support/TestScenes.h: bone and soft tissue shaded, an
// X-ray-like ramp shaded and unshaded) plus a maximum intensity projection; ml uses an opaque band
// around 0.5 instead of bone / soft tissue.
// Views: the camera looks at the centre of the voxel-centre box and is placed, per view, so that the box's
// 8 corners project into the image with a 2% margin (a tight fit, unlike a bounding-sphere fit); zoom
// scales that. The orbit (after seed 003's "axisorbit"): segment "y" turns the view about the image's
// vertical axis (the patient's superior axis, starting from an anterior view), then with all segments
// "x" about the image's horizontal axis, "z" about the view direction (a roll) and "skew" about the
// diagonal of the first two - each segment a full turn in `viewsPerSegment` equal steps.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/render/RenderSettings.h"
#include "core/transfer/TransferFunction.h"
#include "core/volume/Volume.h"

namespace tessera::bench {

struct BenchVolume {
  std::string name;         // head, big, ml
  std::string description;  // for the summary
  std::shared_ptr<const volume::Volume> volume;
  std::string preparation;  // what preparing it meant: "read NRRD", "trilinear resampling", ...
  double preparationMs = 0.0;
};

// Throws util::Error naming the file and the set-up script when the head is missing.
BenchVolume loadHead(const std::filesystem::path& dataDir);
// The head (or any volume) resampled to dims, spread over `threads` threads; the time is the resampling's.
BenchVolume resampleVolume(const BenchVolume& source, const glm::ivec3& dims, const std::string& name,
                           int threads);
BenchVolume marschnerLobb(int size);

// Trilinear resampling that keeps the voxel-centre box; integer types are rounded to nearest.
volume::Volume resampleTrilinear(const volume::Volume& source, const glm::ivec3& dims, int threads);

struct Preset {
  std::string name;  // bone, soft-tissue, xray, xray-unshaded, mip, band
  transfer::TransferFunction tf;
  render::Appearance appearance;
  bool shaded() const { return appearance.shading.enabled; }
  std::string blendName() const;
};

// The presets for a volume; sampleDistance in world units (mm).
std::vector<Preset> presetsFor(const BenchVolume& v, double sampleDistance);

// Smallest voxel spacing of a volume (world units).
double minSpacing(const volume::Geometry& g);

struct OrbitView {
  std::string segment;  // y, x, z, skew
  int index = 0;        // position in the whole orbit
  double angle = 0.0;   // degrees within the segment
  render::View view;
};

// The camera for one view direction: eyeDirection points from the box centre to the eye, up is the
// image's up (made orthogonal). viewAngle 30 degrees for perspective.
render::View fitView(const volume::Geometry& g, const glm::dvec3& eyeDirection, const glm::dvec3& up,
                     bool parallel, int size, double zoom);

std::vector<OrbitView> makeOrbit(const volume::Geometry& g, int viewsPerSegment, bool allSegments,
                                 bool parallel, int size, double zoom);

// `count` views spread evenly over an orbit (for the sub-experiments that cannot afford all views).
std::vector<OrbitView> spreadViews(const std::vector<OrbitView>& orbit, int count);

// The orbit reordered so that every prefix is spread over the whole orbit (0, 1/2, 1/4, 3/4, ... of the
// way round, the base-2 radical inverse): a run cut short by its time budget still sees every side.
std::vector<OrbitView> coverageOrder(const std::vector<OrbitView>& orbit);

}  // namespace tessera::bench
