// SPDX-License-Identifier: MIT
#include "app/export/Orbit.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <glm/glm.hpp>

namespace tessera::exporting {

render::Camera orbitCamera(const render::Camera& camera, double degrees) {
  // Rodrigues' rotation of the eye's offset from the focal point about the unit view-up axis.
  const glm::dvec3 k = glm::normalize(camera.viewUp);
  const glm::dvec3 v = camera.position - camera.focalPoint;
  const double a = glm::radians(degrees), c = std::cos(a), s = std::sin(a);
  render::Camera out = camera;
  out.position = camera.focalPoint + v * c + glm::cross(k, v) * s + k * (glm::dot(k, v) * (1.0 - c));
  return out;
}

double orbitAngle(int frame, int frames) {
  return 360.0 * double(frame) / double(frames);
}

std::filesystem::path orbitFrameFile(const std::filesystem::path& file, int frame, int frames) {
  const std::size_t digits = std::max<std::size_t>(4, std::to_string(std::max(frames - 1, 0)).size());
  std::string number = std::to_string(frame);
  number.insert(0, digits > number.size() ? digits - number.size() : 0, '0');
  std::filesystem::path out = file;
  out.replace_filename(file.stem().string() + "_" + number + file.extension().string());
  return out;
}

}  // namespace tessera::exporting
