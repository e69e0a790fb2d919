// SPDX-License-Identifier: MIT
#include "core/render/RenderSettings.h"

#include <cmath>
#include <string>

#include "core/util/Error.h"

namespace tessera::render {
namespace {
void require(bool ok, const char* where, const std::string& reason) {
  if (!ok) throw util::Error("<settings>", where, reason);
}
bool finite(double v) { return std::isfinite(v); }
}  // namespace

void Appearance::validate() const {
  require(finite(shading.ambient) && shading.ambient >= 0.0 && shading.ambient <= 1.0, "shading.ambient",
          "must lie in [0, 1]");
  require(finite(shading.diffuse) && shading.diffuse >= 0.0 && shading.diffuse <= 1.0, "shading.diffuse",
          "must lie in [0, 1]");
  require(finite(shading.specular) && shading.specular >= 0.0 && shading.specular <= 1.0,
          "shading.specular", "must lie in [0, 1]");
  require(finite(shading.specularPower) && shading.specularPower >= 1.0 && shading.specularPower <= 128.0,
          "shading.specularPower", "must lie in [1, 128]");
  require(finite(sampleDistance) && sampleDistance > 0.0, "sampleDistance", "must be positive");
  require(finite(opacityUnitDistance) && opacityUnitDistance > 0.0, "opacityUnitDistance",
          "must be positive");
  require(terminationThreshold > 0.0 && terminationThreshold <= 1.0, "terminationThreshold",
          "must lie in (0, 1]");
  require(!std::isnan(averageRange[0]) && !std::isnan(averageRange[1]) && averageRange[0] <= averageRange[1],
          "averageRange", "needs min <= max (infinite ends allowed)");
  for (double v : isoValues) require(finite(v), "isoValues", "must be finite");
}

void View::validate() const {
  require(width >= 1 && width <= 16384, "width", "must lie in [1, 16384]");
  require(height >= 1 && height <= 16384, "height", "must lie in [1, 16384]");
  camera.validate();
  if (crop.enabled)
    for (int a = 0; a < 3; ++a)
      require(finite(crop.min[a]) && finite(crop.max[a]) && crop.min[a] <= crop.max[a], "crop",
              "min must not exceed max on any axis");
  require((crop.regions & ~kCropAllRegions) == 0, "crop.regions",
          "holds bits beyond the 27 regions (0x7ffffff), got " + std::to_string(crop.regions));
  const glm::dmat4& m = volumeToWorld;
  bool affine = m[0][3] == 0.0 && m[1][3] == 0.0 && m[2][3] == 0.0 && m[3][3] == 1.0;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) affine = affine && finite(m[c][r]);
  const double det = glm::determinant(glm::dmat3(m));
  require(affine && det != 0.0 && finite(det), "volumeToWorld", "must be a finite, invertible affine matrix");
  for (const ClipPlane& p : clipPlanes)
    require(finite(glm::length(p.point)) && glm::length(p.normal) > 0.0 && finite(glm::length(p.normal)),
            "clipPlanes", "each plane needs a finite point and a non-zero finite normal");
  require(depthLimit.empty() || depthLimit.size() == std::size_t(width) * std::size_t(height), "depthLimit",
          "must be empty or hold width * height values");
  lighting.validate();
}

void Lighting::validate() const {
  auto colour = [](const glm::dvec3& c) { return finite(c.x + c.y + c.z) && c.x >= 0.0 && c.y >= 0.0 && c.z >= 0.0; };
  require(lights.size() <= kMaxLights, "lighting.lights", "at most " + std::to_string(kMaxLights) + " lights");
  require(colour(ambient), "lighting.ambient", "must be finite and not negative");
  for (const Light& l : lights) {
    require(colour(l.diffuse) && colour(l.specular), "lighting.lights", "colours must be finite and not negative");
    if (l.kind == LightKind::Headlight) continue;
    const double length = glm::length(l.direction);
    require(finite(length) && length > 0.0, "lighting.lights", "a light's direction must be finite and non-zero");
    if (l.kind != LightKind::Positional) continue;
    require(finite(glm::length(l.position)), "lighting.lights", "a light's position must be finite");
    require(colour(l.attenuation) && l.attenuation.x + l.attenuation.y + l.attenuation.z > 0.0, "lighting.lights",
            "attenuation must be finite, not negative and not all zero");
    require(finite(l.coneAngle) && l.coneAngle > 0.0 && l.coneAngle <= 180.0, "lighting.lights",
            "coneAngle must lie in (0, 180] degrees");
    require(finite(l.exponent) && l.exponent >= 0.0 && l.exponent <= 128.0, "lighting.lights", "exponent must lie in [0, 128]");
  }
}

void EngineOptions::validate() const {
  require(brickSize >= 2 && brickSize <= 256 && (brickSize & (brickSize - 1)) == 0, "brickSize",
          "must be a power of two in [2, 256], got " + std::to_string(brickSize));
  require(threads >= 0 && threads <= 256, "threads", "must lie in [0, 256] (0: all hardware threads)");
  require(subsample >= 1 && subsample <= 16, "subsample", "must lie in [1, 16]");
  require(isaSupported(isa), "isa", std::string(isaName(isa)) + " is not supported by this CPU");
}

}  // namespace tessera::render
