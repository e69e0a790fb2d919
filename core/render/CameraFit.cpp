// SPDX-License-Identifier: MIT
#include "core/render/CameraFit.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/util/Error.h"

namespace tessera::render {
namespace {

constexpr const char* kSource = "<camera fit>";

// Rodrigues' rotation of v about the unit axis k by angle radians (right-handed).
glm::dvec3 rotate(const glm::dvec3& v, const glm::dvec3& k, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return v * c + glm::cross(k, v) * s + k * (glm::dot(k, v) * (1.0 - c));
}

struct StandardView {
  const char* name;
  glm::dvec3 eyeDirection;  // from the focal point towards the eye
  glm::dvec3 viewUp;
};

constexpr StandardView kViews[] = {
    {"anterior", {0.0, -1.0, 0.0}, {0.0, 0.0, 1.0}}, {"posterior", {0.0, 1.0, 0.0}, {0.0, 0.0, 1.0}},
    {"left", {1.0, 0.0, 0.0}, {0.0, 0.0, 1.0}},      {"right", {-1.0, 0.0, 0.0}, {0.0, 0.0, 1.0}},
    {"superior", {0.0, 0.0, 1.0}, {0.0, -1.0, 0.0}}, {"inferior", {0.0, 0.0, -1.0}, {0.0, -1.0, 0.0}},
};

}  // namespace

Camera fitCamera(const volume::Geometry& geometry, std::string_view view, double zoom, double azimuth,
                 double elevation, bool parallel, double viewAngle) {
  const StandardView* standard = nullptr;
  for (const StandardView& v : kViews)
    if (view == v.name) standard = &v;
  if (!standard)
    throw util::Error(kSource, "view",
                      "unknown view '" + std::string(view) +
                          "' (expected anterior, posterior, left, right, superior or inferior)");
  if (!(zoom > 0.0) || !std::isfinite(zoom))
    throw util::Error(kSource, "zoom", "must be positive and finite");
  if (!std::isfinite(azimuth)) throw util::Error(kSource, "azimuth", "must be finite");
  if (!std::isfinite(elevation)) throw util::Error(kSource, "elevation", "must be finite");
  if (!(viewAngle > 0.0 && viewAngle < 180.0))
    throw util::Error(kSource, "viewAngle", "must lie in (0, 180) degrees");

  const glm::dvec3 centre = geometry.centre();
  double r = 0.5 * geometry.diagonal();
  if (!(r > 0.0)) r = 0.5 * std::max({geometry.spacing.x, geometry.spacing.y, geometry.spacing.z});
  if (!(r > 0.0) || !std::isfinite(r) || !std::isfinite(glm::length(centre)))
    throw util::Error(kSource, "geometry", "the volume's extent or position is not finite and positive");

  const double halfAngle = glm::radians(viewAngle) * 0.5;
  double distance = r / std::sin(halfAngle);
  if (!parallel) {
    const double q = zoom * std::tan(halfAngle);
    distance = std::max(r * std::sqrt(1.0 + 1.0 / (q * q)), 1.01 * r);
  }

  glm::dvec3 offset = standard->eyeDirection * distance;
  glm::dvec3 up = standard->viewUp;
  if (azimuth != 0.0) offset = rotate(offset, up, glm::radians(azimuth));
  if (elevation != 0.0) {
    // VTK's axis: cross(-direction of projection, view-up); the direction of projection is -offset.
    const glm::dvec3 axis = glm::normalize(glm::cross(glm::normalize(offset), up));
    offset = rotate(offset, axis, glm::radians(elevation));
    up = glm::normalize(rotate(up, axis, glm::radians(elevation)));
  }

  Camera camera;
  camera.focalPoint = centre;
  camera.position = centre + offset;
  camera.viewUp = up;
  camera.viewAngle = viewAngle;
  camera.parallelScale = r / zoom;
  camera.parallel = parallel;
  try {
    camera.validate();
  } catch (const util::Error& e) {
    throw util::Error(kSource, e.where(), e.reason());
  }
  return camera;
}

}  // namespace tessera::render
