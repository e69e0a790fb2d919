// SPDX-License-Identifier: MIT
#pragma once
// tessera::render - what the kernels read and write besides the volume: a ray's state between brick
// visits (RayState, RayLight), the frame's flat view (KernelParams, filled once per frame by
// RaycasterFrame.cpp), a unit of traversal work (BrickVisit) and a worker's own state (WorkerState). The
// kernels themselves: RayKernel.h (scalar) and PacketKernel.cpp (packets).
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include <glm/glm.hpp>

#include "core/render/CellCache.h"
#include "core/render/Components.h"
#include "core/render/FrameStats.h"
#include "core/render/GradientCache.h"
#include "core/render/GradientGrid.h"
#include "core/render/RenderSettings.h"
#include "core/transfer/TransferTable.h"
#include "core/volume/BrickLayout.h"
#include "core/volume/MinMaxOctree.h"
#include "core/volume/ValueBins.h"

namespace tessera::render {

// One ray's state between brick visits: one cache line, so taking a ray into a brick visit (and
// writing it back) touches one line. Sample indices n are relative to the ray's first lattice sample:
// sample n sits at t = (lattice + n) * dt, lattice = first + j (RenderContract.h: the first lattice
// index plus the ray's lattice offset, exact in a double); a ray takes at most kMaxSamplesPerRay
// samples, so they fit 32 bits. The directions shading reads are kept apart (RayLight).
struct alignas(64) RayState {
  // The running result of MIP / MinIP (extreme, count), the averages and additive (sum, count).
  struct Extremes {
    float extreme;
    std::int32_t count;
    double sum;
  };
  glm::vec3 origin{0.0f};   // index-space position of sample 0
  glm::vec3 step{0.0f};     // index-space offset between consecutive samples
  double lattice = 0.0;     // t of sample n = (lattice + n) * dt
  std::int32_t n = 0, nLast = -1;
  union {
    float rgba[4] = {0, 0, 0, 0};  // composite: premultiplied colour and opacity
    Extremes acc;                  // every other blend mode (all zero bits to start: 0, 0, 0.0)
  };
  float depth = std::numeric_limits<float>::infinity();
  union {
    float previous = std::numeric_limits<float>::quiet_NaN();  // isosurface: the last sample's scalar (NaN: none yet)
    std::int32_t extremeSample;  // maximum / minimum: the extreme's sample n (the scalar kernel's colour components)
  };
};
static_assert(sizeof(RayState) == 64, "a ray's state is one cache line");

// What shading reads of a ray, apart from its state: world-space unit vectors towards the eye (V) and
// the halfway vector of the first light when it is directional (RenderContract.h: the light model).
struct RayLight {
  glm::vec3 view{0.0f};
  glm::vec3 half{0.0f};
};

// A light as the kernels read it: world space, colours already scaled by the material's diffuse and
// specular coefficients (View::lighting, Shading).
struct KernelLight {
  glm::vec3 direction{0.0f};  // towards the light (directional) or along the spot's axis (positional)
  glm::vec3 position{0.0f};
  glm::vec3 diffuse{0.0f};   // kd * colour
  glm::vec3 specular{0.0f};  // ks * colour
  glm::vec3 attenuation{1.0f, 0.0f, 0.0f};
  float cosCone = -1.0f, exponent = 1.0f;
  bool positional = false, spot = false;
};

// Per-frame flat view the kernels read.
struct KernelParams {
  const void* data = nullptr;
  const volume::BrickLayout* layout = nullptr;
  glm::vec3 maxPosition{0.0f};  // dims - 1
  glm::ivec3 cellMax{0};        // max(dims - 2, 0): largest cell base
  int shift = 0, mask = 0, brickSize = 0;
  std::size_t brickVoxels = 0;

  const transfer::TransferTable* table = nullptr;
  volume::ValueBins bins;
  float stepOverUnit = 1.0f;
  double sampleDistance = 1.0;

  bool shading = false, gradientOpacity = false;
  glm::vec3 ambient{0.0f};               // ka * the ambient light
  const KernelLight* lights = nullptr;   // View::lighting's lights
  int lightCount = 0;
  bool oneGreyLight = false;  // one directional light, its colours and the ambient light grey
  bool twoSided = true;
  glm::mat3 indexToWorld{1.0f};  // positional lights: a sample's world position, indexToWorld * p + worldOrigin
  glm::vec3 worldOrigin{0.0f};
  const float* specularPow = nullptr;  // x^power at 1024 + 1 points over [0, 1]
  glm::mat3 gradientToWorld{1.0f};     // inverse transpose of the index-to-world matrix
  float unshadedGradient2 = 0.0f;

  float terminationThreshold = 2.0f;  // > 1: never
  bool cellCache = false, gradientCache = false, brickSkipping = false;
  bool nearest =
      false;  // nearest-neighbour reconstruction (the packet kernels; the scalar one is a template)
  BlendMode blend = BlendMode::Composite;
  float rangeLow = 0.0f, rangeHigh = 0.0f;  // the volume's value range (normalisedScalar)
  float averageLow = -std::numeric_limits<float>::infinity(), averageHigh = std::numeric_limits<float>::infinity();
  const float* isoValues = nullptr;  // isosurface: the values with non-zero opacity, ascending
  int isoCount = 0;
  // Colour from components (Components.h; the scalar kernel only): the components' bricks (the
  // layout of `data`), MappedComponent's colour table over component 0's bins, DirectRgb's channel maps.
  ComponentMode componentMode = ComponentMode::Single;
  const void* colourData[3] = {nullptr, nullptr, nullptr};
  const transfer::TransferTable* colourTable = nullptr;
  volume::ValueBins colourBins;
  float rgbScale[3] = {0.0f, 0.0f, 0.0f}, rgbOffset[3] = {0.0f, 0.0f, 0.0f};
  // Independent components (Components.h; the scalar kernel only): components 1, 2, ... as views of
  // their own (voxels, table, bins, range; otherwise this frame's), and every component's weight.
  const KernelParams* independent = nullptr;
  int gradientSlot = 0;  // which of a worker's gradient caches holds this view's gradients (0: the volume's)
  int independentCount = 0;
  float weights[4] = {1.0f, 1.0f, 1.0f, 1.0f};
  bool anyGradientOpacity = false;  // some independent component uses gradient opacity
  const std::uint8_t* maskData = nullptr;  // a binary Components::mask as 0 / 1 bytes bricked like `data`
  // A label map (composite; scalar kernel): labels bricked like `data`, each label's table (null: none)
  // over the volume's bins, and the blend factor.
  const std::uint16_t* labelData = nullptr;
  const transfer::TransferTable* const* labelTables = nullptr;
  int labelCount = 0;
  float labelBlend = 1.0f;
  bool cropRegions = false;  // cropping by regions other than the sub-volume: a test per sample
  std::uint32_t cropFlags = 0;
  glm::vec3 cropMin{0.0f}, cropMax{0.0f};

  const std::uint8_t* brickClass = nullptr;  // composite: per brick, kBrickTransparent / Mixed / Visible
  const float* brickMin = nullptr;                 // per brick value range (MIP / MinIP skipping)
  const float* brickMax = nullptr;

  const volume::MinMaxOctree* octree = nullptr;  // node skipping inside bricks (with brickSkipping)
  const std::uint8_t* leafClass = nullptr;        // per brick, leafSide^3 leaf classes (BrickClass.h)
  int leafShift = 0;                              // log2 of the octree's leaf size in cells
  int leafSide = 1;                               // leaves per brick axis

  RayState* rays = nullptr;
  const RayLight* rayLights = nullptr;  // per ray, when shading
  CellCache* cells = nullptr;
  // [worker * brickCount + brick]: each worker appends only to its own block of queue headers, so
  // workers never write the same cache line.
  std::vector<std::uint32_t>* queues = nullptr;
  std::size_t brickCount = 0;
  int workers = 1;
};

// One unit of traversal work: the rays of `brick` at positions [begin, end) of its queues taken in
// worker order. A brick whose list has fewer bricks than there are workers is split into several
// visits that run at once (`shared`): they only read the brick's cell invisibility bits (a transparent
// cell is still skipped, just not remembered), so no two workers write the same memory.
struct BrickVisit {
  std::size_t brick = 0;
  std::size_t begin = 0, end = 0;
  bool shared = false;
};

// Aligned so that two workers' counters and caches never share a cache line.
struct alignas(64) WorkerState {
  FrameCounters counters;
  GradientCache gradients;  // the scalar kernel's lazy cache
  GradientCache componentGradients[3];  // the same for independent components 1, 2, 3
  GradientGrid grid;        // the packet kernels' filled grid (PacketKernel.h)
  GradientGrid componentGrids[3];  // the same for independent components 1, 2, 3
};

}  // namespace tessera::render
