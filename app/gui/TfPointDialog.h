// SPDX-License-Identifier: MIT
#pragma once
// tessera::gui::TfPointDialog - numeric entry for one control point: its position (limited to the
// interval between its neighbours, so the points stay sorted) and its value in [0, 1].
// The spin boxes are named "position" and "value" for tests and accessibility tools.
#include <QDialog>

class QDoubleSpinBox;

namespace tessera::gui {

class TfPointDialog : public QDialog {
  Q_OBJECT
 public:
  // minX / maxX may be infinite (first / last point); decimals follow the axis' zoom.
  TfPointDialog(const QString& title, const QString& positionLabel, const QString& valueLabel, double x,
                double value, double minX, double maxX, int decimals, QWidget* parent = nullptr);
  double position() const;
  double value() const;

 private:
  QDoubleSpinBox* position_;
  QDoubleSpinBox* value_;
};

}  // namespace tessera::gui
