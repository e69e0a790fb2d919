// SPDX-License-Identifier: MIT
#pragma once
// Cameras fitted to a volume: the standard patient views and orbits used by the scene file, the
// benchmarks and the GUI. Directions are in patient coordinates (LPS: +x left, +y posterior,
// +z superior). An anterior view looks from the patient's front (-y) towards +y with +z up; superior
// and inferior views have anterior (-y) up. zoom 1 makes the bounding sphere of the voxel-centre box
// fill the image height; azimuth / elevation rotate the eye about the focal point (VTK's semantics).
//
// The sphere: centre = geometry.centre(), radius r = half the diagonal of the voxel-centre box (half
// the largest spacing for a single voxel). The focal point is the centre.
//   Parallel: parallelScale = r / zoom; the eye sits at r / sin(viewAngle/2) from the centre (where the
//   perspective camera would be at zoom 1) so that rays start outside the volume.
//   Perspective: the view angle stays as given and the eye moves in, to the distance at which the
//   sphere's silhouette is zoom times the zoom-1 size in the image: d = r * sqrt(1 + 1 / (zoom *
//   tan(viewAngle/2))^2), which is r / sin(viewAngle/2) at zoom 1 and approaches r as zoom grows. d is
//   clamped to at least 1.01 r, so the eye always stays outside the sphere (and the volume); beyond
//   zoom ~ 7 / tan(viewAngle/2) (~26 at 30 degrees) a larger zoom changes nothing.
//   Azimuth rotates the eye about the view-up axis through the focal point (positive: the eye moves to
//   the image's right); elevation then rotates eye and view-up about the right axis (positive: the eye
//   moves up). Unlike VTK's Elevation, view-up follows, so it stays orthogonal and valid at +-90.
// zoom must be positive, the angles finite, viewAngle in (0, 180) (also for parallel cameras, where it
// only sets the distance).
#include <string_view>

#include "core/render/Camera.h"
#include "core/volume/Geometry.h"

namespace tessera::render {

// Throws util::Error("<camera fit>", parameter, reason) for an unknown view name or a bad parameter.
Camera fitCamera(const volume::Geometry& geometry, std::string_view view, double zoom, double azimuth,
                 double elevation, bool parallel, double viewAngle);

}  // namespace tessera::render
