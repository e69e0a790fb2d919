// SPDX-License-Identifier: MIT
#include "core/volume/Fixtures.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>

#include "core/util/Error.h"

namespace tessera::volume {
namespace {

double param(const FixtureSpec& s, const char* name, double fallback) {
  const auto it = s.params.find(name);
  return it == s.params.end() ? fallback : it->second;
}

void checkParams(const FixtureSpec& s, std::set<std::string> allowed) {
  for (const auto& [k, v] : s.params) {
    if (!allowed.count(k))
      throw util::Error("<fixture " + s.name + ">", "params." + k, "unknown parameter");
    if (!std::isfinite(v)) throw util::Error("<fixture " + s.name + ">", "params." + k, "must be finite");
  }
}

double normalised(int i, int n) { return n > 1 ? 2.0 * i / double(n - 1) - 1.0 : 0.0; }

template <typename Field>
Volume sample(const FixtureSpec& s, Field field) {
  Geometry g;
  g.dims = s.dims;
  g.spacing = s.spacing;
  g.origin = s.origin;
  Volume v(s.type, g);
  const double scale = fixtureValueScale(s.type);
  dispatchVoxelType(s.type, [&](auto t) {
    using T = decltype(t);
    T* p = v.data<T>();
    for (int k = 0; k < s.dims.z; ++k)
      for (int j = 0; j < s.dims.y; ++j)
        for (int i = 0; i < s.dims.x; ++i) {
          const double f = std::clamp(field(i, j, k), 0.0, 1.0) * scale;
          p[v.linearIndex(i, j, k)] = std::is_floating_point_v<T> ? T(f) : T(std::lround(f));
        }
  });
  v.updateRange();
  return v;
}

}  // namespace

double fixtureValueScale(VoxelType type) {
  switch (type) {
    case VoxelType::UInt8: return 255.0;
    case VoxelType::Int16:
    case VoxelType::UInt16: return 4095.0;
    case VoxelType::Float32: return 1.0;
  }
  return 1.0;
}

double marschnerLobb(double x, double y, double z, double fm, double alpha) {
  const double pi = std::numbers::pi;
  const double r = std::sqrt(x * x + y * y);
  const double rho = std::cos(2.0 * pi * fm * std::cos(pi * r / 2.0));
  return (1.0 - std::sin(pi * z / 2.0) + alpha * (1.0 + rho)) / (2.0 * (1.0 + alpha));
}

Volume makeFixture(const FixtureSpec& s) {
  const glm::ivec3 d = s.dims;
  auto u = [&](int i, int j, int k) {
    return glm::dvec3(normalised(i, d.x), normalised(j, d.y), normalised(k, d.z));
  };
  if (s.name == "sphere") {
    checkParams(s, {"radius", "edge"});
    const double r = param(s, "radius", 0.6), e = std::max(param(s, "edge", 0.1), 1e-9);
    return sample(s, [&](int i, int j, int k) { return (r + e / 2 - glm::length(u(i, j, k))) / e; });
  }
  if (s.name == "ramp") {
    checkParams(s, {"axis"});
    const int axis = int(param(s, "axis", 0));
    if (axis < 0 || axis > 2) throw util::Error("<fixture ramp>", "params.axis", "must be 0, 1 or 2");
    return sample(s, [&](int i, int j, int k) { return 0.5 * (u(i, j, k)[axis] + 1.0); });
  }
  if (s.name == "marschner-lobb") {
    checkParams(s, {"fm", "alpha"});
    const double fm = param(s, "fm", 6.0), alpha = param(s, "alpha", 0.25);
    return sample(s, [&](int i, int j, int k) {
      const glm::dvec3 p = u(i, j, k);
      return marschnerLobb(p.x, p.y, p.z, fm, alpha);
    });
  }
  if (s.name == "single-voxel") {
    checkParams(s, {"i", "j", "k"});
    const glm::ivec3 at(int(param(s, "i", d.x / 2)), int(param(s, "j", d.y / 2)), int(param(s, "k", d.z / 2)));
    return sample(s, [&](int i, int j, int k) { return glm::ivec3(i, j, k) == at ? 1.0 : 0.0; });
  }
  if (s.name == "constant") {
    checkParams(s, {"value"});
    const double value = param(s, "value", 0.5);
    return sample(s, [&](int, int, int) { return value; });
  }
  throw util::Error("<fixture>", "name",
                    "unknown fixture '" + s.name +
                        "' (expected sphere, ramp, marschner-lobb, single-voxel or constant)");
}

}  // namespace tessera::volume
