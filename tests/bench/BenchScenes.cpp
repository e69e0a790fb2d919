// SPDX-License-Identifier: MIT
#include "tests/bench/BenchScenes.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <thread>

#include "core/io/NrrdVolumeIO.h"
#include "core/util/Error.h"
#include "core/volume/Fixtures.h"
#include "tests/support/TestScenes.h"

namespace tessera::bench {
namespace {

double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

std::string dimsText(const glm::ivec3& d) {
  return std::to_string(d.x) + "x" + std::to_string(d.y) + "x" + std::to_string(d.z);
}

std::string describe(const volume::Volume& v) {
  char spacing[96];
  const auto& s = v.geometry().spacing;
  std::snprintf(spacing, sizeof spacing, "%.4g x %.4g x %.4g mm", s.x, s.y, s.z);
  return dimsText(v.dims()) + " " + std::string(volume::voxelTypeName(v.type())) + ", spacing " + spacing;
}

// Per axis of the resampled grid: the source cell's base index and the weight of its upper corner.
struct AxisMap {
  std::vector<int> base;
  std::vector<double> weight;
};

AxisMap axisMap(int from, int to) {
  AxisMap m;
  m.base.resize(std::size_t(to));
  m.weight.resize(std::size_t(to));
  const double scale = to > 1 ? double(from - 1) / double(to - 1) : 0.0;
  for (int i = 0; i < to; ++i) {
    const double x = i * scale;
    const int b = std::clamp(int(std::floor(x)), 0, std::max(from - 2, 0));
    m.base[std::size_t(i)] = b;
    m.weight[std::size_t(i)] = from > 1 ? std::clamp(x - b, 0.0, 1.0) : 0.0;
  }
  return m;
}

template <typename T>
T storeAs(double v) {
  if constexpr (std::is_floating_point_v<T>) {
    return T(v);
  } else {
    const double lo = double(std::numeric_limits<T>::lowest()), hi = double(std::numeric_limits<T>::max());
    return T(std::clamp(std::round(v), lo, hi));
  }
}

glm::dvec3 rotate(const glm::dvec3& v, const glm::dvec3& axis, double degrees) {
  // Rodrigues' formula, axis unit length.
  const double a = glm::radians(degrees), c = std::cos(a), s = std::sin(a);
  return v * c + glm::cross(axis, v) * s + axis * glm::dot(axis, v) * (1.0 - c);
}

// The volume make() returns, with the time make() took as its preparation time.
template <typename Make>
BenchVolume timedVolume(std::string name, std::string preparation, const std::string& descriptionPrefix,
                        Make make) {
  const auto t0 = std::chrono::steady_clock::now();
  auto v = std::make_shared<volume::Volume>(make());
  BenchVolume b;
  b.preparationMs = msSince(t0);
  b.name = std::move(name);
  b.preparation = std::move(preparation);
  b.description = descriptionPrefix + describe(*v);
  b.volume = std::move(v);
  return b;
}

}  // namespace

BenchVolume loadHead(const std::filesystem::path& dataDir) {
  const std::filesystem::path p = dataDir / "ct-head" / "ct-head.nrrd";
  if (!std::filesystem::exists(p))
    throw util::Error(p.string(), "",
                      "sample CT head missing: run scripts/fetch-sample-data.sh (or pass --data DIR)");
  return timedVolume("head", "read NRRD", "CT head, ", [&] { return io::readNrrd(p); });
}

volume::Volume resampleTrilinear(const volume::Volume& source, const glm::ivec3& dims, int threads) {
  volume::Geometry g = source.geometry();
  const glm::ivec3 from = g.dims;
  for (int a = 0; a < 3; ++a)
    if (dims[a] > 1) g.spacing[a] *= double(from[a] - 1) / double(dims[a] - 1);
  g.dims = dims;
  volume::Volume out(source.type(), g);
  const AxisMap mx = axisMap(from.x, dims.x), my = axisMap(from.y, dims.y), mz = axisMap(from.z, dims.z);
  volume::dispatchVoxelType(source.type(), [&](auto tag) {
    using T = decltype(tag);
    const T* src = source.data<T>();
    T* dst = out.data<T>();
    const std::size_t sx = 1, sy = std::size_t(from.x), sz = std::size_t(from.x) * from.y;
    // Along an axis with one voxel the upper corner is never weighted; keep its offset in range.
    const std::size_t ox = from.x > 1 ? sx : 0, oy = from.y > 1 ? sy : 0, oz = from.z > 1 ? sz : 0;
    auto slices = [&](int k0, int k1) {
      for (int k = k0; k < k1; ++k) {
        const double fz = mz.weight[std::size_t(k)];
        for (int j = 0; j < dims.y; ++j) {
          const double fy = my.weight[std::size_t(j)];
          const std::size_t row =
              std::size_t(mz.base[std::size_t(k)]) * sz + std::size_t(my.base[std::size_t(j)]) * sy;
          T* d = dst + out.linearIndex(0, j, k);
          for (int i = 0; i < dims.x; ++i) {
            const double fx = mx.weight[std::size_t(i)];
            const T* c = src + row + std::size_t(mx.base[std::size_t(i)]) * sx;
            const double c00 = double(c[0]) + fx * (double(c[ox]) - double(c[0]));
            const double c10 = double(c[oy]) + fx * (double(c[oy + ox]) - double(c[oy]));
            const double c01 = double(c[oz]) + fx * (double(c[oz + ox]) - double(c[oz]));
            const double c11 = double(c[oz + oy]) + fx * (double(c[oz + oy + ox]) - double(c[oz + oy]));
            const double c0 = c00 + fy * (c10 - c00), c1 = c01 + fy * (c11 - c01);
            d[i] = storeAs<T>(c0 + fz * (c1 - c0));
          }
        }
      }
    };
    const int n = std::clamp(threads, 1, std::max(dims.z, 1));
    std::vector<std::thread> pool;
    for (int t = 1; t < n; ++t) pool.emplace_back(slices, dims.z * t / n, dims.z * (t + 1) / n);
    slices(0, dims.z / n);
    for (auto& th : pool) th.join();
  });
  out.updateRange();
  return out;
}

BenchVolume resampleVolume(const BenchVolume& source, const glm::ivec3& dims, const std::string& name,
                           int threads) {
  return timedVolume(
      name, "trilinear resampling from " + source.name + " (" + std::to_string(threads) + " threads)",
      source.name + " resampled, ", [&] { return resampleTrilinear(*source.volume, dims, threads); });
}

BenchVolume marschnerLobb(int size) {
  volume::FixtureSpec spec;
  spec.name = "marschner-lobb";
  spec.dims = glm::ivec3(size);
  spec.type = volume::VoxelType::Float32;
  return timedVolume("ml", "procedural fixture", "Marschner-Lobb (fM 6, alpha 0.25), ",
                     [&] { return volume::makeFixture(spec); });
}

std::string Preset::blendName() const { return std::string(render::kBlendModeNames[int(appearance.blend)]); }

std::vector<Preset> presetsFor(const BenchVolume& v, double sampleDistance) {
  const bool ct = v.name != "ml";
  // Scalar ends of the ramps: HU for CT (air at -1000 is transparent), the field's [0, 1] for ml.
  const double lo = ct ? -1000.0 : 0.0, hi = ct ? 3000.0 : 1.0, mipHi = ct ? 2000.0 : 1.0;
  auto preset = [&](std::string name, transfer::TransferFunction tf, bool shaded) {
    Preset p;
    p.name = std::move(name);
    p.tf = std::move(tf);
    p.appearance = testing::appearance(shaded, sampleDistance);
    return p;
  };
  std::vector<Preset> out;
  if (ct) {
    out.push_back(preset("bone", testing::boneTF(), true));
    out.push_back(preset("soft-tissue", testing::softTissueTF(), true));
  } else {
    out.push_back(preset("band", testing::bandTF(0.4, 0.6), true));
  }
  out.push_back(preset("xray", testing::xrayRampTF(lo, hi), true));
  out.push_back(preset("xray-unshaded", testing::xrayRampTF(lo, hi), false));
  transfer::TransferFunction mip;
  mip.color = {{lo, {1, 1, 1}}};
  mip.opacity = {{lo, 0.0}, {mipHi, 1.0}};
  Preset m = preset("mip", mip, false);
  m.appearance.blend = render::BlendMode::Maximum;
  out.push_back(std::move(m));
  return out;
}

double minSpacing(const volume::Geometry& g) {
  return std::min({g.spacing.x, g.spacing.y, g.spacing.z});
}

render::View fitView(const volume::Geometry& g, const glm::dvec3& eyeDirection, const glm::dvec3& up,
                     bool parallel, int size, double zoom) {
  constexpr double kMargin = 1.02, kViewAngle = 30.0;
  const glm::dvec3 c = g.centre();
  const glm::dvec3 fwd = -glm::normalize(eyeDirection);
  const glm::dvec3 right = glm::normalize(glm::cross(fwd, up));
  const glm::dvec3 upOrtho = glm::cross(right, fwd);
  const glm::dvec3 hi(g.dims - 1);
  double halfExtent = 0.0;  // largest lateral offset of a corner (parallel fit)
  double nearest = 0.0;     // largest distance of a corner towards the eye
  double distance = 0.0;    // perspective: smallest eye distance that keeps every corner in the image
  const double t = std::tan(glm::radians(kViewAngle) / 2.0) * zoom / kMargin;
  for (int corner = 0; corner < 8; ++corner) {
    const glm::dvec3 ijk((corner & 1) ? hi.x : 0.0, (corner & 2) ? hi.y : 0.0, (corner & 4) ? hi.z : 0.0);
    const glm::dvec3 q = g.indexToWorld(ijk) - c;
    const double lateral = std::max(std::abs(glm::dot(q, right)), std::abs(glm::dot(q, upOrtho)));
    const double depth = glm::dot(q, fwd);  // positive: beyond the centre, seen from the eye
    halfExtent = std::max(halfExtent, lateral);
    nearest = std::max(nearest, -depth);
    distance = std::max(distance, lateral / t - depth);
  }
  const double radius = std::max(0.5 * g.diagonal(), 1e-6);
  render::View v;
  v.width = v.height = size;
  render::Camera& cam = v.camera;
  cam.parallel = parallel;
  cam.viewAngle = kViewAngle;
  cam.parallelScale = std::max(halfExtent * kMargin / zoom, 1e-6);
  // Eye outside the box in both projections (at high zoom the perspective fit would move it inside).
  const double d = parallel ? 2.0 * radius : std::max(distance, nearest + 0.01 * radius);
  cam.position = c - fwd * d;
  cam.focalPoint = c;
  cam.viewUp = upOrtho;
  return v;
}

std::vector<OrbitView> makeOrbit(const volume::Geometry& g, int viewsPerSegment, bool allSegments,
                                 bool parallel, int size, double zoom) {
  // Patient axes (LPS): start anterior (eye towards -y), superior (+z) up.
  const glm::dvec3 eye0(0.0, -1.0, 0.0), up0(0.0, 0.0, 1.0);
  struct Segment {
    const char* name;
    glm::dvec3 axis;
  };
  const std::array<Segment, 4> segments{{{"y", up0},
                                         {"x", glm::dvec3(1.0, 0.0, 0.0)},
                                         {"z", -eye0},
                                         {"skew", glm::normalize(up0 + glm::dvec3(1.0, 0.0, 0.0))}}};
  std::vector<OrbitView> out;
  const int count = allSegments ? 4 : 1;
  for (int s = 0; s < count; ++s)
    for (int i = 0; i < viewsPerSegment; ++i) {
      OrbitView o;
      o.segment = segments[std::size_t(s)].name;
      o.index = int(out.size());
      o.angle = 360.0 * i / viewsPerSegment;
      const glm::dvec3 axis = segments[std::size_t(s)].axis;
      o.view = fitView(g, rotate(eye0, axis, o.angle), rotate(up0, axis, o.angle), parallel, size, zoom);
      out.push_back(std::move(o));
    }
  return out;
}

std::vector<OrbitView> spreadViews(const std::vector<OrbitView>& orbit, int count) {
  if (count <= 0 || std::size_t(count) >= orbit.size()) return orbit;
  std::vector<OrbitView> out;
  for (int i = 0; i < count; ++i) out.push_back(orbit[orbit.size() * std::size_t(i) / std::size_t(count)]);
  return out;
}

std::vector<OrbitView> coverageOrder(const std::vector<OrbitView>& orbit) {
  const std::size_t n = orbit.size();
  std::size_t m = 1;
  int bits = 0;
  while (m < n) {
    m <<= 1;
    ++bits;
  }
  std::vector<bool> used(n, false);
  std::vector<OrbitView> out;
  for (std::size_t i = 0; i < m; ++i) {
    std::size_t r = 0;
    for (int b = 0; b < bits; ++b) r |= ((i >> b) & 1u) << (bits - 1 - b);
    const std::size_t j = r * n / m;
    if (!used[j]) {
      used[j] = true;
      out.push_back(orbit[j]);
    }
  }
  for (std::size_t j = 0; j < n; ++j)
    if (!used[j]) out.push_back(orbit[j]);
  return out;
}

}  // namespace tessera::bench
