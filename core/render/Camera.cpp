// SPDX-License-Identifier: MIT
#include "core/render/Camera.h"

#include <cmath>

#include "core/util/Error.h"

namespace tessera::render {

void Camera::validate() const {
  const glm::dvec3 d = focalPoint - position;
  if (!(glm::length(d) > 0.0) || !std::isfinite(glm::length(d)))
    throw util::Error("<camera>", "position", "must differ from the focal point and be finite");
  if (!(glm::length(glm::cross(glm::normalize(d), viewUp)) > 1e-9))
    throw util::Error("<camera>", "viewUp", "must not be parallel to the view direction");
  if (!parallel && !(viewAngle > 0.0 && viewAngle < 180.0))
    throw util::Error("<camera>", "viewAngle", "must lie in (0, 180) degrees");
  if (parallel && !(parallelScale > 0.0 && std::isfinite(parallelScale)))
    throw util::Error("<camera>", "parallelScale", "must be positive");
  if (!std::isfinite(windowCenter.x) || !std::isfinite(windowCenter.y))
    throw util::Error("<camera>", "windowCenter", "must be finite");
}

void Camera::basis(glm::dvec3& right, glm::dvec3& up, glm::dvec3& fwd) const {
  fwd = forward();
  right = glm::normalize(glm::cross(fwd, viewUp));
  up = glm::cross(right, fwd);
}

Ray Camera::ray(double px, double py, int width, int height) const {
  return RayGenerator(*this, width, height).ray(px, py);
}

RayGenerator::RayGenerator(const Camera& c, int width, int height)
    : eye_(c.position), centre_(c.windowCenter), width_(width), height_(height), parallel_(c.parallel) {
  c.basis(right_, up_, fwd_);
  const double aspect = double(width) / double(height);
  halfH_ = c.parallel ? c.parallelScale : std::tan(glm::radians(c.viewAngle) * 0.5);
  halfW_ = halfH_ * aspect;
}

glm::dvec3 RayGenerator::project(const glm::dvec3& world) const {
  const glm::dvec3 d = world - eye_;
  const double z = glm::dot(d, fwd_);
  double u = glm::dot(d, right_), v = glm::dot(d, up_);
  if (!parallel_) {
    if (z <= 0.0) return {0.0, 0.0, z};
    u /= z;
    v /= z;
  }
  return {(u / halfW_ + 1.0 - centre_.x) * 0.5 * width_, (1.0 - v / halfH_ + centre_.y) * 0.5 * height_, z};
}

}  // namespace tessera::render
