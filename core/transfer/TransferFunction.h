// SPDX-License-Identifier: MIT
#pragma once
// tessera::transfer::TransferFunction - the classification a scene asks for, in data units.
//
// Three piecewise-linear functions, each a list of control points sorted by x:
//   colour(s)            RGB in [0,1] over the scalar value s (e.g. HU); empty means white;
//   opacity(s)           scalar opacity in [0,1] per unit distance (see RenderContract.h); empty means 0;
//   gradientOpacity(g)   factor in [0,1] over the world-space gradient magnitude (data units per mm);
//                        empty means "not used" (factor 1, and the engine need not compute gradients).
// Outside the first / last point each function holds its end value (VTK's clamping). This is the exact
// definition the reference renderer evaluates in double; the engine samples it into tables
// (TransferTable). validate() throws util::Error for unsorted points or values out of range.
#include <array>
#include <vector>

namespace tessera::transfer {

struct ColorPoint {
  double x;
  std::array<double, 3> rgb;
};
struct OpacityPoint {
  double x;
  double alpha;
};

class TransferFunction {
 public:
  std::vector<ColorPoint> color;
  std::vector<OpacityPoint> opacity;
  std::vector<OpacityPoint> gradientOpacity;

  void validate() const;

  std::array<double, 3> evalColor(double s) const;
  double evalOpacity(double s) const;
  double evalGradientOpacity(double g) const;
  bool usesGradientOpacity() const { return !gradientOpacity.empty(); }

  bool operator==(const TransferFunction&) const = default;
};

inline bool operator==(const ColorPoint& a, const ColorPoint& b) { return a.x == b.x && a.rgb == b.rgb; }
inline bool operator==(const OpacityPoint& a, const OpacityPoint& b) {
  return a.x == b.x && a.alpha == b.alpha;
}

}  // namespace tessera::transfer
