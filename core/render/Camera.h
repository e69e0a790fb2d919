// SPDX-License-Identifier: MIT
#pragma once
// tessera::render::Camera - a VTK-style camera and the one definition of a pixel's ray.
//
// viewAngle is the full vertical angle in degrees (perspective); parallelScale is half the image height
// in world units (parallel). Pixel (x, y) counts from the top-left corner of the image; its ray goes
// through the pixel centre (x + 0.5, y + 0.5). Perspective rays start at the eye, parallel rays on the
// plane through the eye perpendicular to the view direction; directions are unit length, so a ray's
// parameter t is a distance in world units. The reference renderer and the engine both call ray().
// windowCenter shifts the image window as VTK's vtkCamera::SetWindowCenter does: in units of the half
// image extents, (1, 0) moves the window right by half its width (tiled rendering, off-centre views).
//
// worldToClip, when set, is the whole projection instead (VTK's composite projection matrix: view
// shear, stereo eyes, off-axis screens, user and model transforms; OpenGL clip space, NDC y up): pixel
// (px, py) is NDC (2 px / width - 1, 1 - 2 py / height); a perspective ray starts at the centre of
// projection (the world point whose clip x, y and w are 0) and goes through the pixel's far-plane
// point; parallel rays share the direction from the near to the far plane and start on the plane
// through `position` perpendicular to it. windowCenter is then already inside the matrix.
#include <glm/glm.hpp>

#include <optional>

namespace tessera::render {

struct Ray {
  glm::dvec3 origin;
  glm::dvec3 direction;  // unit length
};

struct Camera {
  glm::dvec3 position{0.0, 0.0, 1.0};
  glm::dvec3 focalPoint{0.0, 0.0, 0.0};
  glm::dvec3 viewUp{0.0, 1.0, 0.0};
  double viewAngle = 30.0;
  double parallelScale = 1.0;
  bool parallel = false;
  glm::dvec2 windowCenter{0.0, 0.0};
  std::optional<glm::dmat4> worldToClip;

  // Throws util::Error when the camera cannot define rays (position == focal point, view-up parallel
  // to the view direction, angle outside (0, 180), non-positive scale).
  void validate() const;

  glm::dvec3 forward() const { return glm::normalize(focalPoint - position); }
  // Orthonormal basis: right, up (view-up made orthogonal), forward.
  void basis(glm::dvec3& right, glm::dvec3& up, glm::dvec3& fwd) const;

  // The ray through continuous image position (px, py) of a width x height image (pixel centres at
  // x + 0.5). Precomputing the basis is left to RayGenerator for per-frame use.
  Ray ray(double px, double py, int width, int height) const;
};

// Camera basis and screen extents precomputed once per frame; ray() is then a few multiply-adds.
class RayGenerator {
 public:
  RayGenerator(const Camera& camera, int width, int height);
  Ray ray(double px, double py) const {
    if (matrix_) return matrixRay(px, py);
    const double u = (2.0 * px / width_ - 1.0 + centre_.x) * halfW_;
    const double v = (1.0 - 2.0 * py / height_ + centre_.y) * halfH_;
    if (parallel_) return {eye_ + right_ * u + up_ * v, fwd_};
    return {eye_, glm::normalize(fwd_ + right_ * u + up_ * v)};
  }
  bool parallel() const { return parallel_; }
  const glm::dvec3& eye() const { return eye_; }
  const glm::dvec3& forward() const { return fwd_; }
  const glm::dvec3& right() const { return right_; }
  const glm::dvec3& up() const { return up_; }
  // Image position (continuous pixel coordinates) and view depth of a world point; depth <= 0 means at
  // or behind the eye plane (perspective) - then the pixel position is meaningless.
  glm::dvec3 project(const glm::dvec3& world) const;

 private:
  Ray matrixRay(double px, double py) const;
  glm::dvec3 unproject(double x, double y, double z) const;  // NDC to world (worldToClip only)

  bool matrix_ = false;
  glm::dmat4 clip_{1.0}, clipInverse_{1.0};
  glm::dvec3 eye_, right_, up_, fwd_;
  glm::dvec2 centre_;     // the camera's window centre
  double halfW_, halfH_;  // half extents of the screen at distance 1 (perspective) or in world units
  int width_, height_;
  bool parallel_;
};

}  // namespace tessera::render
