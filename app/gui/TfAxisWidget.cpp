// SPDX-License-Identifier: MIT
#include "app/gui/TfAxisWidget.h"

#include <QFontMetrics>
#include <QMetaMethod>
#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

#include "app/gui/TfPaint.h"

namespace tessera::gui {

TfAxisWidget::TfAxisWidget(QWidget* parent) : QWidget(parent) {
  setMouseTracking(true);
}

void TfAxisWidget::setViewRange(double lo, double hi) {
  if (!(std::isfinite(lo) && std::isfinite(hi) && hi > lo) || (lo == lo_ && hi == hi_)) return;
  lo_ = lo;
  hi_ = hi;
  update();
}

void TfAxisWidget::setUnit(const QString& unit) {
  unit_ = unit;
  update();
}

void TfAxisWidget::setAxisLabelsVisible(bool visible) {
  labels_ = visible;
  updateGeometry();
  update();
}

int TfAxisWidget::leftMargin() const {
  // Room for the widest opacity label, and for the unit beside the first tick label, which sits
  // half in the margin.
  const QFontMetrics fm(font());
  return std::max(fm.horizontalAdvance(QStringLiteral("0.75")) + 10,
                  fm.horizontalAdvance(QStringLiteral("HU/mm")) + fm.horizontalAdvance(QStringLiteral("00")));
}

int TfAxisWidget::rightMargin() const {
  // Half of a tick label centred on the last grid line.
  return QFontMetrics(font()).horizontalAdvance(QStringLiteral("-0000")) / 2 + 4;
}

int TfAxisWidget::axisBandHeight() const {
  return labels_ ? QFontMetrics(font()).height() + 6 : 0;
}

QRectF TfAxisWidget::plotRect() const {
  const int top = QFontMetrics(font()).height() / 2 + 2;
  return QRectF(leftMargin(), top, std::max(1, width() - leftMargin() - rightMargin()),
                std::max(1, height() - top - axisBandHeight() - 2));
}

double TfAxisWidget::toPixel(double value) const {
  const QRectF r = plotRect();
  return r.left() + (value - lo_) / (hi_ - lo_) * r.width();
}

double TfAxisWidget::toValue(double px) const {
  const QRectF r = plotRect();
  return lo_ + (px - r.left()) / r.width() * (hi_ - lo_);
}

double TfAxisWidget::valueQuantum() const {
  // The power of ten just below one pixel's worth of the axis, never coarser than 1: whole HU at the
  // usual zoom, finer only where the mouse can resolve it.
  const double perPixel = (hi_ - lo_) / std::max(1.0, plotRect().width());
  return std::min(1.0, std::pow(10.0, std::floor(std::log10(perPixel))));
}

double TfAxisWidget::quantise(double value) const {
  const double q = valueQuantum();
  const double r = std::round(value / q) * q;
  return r == 0.0 ? 0.0 : r;  // no "-0"
}

QString TfAxisWidget::formatValue(double value, bool withUnit) const {
  const int decimals = std::max(0, int(-std::floor(std::log10(valueQuantum()) + 1e-9)));
  QString text = QString::number(quantise(value), 'f', decimals);
  if (withUnit && !unit_.isEmpty()) text += QLatin1Char(' ') + unit_;
  return text;
}

std::vector<double> TfAxisWidget::ticks() const {
  const QFontMetrics fm(font());
  const double span = hi_ - lo_;
  const int labelWidth =
      std::max(fm.horizontalAdvance(formatValue(lo_, false)), fm.horizontalAdvance(formatValue(hi_, false)));
  const double maxTicks =
      std::max(2.0, plotRect().width() / (labelWidth + fm.horizontalAdvance(QStringLiteral("0000"))));
  // The smallest step of 1, 2 or 5 times a power of ten that keeps labels apart.
  const double raw = span / maxTicks, mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = 10.0 * mag;
  for (const double m : {1.0, 2.0, 5.0})
    if (m * mag >= raw) {
      step = m * mag;
      break;
    }
  std::vector<double> out;
  for (double t = std::ceil(lo_ / step) * step; t <= hi_ + step * 1e-9; t += step)
    out.push_back(std::abs(t) < step * 1e-9 ? 0.0 : t);
  return out;
}

void TfAxisWidget::paintAxis(QPainter& p, const QRectF& grid, double labelTop) const {
  const QColor gridColour = tfMix(palette().color(QPalette::Base), palette().color(QPalette::Text), 0.14);
  const QColor label = tfMix(palette().color(QPalette::Window), palette().color(QPalette::WindowText), 0.8);
  const QFontMetrics fm(font());
  const int decimals = std::max(0, int(-std::floor(std::log10(valueQuantum()) + 1e-9)));
  // The unit sits at the left end of the label band; a tick label never covers it or another label.
  const double gap = fm.horizontalAdvance(QLatin1Char(' '));
  const QRectF unitRect(2, labelTop, fm.horizontalAdvance(unit_), fm.height());
  double lastRight = labels_ && !unit_.isEmpty() ? unitRect.right() + gap : -1e9;
  if (labels_ && !unit_.isEmpty()) {
    p.setPen(label);
    p.drawText(unitRect, Qt::AlignLeft | Qt::AlignVCenter, unit_);
  }
  for (const double t : ticks()) {
    const double x = toPixel(t);
    if (!grid.isEmpty()) {
      p.setPen(QPen(gridColour, 1.0));
      p.drawLine(QPointF(x, grid.top()), QPointF(x, grid.bottom()));
    }
    if (!labels_) continue;
    // Labels of the grid step: drop decimals the step does not need.
    const QString text = QString::number(t, 'f', std::fmod(t, 1.0) == 0.0 ? 0 : decimals);
    const double w = fm.horizontalAdvance(text);
    // Centred under the line, pushed inside the widget at its right end.
    const double left = std::min(x - w / 2, width() - w - 1);
    if (left < lastRight) continue;
    p.setPen(label);
    p.drawText(QRectF(left - 1, labelTop, w + 2, fm.height()), Qt::AlignCenter, text);
    lastRight = left + w + gap;
  }
}

QLinearGradient TfAxisWidget::colorGradient(const std::vector<transfer::ColorPoint>& stops, int alpha) const {
  const QRectF r = plotRect();
  QLinearGradient g(r.left(), 0.0, r.right(), 0.0);
  transfer::TransferFunction tf;
  tf.color = stops;
  auto colour = [&](double v) {
    const auto c = tf.evalColor(v);
    return QColor::fromRgbF(std::clamp(c[0], 0.0, 1.0), std::clamp(c[1], 0.0, 1.0),
                            std::clamp(c[2], 0.0, 1.0), alpha / 255.0);
  };
  g.setColorAt(0.0, colour(lo_));
  for (const auto& s : stops)
    if (s.x > lo_ && s.x < hi_) g.setColorAt((s.x - lo_) / (hi_ - lo_), colour(s.x));
  g.setColorAt(1.0, colour(hi_));
  return g;
}

void TfAxisWidget::requestViewRange(double lo, double hi) {
  static const QMetaMethod signal = QMetaMethod::fromSignal(&TfAxisWidget::viewRangeRequested);
  if (isSignalConnected(signal))
    emit viewRangeRequested(lo, hi);
  else
    setViewRange(lo, hi);
}

void TfAxisWidget::wheelEvent(QWheelEvent* event) {
  const QPoint delta = event->angleDelta();
  const double span = hi_ - lo_;
  if (delta.x() != 0 || (event->modifiers() & Qt::ShiftModifier)) {
    // Pan a tenth of the view per notch; with Shift, X11 still reports a vertical wheel.
    const int d = delta.x() != 0 ? delta.x() : delta.y();
    const double shift = -d / 120.0 * 0.1 * span;
    requestViewRange(lo_ + shift, hi_ + shift);
  } else if (delta.y() != 0) {
    const double anchor = toValue(event->position().x());
    const double f = std::pow(0.85, delta.y() / 120.0);
    requestViewRange(anchor - (anchor - lo_) * f, anchor + (hi_ - anchor) * f);
  }
  event->accept();
}

void TfAxisWidget::mousePressEvent(QMouseEvent* event) {
  if (event->button() != Qt::MiddleButton) return QWidget::mousePressEvent(event);
  panning_ = true;
  panValue_ = toValue(event->pos().x());
  setCursor(Qt::ClosedHandCursor);
  event->accept();
}

void TfAxisWidget::mouseMoveEvent(QMouseEvent* event) {
  if (!panning_) return QWidget::mouseMoveEvent(event);
  // Keep the value that was grabbed under the cursor.
  const double shift = panValue_ - toValue(event->pos().x());
  requestViewRange(lo_ + shift, hi_ + shift);
  event->accept();
}

void TfAxisWidget::mouseReleaseEvent(QMouseEvent* event) {
  if (!panning_ || event->button() != Qt::MiddleButton) return QWidget::mouseReleaseEvent(event);
  panning_ = false;
  unsetCursor();
  event->accept();
}

}  // namespace tessera::gui
