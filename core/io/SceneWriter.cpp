// SPDX-License-Identifier: MIT
// writeScene: a Scene as the JSON that parseScene (Scene.cpp) reads back to the same scene.
#include <string>
#include <utility>

#include "core/io/Scene.h"
#include "core/util/Json.h"

namespace tessera::io {
namespace {

using util::Json;

Json vec3Json(const glm::dvec3& v) {
  return Json(Json::Array{v.x, v.y, v.z});
}
Json ivec3Json(const glm::ivec3& v) {
  return Json(Json::Array{v.x, v.y, v.z});
}

}  // namespace

Json transferToJson(const transfer::TransferFunction& t) {
  Json tf = Json::object();
  Json color = Json::array(), opacity = Json::array(), gradient = Json::array();
  for (const auto& p : t.color) color.push(Json(Json::Array{p.x, p.rgb[0], p.rgb[1], p.rgb[2]}));
  for (const auto& p : t.opacity) opacity.push(Json(Json::Array{p.x, p.alpha}));
  for (const auto& p : t.gradientOpacity) gradient.push(Json(Json::Array{p.x, p.alpha}));
  tf.set("color", std::move(color));
  tf.set("opacity", std::move(opacity));
  if (t.usesGradientOpacity()) tf.set("gradientOpacity", std::move(gradient));
  return tf;
}

Json shadingToJson(const render::Shading& s) {
  Json shading = Json::object();
  shading.set("enabled", s.enabled);
  shading.set("ambient", s.ambient);
  shading.set("diffuse", s.diffuse);
  shading.set("specular", s.specular);
  shading.set("power", s.specularPower);
  return shading;
}

Json blendToJson(render::BlendMode b) {
  return Json(std::string(render::kBlendModeNames[int(b)]));
}

std::string writeScene(const Scene& s) {
  return sceneToJson(s).dump();
}

Json sceneToJson(const Scene& s) {
  Json root = Json::object();
  root.set("version", 1);

  Json vol = Json::object();
  const VolumeSource& src = s.volume;
  if (src.format == VolumeFormat::Fixture) {
    const volume::FixtureSpec& f = src.fixture;
    vol.set("fixture", f.name);
    vol.set("dims", ivec3Json(f.dims));
    vol.set("type", volume::voxelTypeName(f.type));
    vol.set("spacing", vec3Json(f.spacing));
    vol.set("origin", vec3Json(f.origin));
    Json params = Json::object();
    for (const auto& [key, value] : f.params) params.set(key, value);
    vol.set("params", std::move(params));
  } else {
    vol.set("path", src.path.string());
    vol.set("format", std::string(formatName(src.format)));
    if (src.format == VolumeFormat::Raw) {
      vol.set("dims", ivec3Json(src.dims));
      vol.set("type", src.rawType);
      vol.set("endian", src.bigEndian ? "big" : "little");
      vol.set("offset", double(src.headerOffset));
      vol.set("spacing", vec3Json(src.spacing));
      vol.set("origin", vec3Json(src.origin));
    }
    if (src.format == VolumeFormat::Stack) vol.set("spacing", vec3Json(src.spacing));
    if (src.format == VolumeFormat::Dicom && !src.series.empty()) vol.set("series", src.series);
  }
  root.set("volume", std::move(vol));

  root.set("transfer", transferToJson(s.transfer));
  const render::Appearance& a = s.appearance;
  root.set("shading", shadingToJson(a.shading));
  root.set("interpolation", a.interpolation == render::Interpolation::Linear ? "linear" : "nearest");
  root.set("blend", blendToJson(a.blend));
  if (!a.isoValues.empty()) {
    Json iso = Json::array();
    for (double v : a.isoValues) iso.push(Json(v));
    root.set("isoValues", std::move(iso));
  }
  if (a.averageRange != render::Appearance().averageRange) {
    // JSON has no infinity: an open end is written as the largest double.
    const double big = std::numeric_limits<double>::max();
    root.set("averageRange", Json(Json::Array{std::clamp(a.averageRange[0], -big, big),
                                              std::clamp(a.averageRange[1], -big, big)}));
  }
  root.set("sampleDistance", a.sampleDistance);
  if (a.jitter) root.set("jitter", true);
  root.set("opacityUnitDistance", a.opacityUnitDistance);
  root.set("terminationThreshold", a.terminationThreshold);

  Json camera = Json::object();
  if (s.cameraFit) {
    const CameraFit& f = *s.cameraFit;
    camera.set("fit", f.view);
    camera.set("zoom", f.zoom);
    camera.set("azimuth", f.azimuth);
    camera.set("elevation", f.elevation);
    camera.set("parallel", f.parallel);
    camera.set("viewAngle", f.viewAngle);
  } else {
    const render::Camera& c = s.view.camera;
    camera.set("position", vec3Json(c.position));
    camera.set("focalPoint", vec3Json(c.focalPoint));
    camera.set("viewUp", vec3Json(c.viewUp));
    camera.set("viewAngle", c.viewAngle);
    camera.set("parallelScale", c.parallelScale);
    camera.set("parallel", c.parallel);
    if (c.windowCenter != glm::dvec2(0.0)) camera.set("windowCenter", Json(Json::Array{c.windowCenter.x, c.windowCenter.y}));
  }
  root.set("camera", std::move(camera));

  Json image = Json::object();
  image.set("width", s.view.width);
  image.set("height", s.view.height);
  root.set("image", std::move(image));
  if (s.view.crop.enabled) {
    Json crop = Json::object();
    crop.set("min", vec3Json(s.view.crop.min));
    crop.set("max", vec3Json(s.view.crop.max));
    if (s.view.crop.regions != render::kCropSubVolume) crop.set("regions", double(s.view.crop.regions));
    root.set("crop", std::move(crop));
  }
  if (!s.view.clipPlanes.empty()) {
    Json planes = Json(Json::Array{});
    for (const render::ClipPlane& c : s.view.clipPlanes) {
      Json plane = Json::object();
      plane.set("point", vec3Json(c.point));
      plane.set("normal", vec3Json(c.normal));
      planes.push(std::move(plane));
    }
    root.set("clipPlanes", std::move(planes));
  }
  if (!(s.view.lighting == render::Lighting())) {
    const render::Lighting& l = s.view.lighting;
    Json lighting = Json::object();
    Json lights = Json(Json::Array{});
    for (const render::Light& light : l.lights) {
      Json entry = Json::object();
      entry.set("type", std::string(render::kLightKindNames[int(light.kind)]));
      if (light.kind != render::LightKind::Headlight) entry.set("direction", vec3Json(light.direction));
      if (light.kind == render::LightKind::Positional) {
        entry.set("position", vec3Json(light.position));
        entry.set("coneAngle", light.coneAngle);
        entry.set("exponent", light.exponent);
        entry.set("attenuation", vec3Json(light.attenuation));
      }
      entry.set("diffuseColor", vec3Json(light.diffuse));
      entry.set("specularColor", vec3Json(light.specular));
      lights.push(std::move(entry));
    }
    lighting.set("lights", std::move(lights));
    lighting.set("ambient", vec3Json(l.ambient));
    lighting.set("twoSided", l.twoSided);
    root.set("lighting", std::move(lighting));
  }
  if (s.view.volumeToWorld != glm::dmat4(1.0)) {
    Json m = Json(Json::Array{});
    for (int row = 0; row < 4; ++row)
      for (int col = 0; col < 4; ++col) m.push(Json(s.view.volumeToWorld[col][row]));
    root.set("volumeTransform", std::move(m));
  }

  const render::EngineOptions& e = s.engine;
  Json engine = Json::object();
  engine.set("brickSize", e.brickSize);
  engine.set("entryPoints", e.entryPoints);
  engine.set("cellCache", e.cellCache);
  engine.set("brickSkipping", e.brickSkipping);
  engine.set("gradientCache", e.gradientCache);
  engine.set("earlyTermination", e.earlyTermination);
  engine.set("threads", e.threads);
  engine.set("subsample", e.subsample);
  if (e.isa != render::Isa::Auto) engine.set("isa", std::string(render::isaName(e.isa)));
  root.set("engine", std::move(engine));
  return root;
}

}  // namespace tessera::io
