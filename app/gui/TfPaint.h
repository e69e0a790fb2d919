// SPDX-License-Identifier: MIT
#pragma once
// Small painting helpers shared by the transfer-function editor's views: colours derived from the
// palette (so the views follow a light or a dark theme without hard-coded greys) and the round handles.
#include <QColor>
#include <QPainter>
#include <QPalette>

#include <algorithm>

namespace tessera::gui {

// a + (b - a) * t per channel, opaque.
inline QColor tfMix(const QColor& a, const QColor& b, double t) {
  return QColor::fromRgbF(a.redF() + (b.redF() - a.redF()) * t, a.greenF() + (b.greenF() - a.greenF()) * t,
                          a.blueF() + (b.blueF() - a.blueF()) * t);
}

// A control-point handle: filled with `fill`, ringed in the text colour (the highlight colour and a
// wider ring when selected), so it reads on a light and a dark background.
inline void tfPaintHandle(QPainter& p, const QPalette& palette, QPointF centre, const QColor& fill,
                          bool selected, bool hovered) {
  const double r = selected ? 6.5 : hovered ? 6.0 : 5.0;
  p.setBrush(fill);
  p.setPen(QPen(palette.color(QPalette::Base), 3.5));  // a dark (or light) halo separates it from the curve
  p.drawEllipse(centre, r, r);
  p.setPen(QPen(selected ? palette.color(QPalette::Highlight).lighter(150) : palette.color(QPalette::Text),
                selected ? 2.2 : 1.5));
  p.drawEllipse(centre, r, r);
}

}  // namespace tessera::gui
