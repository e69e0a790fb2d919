// SPDX-License-Identifier: MIT
#include "app/gui/ColorMapBar.h"

#include <QColorDialog>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QToolTip>

#include <algorithm>
#include <cmath>

#include "app/gui/TfPaint.h"

namespace tessera::gui {
namespace {

constexpr double kHandle = 11.0;  // handle swatch size (device-independent pixels)

QColor toQColor(const std::array<double, 3>& rgb) {
  return QColor::fromRgbF(std::clamp(rgb[0], 0.0, 1.0), std::clamp(rgb[1], 0.0, 1.0),
                          std::clamp(rgb[2], 0.0, 1.0));
}

std::array<double, 3> toRgb(const QColor& c) {
  // Three decimals are plenty for 8-bit colours and keep preset files short.
  auto r = [](double v) { return std::round(v * 1000.0) / 1000.0; };
  return {r(c.redF()), r(c.greenF()), r(c.blueF())};
}

}  // namespace

ColorMapBar::ColorMapBar(QWidget* parent) : TfAxisWidget(parent) {
  registerTfMetaTypes();
  setFocusPolicy(Qt::StrongFocus);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
}

void ColorMapBar::setStops(const Stops& stops) {
  edit_.points = stops;
  edit_.dragging = -1;
  if (edit_.selected >= int(stops.size())) edit_.selected = -1;
  hovered_ = -1;
  update();
}

QRectF ColorMapBar::plotRect() const {
  const double barHeight = std::max(18, fontMetrics().height() + 4);
  return QRectF(leftMargin(), 1.0, std::max(1, width() - leftMargin() - rightMargin()), barHeight);
}

double ColorMapBar::handleTop() const {
  return plotRect().bottom() + 1.0;
}

QSize ColorMapBar::sizeHint() const {
  return {480, int(handleTop() + kHandle + 7 + axisBandHeight())};
}

QSize ColorMapBar::minimumSizeHint() const {
  return {240, sizeHint().height()};
}

QPointF ColorMapBar::stopPosition(int index) const {
  return {toPixel(edit_.points.at(std::size_t(index)).x), handleTop() + 5 + kHandle / 2};
}

QPointF ColorMapBar::barPosition(double value) const {
  return {toPixel(value), plotRect().center().y()};
}

int ColorMapBar::hitStop(QPointF pos) const {
  // A handle, or the bar within a few pixels of a stop's position.
  const int handle = edit_.hit(pos, kGrabRadius, [this](int i) { return stopPosition(i); });
  if (handle >= 0 || !plotRect().contains(pos)) return handle;
  return edit_.hit(QPointF(pos.x(), 0.0), 4.0,
                   [this](int i) { return QPointF(toPixel(edit_.points[std::size_t(i)].x), 0.0); });
}

// --- edits ---------------------------------------------------------------------------------------

void ColorMapBar::emitEdited(const Stops& before, const QString& what) {
  update();
  emit stopsEdited(before, edit_.points, what);
}

void ColorMapBar::setStopColor(int index, const QColor& colour) {
  if (index < 0 || index >= int(edit_.points.size()) || !colour.isValid()) return;
  const Stops before = edit_.points;
  edit_.points[std::size_t(index)].rgb = toRgb(colour);
  if (edit_.points != before) emitEdited(before, tr("Change stop colour"));
}

void ColorMapBar::setStopPosition(int index, double x) {
  if (index < 0 || index >= int(edit_.points.size())) return;
  const Stops before = edit_.points;
  edit_.points[std::size_t(index)].x = edit_.clampX(index, x);
  if (edit_.points != before) emitEdited(before, tr("Move colour stop"));
}

void ColorMapBar::removeStop(int index) {
  if (index < 0 || index >= int(edit_.points.size())) return;
  const Stops before = edit_.points;
  edit_.remove(index);
  hovered_ = -1;
  emitEdited(before, tr("Delete colour stop"));
}

void ColorMapBar::pickColor(int index) {
  if (index < 0 || index >= int(edit_.points.size())) return;
  const Stops before = edit_.points;
  QColorDialog dialog(toQColor(before[std::size_t(index)].rgb), this);
  dialog.setWindowTitle(tr("Colour at %1").arg(formatValue(before[std::size_t(index)].x)));
  // The render follows the dialog's current colour; Cancel goes back.
  connect(&dialog, &QColorDialog::currentColorChanged, this, [&](const QColor& c) {
    if (!c.isValid()) return;
    edit_.points[std::size_t(index)].rgb = toRgb(c);
    update();
    emit stopsChanging(edit_.points);
  });
  const bool accepted = dialog.exec() == QDialog::Accepted;
  const bool previewed = edit_.points != before;
  edit_.points = before;
  if (accepted) setStopColor(index, dialog.selectedColor());
  if (previewed && (!accepted || edit_.points == before)) {
    update();
    emit stopsChanging(edit_.points);
  }
}

// --- mouse and keys ------------------------------------------------------------------------------

void ColorMapBar::mousePressEvent(QMouseEvent* event) {
  const QPointF pos = event->pos();
  const int hit = hitStop(pos);
  if (event->button() == Qt::LeftButton) {
    setFocus(Qt::MouseFocusReason);
    if (hit >= 0) {
      edit_.selected = hit;
      edit_.begin(hit, edit_.points, tr("Move colour stop"));
      edit_.grabOffset = QPointF(pos.x() - toPixel(edit_.points[std::size_t(hit)].x), 0.0);
    } else {
      const QRectF r = plotRect();
      if (pos.x() < r.left() - kGrabRadius || pos.x() > r.right() + kGrabRadius) return;
      const Stops before = edit_.points;
      const double x = quantise(toValue(std::clamp(pos.x(), r.left(), r.right())));
      transfer::TransferFunction f;
      f.color = edit_.points;
      const int i = edit_.insert({x, f.evalColor(x)});
      edit_.selected = i;
      edit_.begin(i, before, tr("Add colour stop"));
      edit_.grabOffset = {};
      emit stopsChanging(edit_.points);
    }
    update();
    event->accept();
    return;
  }
  if (event->button() == Qt::RightButton && hit >= 0 && edit_.dragging < 0) {
    removeStop(hit);
    event->accept();
    return;
  }
  TfAxisWidget::mousePressEvent(event);
}

void ColorMapBar::mouseMoveEvent(QMouseEvent* event) {
  // A gesture runs from the press to the release, whatever buttons() a synthetic move reports.
  if (edit_.dragging >= 0) {
    const int i = edit_.dragging;
    auto& s = edit_.points[std::size_t(i)];
    const double x = edit_.clampX(i, quantise(toValue(event->pos().x() - edit_.grabOffset.x())));
    if (x != s.x) {
      s.x = x;
      edit_.changed = true;
      update();
      emit stopsChanging(edit_.points);
    }
    QToolTip::showText(event->globalPos(), describeStop(s), this);
    return;
  }
  if (panning()) return TfAxisWidget::mouseMoveEvent(event);
  const int hit = hitStop(event->pos());
  if (hit != hovered_) {
    hovered_ = hit;
    setCursor(hit >= 0 ? Qt::SizeHorCursor : Qt::ArrowCursor);
    update();
  }
  if (hit >= 0)
    QToolTip::showText(event->globalPos(), describeStop(edit_.points[std::size_t(hit)]), this);
  else if (plotRect().contains(event->pos()))
    QToolTip::showText(event->globalPos(),
                       tr("%1 (click to add a colour stop)").arg(formatValue(toValue(event->pos().x()))),
                       this);
  else
    QToolTip::hideText();
}

void ColorMapBar::mouseReleaseEvent(QMouseEvent* event) {
  if (event->button() == Qt::LeftButton && edit_.dragging >= 0) {
    if (edit_.finish()) emitEdited(edit_.before, edit_.what);
    event->accept();
    return;
  }
  TfAxisWidget::mouseReleaseEvent(event);
}

void ColorMapBar::mouseDoubleClickEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton) return;
  const int hit = hitStop(event->pos());
  if (hit >= 0) pickColor(hit);
}

void ColorMapBar::keyPressEvent(QKeyEvent* event) {
  if (edit_.dragging >= 0 && event->key() == Qt::Key_Escape) {
    edit_.points = edit_.before;
    edit_.dragging = -1;
    edit_.selected = std::min(edit_.selected, int(edit_.points.size()) - 1);
    update();
    emit stopsChanging(edit_.points);
    return;
  }
  const int i = edit_.selected;
  if (i < 0 || edit_.dragging >= 0) return TfAxisWidget::keyPressEvent(event);
  const double dx = valueQuantum() * ((event->modifiers() & Qt::ShiftModifier) ? 10.0 : 1.0);
  switch (event->key()) {
    case Qt::Key_Delete:
    case Qt::Key_Backspace:
      removeStop(i);
      break;
    case Qt::Key_Left:
      setStopPosition(i, quantise(edit_.points[std::size_t(i)].x - dx));
      break;
    case Qt::Key_Right:
      setStopPosition(i, quantise(edit_.points[std::size_t(i)].x + dx));
      break;
    case Qt::Key_Return:
    case Qt::Key_Enter:
      pickColor(i);
      break;
    default:
      return TfAxisWidget::keyPressEvent(event);
  }
}

void ColorMapBar::leaveEvent(QEvent* event) {
  hovered_ = -1;
  update();
  TfAxisWidget::leaveEvent(event);
}

QString ColorMapBar::describeStop(const transfer::ColorPoint& stop) const {
  return tr("%1, colour %2").arg(formatValue(stop.x), toQColor(stop.rgb).name());
}

// --- painting ------------------------------------------------------------------------------------

void ColorMapBar::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  const QPalette& pal = palette();
  const QRectF bar = plotRect();
  p.fillRect(bar, colorGradient(edit_.points, 255));
  p.setPen(QPen(tfMix(pal.color(QPalette::Base), pal.color(QPalette::Text), 0.3), 1.0));
  p.setBrush(Qt::NoBrush);
  p.drawRect(bar);
  paintAxis(p, QRectF(), handleTop() + kHandle + 7);

  for (int i = 0; i < int(edit_.points.size()); ++i) {
    const double x = toPixel(edit_.points[std::size_t(i)].x);
    if (x < bar.left() - kHandle || x > bar.right() + kHandle) continue;
    const bool selected = i == edit_.selected, hovered = i == hovered_;
    // A tick into the bar marks the exact position; the swatch under it is the handle.
    p.setPen(QPen(pal.color(QPalette::Base), 3.0));
    p.drawLine(QPointF(x, bar.bottom() - 5), QPointF(x, handleTop() + 5));
    p.setPen(QPen(pal.color(QPalette::Text), 1.2));
    p.drawLine(QPointF(x, bar.bottom() - 5), QPointF(x, handleTop() + 5));
    const double s = kHandle + (selected || hovered ? 2.0 : 0.0);
    const QPointF c = stopPosition(i);
    const QRectF swatch(c.x() - s / 2, c.y() - s / 2, s, s);
    p.setBrush(toQColor(edit_.points[std::size_t(i)].rgb));
    p.setPen(QPen(pal.color(QPalette::Base), 3.0));
    p.drawRoundedRect(swatch, 2, 2);
    p.setPen(QPen(selected ? pal.color(QPalette::Highlight).lighter(150) : pal.color(QPalette::Text),
                  selected ? 2.2 : 1.2));
    p.drawRoundedRect(swatch, 2, 2);
  }
  if (hasFocus()) {
    p.setPen(QPen(pal.color(QPalette::Highlight), 1.0));
    p.setBrush(Qt::NoBrush);
    p.drawRect(bar.adjusted(-1, -1, 1, 1));
  }
}

}  // namespace tessera::gui
