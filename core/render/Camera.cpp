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
  if (worldToClip) {
    const glm::dmat4& m = *worldToClip;
    bool finite = true;
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) finite = finite && std::isfinite(m[c][r]);
    const double det = glm::determinant(m);
    if (!finite || !(std::abs(det) > 0.0) || !std::isfinite(det))
      throw util::Error("<camera>", "worldToClip", "must be a finite, invertible matrix");
  }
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
  if (!c.worldToClip) return;
  matrix_ = true;
  clip_ = *c.worldToClip;
  clipInverse_ = glm::inverse(clip_);
  if (!parallel_) {
    // The centre of projection: the null vector of clip rows x, y and w (cofactors of the 3 x 4 matrix).
    auto row = [&](int r) { return glm::dvec4(clip_[0][r], clip_[1][r], clip_[2][r], clip_[3][r]); };
    const glm::dvec4 a = row(0), b = row(1), d = row(3);
    auto minor = [&](int skip) {
      double m[3][3];
      for (int i = 0, k = 0; i < 4; ++i) {
        if (i == skip) continue;
        m[0][k] = a[i];
        m[1][k] = b[i];
        m[2][k] = d[i];
        ++k;
      }
      return glm::determinant(glm::dmat3(m[0][0], m[1][0], m[2][0], m[0][1], m[1][1], m[2][1], m[0][2], m[1][2], m[2][2]));
    };
    const glm::dvec4 cop(minor(0), -minor(1), minor(2), -minor(3));
    eye_ = glm::dvec3(cop) / cop.w;
  }
  const glm::dvec3 nearCentre = unproject(0.0, 0.0, -1.0), farCentre = unproject(0.0, 0.0, 1.0);
  fwd_ = glm::normalize(farCentre - nearCentre);
  if (!parallel_) fwd_ = glm::normalize(farCentre - eye_);
  right_ = glm::normalize(glm::cross(fwd_, up_));
  up_ = glm::cross(right_, fwd_);
}

glm::dvec3 RayGenerator::unproject(double x, double y, double z) const {
  const glm::dvec4 w = clipInverse_ * glm::dvec4(x, y, z, 1.0);
  return glm::dvec3(w) / w.w;
}

Ray RayGenerator::matrixRay(double px, double py) const {
  const double x = 2.0 * px / width_ - 1.0, y = 1.0 - 2.0 * py / height_;
  const glm::dvec3 far = unproject(x, y, 1.0);
  if (!parallel_) return {eye_, glm::normalize(far - eye_)};
  const glm::dvec3 near = unproject(x, y, -1.0);
  return {near + glm::dot(eye_ - near, fwd_) * fwd_, fwd_};
}

glm::dvec3 RayGenerator::project(const glm::dvec3& world) const {
  if (matrix_) {
    // Depth along the central ray: at most the distance along any ray (a lower bound of t).
    const glm::dvec4 q = clip_ * glm::dvec4(world, 1.0);
    const double z = glm::dot(world - eye_, fwd_);
    if (!parallel_ && !(q.w > 0.0)) return {0.0, 0.0, -1.0};
    return {(q.x / q.w + 1.0) * 0.5 * width_, (1.0 - q.y / q.w) * 0.5 * height_, z};
  }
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
