// SPDX-License-Identifier: MIT
#include "app/export/SceneRestore.h"

#include "app/export/EmbeddedMetadata.h"
#include "core/util/Error.h"
#include "core/util/Json.h"

namespace tessera::exporting {
namespace {

namespace fs = std::filesystem;
using util::Json;

Json placeholderVolume() {
  Json v = Json::object();
  v.set("fixture", "constant");
  v.set("dims", Json(Json::Array{2, 2, 2}));
  return v;
}

}  // namespace

RestoredScene parseEmbeddedScene(std::string_view json, const std::string& sourceName,
                                 const fs::path& baseDir) {
  Json root = Json::parse(json, sourceName);
  const Json* volume = root.isObject() ? root.find("volume") : nullptr;
  if (!volume || !volume->isObject() || !volume->find("path"))  // a fixture, or malformed: parseScene says
    return {io::parseScene(json, sourceName, baseDir), true};
  try {
    return {io::parseScene(json, sourceName, baseDir), true};
  } catch (const util::Error& e) {
    if (e.where() != "volume.path") throw;
  }
  const Json* path = volume->find("path");
  const Json* format = volume->find("format");
  io::VolumeSource source;
  if (path->isString()) source.path = (baseDir / path->asString()).lexically_normal();
  // The format the scene names, else what the file's name says (the file is not here to read).
  const std::optional<io::VolumeFormat> named = format && format->isString() ? io::formatNamed(format->asString()) : std::nullopt;
  if (format && format->isString() && !named)
    throw util::Error(sourceName, "volume.format", "unknown format '" + format->asString() + "'");
  const std::optional<io::VolumeFormat> guessed = named ? named : io::detectFormat(source.path);
  if (guessed) source.format = *guessed;
  root.set("volume", placeholderVolume());
  RestoredScene restored{io::parseScene(root.dump(), sourceName, baseDir), false};
  restored.scene.volume = source;
  return restored;
}

std::optional<RestoredScene> restoreSceneFromImage(const fs::path& image) {
  const std::optional<std::string> json = readEmbeddedScene(image);
  if (!json) return std::nullopt;
  std::error_code ec;
  fs::path folder = fs::absolute(image, ec).parent_path();
  if (ec) folder = image.parent_path();
  return parseEmbeddedScene(*json, image.string() + ": " + kSceneKey, folder);
}

}  // namespace tessera::exporting
