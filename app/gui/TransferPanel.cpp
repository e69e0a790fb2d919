// SPDX-License-Identifier: MIT
// TransferPanel: the editor wired to the document (preview, undoable edits, presets' shading and blend).
#include "app/gui/TransferPanel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QVBoxLayout>

#include "app/gui/PresetLibrary.h"
#include "app/gui/TransferFunctionEditor.h"
#include "app/gui/VolumeDocument.h"

namespace tessera::gui {

TransferPanel::TransferPanel(VolumeDocument* doc, QWidget* parent) : QWidget(parent), doc_(doc) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  editor_ = new TransferFunctionEditor(this);
  layout->addWidget(editor_, 1);
  auto* row = new QHBoxLayout;
  shade_ = new QCheckBox(tr("Shading"), this);
  shade_->setObjectName(QStringLiteral("shading"));
  shade_->setChecked(doc_->appearance().shading.enabled);
  jitter_ = new QCheckBox(tr("Jitter"), this);
  jitter_->setObjectName(QStringLiteral("jitter"));
  jitter_->setToolTip(tr("Start each ray's samples at a fixed offset per pixel: the wood-grain rings of a fixed "
                         "sampling lattice on smooth surfaces become fine noise (the same on every machine)"));
  jitter_->setChecked(doc_->appearance().jitter);
  blend_ = new QComboBox(this);
  blend_->addItem(tr("Composite"), int(render::BlendMode::Composite));
  blend_->addItem(tr("Maximum intensity (MIP)"), int(render::BlendMode::Maximum));
  blend_->addItem(tr("Minimum intensity"), int(render::BlendMode::Minimum));
  blend_->addItem(tr("Average (X-ray)"), int(render::BlendMode::Average));
  row->addWidget(shade_);
  row->addWidget(jitter_);
  row->addWidget(new QLabel(tr("Blend"), this));
  row->addWidget(blend_, 1);
  layout->addLayout(row);
  setMinimumWidth(330);

  connect(editor_, &TransferFunctionEditor::previewChanged, this, [this](const transfer::TransferFunction& tf) {
    previewing_ = true;
    doc_->previewTransfer(tf);
    previewing_ = false;
  });
  connect(editor_, &TransferFunctionEditor::edited, this,
          [this](const transfer::TransferFunction& before, const transfer::TransferFunction& after, const QString& what) {
            if (!presetPending_) {
              doc_->editTransfer(before, after, what);
              return;
            }
            // A preset: its curve and its shading / blend are one undo step.
            doc_->undoStack()->beginMacro(what);
            doc_->editTransfer(before, after, what);
            doc_->editAppearance(*presetPending_, what);
            doc_->undoStack()->endMacro();
            presetPending_.reset();
          });
  connect(editor_, &TransferFunctionEditor::presetApplied, this, &TransferPanel::onPreset);
  connect(shade_, &QCheckBox::toggled, this,
          [this](bool on) { pushAppearance(on ? tr("Shading on") : tr("Shading off")); });
  connect(jitter_, &QCheckBox::toggled, this,
          [this](bool on) { pushAppearance(on ? tr("Jitter on") : tr("Jitter off")); });
  connect(blend_, qOverload<int>(&QComboBox::currentIndexChanged), this,
          [this] { pushAppearance(tr("Blend: %1").arg(blend_->currentText())); });
  connect(doc_, &VolumeDocument::volumeChanged, this, &TransferPanel::onVolume);
  connect(doc_, &VolumeDocument::transferChanged, this, &TransferPanel::onDocumentTransfer);
  connect(doc_, &VolumeDocument::appearanceChanged, this, &TransferPanel::onDocumentAppearance);
}

bool TransferPanel::applyPreset(const QString& name) { return editor_->applyPreset(name); }

QStringList TransferPanel::presetIds() const {
  QStringList ids;
  for (const Preset& p : editor_->presetLibrary().presets()) ids << p.id();
  return ids;
}

render::Appearance TransferPanel::presetAppearance(const Preset& preset) const {
  render::Appearance a = doc_->appearance();
  if (preset.shading) a.shading = *preset.shading;
  if (preset.blend) a.blend = *preset.blend;
  return a;
}

void TransferPanel::onPreset(const Preset& preset) {
  // Announced before the editor commits the preset's curve: the shading and blend join that step
  // (edited, above), or stand alone when the curve is already the preset's (no step is made for it).
  doc_->setPresetName(preset.id());
  if (preset.transfer == doc_->transfer()) {
    if (!(presetAppearance(preset) == doc_->appearance())) doc_->editAppearance(presetAppearance(preset), preset.name);
  } else {
    presetPending_ = presetAppearance(preset);
  }
}

void TransferPanel::onVolume() {
  editor_->setVolume(doc_->volume());
  editor_->setUnit(QString::fromStdString(doc_->loaded().units));
  editor_->setModality(doc_->modality());
}

void TransferPanel::onDocumentTransfer() {
  if (!previewing_ && !(editor_->transferFunction() == doc_->transfer())) editor_->setTransferFunction(doc_->transfer());
}

void TransferPanel::onDocumentAppearance() {
  const render::Appearance& a = doc_->appearance();
  const QSignalBlocker b1(shade_), b2(blend_), b3(jitter_);
  shade_->setChecked(a.shading.enabled);
  jitter_->setChecked(a.jitter);
  blend_->setCurrentIndex(std::max(0, blend_->findData(int(a.blend))));
  editor_->setAppearance(a);
}

void TransferPanel::pushAppearance(const QString& what) {
  render::Appearance a = doc_->appearance();
  a.shading.enabled = shade_->isChecked();
  a.jitter = jitter_->isChecked();
  a.blend = render::BlendMode(blend_->currentData().toInt());
  doc_->editAppearance(a, what);
}

}  // namespace tessera::gui
