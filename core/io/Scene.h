// SPDX-License-Identifier: MIT
#pragma once
// tessera::io::Scene - the JSON scene file (docs/scene-format.md): what to render and how.
//
// Used by tessera-render, the tests, the benchmarks and (later) the GUI's sessions. Parsing is strict:
// unknown keys, wrong types, out-of-range values and missing files are util::Error with the file name
// and the JSON path of the offending value (e.g. "scene.json: camera.viewAngle: must lie in (0, 180)").
// Relative volume paths are resolved against the scene file's folder.
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

#include "core/io/VolumeFormat.h"
#include "core/render/RenderSettings.h"
#include "core/transfer/TransferFunction.h"
#include "core/util/Json.h"
#include "core/volume/Fixtures.h"
#include "core/volume/Volume.h"

namespace tessera::io {

// Where the volume comes from: a file or folder, or a procedural fixture.
struct VolumeSource {
  std::filesystem::path path;  // absolute after parsing
  // VolumeFormat.h: nrrd, raw, nifti, metaimage, dicom (file, DICOMDIR or folder), stack (folder or
  // multi-page TIFF) or a fixture. Core reads nrrd (raw encoding), raw (its four types) and fixtures;
  // the others need the application's loaders (a VolumeFileReader).
  VolumeFormat format = VolumeFormat::Nrrd;
  // raw files only
  glm::ivec3 dims{0};
  std::string rawType = "int16";  // uint8, int8, uint16, int16, uint32, int32, float32, float64
  volume::VoxelType type = volume::VoxelType::Int16;  // rawType when it is one of the engine's types
  bool bigEndian = false;
  std::uint64_t headerOffset = 0;
  glm::dvec3 spacing{1.0};  // raw files and image stacks
  glm::dvec3 origin{0.0};
  // DICOM only: the Series Instance UID to load ("" = the default series: the largest CT / MR)
  std::string series;
  // fixtures only
  volume::FixtureSpec fixture;
};

// A camera fitted to the volume at load time instead of explicit coordinates.
struct CameraFit {
  std::string view = "anterior";  // anterior, posterior, left, right, superior, inferior
  double zoom = 1.0;
  double azimuth = 0.0;    // degrees about the view-up axis, after the standard view
  double elevation = 0.0;  // degrees about the right axis
  bool parallel = false;
  double viewAngle = 30.0;
};

struct Scene {
  VolumeSource volume;
  transfer::TransferFunction transfer;
  render::Appearance appearance;
  render::View view;
  std::optional<CameraFit> cameraFit;  // set when the file asked for "camera": {"fit": ...}
  render::EngineOptions engine;
};

// Parses scene text; sourceName names it in errors, baseDir resolves relative paths.
Scene parseScene(std::string_view text, const std::string& sourceName, const std::filesystem::path& baseDir);
// The same from a JSON value (a session holds its scene as one).
Scene sceneFromJson(const util::Json& root, const std::string& sourceName, const std::filesystem::path& baseDir);
util::Json sceneToJson(const Scene& scene);

// The sections that presets and sessions share with scene files, one reader and one writer each, with
// the scene file's keys, checks and messages (paths "transfer.opacity[2]", "shading.power", "blend").
transfer::TransferFunction transferFromJson(const util::Json& v, const std::string& sourceName);
util::Json transferToJson(const transfer::TransferFunction& tf);  // no "gradientOpacity" when it has none
render::Shading shadingFromJson(const util::Json& v, const std::string& sourceName);
util::Json shadingToJson(const render::Shading& s);
render::BlendMode blendFromJson(const util::Json& v, const std::string& sourceName);
util::Json blendToJson(render::BlendMode b);
// Reads and parses a scene file.
Scene loadScene(const std::filesystem::path& file);
// Serialises a scene (explicit camera; a fitted camera is written as the fit). parseScene(writeScene(s))
// gives back s.
std::string writeScene(const Scene& scene);

// Loads the scene's volume and, if the scene asked for a fitted camera, sets view.camera from the
// volume's geometry. File volumes go to `fileReader` when one is given (the application passes its
// loaders, which read every format); without one, core's readers take nrrd and raw and refuse the rest.
using VolumeFileReader = std::function<volume::Volume(const VolumeSource&)>;
volume::Volume loadSceneVolume(Scene& scene, const VolumeFileReader& fileReader = {});

}  // namespace tessera::io
