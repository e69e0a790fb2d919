// SPDX-License-Identifier: MIT
#include "core/transfer/TransferFunction.h"

#include <cmath>
#include <string>

#include "core/util/Error.h"

namespace tessera::transfer {
namespace {

template <typename P, typename Get>
auto evalPiecewise(const std::vector<P>& pts, double x, Get get) {
  if (x <= pts.front().x) return get(pts.front());
  if (x >= pts.back().x) return get(pts.back());
  std::size_t hi = 1;
  while (pts[hi].x < x) ++hi;
  const P& a = pts[hi - 1];
  const P& b = pts[hi];
  const double w = b.x > a.x ? (x - a.x) / (b.x - a.x) : 1.0;
  return get(a) * (1.0 - w) + get(b) * w;
}

template <typename P>
void checkSorted(const std::vector<P>& pts, const char* name) {
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (!std::isfinite(pts[i].x))
      throw util::Error("<transfer function>", std::string(name) + "[" + std::to_string(i) + "]",
                        "position must be finite");
    if (i > 0 && pts[i].x < pts[i - 1].x)
      throw util::Error("<transfer function>", std::string(name) + "[" + std::to_string(i) + "]",
                        "points must be sorted by position (" + std::to_string(pts[i].x) + " after " +
                            std::to_string(pts[i - 1].x) + ")");
  }
}

void checkUnit(double v, const char* name, std::size_t i) {
  if (!(v >= 0.0 && v <= 1.0))
    throw util::Error("<transfer function>", std::string(name) + "[" + std::to_string(i) + "]",
                      "value must lie in [0, 1], got " + std::to_string(v));
}

}  // namespace

void TransferFunction::validate() const {
  checkSorted(color, "color");
  checkSorted(opacity, "opacity");
  checkSorted(gradientOpacity, "gradientOpacity");
  for (std::size_t i = 0; i < color.size(); ++i)
    for (double c : color[i].rgb) checkUnit(c, "color", i);
  for (std::size_t i = 0; i < opacity.size(); ++i) checkUnit(opacity[i].alpha, "opacity", i);
  for (std::size_t i = 0; i < gradientOpacity.size(); ++i)
    checkUnit(gradientOpacity[i].alpha, "gradientOpacity", i);
}

std::array<double, 3> TransferFunction::evalColor(double s) const {
  if (color.empty()) return {1.0, 1.0, 1.0};
  std::array<double, 3> out{};
  for (int c = 0; c < 3; ++c)
    out[c] = evalPiecewise(color, s, [c](const ColorPoint& p) { return p.rgb[c]; });
  return out;
}

double TransferFunction::evalOpacity(double s) const {
  if (opacity.empty()) return 0.0;
  return evalPiecewise(opacity, s, [](const OpacityPoint& p) { return p.alpha; });
}

double TransferFunction::evalGradientOpacity(double g) const {
  if (gradientOpacity.empty()) return 1.0;
  return evalPiecewise(gradientOpacity, g, [](const OpacityPoint& p) { return p.alpha; });
}

}  // namespace tessera::transfer
