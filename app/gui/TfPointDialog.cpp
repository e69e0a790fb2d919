// SPDX-License-Identifier: MIT
#include "app/gui/TfPointDialog.h"

#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>

#include <algorithm>
#include <cmath>

namespace tessera::gui {

TfPointDialog::TfPointDialog(const QString& title, const QString& positionLabel, const QString& valueLabel,
                             double x, double value, double minX, double maxX, int decimals, QWidget* parent)
    : QDialog(parent), position_(new QDoubleSpinBox(this)), value_(new QDoubleSpinBox(this)) {
  setWindowTitle(title);
  constexpr double kFar = 1e9;  // a spin box needs finite limits
  position_->setObjectName(QStringLiteral("position"));
  position_->setDecimals(decimals);
  position_->setRange(std::isfinite(minX) ? minX : -kFar, std::isfinite(maxX) ? maxX : kFar);
  position_->setSingleStep(std::pow(10.0, -decimals));
  position_->setValue(x);
  position_->setKeyboardTracking(false);
  value_->setObjectName(QStringLiteral("value"));
  value_->setDecimals(4);
  value_->setRange(0.0, 1.0);
  value_->setSingleStep(0.01);
  value_->setValue(std::clamp(value, 0.0, 1.0));

  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  auto* form = new QFormLayout(this);
  form->addRow(positionLabel, position_);
  form->addRow(valueLabel, value_);
  form->addRow(buttons);
  position_->selectAll();
}

double TfPointDialog::position() const {
  return position_->value();
}
double TfPointDialog::value() const {
  return value_->value();
}

}  // namespace tessera::gui
