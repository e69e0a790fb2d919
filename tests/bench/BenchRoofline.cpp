// SPDX-License-Identifier: MIT
#include "tests/bench/BenchRoofline.h"

#include <algorithm>
#include <cstring>

namespace tessera::bench {
namespace {

constexpr double kTargetRooflineFraction = 0.5;

std::string rooflinePresetOf(const RunSummary& r) {
  if (r.preset == "mip") return "mip";
  return r.shaded ? "xray" : "xray-unshaded";
}

}  // namespace

BenchVolume rooflineVolume(const BenchVolume& head) {
  const volume::Volume& src = *head.volume;
  const glm::ivec3 n(kRooflineEdge), at = (src.dims() - n) / 2;
  volume::Geometry g = src.geometry();
  g.dims = n;
  g.origin = src.geometry().origin + g.direction * (glm::dvec3(at) * g.spacing);
  auto out = std::make_shared<volume::Volume>(src.type(), g);
  const std::size_t bytes = src.byteSize() / src.voxelCount();
  for (int k = 0; k < n.z; ++k)
    for (int j = 0; j < n.y; ++j)
      std::memcpy(out->bytes() + out->linearIndex(0, j, k) * bytes,
                  src.bytes() + src.linearIndex(at.x, at.y + j, at.z + k) * bytes, bytes * std::size_t(n.x));
  out->updateRange();
  BenchVolume b;
  b.name = "roofline";
  b.description = "32x32x32 block from the centre of the head (" + head.name + "), int16, 64 KiB";
  b.preparation = "copy";
  b.volume = std::move(out);
  return b;
}

bool isRooflinePreset(const std::string& name) {
  return name == "xray" || name == "xray-unshaded" || name == "mip";
}

const RunSummary* rooflineFor(const std::vector<RunSummary>& runs, const RunSummary& real) {
  const std::string preset = rooflinePresetOf(real);
  for (const auto& r : runs)
    if (r.experiment == "roofline" && r.preset == preset && r.projection == real.projection) return &r;
  return nullptr;
}

void rooflineSection(Markdown& md, const Results& results) {
  std::vector<std::vector<std::string>> roof, ratio;
  for (const auto& r : results.runs)
    if (r.experiment == "roofline")
      roof.push_back({r.preset, r.shaded ? "yes" : "no", r.projection, std::to_string(r.ms.count),
                      fixed(r.ms.median, 2), millions(r.rate), millions(r.shadedRate)});
  if (roof.empty()) return;
  for (const auto& r : results.runs) {
    if (r.experiment != "orbit") continue;
    const RunSummary* top = rooflineFor(results.runs, r);
    if (!top || top->rate <= 0.0) continue;
    ratio.push_back({r.scene, r.preset, r.projection, millions(r.rate),
                     top->preset + " " + millions(top->rate), fixed(100.0 * r.rate / top->rate, 1) + "%"});
  }
  md.heading(2, "In-cache roofline");
  md.paragraph(
      "The same kernel (render::Raycaster, all accelerations on, the run's image size and orbit) on one "
      "thread (the block is one brick: a second worker would idle) on a "
      "32^3 int16 block from inside the head: 64 KiB of voxels, in L2, at 1/8 of the run's sample distance "
      "(rays as long in samples as through the real volumes). Presets whose every sample counts (no empty "
      "space, no early termination). Msamples/s/core: all samples / time / threads.");
  md.table(
      {"preset", "shaded", "projection", "views", "median ms", "Msamples/s/core", "shaded Msamples/s/core"},
      roof, 3);
  md.paragraph(
      "Real runs against it (shaded composite presets against the shaded ramp, unshaded against "
      "the unshaded ramp, MIP against MIP):");
  md.table({"scene", "preset", "projection", "Msamples/s/core", "roofline", "fraction"}, ratio, 3);
}

std::vector<std::vector<std::string>> rooflineTargets(const Results& results) {
  std::vector<std::vector<std::string>> rows;
  for (const auto& r : results.runs) {
    if (r.experiment != "orbit" || (r.preset != "xray" && r.preset != "xray-unshaded")) continue;
    const RunSummary* top = rooflineFor(results.runs, r);
    if (!top || top->rate <= 0.0) continue;
    const double f = r.rate / top->rate;
    rows.push_back({"samples/s/core >= 50% of the in-cache roofline (issue 6; " + r.scene + ", " + r.preset +
                        ", " + r.projection + ")",
                    fixed(100.0 * f, 1) + "%", f >= kTargetRooflineFraction ? "met" : "**missed**"});
  }
  return rows;
}

}  // namespace tessera::bench
