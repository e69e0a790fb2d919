// SPDX-License-Identifier: MIT
#include "app/gui/TfPhantom.h"

#include <cmath>
#include <cstdint>
#include <mutex>

namespace tessera::gui {
namespace {

double sq(double v) {
  return v * v;
}

// HU at normalised position (x, y, z) in [-1, 1]^3 (x left, y posterior, z superior).
double tissue(double x, double y, double z) {
  const double body = sq(x / 0.9) + sq(y / 0.62) + sq(z / 1.05);
  if (body > 1.0) return -1000.0;
  const double r = std::hypot(x / 0.8, y / 0.53);                         // elliptic radius of the rib cage
  if (sq((x - 0.03) / 0.07) + sq((y - 0.28) / 0.07) < 1.0) return 300.0;  // aorta
  if (sq((x + 0.12) / 0.24) + sq((y + 0.12) / 0.2) + sq((z + 0.15) / 0.24) < 1.0) {
    const bool chamber = sq((x + 0.12) / 0.15) + sq((y + 0.12) / 0.12) + sq((z + 0.15) / 0.16) < 1.0;
    return chamber ? 300.0 : 45.0;  // heart: wall, blood pool
  }
  const double spine = std::hypot(x / 0.11, (y - 0.47) / 0.1);
  if (spine < 1.0) return spine > 0.75 ? 1200.0 : 700.0;  // vertebrae: cortex, marrow
  if (r > 0.96 && r < 1.02 && std::sin(z * 22.0) > 0.35 && y > -0.55) return 900.0;  // ribs
  for (const double side : {-1.0, 1.0})
    if (sq((x - side * 0.4) / 0.3) + sq((y - 0.05) / 0.36) + sq((z - 0.15) / 0.62) < 1.0) return -850.0;
  return body > 0.8 ? -100.0 : 40.0;  // subcutaneous fat, soft tissue
}

}  // namespace

std::shared_ptr<const volume::Volume> tfPhantom() {
  static std::once_flag once;
  static std::shared_ptr<const volume::Volume> phantom;
  std::call_once(once, [] {
    volume::Geometry g;
    g.dims = {80, 64, 80};
    g.spacing = {4.0, 4.0, 4.0};
    g.origin = {-158.0, -126.0, -158.0};
    auto v = std::make_shared<volume::Volume>(volume::VoxelType::Int16, g, volume::Volume::Uninitialized{});
    std::int16_t* out = v->data<std::int16_t>();
    for (int k = 0; k < g.dims.z; ++k)
      for (int j = 0; j < g.dims.y; ++j)
        for (int i = 0; i < g.dims.x; ++i) {
          double sum = 0.0;
          for (int s = 0; s < 8; ++s) {
            const double di = (s & 1) ? 0.25 : -0.25, dj = (s & 2) ? 0.25 : -0.25,
                         dk = (s & 4) ? 0.25 : -0.25;
            // A common scale (the longest axis) keeps the anatomy's proportions.
            sum += tissue((i + di - 39.5) / 40.0, (j + dj - 31.5) / 40.0, (k + dk - 39.5) / 40.0);
          }
          out[v->linearIndex(i, j, k)] = std::int16_t(std::lround(sum / 8.0));
        }
    v->updateRange();
    phantom = std::move(v);
  });
  return phantom;
}

}  // namespace tessera::gui
