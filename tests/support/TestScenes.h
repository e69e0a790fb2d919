// SPDX-License-Identifier: MIT
#pragma once
// Shared scenes for the engine tests: the real CT head (from the set-up script's data-cache), fixtures,
// transfer-function presets in data units and orbit cameras. A missing sample volume is a test
// failure with a message saying how to get it, never a silent skip.
#include <memory>
#include <string>

#include "core/render/RenderSettings.h"
#include "core/transfer/TransferFunction.h"
#include "core/volume/Fixtures.h"
#include "core/volume/Volume.h"

namespace tessera::testing {

// The CT head (256x256x108 int16 HU), loaded once per test binary. Throws util::Error naming the
// path and the command to run when it is missing.
std::shared_ptr<const volume::Volume> ctHead();

std::shared_ptr<const volume::Volume> fixture(const std::string& name, glm::ivec3 dims, volume::VoxelType type,
                                              glm::dvec3 spacing = glm::dvec3(1.0));

// Presets in HU (CT) or in the fixture's stored units ([0, fixtureValueScale]).
transfer::TransferFunction boneTF();
transfer::TransferFunction softTissueTF();
transfer::TransferFunction xrayRampTF(double lo, double hi);  // linear ramp to a low opacity, grey
transfer::TransferFunction bandTF(double lo, double hi);      // a narrow opaque band, coloured

render::Appearance appearance(bool shaded, double sampleDistance);
// A camera orbiting the volume's centre at the given angles (degrees) that fits the bounding sphere.
render::View orbitView(const volume::Geometry& g, double azimuth, double elevation, bool parallel, int size,
                       double zoom = 1.0);

}  // namespace tessera::testing
