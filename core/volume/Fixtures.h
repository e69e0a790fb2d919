// SPDX-License-Identifier: MIT
#pragma once
// Procedural volumes shared by tests, benchmarks and scene files (Open VKL's testing/volume/Procedural*).
//
// Every fixture is a function of the normalised position u in [-1, 1]^3 over the voxel-centre box,
// sampled at the voxel centres and stored as the requested voxel type (values are scaled to the type:
// `scale` maps the field's [0, 1] to [0, typeMax], 1 for float32; see fixtureValueScale()).
//   sphere          1 inside radius r (param "radius", default 0.6), 0 outside, with a linear edge of
//                   width "edge" (default 0.1) so gradients exist.
//   ramp            u along axis "axis" (0, 1, 2; default 0) mapped to [0, 1].
//   marschner-lobb  the Marschner-Lobb test signal (fM = "fm" default 6, alpha = "alpha" default 0.25),
//                   values in [0, 1]; marschnerLobb() gives the exact field for accuracy checks.
//   single-voxel    0 everywhere but 1 at voxel ("i", "j", "k"; default the centre voxel).
//   constant        "value" (default 0.5) everywhere.
#include <map>
#include <string>

#include "core/volume/Volume.h"

namespace tessera::volume {

struct FixtureSpec {
  std::string name = "sphere";
  glm::ivec3 dims{64, 64, 64};
  VoxelType type = VoxelType::UInt8;
  glm::dvec3 spacing{1.0, 1.0, 1.0};
  glm::dvec3 origin{0.0, 0.0, 0.0};
  std::map<std::string, double> params;  // per fixture, see above; unknown names are an error
};

// Builds the fixture; throws util::Error for an unknown fixture or parameter, or bad dims.
Volume makeFixture(const FixtureSpec& spec);

// Factor from the field's [0, 1] to stored values for a voxel type (255, 4095 for int16/uint16 so CT-like
// ranges appear, 1 for float32).
double fixtureValueScale(VoxelType type);

// The exact Marschner-Lobb field at normalised position u in [-1, 1]^3, in [0, 1].
double marschnerLobb(double x, double y, double z, double fm = 6.0, double alpha = 0.25);

}  // namespace tessera::volume
