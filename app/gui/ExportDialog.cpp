// SPDX-License-Identifier: MIT
// ExportDialog: the fields and the request they make.
#include "app/gui/ExportDialog.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>

namespace tessera::gui {

ExportDialog::ExportDialog(const QString& suggestedPath, const QSize& viewSize, QWidget* parent)
    : QDialog(parent), viewSize_(viewSize) {
  setWindowTitle(tr("Export image"));
  auto* form = new QFormLayout(this);
  auto* fileRow = new QHBoxLayout;
  path_ = new QLineEdit(suggestedPath, this);
  auto* browse = new QPushButton(tr("Browse..."), this);
  fileRow->addWidget(path_, 1);
  fileRow->addWidget(browse);
  connect(browse, &QPushButton::clicked, this, [this] {
    const QString p = QFileDialog::getSaveFileName(this, tr("Export image"), path_->text(),
                                                   tr("PNG (*.png);;16-bit TIFF (*.tif *.tiff);;OpenEXR float (*.exr)"));
    if (!p.isEmpty()) path_->setText(p);
  });
  multiplier_ = new QComboBox(this);
  for (int m : {1, 2, 4, 8}) multiplier_->addItem(QString("%1x").arg(m), m);
  size_ = new QLabel(this);
  transparent_ = new QCheckBox(tr("Transparent background (PNG, TIFF; EXR always has alpha)"), this);
  annotate_ = new QCheckBox(tr("Burn in an annotation"), this);
  annotation_ = new QLineEdit(this);
  annotation_->setObjectName(QStringLiteral("annotation"));
  annotation_->setPlaceholderText(tr("e.g. Tessera, bone preset"));
  identifiers_ = new QCheckBox(tr("Include the patient's name and ID (off: never in the image or its metadata)"), this);
  orbit_ = new QSpinBox(this);
  orbit_->setRange(0, 720);
  orbit_->setSpecialValueText(tr("single image"));
  orbit_->setSuffix(tr(" frames"));
  form->addRow(tr("File"), fileRow);
  form->addRow(tr("Resolution"), multiplier_);
  form->addRow(QString(), size_);
  form->addRow(QString(), transparent_);
  form->addRow(annotate_, annotation_);
  form->addRow(tr("Orbit"), orbit_);
  form->addRow(QString(), identifiers_);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Save | QDialogButtonBox::Cancel, this);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  form->addRow(buttons);
  connect(multiplier_, qOverload<int>(&QComboBox::currentIndexChanged), this, &ExportDialog::updateSize);
  // A report wants more than the view's few hundred pixels: the smallest multiple at least 1600 wide.
  for (int i = 0; i < multiplier_->count(); ++i) {
    multiplier_->setCurrentIndex(i);
    if (viewSize_.width() * multiplier_->currentData().toInt() >= 1600) break;
  }
  // Typing an annotation means burning it in.
  connect(annotation_, &QLineEdit::textEdited, this, [this](const QString& text) {
    if (!text.trimmed().isEmpty()) annotate_->setChecked(true);
  });
  updateSize();
  resize(640, sizeHint().height());
}

void ExportDialog::updateSize() {
  const int m = multiplier_->currentData().toInt();
  size_->setText(tr("%1 x %2 pixels, rendered at full quality").arg(viewSize_.width() * m).arg(viewSize_.height() * m));
}

exporting::ExportRequest ExportDialog::request() const {
  exporting::ExportRequest r;
  r.path = path_->text().toStdString();
  r.multiplier = multiplier_->currentData().toInt();
  r.transparent = transparent_->isChecked();
  r.annotation.enabled = annotate_->isChecked();
  r.annotation.text = annotation_->text().toStdString();
  r.includePatientIdentifiers = identifiers_->isChecked();
  r.orbitFrames = orbit_->value();
  return r;
}

}  // namespace tessera::gui
