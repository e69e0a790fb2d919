// SPDX-License-Identifier: MIT
// One frame of the engine (Raycaster::render): kernel choice, ray set-up, entry points, block-wise
// traversal on the workers, the finish pass.
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numeric>

#include "core/render/PacketKernel.h"
#include "core/render/RayKernel.h"
#include "core/render/RaycasterImpl.h"
#include "core/util/Error.h"

namespace tessera::render {

namespace {

// A split brick's visits hold at least this many rays (each visit has its own fixed costs: lanes
// filled and drained, a gradient grid filled).
constexpr std::size_t kMinRaysPerVisit = 256;

template <typename T, bool Linear>
MarchFn selectForBlend(BlendMode mode, bool gradient) {
  switch (mode) {
    case BlendMode::Composite:
      return gradient ? &marchBrick<T, Linear, true, BlendMode::Composite>
                      : &marchBrick<T, Linear, false, BlendMode::Composite>;
    case BlendMode::Maximum: return &marchBrick<T, Linear, false, BlendMode::Maximum>;
    case BlendMode::Minimum: return &marchBrick<T, Linear, false, BlendMode::Minimum>;
    case BlendMode::Average: return &marchBrick<T, Linear, false, BlendMode::Average>;
    case BlendMode::Additive: return &marchBrick<T, Linear, false, BlendMode::Additive>;
    case BlendMode::OpacityWeightedAverage: return &marchBrick<T, Linear, false, BlendMode::OpacityWeightedAverage>;
    case BlendMode::Isosurface:
      return gradient ? &marchBrick<T, Linear, true, BlendMode::Isosurface>
                      : &marchBrick<T, Linear, false, BlendMode::Isosurface>;
  }
  return nullptr;
}

// A double bound as the kernels' float: infinities stay, finite values beyond float's range clamp to it
// (converting them directly would be undefined).
float toFloatRange(double v) {
  if (std::isinf(v)) return v < 0.0 ? -std::numeric_limits<float>::infinity() : std::numeric_limits<float>::infinity();
  const double big = double(std::numeric_limits<float>::max());
  return float(std::clamp(v, -big, big));
}

// The one switch per frame that picks the kernel instantiation.
MarchFn selectKernel(volume::VoxelType type, bool linear, BlendMode mode, bool gradient) {
  return volume::dispatchVoxelType(type, [&](auto t) {
    using T = decltype(t);
    return linear ? selectForBlend<T, true>(mode, gradient) : selectForBlend<T, false>(mode, gradient);
  });
}

}  // namespace

Image Raycaster::Impl::render(const Appearance& ap, const View& view, const AbortCheck& abort) {
  ap.validate();
  view.validate();
  if (!bricked) throw util::Error("<engine>", "render", "no volume set");
  util::Timer total, stage;
  stats = FrameStats();
  stats.threads = pool->size();
  const int k = options.subsample;
  stats.subsample = k;
  if (!classes) classify();
  transfer::TransferTable* table = &classes->table();
  const std::vector<std::uint8_t>& brickClass = classes->brickClasses();
  const double dt = ap.sampleDistance;
  table->setStep(dt / ap.opacityUnitDistance);

  // The volume's own placement: bricks prepared for the same voxels placed elsewhere serve it too.
  const volume::Geometry geo = placedGeometry(volume->geometry(), view.volumeToWorld);
  const volume::BrickLayout& layout = bricked->layout();
  const int rw = (view.width + k - 1) / k, rh = (view.height + k - 1) / k;
  const std::size_t pixels = std::size_t(rw) * rh;
  Image low(rw, rh);

  glm::dvec3 boxLo, boxHi;
  const bool anyBox = samplingBox(geo.dims, view.crop, boxLo, boxHi);
  const bool composite = ap.blend == BlendMode::Composite;
  const bool isosurface = ap.blend == BlendMode::Isosurface;
  const bool independent = components.mode == ComponentMode::Independent;
  if (independent && !composite)
    throw util::Error("<engine>", "blend", "independent components are rendered in composite blend only");
  bool allTransparent = composite && table->fullyTransparent();
  // A label map in composite blend: labels with functions of their own (labelTables).
  const bool labels = composite && labelMap() && !labelClasses.empty();
  if (labels)
    for (const auto& c : labelClasses) allTransparent = allTransparent && c->table().fullyTransparent();
  // Several functions classify the volume (independent components, label functions): traversal reads
  // their brick and leaf classes combined (combineClasses); the cell cache and the entry points are one
  // function's and stay off.
  const bool severalFunctions = independent || labels;
  if (independent) {  // nothing to draw when no component that counts can draw anything
    allTransparent = true;
    for (std::size_t i = 0; i <= componentClasses.size(); ++i) {
      transfer::TransferTable& t = i == 0 ? *table : componentClasses[i - 1]->table();
      t.setStep(dt / ap.opacityUnitDistance);
      allTransparent = allTransparent && (!(weight(i) > 0.0) || t.fullyTransparent());
    }
  }
  // The iso values that can draw anything (non-zero opacity), ascending.
  std::vector<float> isoValues;
  if (isosurface) {
    for (double v : ap.isoValues) isoValues.push_back(float(v));
    std::sort(isoValues.begin(), isoValues.end());
    isoValues.erase(std::unique(isoValues.begin(), isoValues.end()), isoValues.end());
    KernelParams probe;
    probe.table = table;
    probe.bins = bricked->bins();
    isoValues.erase(std::remove_if(isoValues.begin(), isoValues.end(),
                                   [&](float v) { return !(kernel::classify(probe, v, true).a > 0.0f); }),
                    isoValues.end());
  }

  // Flat kernel view.
  KernelParams P;
  P.data = bricked->data<std::uint8_t>();
  P.layout = &layout;
  P.maxPosition = glm::vec3(geo.dims - 1);
  P.cellMax = glm::max(geo.dims - 2, glm::ivec3(0));
  P.shift = layout.shift();
  P.mask = layout.mask();
  P.brickSize = layout.brickSize();
  P.brickVoxels = layout.brickVoxels();
  P.table = table;
  P.bins = bricked->bins();
  P.stepOverUnit = float(dt / ap.opacityUnitDistance);
  P.sampleDistance = dt;
  P.shading = ap.shading.enabled;
  P.gradientOpacity = composite && table->usesGradientOpacity();  // the other modes ignore it (as VTK's GPU mapper)
  P.specularPow = specularTable(ap.shading.specularPower);
  const glm::dmat3 M = geo.indexToWorldMatrix(), Minv = glm::inverse(M);
  P.gradientToWorld = glm::mat3(glm::transpose(Minv));
  P.indexToWorld = glm::mat3(M);
  P.worldOrigin = glm::vec3(geo.origin);
  setLights(P, ap.shading, view);
  const double minSpacing = std::min({geo.spacing.x, geo.spacing.y, geo.spacing.z});
  const double g0 = unshadedGradient(bricked->maxValue() - bricked->minValue(), minSpacing);
  // Never 0 in float (a constant volume's range gives ~1e-72): a zero gradient must stay unlit.
  P.unshadedGradient2 = std::max(float(g0 * g0), std::numeric_limits<float>::min());
  P.terminationThreshold = options.earlyTermination ? float(ap.terminationThreshold) : 2.0f;
  const bool additive = ap.blend == BlendMode::Additive;
  P.cellCache = options.cellCache && (composite || additive) && !severalFunctions;
  P.gradientCache = options.gradientCache;
  P.brickSkipping = options.brickSkipping && ap.blend != BlendMode::Average && ap.blend != BlendMode::OpacityWeightedAverage;
  P.blend = ap.blend;
  P.nearest = ap.interpolation == Interpolation::Nearest;
  P.rangeLow = bricked->minValue();
  P.rangeHigh = bricked->maxValue();
  P.averageLow = toFloatRange(ap.averageRange[0]);
  P.averageHigh = toFloatRange(ap.averageRange[1]);
  P.isoValues = isoValues.data();
  P.isoCount = int(isoValues.size());
  P.cropRegions = cropByRegions(view.crop);
  // An isosurface brick skip hands the brick's minimum on as the ray's last scalar, which is only
  // right when the brick's samples are taken; cropped away by regions, they are not.
  // So is a binary mask's (its samples are not taken either).
  P.maskData = maskBricks && !labelMap() ? maskBricks->data<std::uint8_t>() : nullptr;
  if (isosurface && (P.cropRegions || P.maskData)) P.brickSkipping = false;
  if (labels) {
    P.labelData = maskBricks->data<std::uint16_t>();
    P.labelTables = labelTables.data();
    P.labelCount = int(labelTables.size());
    P.labelBlend = float(labelBlend);
    for (const auto& c : labelClasses) P.anyGradientOpacity = P.anyGradientOpacity || c->table().usesGradientOpacity();
  }
  P.cropFlags = view.crop.regions;
  for (int a = 0; a < 3; ++a) {
    P.cropMin[a] = toFloatRange(view.crop.min[a]);
    P.cropMax[a] = toFloatRange(view.crop.max[a]);
  }
  P.componentMode = components.mode;
  for (std::size_t c = 0; c < componentBricks.size(); ++c) {
    P.colourData[c] = componentBricks[c]->data<std::uint8_t>();
    double scale = 0.0, offset = 0.0;
    rgbChannelMapping(componentBricks[c]->type() == volume::VoxelType::UInt8, componentBricks[c]->minValue(),
                      componentBricks[c]->maxValue(), scale, offset);
    P.rgbScale[c] = float(scale);
    P.rgbOffset[c] = float(offset);
  }
  if (colourTable) {
    P.colourTable = colourTable.get();
    P.colourBins = componentBricks[0]->bins();
  }
  P.brickClass = severalFunctions ? combinedBrickClass.data() : brickClass.data();
  P.brickMin = bricked->brickMin().data();
  P.brickMax = bricked->brickMax().data();
  P.octree = &bricked->octree();
  P.leafClass = severalFunctions ? combinedLeafClass.data() : classes->leafClasses().data();
  P.leafShift = 0;
  while ((1 << P.leafShift) < bricked->octree().leafCells()) ++P.leafShift;
  P.leafSide = classes->leafSide();
  P.cells = &cells;
  P.queues = queues.data();
  P.workers = int(workers.size());
  P.brickCount = layout.brickCount();
  componentParams.clear();
  if (independent) {
    bool anyGradientOpacity = P.gradientOpacity;
    for (std::size_t i = 0; i < componentBricks.size(); ++i) {
      const volume::BrickedVolume& cb = *componentBricks[i];
      KernelParams C = P;  // the frame's view with component i + 1's voxels, table and range
      C.data = cb.data<std::uint8_t>();
      C.table = &componentClasses[i]->table();
      C.bins = cb.bins();
      C.gradientOpacity = C.table->usesGradientOpacity();
      C.gradientSlot = int(i) + 1;  // its own lazy gradient cache per worker
      C.rangeLow = float(cb.minValue());
      C.rangeHigh = float(cb.maxValue());
      const double gc = unshadedGradient(cb.maxValue() - cb.minValue(), minSpacing);
      C.unshadedGradient2 = std::max(float(gc * gc), std::numeric_limits<float>::min());
      anyGradientOpacity = anyGradientOpacity || C.gradientOpacity;
      componentParams.push_back(C);
    }
    P.independent = componentParams.data();
    P.independentCount = int(componentParams.size());
    for (std::size_t i = 0; i <= componentParams.size(); ++i) P.weights[i] = float(weight(i));
    P.anyGradientOpacity = anyGradientOpacity;
  }
  const bool gradient =
      (composite && (P.shading || P.gradientOpacity || P.anyGradientOpacity)) || (isosurface && P.shading);
  const bool linear = ap.interpolation == Interpolation::Linear;
  // Label maps run the scalar kernel (no packet form); every light, cropping by regions, colour and
  // independent components and binary masks have packet forms.
  const MarchFn packet = isa == Isa::Scalar || P.labelData
                             ? nullptr
                             : packetKernel(isa, bricked->type(), ap.blend, gradient, layout);
  const MarchFn march = packet ? packet : selectKernel(bricked->type(), linear, ap.blend, gradient);
  stats.isa = packet ? isaName(isa) : isaName(Isa::Scalar);
  for (auto& w : workers) {
    w.counters = FrameCounters();
    if (gradient && packet) {
      const GradientGrid::Format format = GradientGrid::formatFor(bricked->type() != volume::VoxelType::Float32,
                                                                  bricked->minValue(), bricked->maxValue());
      if (w.grid.side() != layout.brickSize() + 1 || w.grid.format() != format) w.grid.resize(layout.brickSize(), format);
      for (std::size_t c = 0; c < componentParams.size(); ++c) {
        const volume::BrickedVolume& cb = *componentBricks[c];
        const GradientGrid::Format f =
            GradientGrid::formatFor(cb.type() != volume::VoxelType::Float32, cb.minValue(), cb.maxValue());
        GradientGrid& g = w.componentGrids[c];
        if (g.side() != layout.brickSize() + 1 || g.format() != f) g.resize(layout.brickSize(), f);
      }
    } else if (gradient && P.gradientCache) {
      w.gradients.resize(layout.brickSize());
      for (std::size_t c = 0; c < componentParams.size(); ++c) w.componentGradients[c].resize(layout.brickSize());
    }
  }

  const RayGenerator gen(view.camera, view.width, view.height);
  const glm::dvec3 O = geo.origin;
  // Pixels outside the bounding rectangle of the sampling box's projected corners (one pixel of
  // margin) provably miss it and need no set-up - when every corner is in front of a perspective eye
  // (a parallel projection maps every point) - and so does every pixel when the whole box lies behind
  // the eye plane. Their rays would be clipped away: nothing changes.
  double cullX0 = -1e300, cullX1 = 1e300, cullY0 = -1e300, cullY1 = 1e300;
  bool allCulled = false;
  if (anyBox && !allTransparent) {
    double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
    bool valid = true, behind = true;
    for (int c = 0; c < 8; ++c) {
      const glm::dvec3 index(c & 1 ? boxHi.x : boxLo.x, c & 2 ? boxHi.y : boxLo.y, c & 4 ? boxHi.z : boxLo.z);
      const glm::dvec3 q = gen.project(O + M * index);
      valid = valid && (gen.parallel() || q.z > 0.0) && std::isfinite(q.x) && std::isfinite(q.y);
      behind = behind && q.z < 0.0;
      for (int a = 0; a < 2; ++a) {
        lo[a] = std::min(lo[a], q[a]);
        hi[a] = std::max(hi[a], q[a]);
      }
    }
    if (behind) {  // wholly behind the eye plane: rays only go forward (t >= 0), every one misses
      cullX0 = cullY0 = 1e300;
      cullX1 = cullY1 = -1e300;
      allCulled = true;
    } else if (valid) {
      cullX0 = lo[0] - 1.0;
      cullX1 = hi[0] + 1.0;
      cullY0 = lo[1] - 1.0;
      cullY1 = hi[1] + 1.0;
    }
  }
  const bool entryPoints =
      options.entryPoints && composite && anyBox && !allTransparent && !allCulled && !severalFunctions;
  if (entryPoints) {
    entry.compute(*bricked, geo, *table, brickClass, boxLo, boxHi, gen, k, rw, rh, *pool);
    stats.counters.entryNodesProjected = entry.nodesProjected();
    stats.timings.entryPointsMs = stage.ms();
    stage.reset();
  }

  // Ray setup: clip to the sampling box, find the lattice range, apply the entry point, queue.
  // Each traced ray's state is rewritten below (in parallel, so first-touch page faults are shared
  // out too); the others are marked untraced and left as they are.
  rays.resize(pixels);
  traced.resize(pixels);
  P.rays = rays.data();
  const bool lit = gradient && P.shading;  // composite or isosurface
  if (lit) rayLights.resize(pixels);
  P.rayLights = lit ? rayLights.data() : nullptr;
  const bool firstDirectional = P.lightCount > 0 && !P.lights[0].positional;
  const glm::dvec3 firstLight = firstDirectional ? glm::dvec3(P.lights[0].direction) : glm::dvec3(0.0);
  const bool anyRays = anyBox && !allTransparent;
  pool->parallelFor(std::size_t(rh), [&](int w, std::size_t j) {
    WorkerState& W = workers[w];
    for (int i = 0; i < rw; ++i) {
      const std::uint32_t id = std::uint32_t(j * rw + i);
      traced[id] = 0;
      if (!anyRays) continue;
      const double px = (i + 0.5) * k, py = (double(j) + 0.5) * k;
      if (px < cullX0 || px > cullX1 || py < cullY0 || py > cullY1) continue;
      // A pixel that no visible octree node covers samples nothing visible: no set-up at all.
      const float entryDepth = entryPoints ? entry.depth(id) : 0.0f;
      if (entryDepth == std::numeric_limits<float>::infinity()) continue;
      const Ray ray = gen.ray(px, py);
      const glm::dvec3 o = Minv * (ray.origin - O), d = Minv * ray.direction;
      double t0, t1;
      std::int64_t first, last;
      if (!clipToBox(o, d, boxLo, boxHi, t0, t1) || !clipToPlanes(ray.origin, ray.direction, view.clipPlanes, t0, t1))
        continue;
      t1 = std::min(t1, depthLimitAt(view, px, py));
      const double j = ap.jitter ? rayJitter(px, py) : 0.0;  // the ray's lattice offset
      double shift = 0.0;  // a grazing ray's lattice, shifted onto its segment's midpoint
      const bool grazing = !sampleRange(t0, t1, dt, j, first, last);
      if (grazing) {
        double tMid = 0.0;
        if (!grazingSample(t0, t1, dt, j, tMid, first)) continue;
        last = first;
        shift = tMid - (double(first) + j) * dt;
      }
      // The entry point: samples before the first visible node's depth (one sample earlier still) are
      // skipped; a ray whose every sample lies before it needs no state.
      std::int64_t n0 = 0;
      if (entryPoints && !grazing) {
        n0 = std::max<std::int64_t>(0, std::int64_t(std::floor(double(entryDepth) / dt - j)) - 1 - first);
        W.counters.skippedByEntryPoint += std::uint64_t(std::min<std::int64_t>(n0, last - first + 1));
      }
      ++W.counters.rays;
      if (n0 > last - first) continue;
      // Only the rays that sample anything get a state: the image already holds what a miss shows.
      traced[id] = 1;
      RayState& r = rays[id];
      r = RayState();
      r.lattice = double(first) + j;
      r.n = std::int32_t(n0);
      r.nLast = std::int32_t(last - first);
      r.origin = glm::vec3(o + (r.lattice * dt + shift) * d);
      r.step = glm::vec3(dt * d);
      if (lit) {
        const glm::dvec3 v = -ray.direction;  // RayGenerator's directions are unit vectors
        rayLights[id] = {glm::vec3(v), firstDirectional ? glm::vec3(halfwayVector(firstLight, v)) : glm::vec3(0.0f)};
      }
      kernel::route(P, W, id, kernel::brickOf(P, kernel::cellBase(P, kernel::samplePosition(P, r, r.n))), w);
    }
  });
  stats.timings.setupMs = stage.ms();
  stage.reset();

  // Block-wise traversal: lists front to back, bricks of a list in parallel.
  if (anyBox && !allTransparent) {
    if (gen.parallel()) {
      const glm::vec3 dir(Minv * gen.forward());
      const glm::ivec3 sign(dir.x >= 0 ? 1 : -1, dir.y >= 0 ? 1 : -1, dir.z >= 0 ? 1 : -1);
      if (!order.sameAs(0, sign, layout.bricks())) order = BlockOrder::forParallel(layout.bricks(), dir);
    } else {
      const glm::vec3 eye = glm::clamp(glm::vec3(Minv * (gen.eye() - O)), glm::vec3(0.0f), P.maxPosition);
      const glm::ivec3 eb = kernel::cellBase(P, eye) >> P.shift;
      if (!order.sameAs(1, eb, layout.bricks())) order = BlockOrder::forPerspective(layout.bricks(), eb);
    }
    // Bricks with rays, busiest first: handed out dynamically, that balances the workers (longest
    // processing time first) without changing any ray's arithmetic.
    std::vector<std::pair<std::size_t, std::uint32_t>> active;
    std::vector<BrickVisit> visits;
    const std::size_t W = workers.size();
    for (int l = 0; l < order.listCount(); ++l) {
      if (abort && abort()) {
        // Drop what is queued so the next frame starts clean; the partial image is marked.
        for (auto& q : queues) q.clear();
        stats.aborted = true;
        break;
      }
      active.clear();
      for (std::size_t i = order.listStart(l); i < order.listStart(l + 1); ++i) {
        const std::uint32_t b = order.bricks()[i];
        std::size_t n = 0;
        for (std::size_t w = 0; w < W; ++w) n += queues[w * layout.brickCount() + b].size();
        if (n) active.emplace_back(n, b);
      }
      if (W > 1) std::sort(active.begin(), active.end(), std::greater<>());
      // A list of fewer bricks than workers (small volumes; the eye's own brick) would leave workers
      // idle: its bricks are split into visits of about equal ray counts that run at once.
      visits.clear();
      const std::size_t listRays = std::accumulate(active.begin(), active.end(), std::size_t(0),
                                                   [](std::size_t a, const auto& x) { return a + x.first; });
      const bool split = W > 1 && active.size() < W && listRays >= kMinRaysPerVisit * 2;
      for (const auto& [n, b] : active) {
        const std::size_t parts = split ? std::clamp<std::size_t>(n / kMinRaysPerVisit, 1, 2 * W) : 1;
        for (std::size_t p = 0; p < parts; ++p) visits.push_back({b, n * p / parts, n * (p + 1) / parts, parts > 1});
      }
      pool->parallelFor(visits.size(), [&](int w, std::size_t i) { march(P, workers[w], visits[i], w); });
      for (const auto& a : active)
        for (std::size_t w = 0; w < W; ++w) queues[w * layout.brickCount() + a.second].clear();
    }
  }
  stats.timings.traversalMs = stage.ms();
  stage.reset();

  // Finish: write pixels (classify MIP / MinIP / average once per ray), upsample if subsampled.
  pool->parallelFor(std::size_t(rh), [&](int, std::size_t j) {
    for (int i = 0; i < rw; ++i) {
      if (!traced[j * rw + i]) continue;  // transparent, depth +infinity: as the image starts
      const RayState& r = rays[j * rw + i];
      float* px = low.pixel(i, int(j));
      if (composite || isosurface) {
        std::copy(r.rgba, r.rgba + 4, px);
      } else if (additive) {
        const float g = float(std::clamp(r.acc.sum, 0.0, 1.0));
        px[0] = px[1] = px[2] = g;
        px[3] = 1.0f;
      } else if (r.acc.count > 0 && ap.blend == BlendMode::OpacityWeightedAverage) {
        const float g = float(std::clamp(r.acc.sum / double(r.acc.count), 0.0, 1.0));
        px[0] = px[1] = px[2] = g;
        px[3] = 1.0f;
      } else if (r.acc.count > 0) {
        const float s = ap.blend == BlendMode::Average ? float(r.acc.sum / double(r.acc.count)) : r.acc.extreme;
        kernel::classifyOnce(P, s, px);
        if (components.dependentColour() && ap.blend != BlendMode::Average) {  // the extreme's sample's colour
          float rgb[3];
          volume::dispatchVoxelType(bricked->type(), [&](auto t) {
            using T = decltype(t);
            linear ? kernel::colourAtSample<T, true>(P, r, r.extremeSample, rgb)
                   : kernel::colourAtSample<T, false>(P, r, r.extremeSample, rgb);
          });
          for (int c = 0; c < 3; ++c) px[c] = rgb[c] * px[3];
        }
      }
      low.depth[j * rw + i] = r.depth;
    }
  });
  for (const auto& w : workers) stats.counters += w.counters;
  Image out;
  if (k == 1 || !options.upsample) {
    out = std::move(low);
  } else {
    out = Image(view.width, view.height);
    for (int y = 0; y < view.height; ++y)
      for (int x = 0; x < view.width; ++x) {
        const double u = std::clamp((x + 0.5) / k - 0.5, 0.0, double(rw - 1));
        const double v = std::clamp((y + 0.5) / k - 0.5, 0.0, double(rh - 1));
        const int i0 = int(u), j0 = int(v), i1 = std::min(i0 + 1, rw - 1), j1 = std::min(j0 + 1, rh - 1);
        const float fu = float(u - i0), fv = float(v - j0);
        float* o = out.pixel(x, y);
        for (int c = 0; c < 4; ++c) {
          const float top = kernel::lerp(low.pixel(i0, j0)[c], low.pixel(i1, j0)[c], fu);
          const float bottom = kernel::lerp(low.pixel(i0, j1)[c], low.pixel(i1, j1)[c], fu);
          o[c] = kernel::lerp(top, bottom, fv);
        }
        out.depth[std::size_t(y) * view.width + x] = low.depth[std::size_t(std::lround(v)) * rw + std::size_t(std::lround(u))];
      }
  }
  stats.timings.finishMs = stage.ms();
  stats.timings.totalMs = total.ms();
  return out;
}


}  // namespace tessera::render
