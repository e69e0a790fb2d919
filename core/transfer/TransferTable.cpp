// SPDX-License-Identifier: MIT
#include "core/transfer/TransferTable.h"

#include <cmath>

#include "core/transfer/OpacityCorrection.h"

namespace tessera::transfer {

TransferTable::TransferTable(const TransferFunction& tf, const volume::ValueBins& bins) : bins_(bins) {
  const int n = bins.count;
  entries_.resize(n);
  raw_.resize(n);
  visible_.assign(n + 1, 0);
  for (int i = 0; i < n; ++i) {
    const double s = bins.value(i);
    const auto c = tf.evalColor(s);
    entries_[i] = {float(c[0]), float(c[1]), float(c[2]), 0.0f};
    raw_[i] = float(tf.evalOpacity(s));
    visible_[i + 1] = visible_[i] + (raw_[i] > 0.0f ? 1u : 0u);
  }
  if (tf.usesGradientOpacity()) {
    const int m = 1024;
    const double gmax = std::max(tf.gradientOpacity.back().x, 1e-12);
    gradient_.resize(m);
    for (int i = 0; i < m; ++i) gradient_[i] = float(tf.evalGradientOpacity(gmax * i / (m - 1)));
    gradientScale_ = float((m - 1) / gmax);
  }
  setStep(1.0);
}

void TransferTable::setStep(double stepOverUnit) {
  if (stepOverUnit == stepOverUnit_) return;
  stepOverUnit_ = stepOverUnit;
  for (std::size_t i = 0; i < entries_.size(); ++i)
    entries_[i].a = float(correctOpacity(double(raw_[i]), stepOverUnit));
}

}  // namespace tessera::transfer
