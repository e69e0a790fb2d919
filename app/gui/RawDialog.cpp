// SPDX-License-Identifier: MIT
// RawDialog: the fields and the live size check.
#include "app/gui/RawDialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>

namespace tessera::gui {
namespace {
constexpr const char* kTypes[] = {"u8", "i8", "u16", "i16", "u32", "i32", "f32", "f64"};
}

RawDialog::RawDialog(const QString& path, QWidget* parent) : QDialog(parent) {
  setWindowTitle(tr("Open raw volume: %1").arg(QFileInfo(path).fileName()));
  fileSize_ = std::uint64_t(QFileInfo(path).size());
  auto* form = new QFormLayout(this);
  auto* dimsRow = new QHBoxLayout;
  auto* spacingRow = new QHBoxLayout;
  for (int a = 0; a < 3; ++a) {
    dims_[a] = new QSpinBox(this);
    dims_[a]->setRange(1, 100000);
    dims_[a]->setValue(a < 2 ? 512 : 1);
    dimsRow->addWidget(dims_[a]);
    spacing_[a] = new QDoubleSpinBox(this);
    spacing_[a]->setRange(1e-4, 1e4);
    spacing_[a]->setDecimals(4);
    spacing_[a]->setValue(1.0);
    spacing_[a]->setSuffix(" mm");
    spacingRow->addWidget(spacing_[a]);
    connect(dims_[a], qOverload<int>(&QSpinBox::valueChanged), this, &RawDialog::check);
  }
  type_ = new QComboBox(this);
  for (const char* t : kTypes) type_->addItem(QString::fromLatin1(loaders::rawTypeInfo(t, "").sceneName), t);
  type_->setCurrentIndex(3);
  endian_ = new QComboBox(this);
  endian_->addItems({tr("little endian"), tr("big endian")});
  offset_ = new QSpinBox(this);
  offset_->setRange(0, 1 << 30);
  offset_->setSuffix(tr(" bytes"));
  status_ = new QLabel(this);
  status_->setWordWrap(true);
  form->addRow(tr("File size"), new QLabel(tr("%L1 bytes").arg(fileSize_), this));
  form->addRow(tr("Dimensions (x, y, z)"), dimsRow);
  form->addRow(tr("Voxel type"), type_);
  form->addRow(tr("Byte order"), endian_);
  form->addRow(tr("Header offset"), offset_);
  form->addRow(tr("Spacing (x, y, z)"), spacingRow);
  form->addRow(status_);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Open | QDialogButtonBox::Cancel, this);
  open_ = buttons->button(QDialogButtonBox::Open);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  form->addRow(buttons);
  connect(type_, qOverload<int>(&QComboBox::currentIndexChanged), this, &RawDialog::check);
  connect(offset_, qOverload<int>(&QSpinBox::valueChanged), this, &RawDialog::check);
  check();
}

loaders::RawSpec RawDialog::spec() const {
  loaders::RawSpec s;
  s.dims = {dims_[0]->value(), dims_[1]->value(), dims_[2]->value()};
  s.type = type_->currentData().toString().toStdString();
  s.bigEndian = endian_->currentIndex() == 1;
  s.headerOffset = std::uint64_t(offset_->value());
  s.spacing = {spacing_[0]->value(), spacing_[1]->value(), spacing_[2]->value()};
  return s;
}

void RawDialog::setSpec(const loaders::RawSpec& s) {
  for (int a = 0; a < 3; ++a) {
    dims_[a]->setValue(s.dims[a]);
    spacing_[a]->setValue(s.spacing[a]);
  }
  type_->setCurrentIndex(std::max(0, type_->findData(QString::fromStdString(s.type))));
  endian_->setCurrentIndex(s.bigEndian ? 1 : 0);
  offset_->setValue(int(s.headerOffset));
  check();
}

QString RawDialog::sizeProblem() const {
  const loaders::RawSpec s = spec();
  const std::uint64_t voxels = std::uint64_t(s.dims.x) * std::uint64_t(s.dims.y) * std::uint64_t(s.dims.z);
  const std::uint64_t expected = s.headerOffset + voxels * loaders::rawTypeInfo(s.type, "").size;
  if (expected == fileSize_) return {};
  const std::uint64_t diff = expected > fileSize_ ? expected - fileSize_ : fileSize_ - expected;
  return tr("These settings need %L1 bytes; the file has %L2 (%L3 bytes %4).")
      .arg(expected)
      .arg(fileSize_)
      .arg(diff)
      .arg(expected > fileSize_ ? tr("too few") : tr("too many"));
}

void RawDialog::check() {
  const QString problem = sizeProblem();
  status_->setText(problem.isEmpty() ? tr("The size matches the file.") : problem);
  status_->setStyleSheet(problem.isEmpty() ? "color: #7fbf7f;" : "color: #e08060;");
  open_->setEnabled(problem.isEmpty());
}

}  // namespace tessera::gui
