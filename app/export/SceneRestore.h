// SPDX-License-Identifier: MIT
#pragma once
// Restoring a view from an exported image: the scene embedded as "tessera:scene" (EmbeddedMetadata.h)
// parsed back with io::parseScene, also when its volume no longer resolves.
//
// io::parseScene insists that a file volume exists. An exported scene names only the volume's file or
// folder name, relative, so it resolves against the image's folder (an image saved beside its volume
// restores completely). When it does not, the scene is parsed with a placeholder volume (a 2^3
// constant fixture) in place of the volume object; the transfer function, appearance, camera, image
// size, crop, clip planes, volume transform and engine options come back exactly, and scene.volume
// holds only the name (as path, resolved against the image's folder) and the format, for a message
// such as "rendered from head.nrrd". The GUI keeps the volume it has and applies the rest. Every other
// error in the scene is util::Error as parseScene reports it.
#include <filesystem>
#include <optional>
#include <string_view>

#include "core/io/Scene.h"

namespace tessera::exporting {

struct RestoredScene {
  io::Scene scene;
  bool volumeResolved = false;  // scene.volume is complete and its file exists (or it is a fixture)
};

// Parses an embedded scene; relative volume names resolve against baseDir.
RestoredScene parseEmbeddedScene(std::string_view json, const std::string& sourceName,
                                 const std::filesystem::path& baseDir);

// readEmbeddedScene + parseEmbeddedScene against the image's folder; nullopt when the image carries
// no scene.
std::optional<RestoredScene> restoreSceneFromImage(const std::filesystem::path& image);

}  // namespace tessera::exporting
