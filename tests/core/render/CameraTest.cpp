// SPDX-License-Identifier: MIT
// Camera and RayGenerator: a camera given by a whole projection matrix (worldToClip, VTK's composite
// projection) casts the rays the plain camera casts when the matrix is that camera's own, and for any
// matrix - view shear, a stereo eye's asymmetric frustum - every ray projects back onto its pixel.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

#include "core/render/Camera.h"
#include "core/util/Error.h"

namespace tessera::render {
namespace {

// The camera's own matrix as OpenGL (and VTK) build it: look-at, then the frustum.
glm::dmat4 ownMatrix(const Camera& c, double aspect) {
  const glm::dmat4 view = glm::lookAt(c.position, c.focalPoint, c.viewUp);
  const double d = glm::length(c.focalPoint - c.position);
  const glm::dmat4 proj = c.parallel ? glm::ortho(-c.parallelScale * aspect, c.parallelScale * aspect, -c.parallelScale,
                                                  c.parallelScale, 0.1 * d, 10.0 * d)
                                     : glm::perspective(glm::radians(c.viewAngle), aspect, 0.1 * d, 10.0 * d);
  return proj * view;
}

Camera testCamera(bool parallel) {
  Camera c;
  c.position = {30.0, -200.0, 50.0};
  c.focalPoint = {10.0, 5.0, -3.0};
  c.viewUp = {0.0, 0.3, 1.0};
  c.viewAngle = 35.0;
  c.parallelScale = 40.0;
  c.parallel = parallel;
  return c;
}

TEST(Camera, ItsOwnMatrixCastsTheSameRays) {
  for (bool parallel : {false, true}) {
    const Camera plain = testCamera(parallel);
    Camera matrix = plain;
    matrix.worldToClip = ownMatrix(plain, 64.0 / 48.0);
    const RayGenerator a(plain, 64, 48), b(matrix, 64, 48);
    EXPECT_LT(glm::length(a.eye() - b.eye()), 1e-9) << parallel;
    EXPECT_LT(glm::length(a.forward() - b.forward()), 1e-12) << parallel;
    for (double py : {0.5, 11.5, 47.5})
      for (double px : {0.5, 30.25, 63.5}) {
        const Ray ra = a.ray(px, py), rb = b.ray(px, py);
        EXPECT_LT(glm::length(ra.origin - rb.origin), 1e-9) << parallel << " " << px << " " << py;
        EXPECT_LT(glm::length(ra.direction - rb.direction), 1e-12) << parallel << " " << px << " " << py;
        const glm::dvec3 p = ra.origin + 120.0 * ra.direction;
        EXPECT_LT(glm::length(a.project(p) - b.project(p)), 1e-7);
      }
  }
}

// View shear and a stereo eye (VTK: the eye moved along the camera's right, the frustum sheared so
// that the focal plane stays the screen): each ray's points project back onto its pixel, with a depth
// no larger than their distance along the ray (the entry-point buffer's lower bound), and a
// perspective ray starts at the centre of projection.
TEST(Camera, AnyProjectionsRaysProjectBackOntoTheirPixels) {
  for (bool parallel : {false, true}) {
    const Camera plain = testCamera(parallel);
    const double aspect = 1.5;
    glm::dmat4 shear(1.0);
    shear[2][0] = 0.3;  // x += 0.3 z (eye space): VTK's SetViewShear(0.3, -0.1, ...)
    shear[2][1] = -0.1;
    const glm::dvec3 right = glm::normalize(glm::cross(plain.forward(), plain.viewUp));
    const double e = 3.0;  // half the eye separation
    Camera left = plain;
    left.position -= e * right;
    left.focalPoint -= e * right;
    const double d = glm::length(plain.focalPoint - plain.position), n = 0.1 * d;
    // The left eye's frustum shifted so that the focal plane is shared with the centre view.
    const double h = n * std::tan(glm::radians(plain.viewAngle) * 0.5), w = h * aspect, s = e * n / d;
    const glm::dmat4 stereo = glm::frustum(-w + s, w + s, -h, h, n, 10.0 * d) *
                              glm::lookAt(left.position, left.focalPoint, left.viewUp);
    for (const glm::dmat4& m : {ownMatrix(plain, aspect) * shear, parallel ? ownMatrix(plain, aspect) : stereo}) {
      Camera c = plain;
      c.worldToClip = m;
      c.validate();
      const RayGenerator g(c, 90, 60);
      for (double py : {0.5, 29.5, 59.5})
        for (double px : {0.5, 44.5, 89.5}) {
          const Ray r = g.ray(px, py);
          EXPECT_NEAR(glm::length(r.direction), 1.0, 1e-12);
          for (double t : {50.0, 200.0, 400.0}) {
            const glm::dvec3 q = g.project(r.origin + t * r.direction);
            EXPECT_NEAR(q.x, px, 1e-6) << parallel;
            EXPECT_NEAR(q.y, py, 1e-6) << parallel;
            EXPECT_LE(q.z, t + 1e-9) << parallel;
          }
        }
      if (!parallel) {
        const glm::dvec4 cop = m * glm::dvec4(g.eye(), 1.0);
        EXPECT_NEAR(cop.x, 0.0, 1e-6);
        EXPECT_NEAR(cop.y, 0.0, 1e-6);
        EXPECT_NEAR(cop.w, 0.0, 1e-6);
      }
    }
  }
  // The stereo eye is where the left eye sits.
  Camera c = testCamera(false);
  const glm::dvec3 right = glm::normalize(glm::cross(c.forward(), c.viewUp));
  Camera left = c;
  left.position -= 3.0 * right;
  left.focalPoint -= 3.0 * right;
  c.worldToClip = ownMatrix(left, 1.0);
  EXPECT_LT(glm::length(RayGenerator(c, 8, 8).eye() - left.position), 1e-9);
}

TEST(Camera, ASingularProjectionIsRefused) {
  Camera c = testCamera(false);
  c.worldToClip = glm::dmat4(0.0);
  EXPECT_THROW(c.validate(), util::Error);
  c.worldToClip = glm::dmat4(1.0);
  (*c.worldToClip)[1][1] = std::nan("");
  EXPECT_THROW(c.validate(), util::Error);
}

}  // namespace
}  // namespace tessera::render
