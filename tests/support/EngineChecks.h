// SPDX-License-Identifier: MIT
#pragma once
// The engine tests' common check: a scene rendered by the engine with every acceleration on and with
// all of them off (must be bit-identical), compared with the reference renderer (same contract in
// double precision), and every pixel finite and inside [0, 1]. Plus the small scenes and cameras the
// edge-case, camera, value and split-volume tests build on.
#include <memory>
#include <string>
#include <vector>

#include "core/render/Image.h"
#include "core/render/RenderSettings.h"
#include "core/transfer/TransferFunction.h"
#include "core/volume/Volume.h"

namespace tessera::testing {

struct EngineCase {
  std::shared_ptr<volume::Volume> volume;
  transfer::TransferFunction tf;
  render::Appearance appearance;
  render::View view;
};

// The "sphere" fixture with a narrow opaque band (bandTF), shaded, sampled at half the smallest
// spacing, seen by a 48x48 perspective orbit camera.
EngineCase sphereCase(glm::ivec3 dims, glm::dvec3 spacing, volume::VoxelType type = volume::VoxelType::UInt8);

// The options every check renders with: 2 threads, 8-voxel bricks (many brick faces), all on.
render::EngineOptions checkOptions(bool accelerations = true);

// Engine vs reference (RMSE and max abs below the bounds) and accelerations on vs off (identical);
// no pixel NaN, Inf or outside [0, 1]. Failures are reported through gtest with `what`. Returns the
// engine image.
render::Image checkAgainstReference(const EngineCase& c, const std::string& what, double rmseBound = 2e-3,
                                    double maxBound = 0.05);

// checkAgainstReference in each blend mode (BlendMode's order, the case's transfer function unchanged;
// isosurface at the case's iso values, or three through the volume's range). Returns the engine
// images, indexed by int(BlendMode).
std::vector<render::Image> checkEveryBlendMode(EngineCase c, const std::string& what, double rmseBound = 2e-3,
                                               double maxBound = 0.05);

// One frame of the engine.
render::Image renderEngine(const std::shared_ptr<const volume::Volume>& volume, const transfer::TransferFunction& tf,
                           const render::Appearance& appearance, const render::View& view,
                           const render::EngineOptions& options = {});
render::Image renderEngine(const EngineCase& c, const render::EngineOptions& options = {});

// The sum of all pixels' alpha.
double totalAlpha(const render::Image& image);

// Asserts two frames are bit-identical, colour and depth (the exactness tests' one criterion).
void expectIdentical(const render::Image& a, const render::Image& b, const std::string& what);

// A size x size parallel camera `distance` in front of `centre`, looking along +z, halfHeight mm high.
render::View parallelAlongZ(const glm::dvec3& centre, double distance, int size, double halfHeight);

}  // namespace tessera::testing
