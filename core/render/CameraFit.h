// SPDX-License-Identifier: MIT
#pragma once
// Cameras fitted to a volume: the standard patient views and orbits used by the scene file, the
// benchmarks and the GUI. Directions are in patient coordinates (LPS: +x left, +y posterior,
// +z superior). An anterior view looks from the patient's front (-y) towards +y with +z up; superior
// and inferior views have anterior (-y) up. zoom 1 makes the bounding sphere of the voxel-centre box
// fill the image height; azimuth / elevation rotate the eye about the focal point (VTK's semantics).
#include <string_view>

#include "core/render/Camera.h"
#include "core/volume/Geometry.h"

namespace tessera::render {

// Throws util::Error for an unknown view name.
Camera fitCamera(const volume::Geometry& geometry, std::string_view view, double zoom, double azimuth,
                 double elevation, bool parallel, double viewAngle);

}  // namespace tessera::render
