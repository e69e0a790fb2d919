// SPDX-License-Identifier: MIT
#include "tests/support/TestScenes.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <mutex>

#include "core/io/NrrdVolumeIO.h"
#include "core/util/Error.h"

namespace tessera::testing {

std::shared_ptr<const volume::Volume> ctHead() {
  static std::mutex m;
  static std::shared_ptr<const volume::Volume> head;
  std::lock_guard lock(m);
  if (!head) {
    const std::filesystem::path p = std::filesystem::path(TESSERA_SAMPLE_DATA_DIR) / "ct-head" / "ct-head.nrrd";
    if (!std::filesystem::exists(p))
      throw util::Error(p.string(), "", "sample CT head missing: run scripts/fetch-sample-data.sh (or scripts/setup.sh)");
    head = std::make_shared<volume::Volume>(io::readNrrd(p));
  }
  return head;
}

std::shared_ptr<const volume::Volume> fixture(const std::string& name, glm::ivec3 dims, volume::VoxelType type,
                                              glm::dvec3 spacing) {
  volume::FixtureSpec s;
  s.name = name;
  s.dims = dims;
  s.type = type;
  s.spacing = spacing;
  return std::make_shared<volume::Volume>(volume::makeFixture(s));
}

transfer::TransferFunction boneTF() {
  transfer::TransferFunction tf;
  tf.color = {{150, {0.55, 0.25, 0.15}}, {300, {0.9, 0.8, 0.6}}, {1000, {1.0, 1.0, 0.95}}};
  tf.opacity = {{150, 0.0}, {300, 0.4}, {600, 0.8}, {3000, 0.85}};
  return tf;
}

transfer::TransferFunction softTissueTF() {
  transfer::TransferFunction tf;
  tf.color = {{-600, {0.6, 0.3, 0.2}}, {-100, {0.9, 0.6, 0.45}}, {200, {0.95, 0.85, 0.8}}, {1000, {1, 1, 1}}};
  tf.opacity = {{-600, 0.0}, {-400, 0.05}, {-100, 0.1}, {100, 0.15}, {300, 0.6}, {1500, 0.8}};
  return tf;
}

transfer::TransferFunction xrayRampTF(double lo, double hi) {
  transfer::TransferFunction tf;
  tf.color = {{lo, {1, 1, 1}}};
  tf.opacity = {{lo, 0.0}, {hi, 0.05}};
  return tf;
}

transfer::TransferFunction bandTF(double lo, double hi) {
  transfer::TransferFunction tf;
  tf.color = {{lo, {0.9, 0.3, 0.2}}, {hi, {0.3, 0.5, 0.9}}};
  const double w = 0.1 * (hi - lo);
  tf.opacity = {{lo, 0.0}, {lo + w, 0.9}, {hi - w, 0.9}, {hi, 0.0}};
  return tf;
}

render::Appearance appearance(bool shaded, double sampleDistance) {
  render::Appearance a;
  a.shading.enabled = shaded;
  a.shading.ambient = 0.15;
  a.shading.diffuse = 0.7;
  a.shading.specular = 0.3;
  a.shading.specularPower = 20.0;
  a.sampleDistance = sampleDistance;
  a.opacityUnitDistance = 1.0;
  return a;
}

render::View orbitView(const volume::Geometry& g, double azimuth, double elevation, bool parallel, int size,
                       double zoom) {
  render::View v;
  v.width = v.height = size;
  const glm::dvec3 c = g.centre();
  // A box of one voxel (or a flat one) still gets a camera at a sensible distance.
  const double r = std::max(0.5 * g.diagonal(), std::max({g.spacing.x, g.spacing.y, g.spacing.z}));
  const double az = glm::radians(azimuth), el = glm::radians(elevation);
  // Start anterior (eye at -y, LPS), +z up; azimuth about z, elevation towards +z.
  const glm::dvec3 dir(std::sin(az) * std::cos(el), -std::cos(az) * std::cos(el), std::sin(el));
  render::Camera cam;
  cam.parallel = parallel;
  cam.viewAngle = 30.0;
  const double dist = r / std::sin(glm::radians(cam.viewAngle) / 2.0) / zoom;
  cam.position = c + dir * std::max(dist, 1.05 * r);
  cam.focalPoint = c;
  cam.viewUp = std::abs(dir.z) > 0.99 ? glm::dvec3(0, -1, 0) : glm::dvec3(0, 0, 1);
  cam.parallelScale = r / zoom;
  v.camera = cam;
  return v;
}

}  // namespace tessera::testing
