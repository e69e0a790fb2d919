// SPDX-License-Identifier: MIT
#pragma once
// tessera::gui::OpacityCurveWidget - a piecewise-linear curve in [0, 1] over a data axis, edited with
// the mouse, drawn over a histogram. The editor uses it twice: scalar opacity over HU (with the value
// histogram and the colours under the curve) and gradient opacity over HU/mm.
//
// Mouse: a press on empty space adds a point there and keeps dragging it; dragging moves a point (its
// x stays between its neighbours, alpha in [0, 1]; Shift keeps x, Esc cancels the drag); right-click
// or Delete removes the selected point; double-click opens numeric entry; arrow keys nudge the
// selected point; hovering shows the value as a tooltip. The wheel zooms the axis (TfAxisWidget).
// The opacity axis is linear or square-root (setSqrtScale); edited opacities are rounded to 0.001
// (0.0001 below 0.1).
// Signals: pointsChanging() while a drag is in progress (for a live render), pointsEdited() once per
// finished edit (release, numeric entry, deletion, key nudge) with the points before and after, for
// the undo history. setPoints() emits nothing. The list may become empty: the function then has its
// "empty value" (0 for opacity, 1 for gradient opacity: not used), shown as a dashed line and a hint.
#include <optional>
#include <vector>

#include "app/gui/Histogram.h"
#include "app/gui/TfAxisWidget.h"
#include "app/gui/TfMetaTypes.h"
#include "app/gui/TfPointEdit.h"
#include "core/transfer/TransferFunction.h"

namespace tessera::gui {

class OpacityCurveWidget : public TfAxisWidget {
  Q_OBJECT
 public:
  using Points = std::vector<transfer::OpacityPoint>;

  explicit OpacityCurveWidget(QWidget* parent = nullptr);

  void setPoints(const Points& points);
  const Points& points() const { return edit_.points; }
  // What a point and its value are called in edit names and tooltips ("Move opacity point",
  // "150 HU, opacity 0.25"): "opacity point" / "opacity", or "gradient-opacity point" / "factor".
  void setNames(const QString& point, const QString& value);
  // What the function is without points, and the hint shown then.
  void setEmptyValue(double value, const QString& hint);

  void setHistogram(const Histogram& histogram);
  void clearHistogram();
  const std::optional<Histogram>& histogram() const { return histogram_; }
  void setLogScale(bool log);
  bool logScale() const { return log_; }
  // A square-root opacity axis spreads the low opacities soft tissue needs (0.01 .. 0.05 per mm) over
  // a fifth of the height instead of a twentieth.
  void setSqrtScale(bool sqrt);
  bool sqrtScale() const { return sqrt_; }
  // Colours to fill the area under the curve with (empty: the highlight colour).
  void setFillColors(const std::vector<transfer::ColorPoint>& stops);

  // Edits as the user makes them (each emits pointsEdited when it changes something).
  void setPoint(int index, double x, double alpha, const QString& what = {});
  void removePoint(int index);
  void editPointNumerically(int index);

  int selectedPoint() const { return edit_.selected; }
  void setSelectedPoint(int index);
  // The handle's centre in widget coordinates.
  QPointF pointPosition(int index) const;
  double toAlpha(double py) const;
  double toPixelY(double alpha) const;

  QSize sizeHint() const override;
  QSize minimumSizeHint() const override;

 signals:
  // Spelled out (not Points) so that the meta-type names match TfMetaTypes.h.
  void pointsChanging(const std::vector<tessera::transfer::OpacityPoint>& points);
  void pointsEdited(const std::vector<tessera::transfer::OpacityPoint>& before,
                    const std::vector<tessera::transfer::OpacityPoint>& after, const QString& what);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;
  void leaveEvent(QEvent* event) override;

 private:
  void paintHistogram(QPainter& p, const QRectF& plot) const;
  void paintCurve(QPainter& p, const QRectF& plot) const;
  void showValueTip(QPoint pos);
  QString describePoint(const transfer::OpacityPoint& point) const;
  void emitEdited(const Points& before, const QString& what);

  TfPointEdit<transfer::OpacityPoint> edit_;
  std::optional<Histogram> histogram_;
  std::vector<transfer::ColorPoint> fill_;
  QString pointName_ = tr("opacity point");
  QString valueName_ = tr("opacity");
  double emptyValue_ = 0.0;
  QString emptyHint_;
  bool log_ = true;
  bool sqrt_ = false;
  int hovered_ = -1;
  double dragStartX_ = 0.0;
};

}  // namespace tessera::gui
