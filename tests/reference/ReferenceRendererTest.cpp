// SPDX-License-Identifier: MIT
// Analytic checks of the reference renderer: the ground truth must be right on scenes whose image is
// known in closed form (constant media, ramps, a single voxel, empty rays, cropping, shading of planes).
#include "tests/reference/ReferenceRenderer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/render/Camera.h"
#include "core/render/RenderContract.h"
#include "core/util/Error.h"
#include "core/volume/Fixtures.h"
#include "tests/reference/ImageMetrics.h"

namespace tessera::reference {
namespace {

using glm::dvec3;
using render::Appearance;
using render::BlendMode;
using render::Image;
using render::Interpolation;
using render::View;
using transfer::TransferFunction;

constexpr double kInf = std::numeric_limits<double>::infinity();

volume::Volume fixture(const std::string& name, glm::ivec3 dims, std::map<std::string, double> params = {},
                       volume::VoxelType type = volume::VoxelType::Float32) {
  volume::FixtureSpec spec;
  spec.name = name;
  spec.dims = dims;
  spec.type = type;
  spec.params = std::move(params);
  return volume::makeFixture(spec);
}

// Parallel projection looking along +z from the plane z = eyeZ; with view-up -y the image's x grows
// with world x and its rows with world y, so pixel (i, j) of a suitably sized view sees voxel column (i, j).
View alongZ(double cx, double cy, double eyeZ, double halfHeight, int width, int height) {
  View v;
  v.camera.position = {cx, cy, eyeZ};
  v.camera.focalPoint = {cx, cy, eyeZ + 1.0};
  v.camera.viewUp = {0.0, -1.0, 0.0};
  v.camera.parallel = true;
  v.camera.parallelScale = halfHeight;
  v.width = width;
  v.height = height;
  return v;
}

// Parallel projection looking along +x from the plane x = eyeX (z up).
View alongX(double cy, double cz, double eyeX, double halfHeight, int size) {
  View v;
  v.camera.position = {eyeX, cy, cz};
  v.camera.focalPoint = {eyeX + 1.0, cy, cz};
  v.camera.viewUp = {0.0, 0.0, 1.0};
  v.camera.parallel = true;
  v.camera.parallelScale = halfHeight;
  v.width = v.height = size;
  return v;
}

TransferFunction constantTf(double opacity, std::array<double, 3> rgb) {
  TransferFunction tf;
  tf.color = {{0.0, rgb}};
  tf.opacity = {{0.0, opacity}};
  return tf;
}

Appearance exactAppearance(double dt, double unit) {
  Appearance a;
  a.sampleDistance = dt;
  a.opacityUnitDistance = unit;
  a.terminationThreshold = 1.0;
  return a;
}

// Lattice samples n * dt inside [tEnter, tExit], counted one by one.
int latticeCount(double tEnter, double tExit, double dt) {
  int count = 0;
  for (int n = 0; n * dt <= tExit; ++n)
    if (n * dt >= tEnter) ++count;
  return count;
}

float depthAt(const Image& img, int x, int y) {
  return img.depth[std::size_t(y) * img.width + x];
}

TEST(ReferenceRenderer, ConstantVolumeAlphaFollowsLatticeCount) {
  // Box z in [0, 15], rays from z = -10.25: t in [10.25, 25.25], samples at n * 0.5.
  const volume::Volume vol = fixture("constant", {16, 16, 16}, {{"value", 0.5}});
  const double a = 0.3, dt = 0.5, unit = 2.0;
  const std::array<double, 3> rgb{0.2, 0.6, 1.0};
  const int n = latticeCount(10.25, 10.25 + 15.0, dt);
  ASSERT_EQ(n, 30);
  const double ac = 1.0 - std::pow(1.0 - a, dt / unit);
  const double alpha = 1.0 - std::pow(1.0 - ac, n);
  EXPECT_NEAR(alpha, 1.0 - std::pow(1.0 - a, n * dt / unit), 1e-12);

  const Image img =
      renderReference(vol, constantTf(a, rgb), exactAppearance(dt, unit), alongZ(7.5, 7.5, -10.25, 5, 8, 8));
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) {
      const float* p = img.pixel(x, y);
      EXPECT_NEAR(p[3], alpha, 1e-6) << x << "," << y;
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(p[c], rgb[c] * alpha, 1e-6) << "unshaded colour = rgb * alpha";
      EXPECT_FLOAT_EQ(depthAt(img, x, y), 21 * dt) << "depth = first lattice sample in the box";
    }
}

TEST(ReferenceRenderer, TerminationStopsAtFirstSampleOverThreshold) {
  const volume::Volume vol = fixture("constant", {16, 16, 16}, {{"value", 0.5}});
  const double a = 0.2, dt = 0.5;
  Appearance ap = exactAppearance(dt, 1.0);
  ap.terminationThreshold = 0.5;
  const double ac = render::correctOpacity(a, dt);
  double alpha = 0.0;
  while (alpha < 0.5) alpha += (1.0 - alpha) * ac;  // 30 samples are available, far more than needed
  const Image img = renderReference(vol, constantTf(a, {1, 1, 1}), ap, alongZ(7.5, 7.5, -10.25, 5, 4, 4));
  EXPECT_NEAR(img.pixel(1, 2)[3], alpha, 1e-6);
  EXPECT_GE(img.pixel(1, 2)[3], 0.5f);
}

TEST(ReferenceRenderer, ZeroGradientStaysUnlitAndGradientOpacityUsesIt) {
  const volume::Volume vol = fixture("constant", {16, 16, 16}, {{"value", 0.5}});
  const View view = alongZ(7.5, 7.5, -10.25, 5, 6, 6);
  const TransferFunction tf = constantTf(0.3, {0.2, 0.6, 1.0});
  Appearance plain = exactAppearance(0.5, 1.0), shaded = plain;
  shaded.shading = {true, 0.3, 0.5, 0.4, 12.0};
  EXPECT_TRUE(identical(renderReference(vol, tf, plain, view), renderReference(vol, tf, shaded, view)))
      << "a constant volume has no gradient: every sample is below unshadedGradient() and unlit";

  TransferFunction gradientTf = tf;
  gradientTf.gradientOpacity = {{0.0, 0.0}, {1.0, 1.0}};
  const Image img = renderReference(vol, gradientTf, plain, view);
  for (int y = 0; y < 6; ++y)
    for (int x = 0; x < 6; ++x) {
      EXPECT_EQ(img.pixel(x, y)[3], 0.0f);
      EXPECT_EQ(depthAt(img, x, y), float(kInf)) << "nothing contributed";
    }
}

TEST(ReferenceRenderer, MaximumMinimumAverageOfRamp) {
  // Ramp along x (value x / 15), rays along +x from x = -10: samples at x = 0, 0.5, ..., 15 exactly.
  const volume::Volume vol = fixture("ramp", {16, 16, 16}, {{"axis", 0}});
  TransferFunction tf;
  tf.color = {{0.0, {0.0, 0.2, 0.4}}, {1.0, {1.0, 0.5, 0.25}}};
  tf.opacity = {{0.0, 0.1}, {1.0, 0.8}};
  const View view = alongX(7.5, 7.5, -10.0, 5.0, 6);
  Appearance ap = exactAppearance(0.5, 0.25);  // opacity correction must not apply to projections

  struct Case {
    BlendMode blend;
    double scalar, depth;
  };
  for (const Case& c : {Case{BlendMode::Maximum, 1.0, 25.0}, Case{BlendMode::Minimum, 0.0, 10.0},
                        Case{BlendMode::Average, 0.5, 10.0}}) {
    ap.blend = c.blend;
    const Image img = renderReference(vol, tf, ap, view);
    const double a = tf.evalOpacity(c.scalar);
    const std::array<double, 3> rgb = tf.evalColor(c.scalar);
    for (int y = 0; y < 6; ++y)
      for (int x = 0; x < 6; ++x) {
        const float* p = img.pixel(x, y);
        EXPECT_NEAR(p[3], a, 1e-6) << "blend " << int(c.blend);
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(p[k], rgb[k] * a, 1e-6) << "blend " << int(c.blend);
        EXPECT_FLOAT_EQ(depthAt(img, x, y), c.depth) << "blend " << int(c.blend);
      }
  }
}

TEST(ReferenceRenderer, MaximumTakesFirstOccurrence) {
  const volume::Volume vol = fixture("constant", {8, 8, 8}, {{"value", 0.5}});
  Appearance ap = exactAppearance(0.5, 1.0);
  ap.blend = BlendMode::Maximum;
  const Image img = renderReference(vol, constantTf(0.5, {1, 1, 1}), ap, alongZ(3.5, 3.5, -2.2, 2, 3, 3));
  EXPECT_FLOAT_EQ(depthAt(img, 1, 1), 2.5f) << "every sample ties: the first one (t = 2.5) wins";
}

TEST(ReferenceRenderer, SingleVoxelNearest) {
  // 9^3 zeros with a 1 at (4, 4, 4); pixel centres of a 9x9 view of half height 4.5 sit on voxel columns.
  const volume::Volume vol = fixture("single-voxel", {9, 9, 9});
  ASSERT_EQ(vol.value(4, 4, 4), 1.0);
  TransferFunction tf;
  tf.opacity = {{0.0, 0.0}, {1.0, 0.6}};
  Appearance ap = exactAppearance(0.25, 1.0);
  ap.interpolation = Interpolation::Nearest;
  const double eyeZ = -3.1;
  const Image img = renderReference(vol, tf, ap, alongZ(4, 4, eyeZ, 4.5, 9, 9));

  // Nearest: the samples whose position rounds to z = 4 see the voxel.
  int m = 0;
  double firstT = kInf;
  for (int n = 0; n * 0.25 + eyeZ <= 8.0; ++n) {
    const double z = eyeZ + n * 0.25;
    if (z >= 0.0 && std::floor(z + 0.5) == 4.0) {
      ++m;
      firstT = std::min(firstT, n * 0.25);
    }
  }
  ASSERT_EQ(m, 4);
  const double ac = 1.0 - std::pow(1.0 - 0.6, 0.25);
  for (int y = 0; y < 9; ++y)
    for (int x = 0; x < 9; ++x) {
      const float* p = img.pixel(x, y);
      if (x == 4 && y == 4) {
        EXPECT_NEAR(p[3], 1.0 - std::pow(1.0 - ac, m), 1e-6);
        EXPECT_NEAR(p[0], p[3], 1e-7) << "empty colour function is white";
        EXPECT_FLOAT_EQ(depthAt(img, x, y), firstT);
      } else {
        EXPECT_EQ(p[3], 0.0f) << x << "," << y;
        EXPECT_EQ(depthAt(img, x, y), float(kInf)) << x << "," << y;
      }
    }
}

TEST(ReferenceRenderer, OneVoxelVolumeIsAPoint) {
  // dims 1x1x1: the box is the point (0, 0, 0); only a ray through it, with a lattice sample on it, sees it.
  const volume::Volume vol = fixture("constant", {1, 1, 1}, {{"value", 0.5}});
  const TransferFunction tf = constantTf(0.4, {0.5, 0.25, 1.0});
  const double ac = render::correctOpacity(0.4, 0.5);
  for (Interpolation interp : {Interpolation::Nearest, Interpolation::Linear}) {
    Appearance ap = exactAppearance(0.5, 1.0);
    ap.interpolation = interp;
    const Image one = renderReference(vol, tf, ap, alongZ(0, 0, -2.0, 1.0, 1, 1));
    EXPECT_NEAR(one.pixel(0, 0)[3], ac, 1e-7) << "one sample at t = 2";
    EXPECT_NEAR(one.pixel(0, 0)[1], 0.25 * ac, 1e-7);
    EXPECT_FLOAT_EQ(one.depth[0], 2.0f);

    const Image three = renderReference(vol, tf, ap, alongZ(0, 0, -2.0, 1.0, 3, 3));
    for (int y = 0; y < 3; ++y)
      for (int x = 0; x < 3; ++x)
        if (x != 1 || y != 1) {
          EXPECT_EQ(three.pixel(x, y)[3], 0.0f) << "rays beside the point miss it";
        }
    EXPECT_NEAR(three.pixel(1, 1)[3], ac, 1e-7);
  }
}

TEST(ReferenceRenderer, RaysOutsideTheBoxAreEmpty) {
  const volume::Volume vol = fixture("constant", {16, 16, 16}, {{"value", 0.5}});
  const TransferFunction tf = constantTf(0.3, {1, 1, 1});
  const Appearance ap = exactAppearance(0.5, 1.0);
  // Half height 16: the view spans [-8.5, 23.5] in x and y around the box [0, 15].
  const View view = alongZ(7.5, 7.5, -10.25, 16.0, 32, 32);
  const Image img = renderReference(vol, tf, ap, view);
  const render::RayGenerator rays(view.camera, view.width, view.height);
  int inside = 0, outside = 0;
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) {
      const dvec3 o = rays.ray(x + 0.5, y + 0.5).origin;
      const bool in = o.x > 0.0 && o.x < 15.0 && o.y > 0.0 && o.y < 15.0;
      const bool out = o.x < 0.0 || o.x > 15.0 || o.y < 0.0 || o.y > 15.0;
      if (in) {
        ++inside;
        EXPECT_GT(img.pixel(x, y)[3], 0.0f);
      }
      if (out) {
        ++outside;
        for (int c = 0; c < 4; ++c) EXPECT_EQ(img.pixel(x, y)[c], 0.0f);
        EXPECT_EQ(depthAt(img, x, y), float(kInf));
      }
    }
  EXPECT_GT(inside, 100);
  EXPECT_GT(outside, 500);

  // Looking away from the volume (parallel rays start on the eye plane, nothing behind it counts).
  View away = view;
  away.camera.focalPoint = {7.5, 7.5, -20.0};
  const Image none = renderReference(vol, tf, ap, away);
  EXPECT_EQ(differingPixels(none, Image(32, 32)), 0u);
  for (float d : none.depth) EXPECT_EQ(d, float(kInf));

  // A crop box beside the volume leaves nothing to sample.
  View cropped = view;
  cropped.crop = {true, {20.0, 0.0, 0.0}, {30.0, 15.0, 15.0}};
  EXPECT_EQ(differingPixels(renderReference(vol, tf, ap, cropped), Image(32, 32)), 0u);
}

TEST(ReferenceRenderer, CropBoxHalvesThePath) {
  // Box z in [0, 16]; cropped to [0, 8]. Rays from z = -10.25: 32 samples, 16 when cropped.
  const volume::Volume vol = fixture("constant", {17, 17, 17}, {{"value", 0.5}});
  const double a = 0.15, dt = 0.5;
  const TransferFunction tf = constantTf(a, {1.0, 0.5, 0.0});
  const Appearance ap = exactAppearance(dt, 1.0);
  View view = alongZ(8.0, 8.0, -10.25, 4.0, 8, 8);
  const int full = latticeCount(10.25, 10.25 + 16.0, dt), half = latticeCount(10.25, 10.25 + 8.0, dt);
  ASSERT_EQ(full, 32);
  ASSERT_EQ(half, 16);
  const double ac = render::correctOpacity(a, dt);
  const Image whole = renderReference(vol, tf, ap, view);
  view.crop = {true, {0.0, 0.0, 0.0}, {16.0, 16.0, 8.0}};
  const Image cropped = renderReference(vol, tf, ap, view);
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) {
      EXPECT_NEAR(whole.pixel(x, y)[3], 1.0 - std::pow(1.0 - ac, full), 1e-6);
      EXPECT_NEAR(cropped.pixel(x, y)[3], 1.0 - std::pow(1.0 - ac, half), 1e-6);
      EXPECT_NEAR(1.0 - whole.pixel(x, y)[3], std::pow(1.0 - cropped.pixel(x, y)[3], 2), 1e-6);
      EXPECT_FLOAT_EQ(depthAt(cropped, x, y), depthAt(whole, x, y)) << "same entry, earlier exit";
    }

  // Cropping x to [0, 8] empties the right half of the image (x grows with world x in this view).
  view.crop = {true, {0.0, 0.0, 0.0}, {7.9, 16.0, 16.0}};
  const Image left = renderReference(vol, tf, ap, view);
  for (int y = 0; y < 8; ++y) {
    EXPECT_GT(left.pixel(0, y)[3], 0.0f);
    EXPECT_EQ(left.pixel(7, y)[3], 0.0f);
  }
}

// A ramp along k in a volume rotated about y: its world gradient lies along the volume's k axis
// everywhere (zero across it), so every sample of a ray has the same normal.
volume::Volume tiltedRampPlane() {
  volume::FixtureSpec spec;
  spec.name = "ramp";
  spec.dims = {12, 10, 14};
  spec.type = volume::VoxelType::Float32;
  spec.spacing = {0.8, 1.1, 1.7};
  spec.params = {{"axis", 2}};
  volume::Volume vol = volume::makeFixture(spec);
  const double angle = 0.5;
  vol.geometry().direction = glm::dmat3(dvec3(std::cos(angle), 0, -std::sin(angle)), dvec3(0, 1, 0),
                                        dvec3(std::sin(angle), 0, std::cos(angle)));
  return vol;
}

TEST(ReferenceRenderer, ShadingOfATiltedRampPlane) {
  // A ramp along k has the world gradient along the volume's k axis everywhere (zero across it), so every
  // sample of a ray has the same normal: colour / alpha is the shaded colour exactly. The headlight is
  // directional (from the focal point to the camera), the viewer along each ray (its halfway vector
  // differs per pixel), and two-sided lighting turns the normal towards the viewer.
  volume::Volume vol = tiltedRampPlane();
  const dvec3 kAxis = vol.geometry().direction[2];

  const TransferFunction tf = constantTf(0.2, {0.5, 0.4, 0.3});
  Appearance ap = exactAppearance(0.7, 1.0);
  ap.shading = {true, 0.1, 0.6, 0.3, 8.0};
  View view;
  view.width = view.height = 24;
  view.camera.focalPoint = vol.geometry().centre();
  view.camera.position = view.camera.focalPoint + dvec3(3.0, -4.0, -40.0);
  view.camera.viewAngle = 30.0;
  const Image img = renderReference(vol, tf, ap, view);
  const render::RayGenerator rays(view.camera, view.width, view.height);
  int lit = 0;
  for (int y = 0; y < 24; ++y)
    for (int x = 0; x < 24; ++x) {
      const float* p = img.pixel(x, y);
      if (p[3] < 1e-3f) continue;
      ++lit;
      const dvec3 v = -rays.ray(x + 0.5, y + 0.5).direction;
      const dvec3 l = glm::normalize(view.camera.position - view.camera.focalPoint);
      const dvec3 n = glm::dot(kAxis, v) > 0.0 ? kAxis : -kAxis;
      const double nDotL = glm::dot(n, l), nDotH = glm::dot(n, glm::normalize(l + v));
      ASSERT_GT(nDotL, 0.0);
      const double rgb[3] = {0.5, 0.4, 0.3};
      for (int c = 0; c < 3; ++c) {
        const double expected = rgb[c] * (0.1 + 0.6 * nDotL) + 0.3 * std::pow(nDotH, 8.0);
        EXPECT_NEAR(p[c] / p[3], expected, 2e-5) << x << "," << y;
      }
    }
  EXPECT_GT(lit, 100);
}

TEST(ReferenceRenderer, ColouredLightsOneSidedOnATiltedRampPlane) {
  // The ramp plane of the test above under a tinted ambient light and two coloured directional lights,
  // lit from one side: the normal is the outward one (-k, against the gradient) whichever way the
  // viewer looks, a light behind it adds nothing, and each channel takes its own colours.
  volume::Volume vol = tiltedRampPlane();
  const dvec3 outward = -vol.geometry().direction[2];
  const TransferFunction tf = constantTf(0.2, {0.5, 0.4, 0.3});
  Appearance ap = exactAppearance(0.7, 1.0);
  ap.shading = {true, 0.2, 0.6, 0.3, 8.0};
  View view;
  view.width = view.height = 24;
  view.camera.focalPoint = vol.geometry().centre();
  view.camera.position = view.camera.focalPoint + dvec3(3.0, -4.0, -40.0);
  view.camera.parallel = true;
  view.camera.parallelScale = 12.0;
  render::Light front, behind;
  front.kind = behind.kind = render::LightKind::Directional;
  front.direction = glm::normalize(outward + dvec3(0.2, 0.3, 0.0));
  front.diffuse = {0.2, 0.5, 1.0};
  front.specular = {1.0, 0.0, 0.5};
  behind.direction = -outward;
  behind.diffuse = behind.specular = dvec3(1.0);
  view.lighting.lights = {front, behind};
  view.lighting.ambient = {0.5, 1.0, 0.25};
  view.lighting.twoSided = false;
  const Image img = renderReference(vol, tf, ap, view);
  const dvec3 v = -view.camera.forward();
  const double nDotL = glm::dot(outward, front.direction);
  const double nDotH = glm::dot(outward, glm::normalize(front.direction + v));
  ASSERT_GT(nDotL, 0.0);
  int lit = 0;
  for (int y = 0; y < 24; ++y)
    for (int x = 0; x < 24; ++x) {
      const float* p = img.pixel(x, y);
      if (p[3] < 1e-3f) continue;
      ++lit;
      const double rgb[3] = {0.5, 0.4, 0.3};
      for (int c = 0; c < 3; ++c) {
        const double expected = rgb[c] * (0.2 * view.lighting.ambient[c] + 0.6 * front.diffuse[c] * nDotL) +
                                0.3 * front.specular[c] * std::pow(nDotH, 8.0);
        EXPECT_NEAR(p[c] / p[3], expected, 2e-5) << x << "," << y << " channel " << c;
      }
    }
  EXPECT_GT(lit, 100);
}

TEST(ReferenceRenderer, GradientOpacityUsesWorldGradientMagnitude) {
  // Ramp along i, stored values i / (n - 1): the index gradient is 1 / (n - 1) inside the volume, the world
  // gradient that over spacing.x whatever the rotation. A gradient-opacity ramp reaching 1 at twice that
  // halves the opacity, exactly like halving the scalar opacity.
  volume::FixtureSpec spec;
  spec.name = "ramp";
  spec.dims = {12, 12, 12};
  spec.type = volume::VoxelType::Float32;
  spec.spacing = {2.0, 1.0, 1.5};
  spec.params = {{"axis", 0}};
  volume::Volume vol = volume::makeFixture(spec);
  const double angle = 0.4;  // rotated about z: the k axis stays the world z axis
  vol.geometry().direction = glm::dmat3(dvec3(std::cos(angle), std::sin(angle), 0),
                                        dvec3(-std::sin(angle), std::cos(angle), 0), dvec3(0, 0, 1));
  const double g = (1.0 / 11.0) / 2.0;

  TransferFunction withGradient = constantTf(0.4, {1, 1, 1}), halved = constantTf(0.2, {1, 1, 1});
  withGradient.gradientOpacity = {{0.0, 0.0}, {2.0 * g, 1.0}};
  const Appearance ap = exactAppearance(0.5, 1.0);
  const dvec3 c = vol.geometry().centre();
  const View view = alongZ(c.x, c.y, -10.25, 8.0, 20, 20);
  const Image a = renderReference(vol, withGradient, ap, view), b = renderReference(vol, halved, ap, view);
  const render::RayGenerator rays(view.camera, view.width, view.height);
  int interior = 0;
  for (int y = 0; y < 20; ++y)
    for (int x = 0; x < 20; ++x) {
      const dvec3 idx = vol.geometry().worldToIndex(rays.ray(x + 0.5, y + 0.5).origin);
      // Cells whose 8 corners all have interior (two-sided) differences.
      if (idx.x < 1.0 || idx.x > 9.0 || idx.y < 0.0 || idx.y > 11.0) continue;
      ++interior;
      EXPECT_GT(b.pixel(x, y)[3], 0.0f);
      EXPECT_NEAR(a.pixel(x, y)[3], b.pixel(x, y)[3], 1e-6) << x << "," << y;
    }
  EXPECT_GT(interior, 50);
}

TEST(ReferenceRenderer, GradientAtBordersIsHalfTheOneSidedDifference) {
  // Ramp v(i) = i / 11: grid-point gradient G = 1/11 inside, (v1 - v0) / 2 = 1/22 on the border layers;
  // at x between grid points the trilinear blend of G. Rays along z at x = 0, 0.5, ..., 11 see a
  // constant gradient, and a gradient-opacity ramp reaching 1 at 1/11 turns it into a factor 11 G(x).
  const volume::Volume vol = fixture("ramp", {12, 12, 12}, {{"axis", 0}});
  TransferFunction tf = constantTf(0.5, {1, 1, 1});
  tf.gradientOpacity = {{0.0, 0.0}, {1.0 / 11.0, 1.0}};
  const double dt = 0.5;
  const Appearance ap = exactAppearance(dt, 1.0);
  const Image img = renderReference(vol, tf, ap, alongZ(5.75, 5.75, -10.25, 6.0, 24, 24));
  const int n = latticeCount(10.25, 10.25 + 11.0, dt);
  auto grid = [](int i) { return i == 0 || i == 11 ? 1.0 / 22.0 : 1.0 / 11.0; };
  for (int px = 0; px < 24; ++px) {
    const double x = 0.5 * px;
    if (x > 11.0) {
      EXPECT_EQ(img.pixel(px, 3)[3], 0.0f) << "outside the box";
      continue;
    }
    const int b = std::min(int(std::floor(x)), 10);
    const double w = x - b, g = (1.0 - w) * grid(b) + w * grid(b + 1);
    const double ac = render::correctOpacity(0.5 * g * 11.0, dt);
    EXPECT_NEAR(img.pixel(px, 3)[3], 1.0 - std::pow(1.0 - ac, n), 1e-6) << "x = " << x;
  }
  EXPECT_NEAR(img.pixel(0, 3)[3], 1.0 - std::pow(1.0 - render::correctOpacity(0.25, dt), n), 1e-6);
}

TEST(ReferenceRenderer, NonFiniteVoxelsReadAsTheFiniteRange) {
  volume::Volume vol = fixture("constant", {9, 9, 9}, {{"value", 0.5}});
  const float inf = std::numeric_limits<float>::infinity();
  vol.setValue(0, 0, 0, 0.0);
  vol.setValue(8, 8, 8, 1.0);
  vol.setValue(2, 2, 4, std::numeric_limits<double>::quiet_NaN());
  vol.setValue(6, 6, 4, inf);
  vol.setValue(2, 6, 4, -inf);
  vol.updateRange();
  ASSERT_EQ(vol.minValue(), 0.0);
  ASSERT_EQ(vol.maxValue(), 1.0);
  TransferFunction tf;
  tf.color = {{0.0, {0.0, 0.0, 0.0}}, {1.0, {1.0, 1.0, 1.0}}};  // red = the scalar
  tf.opacity = {{0.0, 1.0}};
  Appearance ap = exactAppearance(0.5, 1.0);
  ap.interpolation = Interpolation::Nearest;
  const View view = alongZ(4, 4, -3.1, 4.5, 9, 9);
  ap.blend = BlendMode::Maximum;
  const Image mip = renderReference(vol, tf, ap, view);
  EXPECT_FLOAT_EQ(mip.pixel(6, 6)[0], 1.0f) << "+Inf reads as the maximum";
  EXPECT_FLOAT_EQ(mip.pixel(2, 2)[0], 0.5f) << "NaN reads as the minimum, not above 0.5";
  EXPECT_FLOAT_EQ(mip.pixel(2, 6)[0], 0.5f);
  ap.blend = BlendMode::Minimum;
  const Image minip = renderReference(vol, tf, ap, view);
  EXPECT_FLOAT_EQ(minip.pixel(2, 2)[0], 0.0f);
  EXPECT_FLOAT_EQ(minip.pixel(2, 6)[0], 0.0f) << "-Inf reads as the minimum";
  EXPECT_FLOAT_EQ(minip.pixel(6, 6)[0], 0.5f);

  // Linear, shaded: no NaN may leak into the image.
  ap.blend = BlendMode::Composite;
  ap.interpolation = Interpolation::Linear;
  ap.shading.enabled = true;
  tf.opacity = {{0.0, 0.05}};
  View persp;
  persp.width = persp.height = 16;
  persp.camera.focalPoint = {4, 4, 4};
  persp.camera.position = {10, 12, -20};
  for (float v : renderReference(vol, tf, ap, persp).rgba) EXPECT_TRUE(std::isfinite(v));
}

TEST(ReferenceRenderer, ImageDoesNotDependOnThreadCount) {
  const volume::Volume vol = fixture("sphere", {24, 20, 28}, {}, volume::VoxelType::UInt8);
  TransferFunction tf;
  tf.color = {{0.0, {1.0, 0.5, 0.2}}, {255.0, {0.9, 0.9, 1.0}}};
  tf.opacity = {{0.0, 0.0}, {60.0, 0.0}, {255.0, 0.6}};
  Appearance ap;
  ap.sampleDistance = 0.4;
  ap.shading.enabled = true;
  View view;
  view.width = 33;
  view.height = 17;
  view.camera.focalPoint = vol.geometry().centre();
  view.camera.position = view.camera.focalPoint + dvec3(20.0, -30.0, 15.0);
  view.camera.viewUp = {0.0, 0.0, 1.0};
  const Image one = renderReference(vol, tf, ap, view, 1);
  EXPECT_GT(one.pixel(16, 8)[3], 0.5f) << "the sphere is in the middle of the view";
  EXPECT_TRUE(identical(one, renderReference(vol, tf, ap, view, 3)));
  EXPECT_TRUE(identical(one, renderReference(vol, tf, ap, view, 0)));
  EXPECT_TRUE(identical(one, renderReference(vol, tf, ap, view, 64)));
}

TEST(ReferenceRenderer, RejectsWhatItCannotRender) {
  const volume::Volume vol = fixture("constant", {4, 4, 4});
  const TransferFunction tf = constantTf(0.5, {1, 1, 1});
  const View view = alongZ(1.5, 1.5, -5, 2, 4, 4);
  EXPECT_THROW(renderReference(volume::Volume(), tf, Appearance(), view), util::Error);
  Appearance bad;
  bad.sampleDistance = 0.0;
  EXPECT_THROW(renderReference(vol, tf, bad, view), util::Error);
  View noSize = view;
  noSize.width = 0;
  EXPECT_THROW(renderReference(vol, tf, Appearance(), noSize), util::Error);
  TransferFunction unsorted = tf;
  unsorted.opacity = {{1.0, 0.5}, {0.0, 0.5}};
  EXPECT_THROW(renderReference(vol, unsorted, Appearance(), view), util::Error);
  EXPECT_THROW(renderReference(vol, tf, Appearance(), view, -1), util::Error);
}

}  // namespace
}  // namespace tessera::reference
