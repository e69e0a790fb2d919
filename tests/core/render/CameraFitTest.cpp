// SPDX-License-Identifier: MIT
#include "core/render/CameraFit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "core/util/Error.h"

namespace tessera::render {
namespace {

volume::Geometry testGeometry() {
  volume::Geometry g;
  g.dims = {20, 30, 40};
  g.spacing = {0.8, 0.9, 1.5};
  g.origin = {-10.0, 5.0, 100.0};
  // Oblique, as from a tilted gantry: the fit must use world (patient) axes, not the volume's.
  const double c = std::cos(0.4), s = std::sin(0.4);
  g.direction = glm::dmat3(glm::dvec3(c, 0.0, s), glm::dvec3(0.0, 1.0, 0.0), glm::dvec3(-s, 0.0, c));
  return g;
}

std::vector<glm::dvec3> boxCorners(const volume::Geometry& g) {
  std::vector<glm::dvec3> out;
  const glm::dvec3 hi(g.dims - 1);
  for (int n = 0; n < 8; ++n)
    out.push_back(g.indexToWorld(glm::dvec3(n & 1 ? hi.x : 0.0, n & 2 ? hi.y : 0.0, n & 4 ? hi.z : 0.0)));
  return out;
}

void expectVec(const glm::dvec3& a, const glm::dvec3& b, double tol = 1e-12) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

struct ViewCase {
  const char* name;
  glm::dvec3 forward;  // view direction
  glm::dvec3 up;
};
const ViewCase kCases[] = {
    {"anterior", {0, 1, 0}, {0, 0, 1}},   {"posterior", {0, -1, 0}, {0, 0, 1}},
    {"left", {-1, 0, 0}, {0, 0, 1}},      {"right", {1, 0, 0}, {0, 0, 1}},
    {"superior", {0, 0, -1}, {0, -1, 0}}, {"inferior", {0, 0, 1}, {0, -1, 0}},
};

TEST(CameraFit, Views_haveTheStatedDirections) {
  const volume::Geometry g = testGeometry();
  for (bool parallel : {false, true})
    for (const ViewCase& v : kCases) {
      SCOPED_TRACE(std::string(v.name) + (parallel ? " parallel" : " perspective"));
      const Camera c = fitCamera(g, v.name, 1.0, 0.0, 0.0, parallel, 30.0);
      expectVec(c.focalPoint, g.centre());
      expectVec(c.forward(), v.forward);
      expectVec(c.viewUp, v.up);
      EXPECT_EQ(c.parallel, parallel);
      EXPECT_EQ(c.viewAngle, 30.0);
      EXPECT_NO_THROW(c.validate());
      // The ray through the image centre goes through the focal point.
      const Ray r = c.ray(50.0, 50.0, 100, 100);
      const glm::dvec3 toFocal = c.focalPoint - r.origin;
      EXPECT_NEAR(glm::length(glm::cross(toFocal, r.direction)), 0.0, 1e-9);
      EXPECT_GT(glm::dot(toFocal, r.direction), 0.0);
    }
}

TEST(CameraFit, Anterior_showsPatientLeftOnTheImageRight) {
  glm::dvec3 right, up, fwd;
  fitCamera(testGeometry(), "anterior", 1.0, 0.0, 0.0, false, 30.0).basis(right, up, fwd);
  expectVec(right, {1, 0, 0});  // +x is the patient's left: radiological convention
}

TEST(CameraFit, Eye_isOutsideTheBoundingSphereAtEveryZoom) {
  const volume::Geometry g = testGeometry();
  const double r = 0.5 * g.diagonal();
  for (double zoom : {0.1, 0.5, 1.0, 2.0, 4.0, 10.0, 30.0, 1e6, 1e300})
    for (bool parallel : {false, true})
      for (const ViewCase& v : kCases) {
        const Camera c = fitCamera(g, v.name, zoom, 17.0, -23.0, parallel, 30.0);
        const double d = glm::length(c.position - g.centre());
        EXPECT_GE(d, 1.01 * r * (1.0 - 1e-12)) << v.name << " zoom " << zoom;
        for (const glm::dvec3& p : boxCorners(g)) EXPECT_LE(glm::length(p - g.centre()), r * (1.0 + 1e-12));
      }
}

TEST(CameraFit, Distance_atZoomOneAndBeyond) {
  const volume::Geometry g = testGeometry();
  const double r = 0.5 * g.diagonal();
  for (double angle : {10.0, 30.0, 60.0, 120.0}) {
    const double t = std::tan(glm::radians(angle) / 2.0);
    const Camera one = fitCamera(g, "anterior", 1.0, 0.0, 0.0, false, angle);
    EXPECT_NEAR(glm::length(one.position - g.centre()), r / std::sin(glm::radians(angle) / 2.0), 1e-9 * r);
    // Perspective zoom z: the sphere's silhouette (tan of its angular radius) grows by z, as long as
    // the clamp at 1.01 r is not reached.
    for (double zoom : {0.5, 2.0, 3.0}) {
      if (zoom * t > 7.0) continue;
      const Camera c = fitCamera(g, "anterior", zoom, 0.0, 0.0, false, angle);
      const double d = glm::length(c.position - g.centre());
      const double tanSilhouette = r / std::sqrt(d * d - r * r);
      EXPECT_NEAR(tanSilhouette / t, zoom, 1e-9) << angle << " " << zoom;
    }
    // Parallel cameras sit where the zoom-1 perspective one does.
    const Camera p = fitCamera(g, "anterior", 3.0, 0.0, 0.0, true, angle);
    EXPECT_NEAR(glm::length(p.position - g.centre()), r / std::sin(glm::radians(angle) / 2.0), 1e-9 * r);
  }
  // Far beyond the clamp, zoom changes nothing.
  const Camera a = fitCamera(g, "left", 1e3, 0.0, 0.0, false, 30.0);
  const Camera b = fitCamera(g, "left", 1e6, 0.0, 0.0, false, 30.0);
  EXPECT_EQ(a.position, b.position);
}

TEST(CameraFit, Zoom2_halvesTheParallelScale) {
  const volume::Geometry g = testGeometry();
  const Camera one = fitCamera(g, "superior", 1.0, 0.0, 0.0, true, 30.0);
  const Camera two = fitCamera(g, "superior", 2.0, 0.0, 0.0, true, 30.0);
  EXPECT_DOUBLE_EQ(one.parallelScale, 0.5 * g.diagonal());
  EXPECT_DOUBLE_EQ(two.parallelScale, 0.5 * one.parallelScale);
  EXPECT_DOUBLE_EQ(fitCamera(g, "superior", 0.5, 0.0, 0.0, true, 30.0).parallelScale,
                   2.0 * one.parallelScale);
}

TEST(CameraFit, Zoom1_wholeBoxProjectsInsideTheImage) {
  const volume::Geometry g = testGeometry();
  for (const auto& [w, h] : std::vector<std::pair<int, int>>{{256, 256}, {400, 300}})
    for (bool parallel : {false, true})
      for (const ViewCase& v : kCases)
        for (double az : {0.0, 37.0})
          for (double angle : {15.0, 30.0, 90.0}) {
            const Camera c = fitCamera(g, v.name, 1.0, az, az / 2.0, parallel, angle);
            const RayGenerator rays(c, w, h);
            double top = h, bottom = 0.0;
            for (const glm::dvec3& p : boxCorners(g)) {
              const glm::dvec3 q = rays.project(p);
              EXPECT_GT(q.z, 0.0);
              EXPECT_GE(q.x, 0.0) << v.name;
              EXPECT_LE(q.x, double(w)) << v.name;
              EXPECT_GE(q.y, 0.0) << v.name;
              EXPECT_LE(q.y, double(h)) << v.name;
              top = std::min(top, q.y);
              bottom = std::max(bottom, q.y);
            }
            // And it is not tiny: the box spans a good part of the height.
            EXPECT_GT(bottom - top, 0.2 * h);
          }
}

TEST(CameraFit, Azimuth_movesTheEyeRightAndElevationUp) {
  const volume::Geometry g = testGeometry();
  const glm::dvec3 centre = g.centre();
  const Camera base = fitCamera(g, "anterior", 1.0, 0.0, 0.0, false, 30.0);
  glm::dvec3 right, up, fwd;
  base.basis(right, up, fwd);
  const double d = glm::length(base.position - centre);

  const Camera az = fitCamera(g, "anterior", 1.0, 30.0, 0.0, false, 30.0);
  EXPECT_GT(glm::dot(az.position - centre, right), 0.0);
  EXPECT_NEAR(glm::length(az.position - centre), d, 1e-9);
  expectVec(az.viewUp, up);
  expectVec(az.focalPoint, centre);
  // 90 degrees of azimuth from anterior is the view from the patient's left.
  const Camera left = fitCamera(g, "left", 1.0, 0.0, 0.0, false, 30.0);
  expectVec(fitCamera(g, "anterior", 1.0, 90.0, 0.0, false, 30.0).position, left.position, 1e-9);
  expectVec(fitCamera(g, "anterior", 1.0, 360.0, 0.0, false, 30.0).position, base.position, 1e-9);

  const Camera el = fitCamera(g, "anterior", 1.0, 0.0, 20.0, false, 30.0);
  EXPECT_GT(glm::dot(el.position - centre, up), 0.0);
  EXPECT_NEAR(glm::length(el.position - centre), d, 1e-9);
  EXPECT_NEAR(glm::dot(el.viewUp, el.forward()), 0.0, 1e-12);  // view-up follows and stays orthogonal
  // Straight up is still a valid camera, looking down.
  const Camera top = fitCamera(g, "anterior", 1.0, 0.0, 90.0, false, 30.0);
  expectVec(top.forward(), {0, 0, -1});
  EXPECT_NO_THROW(top.validate());
}

TEST(CameraFit, Degenerate_singleVoxelStillGivesACamera) {
  volume::Geometry g;
  g.dims = {1, 1, 1};
  g.spacing = {2.0, 1.0, 1.0};
  const Camera c = fitCamera(g, "posterior", 1.0, 0.0, 0.0, true, 30.0);
  EXPECT_DOUBLE_EQ(c.parallelScale, 1.0);
  EXPECT_NO_THROW(c.validate());
}

TEST(CameraFit, Errors_badParameters) {
  const volume::Geometry g = testGeometry();
  const auto reason = [&](std::string_view view, double zoom, double az, double el, double angle) {
    try {
      fitCamera(g, view, zoom, az, el, false, angle);
    } catch (const util::Error& e) {
      return e.where() + ": " + e.reason();
    }
    return std::string();
  };
  EXPECT_NE(reason("front", 1, 0, 0, 30).find("view: unknown view 'front'"), std::string::npos);
  EXPECT_NE(reason("anterior", 0, 0, 0, 30).find("zoom: must be positive"), std::string::npos);
  EXPECT_NE(reason("anterior", -1, 0, 0, 30).find("zoom"), std::string::npos);
  EXPECT_NE(reason("anterior", std::numeric_limits<double>::infinity(), 0, 0, 30).find("zoom"),
            std::string::npos);
  EXPECT_NE(reason("anterior", 1, std::nan(""), 0, 30).find("azimuth: must be finite"), std::string::npos);
  EXPECT_NE(reason("anterior", 1, 0, std::nan(""), 30).find("elevation"), std::string::npos);
  EXPECT_NE(reason("anterior", 1, 0, 0, 0).find("viewAngle"), std::string::npos);
  EXPECT_NE(reason("anterior", 1, 0, 0, 180).find("viewAngle"), std::string::npos);
  EXPECT_EQ(reason("anterior", 1, 0, 0, 30), "");
}

}  // namespace
}  // namespace tessera::render
