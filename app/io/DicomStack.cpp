// SPDX-License-Identifier: MIT
// planStack: slice order, spacing, tilt and resampling of a DICOM series (rules in DicomStack.h).
#include "app/io/DicomStack.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

#include "core/util/Error.h"

namespace tessera::loaders {
namespace {

std::string mm(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g mm", v);
  return b;
}

std::string number(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

double maxAbs(const glm::dvec3& v) { return std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)}); }

}  // namespace

StackPlan planStack(const std::vector<StackInput>& frames, int columns, int rows, const std::string& source) {
  auto refuse = [&](const std::string& why) { return util::Error(source, "geometry", why); };
  if (frames.empty()) throw refuse("the series has no frames");
  const StackInput& first = frames.front();
  const glm::dvec3 r = glm::normalize(first.row), c = glm::normalize(first.column);
  if (!(std::abs(glm::dot(r, c)) < 1e-3) || !std::isfinite(glm::dot(r, c)))
    throw refuse("Image Orientation (Patient) is not two perpendicular unit vectors");
  const glm::dvec3 normal = glm::normalize(glm::cross(r, c));
  for (std::size_t i = 1; i < frames.size(); ++i) {
    if (maxAbs(glm::normalize(frames[i].row) - r) > 1e-4 || maxAbs(glm::normalize(frames[i].column) - c) > 1e-4)
      throw refuse("the frames have different orientations (" + first.name + " and " + frames[i].name + ")");
    if (std::abs(frames[i].pixelSpacing.x - first.pixelSpacing.x) > 1e-4 ||
        std::abs(frames[i].pixelSpacing.y - first.pixelSpacing.y) > 1e-4)
      throw refuse("the frames have different pixel spacings (" + first.name + " and " + frames[i].name + ")");
  }
  if (!(first.pixelSpacing.x > 0.0) || !(first.pixelSpacing.y > 0.0) || !std::isfinite(first.pixelSpacing.x) ||
      !std::isfinite(first.pixelSpacing.y))
    throw refuse("Pixel Spacing is " + number(first.pixelSpacing.y) + "\\" + number(first.pixelSpacing.x) + " in " +
                 first.name + ": it must be two positive numbers (millimetres between rows, between columns)");

  StackPlan plan;
  const int n = int(frames.size());
  plan.order.resize(n);
  std::iota(plan.order.begin(), plan.order.end(), 0);
  std::vector<double> along(n);
  for (int i = 0; i < n; ++i) along[i] = glm::dot(frames[i].position, normal);
  std::stable_sort(plan.order.begin(), plan.order.end(), [&](int a, int b) { return along[a] < along[b]; });

  volume::Geometry& g = plan.geometry;
  g.dims = {columns, rows, n};
  g.spacing = {first.pixelSpacing.x, first.pixelSpacing.y, 1.0};
  g.origin = frames[plan.order.front()].position;
  glm::dvec3 kAxis = normal;

  if (n == 1) {
    g.spacing.z = first.sliceThickness > 0.0 ? first.sliceThickness : first.pixelSpacing.x;
    plan.lower = {0};
    plan.weight = {0.0};
  } else {
    std::vector<double> gaps(n - 1);
    for (int i = 0; i + 1 < n; ++i) gaps[i] = along[plan.order[i + 1]] - along[plan.order[i]];
    std::vector<double> sorted = gaps;
    std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
    const double median = sorted[sorted.size() / 2];
    for (int i = 0; i + 1 < n; ++i) {
      if (gaps[i] <= 0.01 * median || gaps[i] < 1e-6)
        throw refuse(frames[plan.order[i]].name + " and " + frames[plan.order[i + 1]].name +
                     " lie at the same position (" + mm(along[plan.order[i]]) +
                     " along the normal): the series holds more than one volume");
    }
    // The line through the positions: from the first to the last, checked at every slice.
    const glm::dvec3 p0 = frames[plan.order.front()].position, p1 = frames[plan.order.back()].position;
    const double length = along[plan.order.back()] - along[plan.order.front()];
    const glm::dvec3 perSlice = (p1 - p0) / length;  // position change per mm along the normal
    for (int i = 0; i < n; ++i) {
      const glm::dvec3 expected = p0 + perSlice * (along[i] - along[plan.order.front()]);
      const double off = glm::length(frames[i].position - expected);
      if (off > 0.01 * median + 0.01)
        throw refuse("the slice positions do not lie on one line (" + frames[i].name + " is " + mm(off) + " off it)");
    }
    kAxis = glm::normalize(perSlice);
    plan.tiltDegrees = std::acos(std::clamp(glm::dot(kAxis, normal), -1.0, 1.0)) * 180.0 / 3.14159265358979323846;
    if (plan.tiltDegrees > 0.01) {
      char b[160];
      std::snprintf(b, sizeof b,
                    "gantry tilt of %.2f degrees: the slices are sheared along the table, kept exact (not resampled)",
                    plan.tiltDegrees);
      plan.warnings.push_back(b);
    } else {
      kAxis = normal;
      plan.tiltDegrees = 0.0;
    }
    // The spacing along kAxis for one median gap along the normal.
    const double stretch = 1.0 / glm::dot(kAxis, normal);
    const double lo = *std::min_element(gaps.begin(), gaps.end()), hi = *std::max_element(gaps.begin(), gaps.end());
    const double tolerance = 0.01 * median + 0.001;
    plan.resampled = hi - median > tolerance || median - lo > tolerance;
    if (!plan.resampled) {
      g.spacing.z = length / double(n - 1) * stretch;
      plan.lower.resize(n);
      std::iota(plan.lower.begin(), plan.lower.end(), 0);
      plan.weight.assign(n, 0.0);
      plan.lower.back() = n - 2;  // the last slice: weight 1 on the upper neighbour
      plan.weight.back() = 1.0;
    } else {
      const int out = int(std::lround(length / median)) + 1;
      const double step = length / double(out - 1);
      g.dims.z = out;
      g.spacing.z = step * stretch;
      int missing = 0;
      for (double gap : gaps) missing += std::max(0, int(std::lround(gap / median)) - 1);
      std::string w = "slice spacing varies from " + mm(lo) + " to " + mm(hi);
      if (missing > 0) w += " (" + std::to_string(missing) + " slice" + (missing > 1 ? "s" : "") + " missing)";
      w += ": resampled to " + std::to_string(out) + " slices " + mm(step) + " apart by linear interpolation";
      plan.warnings.push_back(w);
      int i = 0;
      for (int z = 0; z < out; ++z) {
        const double t = double(z) * step + along[plan.order.front()];
        while (i < n - 2 && along[plan.order[i + 1]] <= t) ++i;
        const double a = along[plan.order[i]], b = along[plan.order[i + 1]];
        plan.lower.push_back(i);
        plan.weight.push_back(std::clamp((t - a) / (b - a), 0.0, 1.0));
      }
    }
  }
  g.direction = glm::dmat3(r, c, kAxis);
  return plan;
}

}  // namespace tessera::loaders
