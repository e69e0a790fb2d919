// SPDX-License-Identifier: MIT
// Colour from other components (Components.h; VTK's dependent components): the engine against
// the reference renderer, every acceleration, thread count and ISA request bit-identical, the colour
// really taken from the components, and the errors for components that do not fit.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/render/Components.h"
#include "core/render/Isa.h"
#include "core/render/Raycaster.h"
#include "core/util/Error.h"
#include "core/volume/Fixtures.h"
#include "tests/reference/ImageMetrics.h"
#include "tests/reference/ReferenceRenderer.h"
#include "tests/support/EngineChecks.h"
#include "tests/support/TestScenes.h"

namespace tessera {
namespace {

using render::BlendMode;
using render::Components;
using render::ComponentMode;
using render::Image;

constexpr glm::ivec3 kDims{30, 26, 22};

std::shared_ptr<const volume::Volume> ramp(int axis, volume::VoxelType type) {
  volume::FixtureSpec s;
  s.name = "ramp";
  s.dims = kDims;
  s.type = type;
  s.params["axis"] = axis;
  return std::make_shared<volume::Volume>(volume::makeFixture(s));
}

Components components(ComponentMode mode, volume::VoxelType type) {
  Components c;
  c.mode = mode;
  if (mode == ComponentMode::MappedColour) c.volumes = {ramp(0, type)};
  if (mode == ComponentMode::DirectRgb) c.volumes = {ramp(0, type), ramp(1, type), ramp(2, type)};
  return c;
}

// The shaded sphere shell, with the colour function spanning component 0's range red to blue.
testing::EngineCase shell(volume::VoxelType type) {
  testing::EngineCase c = testing::sphereCase(kDims, glm::dvec3(1.0, 1.1, 1.3), type);
  const double top = volume::fixtureValueScale(type);
  c.tf.color = {{0.0, {1.0, 0.0, 0.0}}, {top, {0.0, 0.2, 1.0}}};
  return c;
}

Image renderWith(const testing::EngineCase& c, const Components& colour, const render::EngineOptions& options) {
  render::Raycaster r(options);
  r.setVolume(c.volume, colour);
  r.setTransferFunction(c.tf);
  return r.render(c.appearance, c.view);
}

struct Mode {
  const char* name;
  BlendMode blend;
  bool shaded;
  render::Interpolation interpolation;
};

const Mode kModes[] = {
    {"composite shaded", BlendMode::Composite, true, render::Interpolation::Linear},
    {"composite unshaded nearest", BlendMode::Composite, false, render::Interpolation::Nearest},
    {"maximum", BlendMode::Maximum, false, render::Interpolation::Linear},
    {"minimum", BlendMode::Minimum, false, render::Interpolation::Linear},
    {"isosurface shaded", BlendMode::Isosurface, true, render::Interpolation::Linear},
};

TEST(DependentComponents, EngineMatchesTheReferenceAndEveryPathIsIdentical) {
  for (volume::VoxelType type : {volume::VoxelType::UInt8, volume::VoxelType::Int16, volume::VoxelType::Float32})
    for (ComponentMode mode : {ComponentMode::MappedColour, ComponentMode::DirectRgb})
      for (const Mode& m : kModes) {
        testing::EngineCase c = shell(type);
        c.appearance.blend = m.blend;
        c.appearance.shading.enabled = m.shaded;
        c.appearance.interpolation = m.interpolation;
        const double top = volume::fixtureValueScale(type);
        if (m.blend == BlendMode::Isosurface) c.appearance.isoValues = {0.3 * top, 0.6 * top};
        if (m.blend == BlendMode::Minimum) c.tf.opacity = {{0.0, 0.8}, {top, 0.2}};  // the minimum is 0 around the shell
        const Components colour = components(mode, type);
        const std::string what = std::string(volume::voxelTypeName(type)) + ", " +
                                 (mode == ComponentMode::DirectRgb ? "RGB" : "mapped") + ", " + m.name;
        const Image fast = renderWith(c, colour, testing::checkOptions(true));
        testing::expectIdentical(fast, renderWith(c, colour, testing::checkOptions(false)), what + ": accelerations off");
        // Every kernel path the machine runs, one thread (composite, MIP and MinIP with linear
        // interpolation have packet forms).
        for (render::Isa isa : render::supportedIsas()) {
          render::EngineOptions one = testing::checkOptions(true);
          one.threads = 1;
          one.isa = isa;
          testing::expectIdentical(fast, renderWith(c, colour, one),
                                   what + ": one thread, " + render::isaName(isa));
        }
        const Image ref = reference::renderReference(*c.volume, colour, c.tf, c.appearance, c.view);
        EXPECT_LT(reference::rmse(fast, ref), 2e-3) << what;
        if (std::getenv("TESSERA_PRINT_ERRORS")) std::printf("%s: rmse %.3g\n", what.c_str(), reference::rmse(fast, ref));
        EXPECT_LT(reference::maxAbs(fast, ref), 0.05) << what;
        // The components' colour, not the function's at the opacity scalar.
        const Image plain = testing::renderEngine(c, testing::checkOptions(true));
        EXPECT_GT(reference::rmse(fast, plain), 0.01) << what << ": the colour components change nothing";
        EXPECT_GT(testing::totalAlpha(fast), 10.0) << what;
      }
}

// Analytic: RGB components that are (255, 0, 0) everywhere draw, unshaded, pure red premultiplied by
// the opacity component's alpha - exactly the opacity of the image without them.
TEST(DependentComponents, ConstantRgbChannelsGiveThatColourTimesTheOpacity) {
  testing::EngineCase c = shell(volume::VoxelType::UInt8);
  c.appearance.shading.enabled = false;
  Components colour;
  colour.mode = ComponentMode::DirectRgb;
  for (double value : {255.0, 0.0, 0.0}) {
    volume::FixtureSpec s;
    s.name = "constant";
    s.dims = kDims;
    s.params["value"] = value / 255.0;
    colour.volumes.push_back(std::make_shared<volume::Volume>(volume::makeFixture(s)));
  }
  const Image red = renderWith(c, colour, testing::checkOptions(true));
  const Image plain = testing::renderEngine(c, testing::checkOptions(true));
  double alpha = 0.0;
  for (int y = 0; y < red.height; ++y)
    for (int x = 0; x < red.width; ++x) {
      const float* p = red.pixel(x, y);
      ASSERT_EQ(p[3], plain.pixel(x, y)[3]) << x << "," << y;
      ASSERT_EQ(p[1], 0.0f);
      ASSERT_EQ(p[2], 0.0f);
      ASSERT_NEAR(p[0], p[3], 1e-6);
      alpha += p[3];
    }
  EXPECT_GT(alpha, 10.0);
}

TEST(DependentComponents, AnotherVolumeDropsThemAndBadOnesAreRefused) {
  testing::EngineCase c = shell(volume::VoxelType::UInt8);
  render::Raycaster r(testing::checkOptions(true));
  r.setVolume(c.volume);
  r.setTransferFunction(c.tf);
  const Image plain = r.render(c.appearance, c.view);
  r.setVolume(c.volume, components(ComponentMode::DirectRgb, volume::VoxelType::UInt8));
  const Image coloured = r.render(c.appearance, c.view);
  EXPECT_GT(reference::rmse(coloured, plain), 0.01);
  EXPECT_EQ(r.lastStats().isa, render::isaName(render::supportedIsas().back()));  // the packet form ran
  // A component of another type, other dims, or the wrong count: refused, the previous volume kept whole.
  Components wrongType = components(ComponentMode::MappedColour, volume::VoxelType::Int16);
  Components wrongCount = components(ComponentMode::DirectRgb, volume::VoxelType::UInt8);
  wrongCount.volumes.pop_back();
  Components wrongDims;
  wrongDims.mode = ComponentMode::MappedColour;
  wrongDims.volumes = {testing::fixture("ramp", kDims + 1, volume::VoxelType::UInt8)};
  for (const Components* bad : {&wrongType, &wrongCount, &wrongDims}) {
    try {
      r.setVolume(c.volume, *bad);
      ADD_FAILURE() << "accepted";
    } catch (const util::Error& e) {
      EXPECT_NE(std::string(e.what()).find("components"), std::string::npos) << e.what();
    }
  }
  testing::expectIdentical(r.render(c.appearance, c.view), coloured, "after refused components");
  // A cancelled build keeps the volume and its components.
  EXPECT_THROW(r.setVolume(c.volume, components(ComponentMode::MappedColour, volume::VoxelType::UInt8),
                           [](double p) { return p < 0.6; }),
               util::Error);
  testing::expectIdentical(r.render(c.appearance, c.view), coloured, "after a cancelled build");
  // Another setVolume: the transfer function's colour again.
  r.setVolume(std::make_shared<volume::Volume>(*c.volume));
  testing::expectIdentical(r.render(c.appearance, c.view), plain, "after a new volume");
  r.setVolume(c.volume, components(ComponentMode::DirectRgb, volume::VoxelType::UInt8));
  r.setVolume(c.volume, Components());
  testing::expectIdentical(r.render(c.appearance, c.view), plain, "after an inactive source");
}

TEST(DependentComponents, ABrickSizeChangeRebricksThem) {
  testing::EngineCase c = shell(volume::VoxelType::UInt8);
  const Components colour = components(ComponentMode::MappedColour, volume::VoxelType::UInt8);
  const Image eight = renderWith(c, colour, testing::checkOptions(true));
  render::Raycaster r(testing::checkOptions(true));
  r.setVolume(c.volume, colour);
  r.setTransferFunction(c.tf);
  render::EngineOptions o = testing::checkOptions(true);
  o.brickSize = 16;
  r.setOptions(o);
  testing::expectIdentical(r.render(c.appearance, c.view), eight, "16-voxel bricks");
}

// ---- Masks

// A mask of the case's dims whose voxel (i, j, k) holds inside(i, j, k) (any voxel type).
template <typename F>
std::shared_ptr<volume::Volume> maskOf(volume::VoxelType type, F inside) {
  volume::Geometry g;
  g.dims = kDims;
  auto m = std::make_shared<volume::Volume>(type, g);
  for (int k = 0; k < kDims.z; ++k)
    for (int j = 0; j < kDims.y; ++j)
      for (int i = 0; i < kDims.x; ++i) m->setValue(i, j, k, inside(i, j, k));
  m->updateRange();
  return m;
}

TEST(Mask, EngineMatchesTheReferenceInEveryBlendMode) {
  // Masks of two types over volumes of 1-, 2- and 4-byte voxels (the packet kernels address the mask
  // through the volume's neighbour steps).
  using VT = volume::VoxelType;
  for (const auto& [maskType, type] : {std::pair{VT::UInt8, VT::UInt8}, std::pair{VT::Float32, VT::Int16},
                                       std::pair{VT::UInt8, VT::Float32}}) {
    // Inside: x < 14 and not on a slanted band; float masks mark some outside voxels NaN or negative.
    const auto mask = maskOf(maskType, [&](int i, int j, int k) {
      if (i >= 14 || (j + k) % 9 == 0) return maskType == volume::VoxelType::Float32 && i % 2 ? std::nan("") : 0.0;
      return maskType == volume::VoxelType::Float32 && j % 3 == 0 ? 0.25 : 200.0;
    });
    Components components;
    components.mask = mask;
    for (int b = 0; b <= int(BlendMode::Isosurface); ++b) {
      testing::EngineCase c = shell(type);
      const double top = volume::fixtureValueScale(type);
      c.appearance.blend = BlendMode(b);
      if (c.appearance.blend == BlendMode::Isosurface) c.appearance.isoValues = {0.3 * top, 0.6 * top};
      if (c.appearance.blend == BlendMode::Minimum) c.tf.opacity = {{0.0, 0.8}, {top, 0.2}};
      const std::string what = std::string(volume::voxelTypeName(maskType)) + " mask on " +
                               std::string(volume::voxelTypeName(type)) + ", blend " + std::to_string(b);
      const Image fast = renderWith(c, components, testing::checkOptions(true));
      testing::expectIdentical(fast, renderWith(c, components, testing::checkOptions(false)), what + ": accelerations off");
      for (render::Isa isa : render::supportedIsas()) {  // every kernel path, one thread
        render::EngineOptions one = testing::checkOptions(true);
        one.threads = 1;
        one.isa = isa;
        testing::expectIdentical(fast, renderWith(c, components, one), what + ", " + render::isaName(isa));
      }
      const Image ref = reference::renderReference(*c.volume, components, c.tf, c.appearance, c.view);
      EXPECT_LT(reference::rmse(fast, ref), 2e-3) << what;
      EXPECT_LT(reference::maxAbs(fast, ref), 0.05) << what;
      const Image unmasked = testing::renderEngine(c, testing::checkOptions(true));
      EXPECT_GT(reference::rmse(fast, unmasked), 0.005) << what << ": the mask changes the picture";
      EXPECT_GT(testing::totalAlpha(fast), 5.0) << what;
    }
  }
}

TEST(Mask, AllInsideChangesNothingAndAllOutsideDrawsNothing) {
  testing::EngineCase c = shell(volume::VoxelType::UInt8);
  Components inside;
  inside.mask = maskOf(volume::VoxelType::UInt16, [](int, int, int) { return 1.0; });
  // The unmasked frame runs the packet kernels where the CPU has them: the same bits.
  testing::expectIdentical(renderWith(c, inside, testing::checkOptions(true)),
                           testing::renderEngine(c, testing::checkOptions(true)), "mask everywhere inside");
  Components outside;
  outside.mask = maskOf(volume::VoxelType::Int16, [](int, int, int) { return -3.0; });
  EXPECT_EQ(testing::totalAlpha(renderWith(c, outside, testing::checkOptions(true))), 0.0);
  Components wrongDims;
  wrongDims.mask = testing::fixture("ramp", kDims + 1, volume::VoxelType::UInt8);
  render::Raycaster r(testing::checkOptions(true));
  EXPECT_THROW(r.setVolume(c.volume, wrongDims), util::Error);
}

// ---- Label maps

Image renderLabelled(const testing::EngineCase& c, const Components& components,
                     const std::map<int, transfer::TransferFunction>& labels, double blend,
                     const render::EngineOptions& options) {
  render::Raycaster r(options);
  r.setVolume(c.volume, components);
  r.setTransferFunction(c.tf);
  r.setLabelTransferFunctions(labels, blend);
  return r.render(c.appearance, c.view);
}

TEST(LabelMap, EngineMatchesTheReferenceAndSkipsStayExact) {
  testing::EngineCase base = shell(volume::VoxelType::UInt8);
  const double top = 255.0;
  // Labels by octant-like regions: 0, 1, 2 (no functions of its own), 7; one float mask with
  // fractional and huge values (truncated, clamped).
  Components components;
  components.maskKind = Components::MaskKind::Labels;
  components.mask = maskOf(volume::VoxelType::Float32, [](int i, int j, int k) {
    if (i < 10) return 0.0;
    if (j < 12) return 1.7;
    if (k < 9) return 2.0;
    return (i + j) % 5 == 0 ? 1e9 : 7.2;
  });
  std::map<int, transfer::TransferFunction> labels;
  labels[1].color = {{0.0, {0.0, 1.0, 0.0}}, {top, {0.0, 1.0, 0.5}}};
  labels[1].opacity = {{0.0, 0.0}, {0.1 * top, 0.3}, {top, 0.3}};  // visible where the volume's is not
  labels[7].color = {{0.0, {1.0, 1.0, 0.0}}, {top, {1.0, 0.0, 0.0}}};
  labels[7].opacity = {{0.0, 0.0}, {0.5 * top, 0.0}, {0.8 * top, 0.9}, {top, 0.9}};
  labels[7].gradientOpacity = {{0.0, 0.1}, {0.05 * top, 1.0}};
  labels[65535] = labels[1];  // the clamped huge values
  for (double blend : {1.0, 0.4})
    for (bool shaded : {true, false}) {
      testing::EngineCase c = base;
      c.appearance.shading.enabled = shaded;
      const std::string what = "blend " + std::to_string(blend) + (shaded ? ", shaded" : ", unshaded");
      const Image fast = renderLabelled(c, components, labels, blend, testing::checkOptions(true));
      testing::expectIdentical(fast, renderLabelled(c, components, labels, blend, testing::checkOptions(false)),
                               what + ": accelerations off");
      render::EngineOptions one = testing::checkOptions(true);
      one.threads = 1;
      testing::expectIdentical(fast, renderLabelled(c, components, labels, blend, one), what + ": one thread");
      reference::Functions functions;
      functions.components = {c.tf};
      functions.labels = labels;
      functions.labelBlend = blend;
      const Image ref = reference::renderReference(*c.volume, components, functions, c.appearance, c.view);
      EXPECT_LT(reference::rmse(fast, ref), 2e-3) << what;
      EXPECT_LT(reference::maxAbs(fast, ref), 0.05) << what;
      if (std::getenv("TESSERA_PRINT_ERRORS")) std::printf("label map %s: rmse %.3g\n", what.c_str(), reference::rmse(fast, ref));
      EXPECT_GT(reference::rmse(fast, testing::renderEngine(c, testing::checkOptions(true))), 0.01) << what;
    }
  // Blend factor 0, or a blend mode other than composite: the labels change nothing.
  testing::expectIdentical(renderLabelled(base, components, labels, 0.0, testing::checkOptions(true)),
                           testing::renderEngine(base, testing::checkOptions(true)), "blend factor 0");
  testing::EngineCase mip = base;
  mip.appearance.blend = BlendMode::Maximum;
  testing::expectIdentical(renderLabelled(mip, components, labels, 1.0, testing::checkOptions(true)),
                           testing::renderEngine(mip, testing::checkOptions(true)), "maximum");
  render::Raycaster r(testing::checkOptions(true));
  EXPECT_THROW(r.setLabelTransferFunctions(labels, 1.5), util::Error);
  EXPECT_THROW(r.setLabelTransferFunctions({{0, base.tf}}, 1.0), util::Error);
  Components withColour = components;
  withColour.mode = ComponentMode::MappedColour;
  withColour.volumes = {ramp(0, volume::VoxelType::UInt8)};
  EXPECT_THROW(r.setVolume(base.volume, withColour), util::Error);
}

// ---- Independent components

Components independentComponents(volume::VoxelType type) {
  Components c;
  c.mode = ComponentMode::Independent;
  c.volumes = {ramp(0, type), ramp(2, type), testing::fixture("marschner-lobb", kDims, type)};
  return c;
}

// Component 0 the shell, 1 a translucent x ramp, 2 a z ramp with gradient opacity, 3 Marschner-Lobb.
std::vector<transfer::TransferFunction> independentTFs(volume::VoxelType type) {
  const double top = volume::fixtureValueScale(type);
  std::vector<transfer::TransferFunction> tfs(4, shell(type).tf);
  tfs[1].color = {{0.0, {0.1, 0.9, 0.2}}, {top, {0.9, 0.9, 0.1}}};
  tfs[1].opacity = {{0.0, 0.0}, {0.5 * top, 0.0}, {top, 0.15}};
  tfs[2].color = {{0.0, {0.2, 0.2, 1.0}}, {top, {1.0, 0.2, 1.0}}};
  tfs[2].opacity = {{0.0, 0.05}, {top, 0.1}};
  tfs[2].gradientOpacity = {{0.0, 0.2}, {0.05 * top, 1.0}};
  tfs[3].color = {{0.0, {1.0, 1.0, 1.0}}, {top, {1.0, 0.5, 0.0}}};
  tfs[3].opacity = {{0.0, 0.0}, {0.7 * top, 0.0}, {0.9 * top, 0.6}, {top, 0.6}};
  return tfs;
}

Image renderIndependent(const testing::EngineCase& c, const Components& components,
                        const std::vector<transfer::TransferFunction>& tfs,
                        const std::vector<double>& weights, const render::EngineOptions& options,
                        std::string* ran = nullptr) {
  render::Raycaster r(options);
  r.setVolume(c.volume, components);
  r.setTransferFunctions(tfs, weights);
  Image out = r.render(c.appearance, c.view);
  if (ran) *ran = r.lastStats().isa;
  return out;
}

TEST(IndependentComponents, EngineMatchesTheReferenceAndEveryPathIsIdentical) {
  for (volume::VoxelType type : {volume::VoxelType::UInt8, volume::VoxelType::Int16, volume::VoxelType::Float32})
    for (const Mode& m : {kModes[0], kModes[1]}) {
      testing::EngineCase c = shell(type);
      c.appearance.shading.enabled = m.shaded;
      c.appearance.interpolation = m.interpolation;
      const Components components = independentComponents(type);
      const std::vector<transfer::TransferFunction> tfs = independentTFs(type);
      const std::vector<double> weights = {1.0, 0.7, 1.5, 0.5};  // VTK's weights are not normalised
      const std::string what = std::string(volume::voxelTypeName(type)) + ", " + m.name;
      const Image fast = renderIndependent(c, components, tfs, weights, testing::checkOptions(true));
      testing::expectIdentical(fast, renderIndependent(c, components, tfs, weights, testing::checkOptions(false)),
                               what + ": accelerations off");
      // Every kernel path the machine runs (independent components have a packet form), one thread.
      for (render::Isa isa : render::supportedIsas()) {
        render::EngineOptions one = testing::checkOptions(true);
        one.threads = 1;
        one.isa = isa;
        std::string ran;
        testing::expectIdentical(fast, renderIndependent(c, components, tfs, weights, one, &ran),
                                 what + ": one thread, " + render::isaName(isa));
        if (m.interpolation == render::Interpolation::Linear) EXPECT_EQ(ran, render::isaName(isa)) << what;
      }
      const Image ref = reference::renderReference(*c.volume, components, {tfs, weights}, c.appearance, c.view);
      EXPECT_LT(reference::rmse(fast, ref), 2e-3) << what;
      EXPECT_LT(reference::maxAbs(fast, ref), 0.05) << what;
      if (std::getenv("TESSERA_PRINT_ERRORS")) std::printf("independent %s: rmse %.3g\n", what.c_str(), reference::rmse(fast, ref));
      EXPECT_GT(reference::rmse(fast, testing::renderEngine(c, testing::checkOptions(true))), 0.01) << what;
    }
}

// Weighted 0, a component is not drawn: component 0 alone gives the one-component image (to float
// rounding: the combination divides a^2 by a), and each component alone differs from it.
TEST(IndependentComponents, ZeroWeightsLeaveComponentsOut) {
  testing::EngineCase c = shell(volume::VoxelType::UInt8);
  const Components components = independentComponents(volume::VoxelType::UInt8);
  const std::vector<transfer::TransferFunction> tfs = independentTFs(volume::VoxelType::UInt8);
  const Image first = renderIndependent(c, components, tfs, {1.0, 0.0, 0.0, 0.0}, testing::checkOptions(true));
  const Image single = testing::renderEngine(c, testing::checkOptions(true));
  EXPECT_LT(reference::maxAbs(first, single), 1e-5);
  EXPECT_GT(testing::totalAlpha(first), 10.0);
  const Image nothing = renderIndependent(c, components, tfs, {0.0, 0.0, 0.0, 0.0}, testing::checkOptions(true));
  EXPECT_EQ(testing::totalAlpha(nothing), 0.0);
  // Functions not given are component 0's, weights not given are 1.
  const Image defaults = renderIndependent(c, components, {tfs[0]}, {}, testing::checkOptions(true));
  const Image explicitOnes =
      renderIndependent(c, components, {tfs[0], tfs[0], tfs[0], tfs[0]}, {1, 1, 1, 1}, testing::checkOptions(true));
  testing::expectIdentical(defaults, explicitOnes, "defaults");
}

TEST(IndependentComponents, OtherBlendModesAndBadWeightsAreRefused) {
  testing::EngineCase c = shell(volume::VoxelType::UInt8);
  render::Raycaster r(testing::checkOptions(true));
  r.setVolume(c.volume, independentComponents(volume::VoxelType::UInt8));
  EXPECT_THROW(r.setTransferFunctions({c.tf}, {1.0, -1.0}), util::Error);
  EXPECT_THROW(r.setTransferFunctions({}, {}), util::Error);
  r.setTransferFunctions({c.tf}, {1.0, 0.5});
  c.appearance.blend = BlendMode::Maximum;
  EXPECT_THROW(r.render(c.appearance, c.view), util::Error);
  c.appearance.blend = BlendMode::Composite;
  EXPECT_GT(testing::totalAlpha(r.render(c.appearance, c.view)), 10.0);
  Components five = independentComponents(volume::VoxelType::UInt8);
  five.volumes.push_back(five.volumes[0]);
  EXPECT_THROW(r.setVolume(c.volume, five), util::Error);
}

}  // namespace
}  // namespace tessera
