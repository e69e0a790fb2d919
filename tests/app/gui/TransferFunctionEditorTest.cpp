// SPDX-License-Identifier: MIT
// Tests of the transfer-function editor: the histogram, the opacity curve and colour bar under the
// mouse (drags, adds, deletes, constraints, numeric entry, cancel), the editor's signals (live preview,
// one edit per gesture, none from setTransferFunction), the shift slider, the shared zoom, and a
// screenshot of the panel on a real CT (written to $TESSERA_TEST_IMAGES or /tmp).
#include <QAbstractItemView>
#include <QApplication>
#include <QCheckBox>
#include <QColorDialog>
#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QSignalSpy>
#include <QSlider>
#include <QTemporaryDir>
#include <QTimer>
#include <QtTest>

#include <cmath>
#include <limits>

#include "app/gui/ColorMapBar.h"
#include "app/gui/Histogram.h"
#include "app/gui/OpacityCurveWidget.h"
#include "app/gui/TfPointDialog.h"
#include "app/gui/Theme.h"
#include "app/gui/TransferFunctionEditor.h"
#include "app/io/VolumeLoader.h"

using namespace tessera;
using gui::ColorMapBar;
using gui::Histogram;
using gui::OpacityCurveWidget;
using gui::TransferFunctionEditor;

namespace {

using Points = OpacityCurveWidget::Points;

// A move with the left button held (QTest::mouseMove only warps the cursor, which carries no buttons).
void dragTo(QWidget* w, QPointF pos, Qt::KeyboardModifiers mods = Qt::NoModifier) {
  QMouseEvent move(QEvent::MouseMove, pos, w->mapToGlobal(pos.toPoint()), Qt::NoButton, Qt::LeftButton, mods);
  QApplication::sendEvent(w, &move);
}

void drag(QWidget* w, QPointF from, QPointF to) {
  QTest::mousePress(w, Qt::LeftButton, {}, from.toPoint());
  for (int i = 1; i <= 4; ++i) dragTo(w, from + (to - from) * (i / 4.0));
  QTest::mouseRelease(w, Qt::LeftButton, {}, to.toPoint());
}

Points threePoints() {
  return {{0.0, 0.0}, {100.0, 0.5}, {200.0, 1.0}};
}

transfer::TransferFunction sampleFunction() {
  transfer::TransferFunction tf;
  tf.opacity = {{-1000.0, 0.0}, {150.0, 0.0}, {400.0, 0.6}, {3000.0, 0.8}};
  tf.color = {{150.0, {0.5, 0.2, 0.1}}, {600.0, {1.0, 0.9, 0.8}}};
  tf.gradientOpacity = {{0.0, 0.2}, {100.0, 1.0}};
  return tf;
}

volume::Volume rampVolume(volume::VoxelType type, glm::ivec3 dims, double lo, double step) {
  volume::Geometry g;
  g.dims = dims;
  volume::Volume v(type, g);
  for (int k = 0; k < dims.z; ++k)
    for (int j = 0; j < dims.y; ++j)
      for (int i = 0; i < dims.x; ++i) v.setValue(i, j, k, lo + step * double(v.linearIndex(i, j, k) % 997));
  v.updateRange();
  return v;
}

QString imageDir() {
  const QString dir = qEnvironmentVariable("TESSERA_TEST_IMAGES", QDir::tempPath());
  QDir().mkpath(dir);
  return dir;
}

}  // namespace

class TransferFunctionEditorTest : public QObject {
  Q_OBJECT

 private slots:
  // --- Histogram ---------------------------------------------------------------------------------

  void histogram_countsEveryVoxelInWholeValueBins() {
    const volume::Volume v = rampVolume(volume::VoxelType::Int16, {13, 11, 7}, -300.0, 1.0);  // -300 .. 696
    const Histogram h = Histogram::ofValues(v, 100);
    QCOMPARE(h.total, std::uint64_t(v.voxelCount()));
    std::uint64_t sum = 0;
    for (auto c : h.counts) sum += c;
    QCOMPARE(sum, h.total);
    QCOMPARE(h.stride, std::uint64_t(1));
    // Bins are whole numbers of integer values, from just below the minimum to just above the maximum.
    QCOMPARE(h.binWidth(), 10.0);
    QCOMPARE(h.low, -300.5);
    QVERIFY(h.high >= 696.5 && h.high < 696.5 + h.binWidth());
    QCOMPARE(h.binOf(-300.0), 0);
    QCOMPARE(h.binOf(696.0), h.size() - 1);
    QVERIFY(h.counts.front() > 0 && h.counts.back() > 0);
    // Value -300 + i occurs where linearIndex % 997 == i: count the first bin's values directly.
    std::uint64_t first = 0;
    for (std::size_t i = 0; i < v.voxelCount(); ++i) first += (i % 997) < 10;
    QCOMPARE(h.counts.front(), first);
  }

  void histogram_uint8AndFloatWithNaN() {
    volume::Geometry gu;
    gu.dims = {16, 16, 4};  // 1024 voxels, each uint8 value 4 times
    volume::Volume u(volume::VoxelType::UInt8, gu);
    for (std::size_t i = 0; i < u.voxelCount(); ++i) u.data<std::uint8_t>()[i] = std::uint8_t(i % 256);
    u.updateRange();
    const Histogram hu = Histogram::ofValues(u, 256);
    QCOMPARE(hu.total, std::uint64_t(u.voxelCount()));
    QCOMPARE(hu.binWidth(), 1.0);
    QCOMPARE(hu.size(), 256);
    for (auto c : hu.counts) QCOMPARE(c, std::uint64_t(4));
    volume::Geometry g;
    g.dims = {10, 10, 10};
    volume::Volume f(volume::VoxelType::Float32, g);
    for (int k = 0; k < 10; ++k)
      for (int j = 0; j < 10; ++j)
        for (int i = 0; i < 10; ++i)
          f.setValue(i, j, k, i == 3 ? std::numeric_limits<double>::quiet_NaN() : i * 0.5);
    f.updateRange();
    const Histogram hf = Histogram::ofValues(f, 9);
    QCOMPARE(hf.total, std::uint64_t(900));  // the NaN column is not counted
    QCOMPARE(hf.low, 0.0);
    QCOMPARE(hf.high, 4.5);
    QCOMPARE(hf.counts.front(), std::uint64_t(100));
    QCOMPARE(hf.counts.back(), std::uint64_t(200));  // 4.0 and the maximum, 4.5, which closes the last bin
  }

  void histogram_subsamplesLargeVolumes() {
    const volume::Volume v = rampVolume(volume::VoxelType::Int16, {64, 64, 64}, 0.0, 1.0);
    const Histogram h = Histogram::ofValues(v, 256, 50000);
    QCOMPARE(h.stride, std::uint64_t(6));  // ceil(262144 / 50000)
    QCOMPARE(h.total, std::uint64_t((v.voxelCount() + 5) / 6));
  }

  void histogram_gradientOfARamp() {
    // 10 HU per voxel along x, 2 mm voxels: 5 HU/mm everywhere inside.
    volume::Geometry g;
    g.dims = {12, 10, 8};
    g.spacing = {2.0, 1.0, 1.0};
    volume::Volume v(volume::VoxelType::Int16, g);
    for (int k = 0; k < 8; ++k)
      for (int j = 0; j < 10; ++j)
        for (int i = 0; i < 12; ++i) v.setValue(i, j, k, 10.0 * i);
    v.updateRange();
    const Histogram h = Histogram::ofGradientMagnitude(v, 64);
    QCOMPARE(h.total, std::uint64_t(10 * 8 * 6));
    QCOMPARE(h.counts[std::size_t(h.binOf(5.0))], h.total);
  }

  void histogram_isFastOnACtSizedVolume() {
    volume::Geometry g;
    g.dims = {512, 512, 300};
    volume::Volume v(volume::VoxelType::Int16, g, volume::Volume::Uninitialized{});
    auto* p = v.data<std::int16_t>();
    std::uint32_t seed = 12345;
    for (std::size_t i = 0; i < v.voxelCount(); ++i) {
      seed = seed * 1664525u + 1013904223u;
      // Half air, the rest soft tissue with noise and some bone.
      p[i] = std::int16_t((seed >> 31)              ? -1000 + int((seed >> 8) & 31)
                          : ((seed >> 20) & 7) == 0 ? 1200
                                                    : 40 + int((seed >> 10) & 63));
    }
    v.updateRange();
    QElapsedTimer timer;
    timer.start();
    const Histogram h = Histogram::ofValues(v, 512);
    const qint64 ms = timer.elapsed();
    qInfo("Histogram::ofValues 512x512x300 int16: %lld ms (stride %llu)", ms, (unsigned long long)h.stride);
    QCOMPARE(h.total, std::uint64_t((v.voxelCount() + h.stride - 1) / h.stride));
    QVERIFY2(ms < 1000, "far slower than the 200 ms budget (a shared 2-core machine may add some)");
    timer.restart();
    const Histogram gm = Histogram::ofGradientMagnitude(v);
    qInfo("Histogram::ofGradientMagnitude 512x512x300 int16: %lld ms (%llu samples)", timer.elapsed(),
          (unsigned long long)gm.total);
    QVERIFY(gm.total > 500000 && gm.total <= (1u << 20));
  }

  // --- OpacityCurveWidget ------------------------------------------------------------------------

  void curve_dragMovesPointAndEmitsOneEdit() {
    OpacityCurveWidget w;
    w.resize(420, 220);
    w.setViewRange(-100.0, 300.0);
    w.setPoints(threePoints());
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QSignalSpy live(&w, &OpacityCurveWidget::pointsChanging), edits(&w, &OpacityCurveWidget::pointsEdited);

    const QPointF from = w.pointPosition(1);
    const QPointF to(w.toPixel(140.0), w.toPixelY(0.8));
    drag(&w, from, to);

    QCOMPARE(w.points().size(), std::size_t(3));
    QVERIFY(std::abs(w.points()[1].x - 140.0) <= 1.0);
    QVERIFY(std::abs(w.points()[1].alpha - 0.8) <= 0.01);
    QCOMPARE(w.points()[1].x, std::round(w.points()[1].x));  // whole HU at this zoom
    QVERIFY(live.count() >= 1);
    QCOMPARE(edits.count(), 1);
    QCOMPARE(edits[0][0].value<Points>(), threePoints());
    QCOMPARE(edits[0][1].value<Points>(), w.points());
    QCOMPARE(edits[0][2].toString(), QStringLiteral("Move opacity point"));
    // The neighbours did not move.
    QCOMPARE(w.points()[0], threePoints()[0]);
    QCOMPARE(w.points()[2], threePoints()[2]);
  }

  void curve_dragWithTheRealCursor() {
    // QTest::mouseMove moves the X server's pointer; the widget follows a gesture from press to release.
    OpacityCurveWidget w;
    w.resize(420, 220);
    w.setViewRange(-100.0, 300.0);
    w.setPoints(threePoints());
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QSignalSpy edits(&w, &OpacityCurveWidget::pointsEdited);
    const QPoint to(int(w.toPixel(60.0)), int(w.toPixelY(0.25)));
    QTest::mousePress(&w, Qt::LeftButton, {}, w.pointPosition(1).toPoint());
    QTest::mouseMove(&w, to);
    QTRY_VERIFY(std::abs(w.points()[1].x - 60.0) <= 1.5);
    QTest::mouseRelease(&w, Qt::LeftButton, {}, to);
    QVERIFY(std::abs(w.points()[1].alpha - 0.25) <= 0.01);
    QCOMPARE(edits.count(), 1);
  }

  void curve_dragStaysBetweenNeighboursAndInRange() {
    OpacityCurveWidget w;
    w.resize(420, 220);
    w.setViewRange(-100.0, 300.0);
    w.setPoints(threePoints());
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QSignalSpy edits(&w, &OpacityCurveWidget::pointsEdited);
    drag(&w, w.pointPosition(1), QPointF(w.toPixel(280.0), w.toPixelY(1.0) - 40));
    QCOMPARE(w.points()[1].x, 200.0);  // stopped at the right neighbour
    QCOMPARE(w.points()[1].alpha, 1.0);
    drag(&w, w.pointPosition(1), QPointF(w.toPixel(-90.0), w.toPixelY(0.0) + 40));
    QCOMPARE(w.points()[1].x, 0.0);  // and at the left one
    QCOMPARE(w.points()[1].alpha, 0.0);
    QCOMPARE(edits.count(), 2);
    // Shift keeps x.
    const double x = w.points()[1].x;
    QTest::mousePress(&w, Qt::LeftButton, {}, w.pointPosition(1).toPoint());
    dragTo(&w, QPointF(w.toPixel(150.0), w.toPixelY(0.5)), Qt::ShiftModifier);
    QTest::mouseRelease(&w, Qt::LeftButton, Qt::ShiftModifier,
                        QPoint(int(w.toPixel(150.0)), int(w.toPixelY(0.5))));
    QCOMPARE(w.points()[1].x, x);
    QVERIFY(std::abs(w.points()[1].alpha - 0.5) <= 0.01);
  }

  void curve_clickAddsAndRightClickDeletes() {
    OpacityCurveWidget w;
    w.resize(420, 220);
    w.setViewRange(-100.0, 300.0);
    w.setPoints(threePoints());
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QSignalSpy edits(&w, &OpacityCurveWidget::pointsEdited);

    const QPoint at(int(std::round(w.toPixel(50.0))), int(std::round(w.toPixelY(0.9))));
    QTest::mouseClick(&w, Qt::LeftButton, {}, at);
    QCOMPARE(w.points().size(), std::size_t(4));
    QVERIFY(std::abs(w.points()[1].x - 50.0) <= 1.0);
    QVERIFY(std::abs(w.points()[1].alpha - 0.9) <= 0.01);
    QCOMPARE(w.selectedPoint(), 1);
    QCOMPARE(edits.count(), 1);
    QCOMPARE(edits[0][2].toString(), QStringLiteral("Add opacity point"));
    QCOMPARE(edits[0][0].value<Points>(), threePoints());

    QTest::mouseClick(&w, Qt::RightButton, {}, w.pointPosition(1).toPoint());
    QCOMPARE(w.points(), threePoints());
    QCOMPARE(edits.count(), 2);
    QCOMPARE(edits[1][2].toString(), QStringLiteral("Delete opacity point"));

    // Delete removes the selected point; the list may become empty (all transparent).
    w.setSelectedPoint(2);
    QTest::keyClick(&w, Qt::Key_Delete);
    QCOMPARE(w.points().size(), std::size_t(2));
    QCOMPARE(edits.count(), 3);
    w.setPoints({});
    QTest::mouseClick(&w, Qt::LeftButton, {}, at);
    QCOMPARE(w.points().size(), std::size_t(1));
  }

  void curve_numericEntryKeepsOrder() {
    OpacityCurveWidget w;
    w.resize(420, 220);
    w.setViewRange(-100.0, 300.0);
    w.setPoints(threePoints());
    QSignalSpy edits(&w, &OpacityCurveWidget::pointsEdited);
    w.setPoint(1, 500.0, 1.7);
    QCOMPARE(w.points()[1].x, 200.0);
    QCOMPARE(w.points()[1].alpha, 1.0);
    w.setPoint(1, -50.0, 0.25);
    QCOMPARE(w.points()[1].x, 0.0);
    QCOMPARE(edits.count(), 2);
    w.setPoint(1, 0.0, 0.25);  // no change: no edit
    QCOMPARE(edits.count(), 2);

    // The dialog (double-click): its position box is limited to the neighbours.
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    bool seen = false;
    QTimer::singleShot(0, [&] {
      auto* dialog = qobject_cast<gui::TfPointDialog*>(QApplication::activeModalWidget());
      if (!dialog) return;
      auto* position = dialog->findChild<QDoubleSpinBox*>("position");
      auto* value = dialog->findChild<QDoubleSpinBox*>("value");
      seen = position && value && position->minimum() == 0.0 && position->maximum() == 200.0;
      position->setValue(150.0);
      value->setValue(0.75);
      dialog->accept();
    });
    QTest::mouseDClick(&w, Qt::LeftButton, {}, w.pointPosition(1).toPoint());
    QVERIFY(seen);
    QCOMPARE(w.points()[1].x, 150.0);
    QCOMPARE(w.points()[1].alpha, 0.75);
    QCOMPARE(edits.count(), 3);
    QCOMPARE(edits[2][2].toString(), QStringLiteral("Edit opacity point"));
  }

  void curve_escapeCancelsADrag() {
    OpacityCurveWidget w;
    w.resize(420, 220);
    w.setViewRange(-100.0, 300.0);
    w.setPoints(threePoints());
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QSignalSpy live(&w, &OpacityCurveWidget::pointsChanging), edits(&w, &OpacityCurveWidget::pointsEdited);
    QTest::mousePress(&w, Qt::LeftButton, {}, w.pointPosition(1).toPoint());
    dragTo(&w, QPointF(w.toPixel(150.0), w.toPixelY(0.9)));
    QVERIFY(w.points() != threePoints());
    QTest::keyClick(&w, Qt::Key_Escape);
    QCOMPARE(w.points(), threePoints());
    QTest::mouseRelease(&w, Qt::LeftButton, {}, QPoint(int(w.toPixel(150.0)), int(w.toPixelY(0.9))));
    QCOMPARE(edits.count(), 0);
    QCOMPARE(live.last()[0].value<Points>(), threePoints());  // the live render is told to go back
  }

  // --- ColorMapBar -------------------------------------------------------------------------------

  void bar_addDragAndDeleteStops() {
    ColorMapBar bar;
    bar.resize(420, bar.sizeHint().height());
    bar.setViewRange(0.0, 400.0);
    const ColorMapBar::Stops stops = {{100.0, {1.0, 0.0, 0.0}}, {300.0, {0.0, 0.0, 1.0}}};
    bar.setStops(stops);
    bar.show();
    QVERIFY(QTest::qWaitForWindowExposed(&bar));
    QSignalSpy edits(&bar, &ColorMapBar::stopsEdited);

    // A click on the bar adds a stop with the colour the function already has there.
    QTest::mouseClick(&bar, Qt::LeftButton, {}, bar.barPosition(200.0).toPoint());
    QCOMPARE(bar.stops().size(), std::size_t(3));
    const auto& added = bar.stops()[1];
    QVERIFY(std::abs(added.x - 200.0) <= 1.0);
    QVERIFY(std::abs(added.rgb[0] - 0.5) < 0.01 && std::abs(added.rgb[2] - 0.5) < 0.01 &&
            added.rgb[1] == 0.0);
    QCOMPARE(edits.count(), 1);
    QCOMPARE(edits[0][2].toString(), QStringLiteral("Add colour stop"));

    // Dragging moves only x, and not past a neighbour.
    drag(&bar, bar.stopPosition(1), bar.stopPosition(1) + QPointF(1000.0, 20.0));
    QCOMPARE(bar.stops()[1].x, 300.0);
    QCOMPARE(edits.count(), 2);

    QTest::mouseClick(&bar, Qt::RightButton, {}, bar.stopPosition(1).toPoint());
    QCOMPARE(bar.stops().size(), std::size_t(2));
    QCOMPARE(edits.count(), 3);
    QCOMPARE(edits[2][2].toString(), QStringLiteral("Delete colour stop"));

    bar.setStopColor(0, QColor(0, 255, 0));
    QCOMPARE(bar.stops()[0].rgb, (std::array<double, 3>{0.0, 1.0, 0.0}));
    QCOMPARE(edits.count(), 4);
  }

  void bar_colorDialogPreviewsAndCommits() {
    ColorMapBar bar;
    bar.resize(420, bar.sizeHint().height());
    bar.setViewRange(0.0, 400.0);
    const ColorMapBar::Stops stops = {{100.0, {1.0, 0.0, 0.0}}, {300.0, {0.0, 0.0, 1.0}}};
    bar.setStops(stops);
    bar.show();
    QVERIFY(QTest::qWaitForWindowExposed(&bar));
    QSignalSpy live(&bar, &ColorMapBar::stopsChanging), edits(&bar, &ColorMapBar::stopsEdited);
    auto answer = [](bool accept) {
      QTimer::singleShot(0, [accept] {
        auto* dialog = qobject_cast<QColorDialog*>(QApplication::activeModalWidget());
        if (!dialog) return;
        dialog->setCurrentColor(QColor(0, 255, 0));
        accept ? dialog->accept() : dialog->reject();
      });
    };
    answer(false);
    QTest::mouseDClick(&bar, Qt::LeftButton, {}, bar.stopPosition(1).toPoint());
    QCOMPARE(bar.stops(), stops);  // cancelled: back to blue, no edit
    QCOMPARE(edits.count(), 0);
    QVERIFY(live.count() >= 2);  // the preview, and the way back
    QCOMPARE(live.last()[0].value<ColorMapBar::Stops>(), stops);
    answer(true);
    QTest::mouseDClick(&bar, Qt::LeftButton, {}, bar.stopPosition(1).toPoint());
    QCOMPARE(bar.stops()[1].rgb, (std::array<double, 3>{0.0, 1.0, 0.0}));
    QCOMPARE(edits.count(), 1);
    QCOMPARE(edits[0][0].value<ColorMapBar::Stops>(), stops);
    QCOMPARE(edits[0][2].toString(), QStringLiteral("Change stop colour"));
  }

  // --- TransferFunctionEditor --------------------------------------------------------------------

  void editor_dragEmitsLivePreviewAndOneEdit() {
    TransferFunctionEditor editor;
    editor.resize(560, 480);
    editor.setTransferFunction(sampleFunction());
    editor.setViewRange(-1100.0, 3100.0);
    editor.show();
    QVERIFY(QTest::qWaitForWindowExposed(&editor));
    QSignalSpy live(&editor, &TransferFunctionEditor::previewChanged),
        edits(&editor, &TransferFunctionEditor::edited);

    OpacityCurveWidget* curve = editor.opacityCurve();
    const QPointF from = curve->pointPosition(2), to(curve->toPixel(600.0), curve->toPixelY(0.3));
    drag(curve, from, to);

    QCOMPARE(edits.count(), 1);
    const auto before = edits[0][0].value<transfer::TransferFunction>();
    const auto after = edits[0][1].value<transfer::TransferFunction>();
    QCOMPARE(before, sampleFunction());
    QCOMPARE(after, editor.transferFunction());
    const double onePixel = (curve->viewHigh() - curve->viewLow()) / curve->plotRect().width();
    QVERIFY(std::abs(after.opacity[2].x - 600.0) <= onePixel + 1.0);
    QVERIFY(std::abs(after.opacity[2].alpha - 0.3) <= 0.01);
    QCOMPARE(after.color, sampleFunction().color);
    QCOMPARE(after.gradientOpacity, sampleFunction().gradientOpacity);
    QVERIFY(live.count() >= 2);  // during the drag, and the final function
    QCOMPARE(live.last()[0].value<transfer::TransferFunction>(), after);

    // Undo from the main window: no signal back.
    live.clear();
    edits.clear();
    editor.setTransferFunction(before);
    QCOMPARE(editor.transferFunction(), before);
    QCOMPARE(live.count(), 0);
    QCOMPARE(edits.count(), 0);
    QCOMPARE(curve->points(), before.opacity);

    // A colour edit goes through the same path.
    drag(editor.colorBar(), editor.colorBar()->stopPosition(0),
         editor.colorBar()->stopPosition(0) + QPointF(-30, 0));
    QCOMPARE(edits.count(), 1);
    QVERIFY(edits[0][1].value<transfer::TransferFunction>().color[0].x < 150.0);
    QCOMPARE(edits[0][2].toString(), QStringLiteral("Move colour stop"));
  }

  void editor_shiftSliderMovesEveryPosition() {
    TransferFunctionEditor editor;
    editor.setTransferFunction(sampleFunction());
    QSignalSpy live(&editor, &TransferFunctionEditor::previewChanged),
        edits(&editor, &TransferFunctionEditor::edited);
    QSlider* slider = editor.shiftSlider();
    const double unit = editor.shiftUnit();
    QCOMPARE(unit, 1.0);  // whole HU for the default CT range

    slider->setSliderDown(true);
    slider->setValue(40);
    slider->setValue(120);
    QCOMPARE(edits.count(), 0);
    QCOMPARE(live.count(), 2);
    QCOMPARE(live.last()[0].value<transfer::TransferFunction>().opacity[1].x, 150.0 + 120.0 * unit);
    slider->setSliderDown(false);
    QCOMPARE(slider->value(), 0);  // relative to the start of the next drag

    QCOMPARE(edits.count(), 1);
    const auto after = editor.transferFunction();
    QCOMPARE(edits[0][0].value<transfer::TransferFunction>(), sampleFunction());
    QCOMPARE(edits[0][1].value<transfer::TransferFunction>(), after);
    QCOMPARE(edits[0][2].toString(), QStringLiteral("Shift transfer function"));
    for (std::size_t i = 0; i < after.opacity.size(); ++i)
      QCOMPARE(after.opacity[i].x, sampleFunction().opacity[i].x + 120.0);
    for (std::size_t i = 0; i < after.color.size(); ++i)
      QCOMPARE(after.color[i].x, sampleFunction().color[i].x + 120.0);
    QCOMPARE(after.gradientOpacity, sampleFunction().gradientOpacity);  // gradient magnitudes do not shift

    // A second drag starts from the shifted function; a key step is one edit of its own.
    slider->setSliderDown(true);
    slider->setValue(-20);
    slider->setSliderDown(false);
    QCOMPARE(editor.transferFunction().opacity[1].x, 150.0 + 100.0);
    QTest::keyClick(slider, Qt::Key_Right);
    QCOMPARE(edits.count(), 3);
    QCOMPARE(editor.transferFunction().opacity[1].x, 150.0 + 101.0);
  }

  void editor_wheelZoomsTheSharedAxis() {
    TransferFunctionEditor editor;
    editor.resize(560, 480);
    editor.setTransferFunction(sampleFunction());
    editor.setViewRange(-1000.0, 3000.0);
    editor.show();
    QVERIFY(QTest::qWaitForWindowExposed(&editor));
    OpacityCurveWidget* curve = editor.opacityCurve();
    const QPointF at(curve->toPixel(1000.0), curve->height() / 2.0);
    QWheelEvent wheel(at, curve->mapToGlobal(at.toPoint()), QPoint(), QPoint(0, 120), Qt::NoButton,
                      Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(curve, &wheel);
    const auto [lo, hi] = editor.viewRange();
    QVERIFY(hi - lo < 4000.0 * 0.9);
    QVERIFY(std::abs(curve->toValue(at.x()) - 1000.0) < 1.0);  // zoomed about the cursor
    QCOMPARE(editor.colorBar()->viewLow(), lo);
    QCOMPARE(editor.colorBar()->viewHigh(), hi);
  }

  void editor_presetIsOneEdit() {
    TransferFunctionEditor editor;
    editor.presetLibrary().setDirectories(QStringLiteral(TESSERA_SOURCE_DIR "/resources/presets"),
                                          QDir::tempPath() + "/tessera-tf-editor-test-none");
    editor.reloadPresets();
    editor.setTransferFunction(sampleFunction());
    QCOMPARE(editor.presetBox()->currentText(), QStringLiteral("Custom"));
    QSignalSpy applied(&editor, &TransferFunctionEditor::presetApplied),
        edits(&editor, &TransferFunctionEditor::edited);
    QVERIFY(editor.applyPreset(QStringLiteral("ct-bone")));
    QCOMPARE(applied.count(), 1);
    QCOMPARE(edits.count(), 1);
    QCOMPARE(edits[0][0].value<transfer::TransferFunction>(), sampleFunction());
    QCOMPARE(editor.transferFunction(), editor.presetLibrary().find("ct-bone")->transfer);
    QCOMPARE(editor.presetBox()->currentText(), QStringLiteral("CT Bone"));
    QVERIFY(!editor.applyPreset(QStringLiteral("no-such-preset")));

    // "Save preset..." without its dialogs: the current function becomes a user preset, selected.
    QTemporaryDir user;
    editor.presetLibrary().setDirectories(QStringLiteral(TESSERA_SOURCE_DIR "/resources/presets"),
                                          user.path());
    editor.setTransferFunction(sampleFunction());
    render::Appearance appearance;
    appearance.blend = render::BlendMode::Maximum;
    editor.setAppearance(appearance);
    QString error;
    QVERIFY2(editor.savePreset(QStringLiteral("My soft tissue"), &error), qPrintable(error));
    QCOMPARE(editor.presetBox()->currentText(), QStringLiteral("My soft tissue"));
    const gui::Preset* mine = editor.presetLibrary().find("my-soft-tissue");
    QVERIFY(mine && !mine->builtIn);
    QCOMPARE(mine->transfer, sampleFunction());
    QCOMPARE(*mine->blend, render::BlendMode::Maximum);
    // A folder that cannot be written to gives a message naming the file, not a crash.
    editor.presetLibrary().setDirectories(QStringLiteral(TESSERA_SOURCE_DIR "/resources/presets"),
                                          "/proc/tessera-no");
    QVERIFY(!editor.savePreset(QStringLiteral("Nowhere"), &error));
    QVERIFY2(error.contains("/proc/tessera-no"), qPrintable(error));
  }

  // --- the screenshot ----------------------------------------------------------------------------

  void editor_screenshotOnRealCt() {
    const QString file = QStringLiteral(TESSERA_SHARED_DATA_DIR "/ct-lung-nrrd/lung1_image.nrrd");
    if (!QFileInfo::exists(file)) QSKIP("shared CT data not present");
    auto volume = std::make_shared<volume::Volume>(loaders::readNrrdAnyEncoding(file.toStdString()));
    gui::applyDarkTheme(*qApp);  // as the application shows it (the last test: the theme stays)
    TransferFunctionEditor editor;
    editor.presetLibrary().setDirectories(QStringLiteral(TESSERA_SOURCE_DIR "/resources/presets"),
                                          QDir::tempPath() + "/tessera-tf-editor-test-none");
    editor.reloadPresets();
    QSignalSpy thumbs(&editor.thumbnails(), &gui::PresetThumbnails::thumbnailReady);
    editor.setVolume(volume);
    QVERIFY(editor.applyPreset(QStringLiteral("ct-bone")));
    editor.resize(560, 470);
    editor.show();
    QVERIFY(QTest::qWaitForWindowExposed(&editor));
    QTRY_VERIFY_WITH_TIMEOUT(editor.opacityCurve()->histogram().has_value(), 20000);
    editor.thumbnails().waitForDone();
    QTRY_VERIFY_WITH_TIMEOUT(std::size_t(thumbs.count()) >= editor.presetLibrary().presets().size(), 20000);
    // Hover a point so the grab shows the hover state.
    editor.opacityCurve()->setSelectedPoint(2);
    QApplication::processEvents();
    const QString out = imageDir() + "/tf-editor-ct-bone.png";
    QVERIFY(editor.grab().save(out));
    qInfo("screenshot: %s", qPrintable(out));

    editor.setGradientSectionExpanded(true);
    editor.applyPreset(QStringLiteral("ct-soft-tissue"));
    editor.findChild<QCheckBox*>("sqrtOpacity")->setChecked(true);
    editor.resize(560, 640);
    QApplication::processEvents();
    const QString out2 = imageDir() + "/tf-editor-ct-soft-tissue.png";
    QVERIFY(editor.grab().save(out2));
    qInfo("screenshot: %s", qPrintable(out2));

    // The preset list open, with its thumbnails.
    editor.presetBox()->showPopup();
    QTest::qWait(200);
    QWidget* popup = editor.presetBox()->view()->window();
    const QString out3 = imageDir() + "/tf-editor-presets.png";
    QVERIFY(popup->grab().save(out3));
    qInfo("screenshot: %s", qPrintable(out3));
    editor.presetBox()->hidePopup();
  }
};

QTEST_MAIN(TransferFunctionEditorTest)
#include "TransferFunctionEditorTest.moc"
