// SPDX-License-Identifier: MIT
#pragma once
// tessera::gui::ColorMapBar - the colour part of a transfer function: a gradient bar over the data axis
// with one handle per colour stop (transfer::ColorPoint) under it.
//
// Mouse: a press on the bar (or between handles) adds a stop there, coloured as the function already
// is at that value, and keeps dragging it; dragging a handle moves its stop (between its neighbours);
// double-click picks a colour (QColorDialog, previewed live); right-click or Delete removes a stop;
// Left / Right nudge the selected stop. The wheel zooms the axis (TfAxisWidget). The tick labels of
// the shared axis are drawn under the handles.
// Signals follow OpacityCurveWidget: stopsChanging() while dragging or picking, stopsEdited() once per
// finished edit. setStops() emits nothing. No stops means white everywhere (TransferFunction).
#include <QColor>

#include <vector>

#include "app/gui/TfAxisWidget.h"
#include "app/gui/TfMetaTypes.h"
#include "app/gui/TfPointEdit.h"
#include "core/transfer/TransferFunction.h"

namespace tessera::gui {

class ColorMapBar : public TfAxisWidget {
  Q_OBJECT
 public:
  using Stops = std::vector<transfer::ColorPoint>;

  explicit ColorMapBar(QWidget* parent = nullptr);

  void setStops(const Stops& stops);
  const Stops& stops() const { return edit_.points; }

  void setStopColor(int index, const QColor& colour);
  void setStopPosition(int index, double x);
  void removeStop(int index);
  void pickColor(int index);

  int selectedStop() const { return edit_.selected; }
  // The centre of the stop's handle, and a point on the bar, in widget coordinates.
  QPointF stopPosition(int index) const;
  QPointF barPosition(double value) const;

  QRectF plotRect() const override;  // the bar
  QSize sizeHint() const override;
  QSize minimumSizeHint() const override;

 signals:
  void stopsChanging(const std::vector<tessera::transfer::ColorPoint>& stops);
  void stopsEdited(const std::vector<tessera::transfer::ColorPoint>& before,
                   const std::vector<tessera::transfer::ColorPoint>& after, const QString& what);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;
  void leaveEvent(QEvent* event) override;

 private:
  int hitStop(QPointF pos) const;
  double handleTop() const;
  QString describeStop(const transfer::ColorPoint& stop) const;
  void emitEdited(const Stops& before, const QString& what);

  TfPointEdit<transfer::ColorPoint> edit_;
  int hovered_ = -1;
};

}  // namespace tessera::gui
