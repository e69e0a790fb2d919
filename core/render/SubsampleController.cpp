// SPDX-License-Identifier: MIT
#include "core/render/SubsampleController.h"

#include <algorithm>
#include <cmath>

namespace tessera::render {

std::size_t subsampledRays(int k, int w, int h) {
  k = std::max(k, 1);
  return std::size_t((w + k - 1) / k) * std::size_t((h + k - 1) / k);
}

SubsampleController::SubsampleController(int maxFactor) { setMaxFactor(maxFactor); }

void SubsampleController::setMaxFactor(int maxFactor) { maxFactor_ = std::clamp(maxFactor, 1, 16); }

void SubsampleController::reset() {
  msPerRay_ = 0.0;
  fixedMs_ = 0.0;
}

double SubsampleController::predictMs(int k, int w, int h) const {
  return double(subsampledRays(k, w, h)) * msPerRay_ + fixedMs_;
}

int SubsampleController::choose(double budgetMs, int w, int h) const {
  if (!(budgetMs > 0.0) || !std::isfinite(budgetMs) || !calibrated()) return 1;
  for (int k = 1; k <= maxFactor_; ++k)
    if (predictMs(k, w, h) <= kSafety * budgetMs) return k;
  return maxFactor_;
}

void SubsampleController::record(int k, int w, int h, double rayMs, double fixedMs) {
  const std::size_t rays = subsampledRays(k, w, h);
  if (rays == 0 || !(rayMs >= 0.0) || !(fixedMs >= 0.0)) return;
  const double perRay = rayMs / double(rays);
  if (!calibrated()) {
    msPerRay_ = perRay;
    fixedMs_ = fixedMs;
    return;
  }
  // Slower than expected: believe it at once (the frame rate must hold); faster: move halfway, so
  // one lucky frame does not push the next one over budget.
  msPerRay_ = perRay > msPerRay_ ? perRay : 0.5 * (msPerRay_ + perRay);
  fixedMs_ = fixedMs > fixedMs_ ? fixedMs : 0.5 * (fixedMs_ + fixedMs);
}

}  // namespace tessera::render
