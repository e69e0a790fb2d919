// SPDX-License-Identifier: MIT
#include "tests/bench/vtk/VtkBenchScenes.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "core/volume/Fixtures.h"
#include "tests/bench/BenchScenes.h"
#include "tests/bench/BenchSharedData.h"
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

const std::vector<std::string>& allSceneNames() {
  static const std::vector<std::string> names{"head",   "big",    "chest",   "chest-big", "ml",
                                              "bonsai", "engine", "heptane", "fuel"};
  return names;
}

bool knownScene(const std::string& name) {
  const auto& n = allSceneNames();
  return std::find(n.begin(), n.end(), name) != n.end();
}

namespace {

bench::BenchVolume loadSource(const std::string& name, const std::filesystem::path& dataDir,
                              const std::filesystem::path& sharedDir) {
  if (name == "head" || name == "big") return bench::loadHead(dataDir);
  if (name == "chest" || name == "chest-big") return bench::loadSharedScene("chest", sharedDir);
  if (name == "ml") return bench::marschnerLobb(128);
  if (bench::isScivisScene(name)) return bench::loadSharedScene(name, sharedDir);
  throw std::invalid_argument("unknown scene " + name);
}

}  // namespace

SceneData loadScene(const std::string& name, const std::filesystem::path& dataDir,
                    const std::filesystem::path& sharedDir, int threads) {
  bench::BenchVolume source = loadSource(name, dataDir, sharedDir);
  SceneData s;
  s.kind = name == "ml" ? "field" : bench::isScivisScene(name) ? "scivis" : "ct";
  if (source.volume->geometry().direction != glm::dmat3(1.0)) {
    source.volume = std::make_shared<volume::Volume>(withIdentityDirection(*source.volume));
    s.reoriented = true;
  }
  s.dataLo = source.volume->minValue();
  s.dataHi = source.volume->maxValue();
  bench::BenchVolume v;
  if (name == "big")
    v = bench::resampleVolume(source, glm::ivec3(512, 512, 432), "big", threads);
  else if (name == "chest-big")
    v = bench::resampleVolume(source, glm::ivec3(1024, 1024, 512), "chest-big", threads);
  else
    v = std::move(source);
  s.name = name;
  s.description = v.description;
  if (s.reoriented)
    s.description +=
        "; voxels reordered to an identity direction matrix (same world positions; VTK 9.1's "
        "fixed-point and GPU mappers do not render other direction matrices correctly)";
  s.preparation = v.preparation;
  s.preparationMs = v.preparationMs;
  s.volume = std::move(v.volume);
  return s;
}

std::shared_ptr<const volume::Volume> truthVolume(const SceneData& scene, int factor) {
  if (scene.kind != "field" || factor <= 1) return scene.volume;
  const volume::Geometry& g = scene.volume->geometry();
  volume::FixtureSpec spec;
  spec.name = "marschner-lobb";
  spec.type = volume::VoxelType::Float32;
  spec.dims = (g.dims - 1) * factor + 1;
  spec.spacing = g.spacing / double(factor);
  spec.origin = g.origin;
  return std::make_shared<volume::Volume>(volume::makeFixture(spec));
}

namespace {

transfer::TransferFunction ramp(double lo, double hi, double opacity, std::array<double, 3> colour) {
  transfer::TransferFunction tf;
  tf.color = {{lo, colour}};
  tf.opacity = {{lo, 0.0}, {hi, opacity}};
  return tf;
}

// Non-CT transfer functions in fractions of the data range [lo, hi] (uint8 0..255 for scivis, the
// field's [0, 1] for ml): an opaque surface, a translucent layer under an opaque core.
transfer::TransferFunction fractionTF(const SceneData& s, const std::string& name) {
  const double lo = s.dataLo, w = s.dataHi - s.dataLo;
  auto at = [&](double f) { return lo + f * w; };
  if (name == "bone" && s.kind == "field") return testing::bandTF(0.4, 0.6);
  transfer::TransferFunction tf;
  if (name == "bone") {
    tf.color = {{at(0.0), {0.9, 0.8, 0.6}}, {at(1.0), {1.0, 1.0, 0.95}}};
    tf.opacity = {{at(0.0), 0.0}, {at(0.35), 0.0}, {at(0.6), 0.8}, {at(1.0), 0.8}};
  } else {
    tf.color = {{at(0.0), {0.8, 0.4, 0.3}}, {at(0.5), {0.9, 0.8, 0.6}}, {at(1.0), {1.0, 1.0, 1.0}}};
    tf.opacity = {{at(0.0), 0.0}, {at(0.08), 0.0}, {at(0.3), 0.1}, {at(0.6), 0.6}, {at(1.0), 0.6}};
  }
  return tf;
}

}  // namespace

Preset makePreset(const std::string& name, const SceneData& scene, double sampleDistance) {
  Preset p;
  p.name = name;
  const bool ct = scene.kind == "ct";
  if (name == "xray")
    p.tf = ct ? testing::xrayRampTF(scene.dataLo, scene.dataHi)
              : ramp(scene.dataLo, scene.dataHi, 0.05, {1, 1, 1});
  else if (name == "mip")
    p.tf = ramp(ct ? -1000.0 : scene.dataLo, ct ? 2000.0 : scene.dataHi, 1.0, {1, 1, 1});
  else if (name != "bone" && name != "soft-tissue")
    throw std::invalid_argument("unknown preset " + name);
  else if (ct)
    p.tf = name == "bone" ? testing::boneTF() : testing::softTissueTF();
  else
    p.tf = fractionTF(scene, name);
  p.appearance = testing::appearance(name != "xray" && name != "mip", sampleDistance);
  if (name == "mip") p.appearance.blend = render::BlendMode::Maximum;
  return p;
}

std::string presetDescription(const std::string& name, const std::string& kind) {
  const bool ct = kind == "ct";
  if (name == "bone")
    return ct                ? "boneTF(), shaded"
           : kind == "field" ? "bandTF(0.4, 0.6): an opaque band around 0.5, shaded"
                             : "opaque surface: opacity 0 up to 35% of the range, 0.8 from 60%, shaded";
  if (name == "soft-tissue")
    return ct ? "softTissueTF(), shaded"
              : "translucent layer: opacity 0 to 8%, 0.1 at 30%, 0.6 from 60% of the range, shaded";
  if (name == "xray")
    return std::string(ct ? "xrayRampTF(min, max)" : "a ramp over the data range") +
           ": white, opacity 0 to 0.05; unshaded";
  if (name == "mip")
    return std::string("maximum intensity, white, opacity 0 to 1 over ") +
           (ct ? "-1000 to 2000 HU" : "the data range") + "; unshaded";
  return name;
}

std::vector<OrbitStep> makeOrbit(const volume::Geometry& g, const OrbitSpec& spec) {
  std::vector<OrbitStep> out;
  if (spec.allSegments) {
    for (auto& v : bench::makeOrbit(g, spec.views, true, spec.parallel, spec.size, spec.zoom)) {
      OrbitStep o;
      o.index = v.index;
      o.segment = v.segment;
      o.azimuth = v.angle;
      o.view = std::move(v.view);
      out.push_back(std::move(o));
    }
    return out;
  }
  for (int i = 0; i < spec.views; ++i) {
    OrbitStep o;
    o.index = i;
    o.azimuth = 360.0 * i / spec.views;
    o.elevation = spec.elevations.empty() ? 0.0 : spec.elevations[std::size_t(i) % spec.elevations.size()];
    o.view = testing::orbitView(g, o.azimuth, o.elevation, spec.parallel, spec.size, spec.zoom);
    out.push_back(std::move(o));
  }
  return out;
}

}  // namespace tessera::vtkbench
