// SPDX-License-Identifier: MIT
#pragma once
// The transfer-function dock: the editor (histogram, opacity and gradient-opacity curves, colour map,
// shift), presets, and the rendering controls (shading, blend mode). Each finished edit becomes one
// undo step on the document; live drags re-classify without one.
#include <QWidget>

namespace tessera::gui {

class VolumeDocument;

class TransferPanel : public QWidget {
  Q_OBJECT
 public:
  explicit TransferPanel(VolumeDocument* doc, QWidget* parent = nullptr);
  // Applies a preset by its name or file name ("CT Bone", "ct-bone"); false when there is none.
  bool applyPreset(const QString& name);
  QStringList presetNames() const;

 private:
  VolumeDocument* doc_;
};

}  // namespace tessera::gui
