// SPDX-License-Identifier: MIT
#pragma once
// What a frame asks for, apart from the volume and the transfer function: the appearance settings
// (shading, interpolation, blend mode, sampling), the camera and image, the crop box, and the engine's
// own options (which accelerations are on, brick size, threads). Plain structs; validate() throws
// util::Error naming the offending field. These are shared by the engine, the reference renderer,
// the scene file and the benchmarks.
#include <glm/glm.hpp>

#include <cstdint>
#include <limits>
#include <string_view>
#include <vector>

#include "core/render/Camera.h"
#include "core/render/Isa.h"

namespace tessera::render {

enum class Interpolation { Nearest, Linear };
// Composite: front-to-back emission-absorption. Maximum / Minimum / Average: the extreme or mean scalar
// along the ray, classified once. The rest follow VTK's GPU mapper (vtkVolumeMapper's blend modes of the
// same names; RenderContract.h states each): Additive, the clamped sum of opacity-weighted normalised
// scalars as a grey level; OpacityWeightedAverage (VTK's AVERAGE_INTENSITY_BLEND), their mean as a grey
// level; Isosurface, the shaded surfaces where the scalar crosses Appearance::isoValues.
enum class BlendMode { Composite, Maximum, Minimum, Average, Additive, OpacityWeightedAverage, Isosurface };
// The name of each blend mode (scene files, benchmark tables), in BlendMode's order.
inline constexpr std::string_view kBlendModeNames[] = {"composite", "maximum",         "minimum",   "average",
                                                       "additive",  "weightedAverage", "isosurface"};

struct Shading {
  bool enabled = false;
  double ambient = 0.1;
  double diffuse = 0.7;
  double specular = 0.2;
  double specularPower = 10.0;

  bool operator==(const Shading&) const = default;
};

// Cropping in voxel index coordinates. The planes min and max split each axis into three parts (below
// min, [min, max], above max) and the volume into 27 regions, numbered x + 3y + 9z by part; `regions`
// holds one bit per region kept (vtkVolumeMapper's cropping region flags: kCropSubVolume keeps the
// middle box, kCropFence, kCropCross and their inversions the others). Samples in the other regions
// are not taken (RenderContract.h: cropKeeps).
inline constexpr std::uint32_t kCropSubVolume = 0x0002000, kCropFence = 0x2ebfeba, kCropInvertedFence = 0x5140145,
                               kCropCross = 0x0417410, kCropInvertedCross = 0x7be8bef, kCropAllRegions = 0x7ffffff;
struct CropBox {
  bool enabled = false;
  glm::dvec3 min{0.0};
  glm::dvec3 max{0.0};
  std::uint32_t regions = kCropSubVolume;
};

struct Appearance {
  Shading shading;
  Interpolation interpolation = Interpolation::Linear;
  BlendMode blend = BlendMode::Composite;
  double sampleDistance = 1.0;       // world units between samples along a ray
  double opacityUnitDistance = 1.0;  // the distance the transfer function's opacities refer to
  // Compositing stops once accumulated opacity reaches this value (1.0: only when saturated, which
  // keeps the image exact). The reference renderer honours the same threshold.
  double terminationThreshold = 0.99;
  // Each ray's samples at a fixed per-pixel offset along it (RenderContract.h: rayJitter), VTK's
  // UseJittering: fine noise instead of the rings a fixed lattice draws on smooth surfaces.
  bool jitter = false;
  // Average and OpacityWeightedAverage count only samples whose scalar lies in [min, max] (VTK's
  // AverageIPScalarRange); the default counts every sample.
  glm::dvec2 averageRange{-std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  // Isosurface: the scalar values whose crossings are drawn (any order; finite).
  std::vector<double> isoValues;

  void validate() const;
  bool operator==(const Appearance&) const = default;
};

// A half-space in world coordinates: samples with dot(normal, x - point) >= 0 are kept (VTK's
// clipping-plane convention: the normal points into the part that stays).
struct ClipPlane {
  glm::dvec3 point{0.0};
  glm::dvec3 normal{0.0, 0.0, 1.0};
};

// The lights, as VTK's vtkLight describes them, in world space (RenderContract.h: the light model).
// Headlight: a directional light from the camera's position towards its focal point (VTK's headlight),
// followed with the camera. Directional: a light infinitely far away in `direction`. Positional: a
// light at `position`, attenuated by 1 / (c + l d + q d^2) with distance d; a spot when coneAngle < 90
// degrees (about the axis `direction` points along, sharpened by cos^exponent), a point light otherwise.
// The colours include the light's intensity.
enum class LightKind { Headlight, Directional, Positional };
inline constexpr std::string_view kLightKindNames[] = {"headlight", "directional", "positional"};
struct Light {
  LightKind kind = LightKind::Headlight;
  glm::dvec3 direction{0.0, 0.0, 1.0};  // Directional: towards the light; Positional: the spot's axis
  glm::dvec3 position{0.0};             // Positional
  glm::dvec3 diffuse{1.0};
  glm::dvec3 specular{1.0};
  glm::dvec3 attenuation{1.0, 0.0, 0.0};  // constant, linear, quadratic (Positional)
  double coneAngle = 90.0;                // degrees (Positional: below 90 a spot)
  double exponent = 1.0;                  // spot fall-off

  bool operator==(const Light&) const = default;
};
struct Lighting {
  static constexpr std::size_t kMaxLights = 16;
  std::vector<Light> lights{Light{}};  // default: the headlight; empty: the ambient term only
  glm::dvec3 ambient{1.0};             // the ambient light's colour, which Shading::ambient scales
  bool twoSided = true;                // normals turned towards the viewer (VTK's two-sided lighting)

  void validate() const;
  bool operator==(const Lighting&) const = default;
};

struct View {
  Camera camera;
  int width = 512;
  int height = 512;
  CropBox crop;
  // Where the volume sits beyond its own geometry (VTK's vtkVolume matrix: user matrix, position,
  // orientation, scale): world = volumeToWorld * geometry's world. Affine and invertible.
  glm::dmat4 volumeToWorld{1.0};
  std::vector<ClipPlane> clipPlanes;
  Lighting lighting;  // what shading (Appearance::shading) lights with
  // Opaque geometry: empty, or width * height ray parameters (rows from the top) beyond which a pixel's
  // ray takes no samples (t_n <= limit); +infinity where nothing is in the way. See RenderContract.h.
  std::vector<float> depthLimit;

  void validate() const;
};

// Engine options. Every acceleration can be switched off on its own; the image must not change beyond
// float rounding when it is (the exactness tests check this).
struct EngineOptions {
  int brickSize = 32;  // power of two, 2..256
  bool entryPoints = true;
  bool cellCache = true;
  bool brickSkipping = true;  // transparent bricks and octree nodes skipped during traversal
  bool gradientCache = true;
  bool earlyTermination = true;
  int threads = 0;    // 0: one per hardware thread
  int subsample = 1;  // render every k-th pixel in x and y, upsample (interactive frames)
  // false: a subsampled frame returns its ceil(w/k) x ceil(h/k) rays as they are (pixel (i, j) is the
  // ray through ((i + 0.5) k, (j + 0.5) k)), for callers that scale the image on the GPU.
  bool upsample = true;
  // Kernel instruction set (Isa.h): auto picks the best the CPU has (or TESSERA_ISA); every path gives
  // the same image bit for bit.
  Isa isa = Isa::Auto;

  void validate() const;
};

}  // namespace tessera::render
