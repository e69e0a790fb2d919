// SPDX-License-Identifier: MIT
#include "app/gui/OpacityCurveWidget.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QToolTip>

#include <algorithm>
#include <cmath>

#include "app/gui/TfPaint.h"
#include "app/gui/TfPointDialog.h"

namespace tessera::gui {
namespace {

double roundAlpha(double a) {
  const double steps = a < 0.1 ? 10000.0 : 1000.0;
  return std::clamp(std::round(a * steps) / steps, 0.0, 1.0);
}

}  // namespace

OpacityCurveWidget::OpacityCurveWidget(QWidget* parent) : TfAxisWidget(parent) {
  registerTfMetaTypes();
  setFocusPolicy(Qt::StrongFocus);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

void OpacityCurveWidget::setPoints(const Points& points) {
  edit_.points = points;
  edit_.dragging = -1;
  if (edit_.selected >= int(points.size())) edit_.selected = -1;
  hovered_ = -1;
  update();
}

void OpacityCurveWidget::setNames(const QString& point, const QString& value) {
  pointName_ = point;
  valueName_ = value;
}

void OpacityCurveWidget::setEmptyValue(double value, const QString& hint) {
  emptyValue_ = value;
  emptyHint_ = hint;
  update();
}

void OpacityCurveWidget::setHistogram(const Histogram& histogram) {
  histogram_ = histogram;
  update();
}

void OpacityCurveWidget::clearHistogram() {
  histogram_.reset();
  update();
}

void OpacityCurveWidget::setLogScale(bool log) {
  log_ = log;
  update();
}

void OpacityCurveWidget::setSqrtScale(bool sqrt) {
  sqrt_ = sqrt;
  update();
}

void OpacityCurveWidget::setFillColors(const std::vector<transfer::ColorPoint>& stops) {
  fill_ = stops;
  update();
}

void OpacityCurveWidget::setSelectedPoint(int index) {
  edit_.selected = index >= 0 && index < int(edit_.points.size()) ? index : -1;
  update();
}

double OpacityCurveWidget::toPixelY(double alpha) const {
  const QRectF r = plotRect();
  const double a = std::clamp(alpha, 0.0, 1.0);
  return r.bottom() - (sqrt_ ? std::sqrt(a) : a) * r.height();
}

double OpacityCurveWidget::toAlpha(double py) const {
  const QRectF r = plotRect();
  const double f = std::clamp((r.bottom() - py) / r.height(), 0.0, 1.0);
  return sqrt_ ? f * f : f;
}

QPointF OpacityCurveWidget::pointPosition(int index) const {
  const auto& p = edit_.points.at(std::size_t(index));
  return {toPixel(p.x), toPixelY(p.alpha)};
}

QSize OpacityCurveWidget::sizeHint() const {
  return {480, 190};
}

QSize OpacityCurveWidget::minimumSizeHint() const {
  return {240, 4 * fontMetrics().height() + axisBandHeight()};
}

// --- edits ---------------------------------------------------------------------------------------

void OpacityCurveWidget::emitEdited(const Points& before, const QString& what) {
  update();
  emit pointsEdited(before, edit_.points, what);
}

void OpacityCurveWidget::setPoint(int index, double x, double alpha, const QString& what) {
  if (index < 0 || index >= int(edit_.points.size())) return;
  const Points before = edit_.points;
  auto& p = edit_.points[std::size_t(index)];
  p.x = edit_.clampX(index, x);
  p.alpha = std::clamp(alpha, 0.0, 1.0);
  if (edit_.points == before) return;
  emitEdited(before, what.isEmpty() ? tr("Edit %1").arg(pointName_) : what);
}

void OpacityCurveWidget::removePoint(int index) {
  if (index < 0 || index >= int(edit_.points.size())) return;
  const Points before = edit_.points;
  edit_.remove(index);
  hovered_ = -1;
  emitEdited(before, tr("Delete %1").arg(pointName_));
}

void OpacityCurveWidget::editPointNumerically(int index) {
  if (index < 0 || index >= int(edit_.points.size())) return;
  const auto p = edit_.points[std::size_t(index)];
  const int decimals = std::max(0, int(-std::floor(std::log10(valueQuantum()) + 1e-9)));
  const QString title = pointName_.left(1).toUpper() + pointName_.mid(1);
  TfPointDialog dialog(title, tr("Position (%1)").arg(unit()),
                       valueName_.left(1).toUpper() + valueName_.mid(1), p.x, p.alpha, edit_.minX(index),
                       edit_.maxX(index), decimals, this);
  if (dialog.exec() == QDialog::Accepted) setPoint(index, dialog.position(), dialog.value());
}

// --- mouse and keys ------------------------------------------------------------------------------

void OpacityCurveWidget::mousePressEvent(QMouseEvent* event) {
  const QPointF pos = event->pos();
  const int hit = edit_.hit(pos, kGrabRadius, [this](int i) { return pointPosition(i); });
  if (event->button() == Qt::LeftButton) {
    setFocus(Qt::MouseFocusReason);
    if (hit >= 0) {
      edit_.selected = hit;
      edit_.begin(hit, edit_.points, tr("Move %1").arg(pointName_));
      edit_.grabOffset = pos - pointPosition(hit);
    } else {
      const QRectF r = plotRect();
      if (!r.adjusted(-kGrabRadius, -kGrabRadius, kGrabRadius, kGrabRadius).contains(pos)) return;
      const Points before = edit_.points;
      const int i = edit_.insert(
          {quantise(toValue(std::clamp(pos.x(), r.left(), r.right()))), roundAlpha(toAlpha(pos.y()))});
      edit_.selected = i;
      edit_.begin(i, before, tr("Add %1").arg(pointName_));
      edit_.grabOffset = {};
      emit pointsChanging(edit_.points);
    }
    dragStartX_ = edit_.points[std::size_t(edit_.dragging)].x;
    update();
    event->accept();
    return;
  }
  if (event->button() == Qt::RightButton && hit >= 0 && edit_.dragging < 0) {
    removePoint(hit);
    event->accept();
    return;
  }
  TfAxisWidget::mousePressEvent(event);
}

void OpacityCurveWidget::mouseMoveEvent(QMouseEvent* event) {
  const QPointF pos = event->pos();
  // A gesture runs from the press to the release, whatever buttons() a synthetic move reports.
  if (edit_.dragging >= 0) {
    const int i = edit_.dragging;
    const QPointF target = pos - edit_.grabOffset;
    const double x = (event->modifiers() & Qt::ShiftModifier) ? dragStartX_ : quantise(toValue(target.x()));
    auto& p = edit_.points[std::size_t(i)];
    const transfer::OpacityPoint moved{edit_.clampX(i, x), roundAlpha(toAlpha(target.y()))};
    if (!(moved == p)) {
      p = moved;
      edit_.changed = true;
      update();
      emit pointsChanging(edit_.points);
    }
    QToolTip::showText(event->globalPos(), describePoint(p), this);
    return;
  }
  if (panning()) return TfAxisWidget::mouseMoveEvent(event);
  const int hit = edit_.hit(pos, kGrabRadius, [this](int i) { return pointPosition(i); });
  if (hit != hovered_) {
    hovered_ = hit;
    setCursor(hit >= 0 ? Qt::SizeAllCursor : Qt::CrossCursor);
    update();
  }
  showValueTip(event->pos());
}

void OpacityCurveWidget::mouseReleaseEvent(QMouseEvent* event) {
  if (event->button() == Qt::LeftButton && edit_.dragging >= 0) {
    if (edit_.finish()) emitEdited(edit_.before, edit_.what);
    event->accept();
    return;
  }
  TfAxisWidget::mouseReleaseEvent(event);
}

void OpacityCurveWidget::mouseDoubleClickEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton) return;
  // The first click of a double-click on empty space already added the point this opens.
  const int hit = edit_.hit(event->pos(), kGrabRadius, [this](int i) { return pointPosition(i); });
  if (hit >= 0) editPointNumerically(hit);
}

void OpacityCurveWidget::keyPressEvent(QKeyEvent* event) {
  const int i = edit_.selected;
  if (edit_.dragging >= 0 && event->key() == Qt::Key_Escape) {
    // Cancel the drag: back to the points the gesture started from, no undo step.
    edit_.points = edit_.before;
    edit_.dragging = -1;
    edit_.selected = std::min(edit_.selected, int(edit_.points.size()) - 1);
    update();
    emit pointsChanging(edit_.points);
    return;
  }
  if (i < 0 || edit_.dragging >= 0) return TfAxisWidget::keyPressEvent(event);
  const bool coarse = event->modifiers() & Qt::ShiftModifier;
  const double dx = valueQuantum() * (coarse ? 10.0 : 1.0), da = coarse ? 0.1 : 0.01;
  const auto p = edit_.points[std::size_t(i)];
  const QString nudge = tr("Nudge %1").arg(pointName_);
  switch (event->key()) {
    case Qt::Key_Delete:
    case Qt::Key_Backspace:
      removePoint(i);
      break;
    case Qt::Key_Left:
      setPoint(i, quantise(p.x - dx), p.alpha, nudge);
      break;
    case Qt::Key_Right:
      setPoint(i, quantise(p.x + dx), p.alpha, nudge);
      break;
    case Qt::Key_Up:
      setPoint(i, p.x, roundAlpha(p.alpha + da), nudge);
      break;
    case Qt::Key_Down:
      setPoint(i, p.x, roundAlpha(p.alpha - da), nudge);
      break;
    case Qt::Key_Return:
    case Qt::Key_Enter:
      editPointNumerically(i);
      break;
    default:
      return TfAxisWidget::keyPressEvent(event);
  }
}

void OpacityCurveWidget::leaveEvent(QEvent* event) {
  hovered_ = -1;
  update();
  TfAxisWidget::leaveEvent(event);
}

QString OpacityCurveWidget::describePoint(const transfer::OpacityPoint& point) const {
  return tr("%1, %2 %3")
      .arg(formatValue(point.x), valueName_, QString::number(point.alpha, 'f', point.alpha < 0.1 ? 4 : 3));
}

void OpacityCurveWidget::showValueTip(QPoint pos) {
  const QRectF r = plotRect();
  if (hovered_ >= 0) {
    QToolTip::showText(mapToGlobal(pos), describePoint(edit_.points[std::size_t(hovered_)]), this);
    return;
  }
  if (!r.contains(pos)) return QToolTip::hideText();
  const double v = toValue(pos.x());
  transfer::TransferFunction f;
  f.opacity = edit_.points;
  const double a = edit_.points.empty() ? emptyValue_ : f.evalOpacity(v);
  QString text = describePoint({v, a});
  if (histogram_ && !histogram_->empty() && v >= histogram_->low && v < histogram_->high) {
    const std::uint64_t n = histogram_->countAt(v) * histogram_->stride;
    text += tr("\n%1%2 voxels in %3 .. %4")
                .arg(histogram_->stride > 1 ? QStringLiteral("~") : QString(), QString::number(n),
                     formatValue(histogram_->binLow(histogram_->binOf(v)), false),
                     formatValue(histogram_->binLow(histogram_->binOf(v) + 1)));
  }
  QToolTip::showText(mapToGlobal(pos), text, this);
}

// --- painting ------------------------------------------------------------------------------------

void OpacityCurveWidget::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  const QRectF plot = plotRect();
  const QPalette& pal = palette();
  p.fillRect(plot, pal.color(QPalette::Base));
  paintAxis(p, plot, plot.bottom() + 3);

  // Opacity grid and labels, as many as fit without touching (0, 0.5 and 1 always).
  const QFontMetrics fm(font());
  const QColor grid = tfMix(pal.color(QPalette::Base), pal.color(QPalette::Text), 0.14);
  const QColor label = tfMix(pal.color(QPalette::Window), pal.color(QPalette::WindowText), 0.8);
  static const std::vector<double> linearTicks{0.0, 0.5, 1.0, 0.25, 0.75};
  static const std::vector<double> sqrtTicks{0.0, 0.5, 1.0, 0.1, 0.25, 0.02, 0.05, 0.01};
  std::vector<double> drawn;
  for (const double a : sqrt_ ? sqrtTicks : linearTicks) {
    const double y = toPixelY(a);
    if (std::any_of(drawn.begin(), drawn.end(), [&](double d) { return std::abs(d - y) < fm.height() + 2; }))
      continue;
    drawn.push_back(y);
    p.setPen(QPen(grid, 1.0));
    p.drawLine(QPointF(plot.left(), y), QPointF(plot.right(), y));
    p.setPen(label);
    p.drawText(QRectF(0, y - fm.height() / 2.0, leftMargin() - 10, fm.height()),
               Qt::AlignRight | Qt::AlignVCenter, QString::number(a));
  }

  p.save();
  p.setClipRect(plot);
  paintHistogram(p, plot);
  paintCurve(p, plot);
  p.restore();

  // Handles are drawn unclipped so that a point on the border stays whole and grabbable.
  transfer::TransferFunction colours;
  colours.color = fill_;
  for (int i = 0; i < int(edit_.points.size()); ++i) {
    const auto c = colours.evalColor(edit_.points[std::size_t(i)].x);
    const QColor fill = fill_.empty() ? pal.color(QPalette::Highlight) : QColor::fromRgbF(c[0], c[1], c[2]);
    tfPaintHandle(p, pal, pointPosition(i), fill, i == edit_.selected, i == hovered_);
  }
  p.setPen(QPen(tfMix(pal.color(QPalette::Base), pal.color(QPalette::Text), 0.3), 1.0));
  p.setBrush(Qt::NoBrush);
  p.drawRect(plot);
  if (hasFocus()) {
    p.setPen(QPen(pal.color(QPalette::Highlight), 1.0));
    p.drawRect(plot.adjusted(-1, -1, 1, 1));
  }
}

void OpacityCurveWidget::paintHistogram(QPainter& p, const QRectF& plot) const {
  if (!histogram_ || histogram_->empty()) return;
  const Histogram& h = *histogram_;
  const double top = log_ ? std::log1p(double(h.maxCount())) : double(h.displayPeak());
  if (top <= 0.0) return;
  QPainterPath path(QPointF(plot.left(), plot.bottom()));
  double lastX = plot.left();
  for (int i = 0; i < h.size(); ++i) {
    const double x0 = std::max(plot.left() - 1, toPixel(h.binLow(i))),
                 x1 = std::min(plot.right() + 1, toPixel(h.binLow(i + 1)));
    if (x1 < plot.left() || x0 > plot.right()) continue;
    const double c = double(h.counts[std::size_t(i)]);
    const double f = std::min(1.0, (log_ ? std::log1p(c) : c) / top);
    const double y = plot.bottom() - f * plot.height() * 0.96;
    path.lineTo(x0, plot.bottom());
    path.lineTo(x0, y);
    path.lineTo(x1, y);
    path.lineTo(x1, plot.bottom());
    lastX = x1;
  }
  path.lineTo(lastX, plot.bottom());
  path.closeSubpath();
  const QColor base = palette().color(QPalette::Base), text = palette().color(QPalette::Text);
  p.setPen(Qt::NoPen);
  p.setBrush(tfMix(base, text, 0.2));
  p.drawPath(path);
}

void OpacityCurveWidget::paintCurve(QPainter& p, const QRectF& plot) const {
  const QPalette& pal = palette();
  if (edit_.points.empty()) {
    const double y = toPixelY(emptyValue_);
    p.setPen(QPen(pal.color(QPalette::Text), 1.5, Qt::DashLine));
    p.drawLine(QPointF(plot.left(), y), QPointF(plot.right(), y));
    p.setPen(tfMix(pal.color(QPalette::Base), pal.color(QPalette::Text), 0.75));
    p.drawText(plot.adjusted(8, 8, -8, -8), Qt::AlignCenter | Qt::TextWordWrap, emptyHint_);
    return;
  }
  // The function holds its end values beyond the first and last points.
  QPolygonF line;
  line << QPointF(std::min(plot.left(), toPixel(edit_.points.front().x)),
                  toPixelY(edit_.points.front().alpha));
  for (int i = 0; i < int(edit_.points.size()); ++i) line << pointPosition(i);
  line << QPointF(std::max(plot.right(), toPixel(edit_.points.back().x)),
                  toPixelY(edit_.points.back().alpha));

  QPolygonF area = line;
  area << QPointF(line.back().x(), plot.bottom() + 1) << QPointF(line.front().x(), plot.bottom() + 1);
  p.setPen(Qt::NoPen);
  if (fill_.empty()) {
    QColor c = pal.color(QPalette::Highlight);
    c.setAlpha(70);
    p.setBrush(c);
  } else {
    p.setBrush(colorGradient(fill_, 150));
  }
  p.drawPolygon(area);
  p.setBrush(Qt::NoBrush);
  p.setPen(QPen(pal.color(QPalette::Text), 1.8, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
  p.drawPolyline(line);
}

}  // namespace tessera::gui
