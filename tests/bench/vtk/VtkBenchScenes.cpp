// SPDX-License-Identifier: MIT
#include "tests/bench/vtk/VtkBenchScenes.h"

#include <cmath>
#include <cstring>
#include <stdexcept>

#include "tests/bench/BenchScenes.h"
#include "tests/support/TestScenes.h"

namespace tessera::vtkbench {
namespace {

// Which axes the direction matrix reverses; throws unless it is diagonal with entries +-1.
glm::bvec3 reversedAxes(const glm::dmat3& d) {
  glm::bvec3 reversed(false);
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) {
      const double v = d[c][r];
      if (r == c ? std::abs(v) != 1.0 : v != 0.0)
        throw std::invalid_argument(
            "tessera-vtk-bench needs an axis-aligned volume (direction diagonal, +-1)");
      if (r == c) reversed[c] = v < 0.0;
    }
  return reversed;
}

}  // namespace

volume::Volume withIdentityDirection(const volume::Volume& v) {
  const glm::bvec3 rev = reversedAxes(v.geometry().direction);
  volume::Geometry g = v.geometry();
  const glm::ivec3 n = g.dims;
  for (int a = 0; a < 3; ++a)
    if (rev[a]) g.origin += v.geometry().direction[a] * (g.spacing[a] * double(n[a] - 1));
  g.direction = glm::dmat3(1.0);
  volume::Volume out(v.type(), g);
  const std::size_t bytes = v.byteSize() / v.voxelCount();
  for (int k = 0; k < n.z; ++k)
    for (int j = 0; j < n.y; ++j)
      for (int i = 0; i < n.x; ++i) {
        const int si = rev.x ? n.x - 1 - i : i, sj = rev.y ? n.y - 1 - j : j, sk = rev.z ? n.z - 1 - k : k;
        std::memcpy(out.bytes() + out.linearIndex(i, j, k) * bytes,
                    v.bytes() + v.linearIndex(si, sj, sk) * bytes, bytes);
      }
  out.updateRange();
  return out;
}

SceneData loadScene(const std::string& name, const std::filesystem::path& dataDir, int threads) {
  bench::BenchVolume head = bench::loadHead(dataDir);
  SceneData s;
  if (head.volume->geometry().direction != glm::dmat3(1.0)) {
    head.volume = std::make_shared<volume::Volume>(withIdentityDirection(*head.volume));
    s.reoriented = true;
  }
  s.headLo = head.volume->minValue();
  s.headHi = head.volume->maxValue();
  bench::BenchVolume v;
  if (name == "head")
    v = std::move(head);
  else if (name == "big")
    v = bench::resampleVolume(head, glm::ivec3(512, 512, 432), "big", threads);
  else
    throw std::invalid_argument("unknown scene " + name);
  s.name = v.name;
  s.description = v.description;
  if (s.reoriented)
    s.description += "; voxels reordered to an identity direction matrix (same world positions; VTK 9.1's "
                     "fixed-point and GPU mappers do not render the NRRD's diag(1, -1, 1) correctly)";
  s.preparation = v.preparation;
  s.preparationMs = v.preparationMs;
  s.volume = std::move(v.volume);
  return s;
}

Preset makePreset(const std::string& name, const SceneData& scene, double sampleDistance) {
  Preset p;
  p.name = name;
  if (name == "bone")
    p.tf = testing::boneTF();
  else if (name == "soft-tissue")
    p.tf = testing::softTissueTF();
  else if (name == "xray")
    p.tf = testing::xrayRampTF(scene.headLo, scene.headHi);
  else
    throw std::invalid_argument("unknown preset " + name);
  p.appearance = testing::appearance(name != "xray", sampleDistance);
  return p;
}

std::string presetDescription(const std::string& name) {
  if (name == "bone") return "boneTF(), shaded";
  if (name == "soft-tissue") return "softTissueTF(), shaded";
  if (name == "xray") return "xrayRampTF(head min, head max): white, opacity 0 to 0.05; unshaded";
  return name;
}

std::vector<OrbitStep> makeOrbit(const volume::Geometry& g, int views, const std::vector<double>& elevations,
                                 bool parallel, int size) {
  std::vector<OrbitStep> out;
  for (int i = 0; i < views; ++i) {
    OrbitStep o;
    o.index = i;
    o.azimuth = 360.0 * i / views;
    o.elevation = elevations.empty() ? 0.0 : elevations[std::size_t(i) % elevations.size()];
    o.view = testing::orbitView(g, o.azimuth, o.elevation, parallel, size, 1.0);
    out.push_back(std::move(o));
  }
  return out;
}

}  // namespace tessera::vtkbench
