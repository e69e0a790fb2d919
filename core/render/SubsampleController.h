// SPDX-License-Identifier: MIT
#pragma once
// tessera::render::SubsampleController - picks the image-subsampling factor of interactive frames
// (seed 002: subsampled images while the view moves, full resolution when it stops).
//
// Model of a frame with factor k on a w x h image: rays(k) * msPerRay + fixedMs, rays(k) =
// ceil(w/k) * ceil(h/k). Both terms are learnt from the frames actually rendered (record()), so the
// choice follows the machine, the volume, the transfer function and the view as they change. choose()
// returns the smallest k whose predicted time fits the budget (with a safety margin), or the largest
// allowed k when none does. Plain logic, no clock: callers measure and report.
#include <cstddef>

namespace tessera::render {

class SubsampleController {
 public:
  explicit SubsampleController(int maxFactor = 6);

  void setMaxFactor(int maxFactor);  // clamped to [1, 16]
  int maxFactor() const { return maxFactor_; }

  // budgetMs: time allotted to the frame; not positive or not finite means no limit (factor 1).
  int choose(double budgetMs, int width, int height) const;
  // A frame was rendered with factor k: rayMs is the part that scales with the number of rays (the
  // raycast), fixedMs the rest (depth read-back, upload, drawing).
  void record(int factor, int width, int height, double rayMs, double fixedMs);
  double predictMs(int factor, int width, int height) const;
  bool calibrated() const { return msPerRay_ > 0.0; }
  void reset();

  // Fraction of the budget a prediction may use (room for noise between frames).
  static constexpr double kSafety = 0.85;

 private:
  int maxFactor_;
  double msPerRay_ = 0.0;
  double fixedMs_ = 0.0;
};

// Number of rays a w x h image takes with factor k.
std::size_t subsampledRays(int factor, int width, int height);

}  // namespace tessera::render
