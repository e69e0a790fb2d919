// SPDX-License-Identifier: MIT
#pragma once
#include <optional>
// The transfer-function dock: the editor (histogram, opacity and gradient-opacity curves, colour map,
// shift, presets) and the rendering controls (shading, blend mode). Each finished edit becomes one undo
// step on the document; live drags re-classify the views without one.
#include <QWidget>

#include "core/render/RenderSettings.h"

class QCheckBox;
class QComboBox;

namespace tessera::gui {

class TransferFunctionEditor;
class VolumeDocument;
struct Preset;

class TransferPanel : public QWidget {
  Q_OBJECT
 public:
  explicit TransferPanel(VolumeDocument* doc, QWidget* parent = nullptr);
  // Applies a preset by its id or name ("ct-bone", "CT Bone"); false when there is none.
  bool applyPreset(const QString& name);
  QStringList presetIds() const;
  TransferFunctionEditor* editor() const { return editor_; }

 private:
  void onPreset(const Preset& preset);
  void onVolume();
  void onDocumentTransfer();
  void onDocumentAppearance();
  void pushAppearance(const QString& what);
  render::Appearance presetAppearance(const Preset& preset) const;

  VolumeDocument* doc_;
  TransferFunctionEditor* editor_;
  QCheckBox* shade_;
  QCheckBox* jitter_;
  QComboBox* blend_;
  bool previewing_ = false;  // the document's change came from our own live preview
  std::optional<render::Appearance> presetPending_;  // a preset's shading / blend, undone with its curve
};

}  // namespace tessera::gui
