// SPDX-License-Identifier: MIT
// TransferPanel (placeholder until the editor lands).
#include "app/gui/TransferPanel.h"

#include <QStringList>

#include "app/gui/VolumeDocument.h"

namespace tessera::gui {

TransferPanel::TransferPanel(VolumeDocument* doc, QWidget* parent) : QWidget(parent), doc_(doc) {}

bool TransferPanel::applyPreset(const QString& name) {
  // A bone-like ramp until the preset library lands.
  if (!name.toLower().contains("bone")) return false;
  transfer::TransferFunction tf;
  tf.color = {{-1000, {0.3, 0.2, 0.15}}, {200, {0.9, 0.75, 0.6}}, {1500, {1.0, 0.98, 0.95}}};
  tf.opacity = {{-1000, 0.0}, {150, 0.0}, {400, 0.5}, {2000, 0.9}};
  doc_->editTransfer(doc_->transfer(), tf, tr("Preset %1").arg(name));
  doc_->setPresetName(name);
  return true;
}

QStringList TransferPanel::presetNames() const { return {"ct-bone"}; }

}  // namespace tessera::gui
