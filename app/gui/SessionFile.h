// SPDX-License-Identifier: MIT
#pragma once
// Sessions: everything needed to resume work exactly. The engine's scene (volume reference,
// transfer function, appearance, camera, clip planes: docs/scene-format.md) plus the application's
// state (layout, window / level, crop box, crosshair, slab, preset name), as one JSON file:
//   {"tessera": "session", "version": 1, "scene": {...scene...}, "ui": {...}}
// Written atomically (QSaveFile: a crash mid-write leaves the previous file). Reading checks every
// value (the scene parser's messages, with the session file's name).
#include <QString>
#include <array>

#include <glm/glm.hpp>

#include "core/io/Scene.h"

namespace tessera::gui {

struct SessionState {
  io::Scene scene;
  bool hasUi = true;  // false for a bare scene (a scene file, an exported image): only its view applies
  QString layout = "2x2";
  double window = 400.0, level = 40.0;
  std::array<double, 6> cropBounds{};
  bool cropEnabled = false;
  glm::dvec3 crosshair{0.0};
  double slab = 0.0;
  QString preset;
};

QByteArray sessionJson(const SessionState& state);
SessionState parseSession(const QByteArray& json, const QString& sourceName, const QString& baseDir);
// Throws util::Error naming the file when it cannot be written or read.
void saveSession(const QString& path, const SessionState& state);
SessionState loadSession(const QString& path);

}  // namespace tessera::gui
