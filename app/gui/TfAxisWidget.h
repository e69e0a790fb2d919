// SPDX-License-Identifier: MIT
#pragma once
// tessera::gui::TfAxisWidget - the base of the transfer-function editor's views (opacity curve, colour
// bar): a horizontal data axis (HU, or HU/mm for gradient magnitude) with zoom and pan.
//
// The visible part of the axis is [viewLow, viewHigh]. The plot's left and right margins depend only on
// the font, so views stacked in one column line up value for value. The mouse wheel zooms about the
// value under the cursor, Shift+wheel (or a horizontal wheel) pans, the middle button drags the axis;
// each asks for a new range with viewRangeRequested(). The owner (the editor) applies it to every view
// that shares the axis; a widget nobody listens to applies it to itself.
// Positions that edits produce are rounded to valueQuantum(): whole HU at the usual zoom, finer when
// zoomed in, so presets and numeric entry show short numbers.
#include <QLinearGradient>
#include <QWidget>

#include <vector>

#include "core/transfer/TransferFunction.h"

namespace tessera::gui {

class TfAxisWidget : public QWidget {
  Q_OBJECT
 public:
  explicit TfAxisWidget(QWidget* parent = nullptr);

  // No signal; ignored unless hi > lo and both are finite.
  void setViewRange(double lo, double hi);
  double viewLow() const { return lo_; }
  double viewHigh() const { return hi_; }
  void setUnit(const QString& unit);
  const QString& unit() const { return unit_; }
  void setAxisLabelsVisible(bool visible);
  bool axisLabelsVisible() const { return labels_; }

  // The rectangle the data is drawn in (widget coordinates).
  virtual QRectF plotRect() const;
  double toPixel(double value) const;
  double toValue(double px) const;
  double valueQuantum() const;
  double quantise(double value) const;
  // "150 HU" with as many decimals as the quantum needs.
  QString formatValue(double value, bool withUnit = true) const;

  // The margins every axis widget leaves left and right of the plot (they only depend on the font).
  int leftMargin() const;
  int rightMargin() const;

 signals:
  void viewRangeRequested(double lo, double hi);

 protected:
  void wheelEvent(QWheelEvent* event) override;
  // Middle-button panning; subclasses pass on the events they do not handle.
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;

  // The height of the label band under the plot (0 when labels are hidden).
  int axisBandHeight() const;
  // Vertical grid lines at the ticks across `grid` (none when it is empty) and, when labels are
  // visible, the tick labels and the unit in a band from labelTop down.
  void paintAxis(QPainter& painter, const QRectF& grid, double labelTop) const;
  // The colour function as a horizontal gradient across the plot, exact for piecewise-linear RGB.
  QLinearGradient colorGradient(const std::vector<transfer::ColorPoint>& stops, int alpha) const;
  std::vector<double> ticks() const;
  void requestViewRange(double lo, double hi);
  bool panning() const { return panning_; }
  // The radius within which a press grabs a handle: comfortable for a mouse at any DPI.
  static constexpr double kGrabRadius = 9.0;

 private:
  double lo_ = -1024.0, hi_ = 3071.0;
  QString unit_ = QStringLiteral("HU");
  bool labels_ = true;
  bool panning_ = false;
  double panValue_ = 0.0;
};

}  // namespace tessera::gui
