// SPDX-License-Identifier: MIT
#pragma once
// Orbit export: N frames with the eye rotated about the view-up axis through the focal point, 360 / N
// degrees apart, frame 0 being the scene's own view. The sense is CameraFit's azimuth (positive: the
// eye moves to the image's right); view-up, angle, scale and window centre stay, so every frame frames
// the volume as the first does. Files are numbered: out.png -> out_0000.png, out_0001.png, ... (four
// digits, more when N needs them).
#include <filesystem>

#include "core/render/Camera.h"

namespace tessera::exporting {

inline constexpr int kMaxOrbitFrames = 3600;

// The camera rotated by `degrees` about its view-up axis through its focal point.
render::Camera orbitCamera(const render::Camera& camera, double degrees);

// The rotation of frame `frame` of `frames`: frame * 360 / frames degrees.
double orbitAngle(int frame, int frames);

// out.png, frame 3 of 36 -> out_0003.png (same folder and extension).
std::filesystem::path orbitFrameFile(const std::filesystem::path& file, int frame, int frames);

}  // namespace tessera::exporting
