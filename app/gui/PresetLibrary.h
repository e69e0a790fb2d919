// SPDX-License-Identifier: MIT
#pragma once
// tessera::gui::PresetLibrary - transfer-function presets: the built-in ones shipped as data files and
// the ones the user saved. Format and search order: docs/presets.md.
//
// A preset is a JSON file {"name", "modality", "description"?, "transfer", "shading"?, "blend"?}, where
// "transfer", "shading" and "blend" are exactly the scene file's (docs/scene-format.md; "mip" is
// accepted for "maximum"). Parsing wraps them in a minimal scene and runs io::parseScene, so a preset is
// checked by the same code as a scene and its errors read the same ("ct-bone.json: transfer.opacity[2]:
// ..."). A file that does not parse is left out and reported in errors(), naming the file.
// Built-in presets come from one folder, the first of: $TESSERA_PRESET_DIR; <prefix>/share/tessera/
// presets next to the executable (<prefix>/bin); share/tessera/presets in the XDG data folders; the
// source tree's resources/presets (a build that was not installed). User presets live in
// QStandardPaths::AppDataLocation/presets; both folders can be set (tests). Listed order: built-in
// presets sorted by file name, then user presets sorted by name. Saving writes atomically (QSaveFile)
// to <user folder>/<fileNameFor(name)>.json.
#include <QString>
#include <QStringList>

#include <optional>
#include <vector>

#include "core/render/RenderSettings.h"
#include "core/transfer/TransferFunction.h"

namespace tessera::gui {

struct Preset {
  QString name;      // shown in the list: "CT Bone"
  QString modality;  // "CT", "MR", or "" when it fits any
  QString description;
  transfer::TransferFunction transfer;
  std::optional<render::Shading> shading;  // absent: keep the current shading
  std::optional<render::BlendMode> blend;  // absent: keep the current blend mode
  QString file;                            // where it was read from or saved to ("" for one not saved yet)
  bool builtIn = false;

  // The file's base name ("ct-bone"): what --preset and applyPresetByName take.
  QString id() const;
};

class PresetLibrary {
 public:
  // Empty folder arguments pick the defaults.
  explicit PresetLibrary(const QString& builtInDir = {}, const QString& userDir = {});

  static QString defaultBuiltInDir();
  static QString defaultUserDir();
  const QString& builtInDir() const { return builtInDir_; }
  const QString& userDir() const { return userDir_; }
  void setDirectories(const QString& builtInDir, const QString& userDir);

  // Reads both folders again.
  void reload();
  const std::vector<Preset>& presets() const { return presets_; }
  // One message per file that could not be read, each naming the file.
  const QStringList& errors() const { return errors_; }
  // By id or by name (case-insensitive); a user preset wins over a built-in one of the same name.
  const Preset* find(const QString& idOrName) const;

  // Writes a user preset (as <userDir>/<fileNameFor(name)>.json, replacing one of that name) and
  // reloads; returns the stored preset. Throws util::Error naming the file when writing fails.
  Preset save(const Preset& preset);
  bool userPresetExists(const QString& name) const;
  // Deletes a user preset's file and reloads; built-in presets are never removed.
  bool remove(const Preset& preset);

  // "CT Bone (mine)" -> "ct-bone-mine": letters and digits kept (lower case), every other run of
  // characters one '-', at most 64 characters, "preset" when nothing is left.
  static QString fileNameFor(const QString& name);
  // Parses preset text; sourceName names it in errors. Throws util::Error.
  static Preset parse(const QByteArray& text, const QString& sourceName);
  static Preset load(const QString& file);
  static QByteArray serialise(const Preset& preset);

 private:
  void scan(const QString& dir, bool builtIn);

  QString builtInDir_, userDir_;
  std::vector<Preset> presets_;
  QStringList errors_;
};

}  // namespace tessera::gui
