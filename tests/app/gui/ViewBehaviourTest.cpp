// SPDX-License-Identifier: MIT
// The views of the application window under Xvfb, as a radiologist drives them: window / level by the
// mouse, the linked crosshair, stepping by the acquired slice with the corner overlays, the panel that
// gives its width back, radiological orientation letters, layouts and maximising (keeping the crosshair),
// and hidden views catching up and refitting.
#include <QAction>
#include <QApplication>
#include <QMouseEvent>
#include <QStandardPaths>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <memory>

#include "QVTKOpenGLNativeWidget.h"
#include "app/gui/MainWindow.h"
#include "app/gui/SliceView.h"
#include "app/gui/Theme.h"
#include "app/gui/TransferPanel.h"
#include "app/gui/View3D.h"
#include "app/gui/ViewGrid.h"
#include "app/gui/VolumeDocument.h"
#include "tests/app/gui/GuiTestSupport.h"
#include "vtkCamera.h"
#include "vtkCornerAnnotation.h"
#include "vtkRenderer.h"

using namespace tessera::gui;
using namespace tessera::gui::testing;

class ViewBehaviourTest : public QObject {
  Q_OBJECT

 private:
  std::unique_ptr<MainWindow> window_;
  QTemporaryDir dir_;

  void loadJ2k() { openJ2k(window_.get()); }

 private slots:
  void initTestCase() {
    window_ = testWindow(dir_.filePath("autosave.tessera-session"));
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
    loadJ2k();
  }

  void windowLevelFollowsTheMouse() {
    SliceView* axial = window_->sliceView(0);
    const double w0 = window_->document()->window(), l0 = window_->document()->level();
    const QPoint c = axial->rect().center();
    QTest::mousePress(axial, Qt::LeftButton, Qt::NoModifier, c);
    QMouseEvent move(QEvent::MouseMove, c + QPoint(60, -40), Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(axial, &move);
    QTest::mouseRelease(axial, Qt::LeftButton, Qt::NoModifier, c + QPoint(60, -40));
    QVERIFY(window_->document()->window() > w0);  // right: wider
    QVERIFY(window_->document()->level() != l0);
  }

  void clickMovesTheCrosshairAndTheOtherViewsFollow() {
    VolumeDocument* doc = window_->document();
    SliceView* axial = window_->sliceView(0);
    SliceView* coronal = window_->sliceView(1);
    const glm::dvec3 before = doc->crosshair();
    const QPoint at = axial->rect().center() + QPoint(50, 30);
    QTest::mouseClick(axial, Qt::LeftButton, Qt::NoModifier, at);
    const glm::dvec3 after = doc->crosshair();
    QVERIFY(glm::length(after - before) > 1.0);
    QVERIFY(std::abs(after.z - before.z) < 1e-6);  // an axial click stays on its slice
    double fp[3];
    coronal->renderer()->GetActiveCamera()->GetFocalPoint(fp);
    QVERIFY2(std::abs(fp[1] - after.y) < 1e-6, "the coronal view moved to the crosshair's y");
    const double z0 = doc->crosshair().z;
    axial->scroll(3);
    QVERIFY(doc->crosshair().z > z0);
  }

  // The wheel, PageUp and the arrow keys step by the acquired slice (2 mm here, with 0.98 mm pixels),
  // onto slice planes, never to the interpolated planes between them.
  void slicesStepByTheAcquiredSlice() {
    loadJ2k();
    VolumeDocument* doc = window_->document();
    SliceView* axial = window_->sliceView(0);
    const tessera::volume::Geometry g = doc->volume()->geometry();
    const glm::dvec3 start = doc->crosshair() + glm::dvec3(0.0, 0.0, 0.7);  // between two slices
    doc->setCrosshair(start);
    axial->scroll(1);
    const glm::dvec3 one = doc->crosshair();
    const double k = g.worldToIndex(one).z;
    QVERIFY2(std::abs(k - std::round(k)) < 1e-9, "on a slice plane");
    QVERIFY(std::abs(one.x - start.x) < 1e-9 && std::abs(one.y - start.y) < 1e-9);  // along the normal only
    axial->scroll(2);
    QVERIFY2(std::abs(std::abs(doc->crosshair().z - one.z) - 2.0 * g.spacing.z) < 1e-9, "two slices of 2 mm");
    const double before = g.worldToIndex(doc->crosshair()).z;
    axial->setFocus();
    QTest::keyClick(axial, Qt::Key_Up);
    QVERIFY2(std::abs(std::abs(g.worldToIndex(doc->crosshair()).z - before) - 1.0) < 1e-9, "the Up arrow: one slice");
    QTest::keyClick(axial, Qt::Key_Down);
    QVERIFY(std::abs(g.worldToIndex(doc->crosshair()).z - before) < 1e-9);
    // The corners say where one is (DICOM-viewer convention).
    const int shown = int(std::lround(before)) + 1;
    QVERIFY2(axial->cornerText(vtkCornerAnnotation::UpperLeft).contains(QString("Slice %1 / 20").arg(shown)),
             qPrintable(axial->cornerText(vtkCornerAnnotation::UpperLeft)));
    QVERIFY(axial->cornerText(vtkCornerAnnotation::LowerLeft).startsWith("W "));
    QVERIFY2(axial->cornerText(vtkCornerAnnotation::LowerRight).contains("2 mm"),
             qPrintable(axial->cornerText(vtkCornerAnnotation::LowerRight)));
  }

  // The transfer-function panel can be closed (F9 or the View menu brings it back): the views take the
  // width, which matters on a 1024-pixel screen.
  void theTransferPanelCanBeHidden() {
    QAction* panel = nullptr;
    for (QAction* a : window_->shortcutActions())
      if (a->text() == "Transfer-function panel") panel = a;
    QVERIFY(panel);
    QCOMPARE(panel->shortcut(), QKeySequence(Qt::Key_F9));
    QVERIFY(window_->transferPanel()->isVisible());
    const int before = window_->viewGrid()->width();
    panel->trigger();
    QTRY_VERIFY(!window_->transferPanel()->isVisible());
    QTRY_VERIFY(window_->viewGrid()->width() > before + 200);
    panel->trigger();
    QTRY_VERIFY(window_->transferPanel()->isVisible());
    QVERIFY(window_->transferPanel()->minimumWidth() <= 340);
  }

  void orientationLettersAreRadiological() {
    QCOMPARE(window_->sliceView(0)->orientationLetters(), QStringList({"R", "L", "A", "P"}));
    QCOMPARE(window_->sliceView(1)->orientationLetters(), QStringList({"R", "L", "S", "I"}));
    QCOMPARE(window_->sliceView(2)->orientationLetters(), QStringList({"A", "P", "S", "I"}));
  }

  void layoutsAndMaximise() {
    ViewGrid* grid = window_->viewGrid();
    grid->setLayoutMode(Layout::Single);
    QVERIFY(window_->view3D()->isVisible());
    QVERIFY(!window_->sliceView(0)->isVisible());
    grid->setLayoutMode(Layout::OnePlusThree);
    QVERIFY(window_->sliceView(2)->isVisible());
    saveScreenshot(window_.get(), "main-window-1plus3");
    QTest::mouseDClick(window_->sliceView(1), Qt::LeftButton);
    QCOMPARE(grid->maximised(), static_cast<QWidget*>(window_->sliceView(1)));
    QVERIFY(!window_->view3D()->isVisible());
    QTest::mouseDClick(window_->sliceView(1), Qt::LeftButton);
    QVERIFY(window_->view3D()->isVisible());
    grid->setLayoutMode(Layout::Grid);
  }

  // Double-clicking a slice view maximises it and leaves the crosshair where it was (the click that
  // began the double-click is taken back); a single click still moves it.
  void maximisingKeepsTheCrosshair() {
    VolumeDocument* doc = window_->document();
    SliceView* axial = window_->sliceView(0);
    const glm::dvec3 before = doc->crosshair();
    const QPoint at = axial->rect().center() + QPoint(-60, 40);
    // What the window system sends: a click (press, release), then the second press as a double-click.
    QTest::mouseClick(axial, Qt::LeftButton, Qt::NoModifier, at);
    QTest::mouseDClick(axial, Qt::LeftButton, Qt::NoModifier, at);
    QCOMPARE(window_->viewGrid()->maximised(), static_cast<QWidget*>(axial));
    QVERIFY2(glm::length(doc->crosshair() - before) < 1e-9, "the double-click did not move the crosshair");
    QTest::mouseDClick(axial, Qt::LeftButton, Qt::NoModifier, axial->rect().center());
    QVERIFY(window_->viewGrid()->maximised() == nullptr);
    QVERIFY(glm::length(doc->crosshair() - before) < 1e-9);
    QTest::mouseClick(axial, Qt::LeftButton, Qt::NoModifier, at);
    QVERIFY2(glm::length(doc->crosshair() - before) > 1.0, "a single click moves it");
  }

  // A slice view that was hidden while the crosshair moved (the 3D view alone, then the grid again)
  // shows the current slice, not its last frame; a layout change refits the slice views (the slice
  // fits the new shape, at the user's zoom relative to the fit).
  void hiddenViewsCatchUpAndLayoutsRefit() {
    VolumeDocument* doc = window_->document();
    ViewGrid* grid = window_->viewGrid();
    SliceView* coronal = window_->sliceView(1);
    grid->setLayoutMode(Layout::Grid);
    QTest::qWait(200);
    const QImage shownBefore = coronal->grabFramebuffer();
    grid->setLayoutMode(Layout::Single);
    double b[6];
    doc->worldBounds(b);
    doc->setCrosshair(doc->crosshair() + glm::dvec3(0.0, 0.3 * (b[3] - b[2]), 0.0));  // another coronal slice
    grid->setLayoutMode(Layout::Grid);
    QTest::qWait(200);
    const QImage shown = coronal->grabFramebuffer();
    coronal->renderNow();
    const QImage current = coronal->grabFramebuffer();
    QVERIFY2(shown != shownBefore, "the coronal view moved on to the new slice");
    QVERIFY2(shown == current, "the coronal view shows the current slice once it is shown again");

    // Fit: the projected volume within the view in both directions, at 1.05 of the larger need.
    auto fitOf = [&](SliceView* v) {
      double scale = v->renderer()->GetActiveCamera()->GetParallelScale();
      const double aspect = double(v->width()) / double(v->height());
      const double halfWidth = 0.5 * (b[1] - b[0]), halfHeight = 0.5 * (b[5] - b[4]);  // coronal: x across, z up
      return scale / std::max(halfHeight, halfWidth / aspect);
    };
    QTRY_VERIFY2(std::abs(fitOf(coronal) - 1.05) < 1e-6, qPrintable(QString::number(fitOf(coronal))));
    coronal->renderer()->GetActiveCamera()->SetParallelScale(coronal->renderer()->GetActiveCamera()->GetParallelScale() / 2.0);
    grid->setLayoutMode(Layout::OnePlusThree);  // a smaller view of another shape
    QTRY_VERIFY2(std::abs(fitOf(coronal) - 1.05 / 2.0) < 1e-6, qPrintable(QString::number(fitOf(coronal))));
    coronal->resetZoom();
    grid->setLayoutMode(Layout::Grid);
    QTRY_VERIFY2(std::abs(fitOf(coronal) - 1.05) < 1e-6, qPrintable(QString::number(fitOf(coronal))));
  }

  void cleanupTestCase() { window_.reset(); }
};

int main(int argc, char** argv) { return runGuiTest<ViewBehaviourTest>(argc, argv); }
#include "ViewBehaviourTest.moc"
