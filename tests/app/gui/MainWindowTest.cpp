// SPDX-License-Identifier: MIT
// The application window under Xvfb: loading a real series, a failed load keeping the volume, a
// cancelled load, shortcuts, renders requested and coalesced, presets and undo, export, and a session
// saved and restored to the same image. How the views behave under the mouse and the keys:
// ViewBehaviourTest.cpp.
#include <QAction>
#include <QComboBox>
#include <QLineEdit>
#include <QMessageBox>
#include <QSlider>
#include <QCheckBox>
#include <QApplication>
#include <QElapsedTimer>
#include <QProgressDialog>
#include <QStandardPaths>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <QTimer>
#include <QUndoStack>
#include <QtTest>

#include <OpenImageIO/imageio.h>

#include "QVTKOpenGLNativeWidget.h"
#include "app/gui/ExportDialog.h"
#include "app/gui/LoadController.h"
#include "vtkCornerAnnotation.h"
#include "app/gui/OpacityCurveWidget.h"
#include "app/gui/TransferFunctionEditor.h"
#include "app/gui/TransferPanel.h"
#include "app/gui/MainWindow.h"
#include "app/gui/SliceView.h"
#include "app/gui/Theme.h"
#include "app/gui/View3D.h"
#include "app/gui/ViewGrid.h"
#include "app/gui/VolumeDocument.h"
#include "core/volume/BrickedVolume.h"
#include "tests/app/gui/GuiTestSupport.h"
#include "plugins/RenderingTessera/vtkTesseraVolumeMapper.h"
#include "vtkCamera.h"
#include "vtkImageData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkUnsignedCharArray.h"

using namespace tessera::gui;
using namespace tessera::gui::testing;

namespace {

// The 3D view's pixels (RGB) as the render window holds them after a full-quality render.
std::vector<unsigned char> pixels(View3D* view) {
  vtkRenderWindow* w = view->renderWindow();
  w->Render();
  const int* size = w->GetSize();
  vtkNew<vtkUnsignedCharArray> data;
  w->GetPixelData(0, 0, size[0] - 1, size[1] - 1, 0, data);
  return {data->GetPointer(0), data->GetPointer(0) + data->GetNumberOfValues()};
}

double nonBlackFraction(const std::vector<unsigned char>& p) {
  std::size_t lit = 0;
  for (std::size_t i = 0; i + 2 < p.size(); i += 3) lit += (p[i] + p[i + 1] + p[i + 2]) > 60 ? 1 : 0;
  return double(lit) / double(p.size() / 3);
}

}  // namespace

class MainWindowTest : public QObject {
  Q_OBJECT

 private:
  std::unique_ptr<MainWindow> window_;
  QTemporaryDir dir_;

  void loadJ2k() { openJ2k(window_.get()); }

 private slots:
  void initTestCase() {
    qputenv("TESSERA_PROGRESS_AT_ONCE", "1");  // so that the cancel test finds the dialog on any machine
    window_ = testWindow(dir_.filePath("autosave.tessera-session"));
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
  }

  // Before any file is open, the tools that need a volume are disabled (a crop box, ruler, slab or
  // export of nothing does nothing useful); opening one enables them.
  void toolsWaitForAVolume() {
    QStringList disabled, enabled;
    for (QAction* a : window_->shortcutActions()) (a->isEnabled() ? enabled : disabled) << a->text();
    for (const char* tool : {"&Export image...", "Crop box", "Distance ruler", "Thick-slab MIP (10 mm)",
                                "&Save session...", "Reset views", "Parallel projection"})
      QVERIFY2(disabled.contains(tool), tool);
    for (const char* always : {"&Open file...", "Open DICOM &folder...", "Open &session...", "&Quit"})
      QVERIFY2(enabled.contains(always), always);
  }

  void loadsASeriesAndRendersIt() {
    loadJ2k();
    for (QAction* a : window_->shortcutActions())
      QVERIFY2(a->isEnabled() || a->text() == "&Undo" || a->text() == "&Redo", qPrintable(a->text()));
    VolumeDocument* doc = window_->document();
    QCOMPARE(doc->volume()->dims().x, 512);
    QCOMPARE(doc->volume()->dims().z, 20);
    QCOMPARE(QString::fromStdString(doc->loaded().units), QString("HU"));
    QVERIFY(!doc->transfer().opacity.empty());  // a CT preset was applied
    const auto p = pixels(window_->view3D());
    QVERIFY2(nonBlackFraction(p) > 0.02, "the 3D view shows the volume");
    // Bricked on the loader's worker behind its dialog, not in the first frame on the GUI thread.
    QCOMPARE(window_->view3D()->mapper()->GetAdoptedVolumeCount(), 1);
    QCOMPARE(window_->view3D()->mapper()->GetBrickBuildCount(), 0);
    saveScreenshot(window_.get(), "main-window-j2k");
    // A CT series is offered the CT presets (and those for any modality), not MR ones.
    auto* presets = window_->transferPanel()->findChild<QComboBox*>(QStringLiteral("presets"));
    QVERIFY(presets);
    QStringList names;
    for (int i = 0; i < presets->count(); ++i) names << presets->itemText(i);
    QVERIFY2(names.contains("CT Bone") && names.contains("CT Soft Tissue"), qPrintable(names.join(", ")));
    for (const QString& n : names) QVERIFY2(!n.startsWith("MR "), qPrintable(names.join(", ")));
  }

  void failedLoadKeepsTheVolume() {
    const auto before = window_->document()->volume();
    window_->openPath(kData + "/dicom-edge/MR_truncated.dcm");
    QVERIFY2(window_->lastError().contains("truncated"), qPrintable(window_->lastError()));
    QCOMPARE(window_->document()->volume(), before);
    window_->openPath(dir_.filePath("no-such-file.nrrd"));
    QVERIFY(window_->lastError().contains("no-such-file.nrrd"));
    QCOMPARE(window_->document()->volume(), before);
  }

  // One CT slice: the 3D view shows it (a slab of its thickness), and the warning says so.
  void aSingleSliceIsShownInThe3DView() {
    window_->openPath(kData + "/dicom-edge/CT_small.dcm");
    QVERIFY(window_->document()->hasVolume());
    QCOMPARE(window_->document()->volume()->dims().z, 2);
    const auto& warnings = window_->document()->loaded().warnings;
    QVERIFY(std::any_of(warnings.begin(), warnings.end(), [](const std::string& w) { return w.find("a single slice") == 0; }));
    const auto p = pixels(window_->view3D());
    QVERIFY2(nonBlackFraction(p) > 0.01, "the 3D view shows the slice");
    saveScreenshot(window_.get(), "main-window-single-slice");
  }

  // The export's identifier rule on screen too: the patient's name and ID stay out of the 3D view's
  // corner, and out of the title (the file is named after the patient here), until the user shows them.
  void patientIdentifiersStayOffTheScreenUntilShown() {
    const QString file = dir_.filePath("CompressedSamples_CT1.dcm");
    QVERIFY(QFile::copy(kData + "/dicom-edge/CT_small.dcm", file));
    window_->openPath(file);
    QVERIFY(window_->document()->hasVolume());
    QAction* show = nullptr;
    for (QAction* a : window_->findChildren<QAction*>())
      if (a->text() == "Show patient identifiers") show = a;
    QVERIFY(show);
    if (show->isChecked()) show->trigger();  // the default, whatever an earlier run left in the settings
    View3D* v = window_->view3D();
    QCOMPARE(v->cornerText(vtkCornerAnnotation::UpperLeft), QString());
    QVERIFY2(!v->cornerText(vtkCornerAnnotation::UpperRight).contains("CompressedSamples", Qt::CaseInsensitive),
             qPrintable(v->cornerText(vtkCornerAnnotation::UpperRight)));
    QVERIFY(v->cornerText(vtkCornerAnnotation::UpperRight).contains("***"));
    QVERIFY2(!window_->windowTitle().contains("CompressedSamples", Qt::CaseInsensitive), qPrintable(window_->windowTitle()));
    saveScreenshot(window_.get(), "main-window-identifiers-hidden");
    show->trigger();
    QVERIFY2(v->cornerText(vtkCornerAnnotation::UpperLeft).contains("CompressedSamples^CT1"),
             qPrintable(v->cornerText(vtkCornerAnnotation::UpperLeft)));
    QVERIFY(v->cornerText(vtkCornerAnnotation::UpperLeft).contains("1CT1"));
    QVERIFY(v->cornerText(vtkCornerAnnotation::UpperRight).contains("CompressedSamples_CT1"));
    QVERIFY(window_->windowTitle().contains("CompressedSamples_CT1"));
    show->trigger();
    QCOMPARE(v->cornerText(vtkCornerAnnotation::UpperLeft), QString());
  }

  // A file on which GDCM aborts (an assertion inside the library) ends the DICOM worker process, not
  // the application: the user gets a message naming the file, and the volume stays.
  void anAbortInsideTheDicomToolkitKeepsTheApplication() {
    const auto before = window_->document()->volume();
    const QString file = QString(TESSERA_DICOM_FIXTURES) + "/abort-rtdose-no-number-of-frames.dcm";
    QVERIFY2(QFileInfo::exists(file), "the build writes the DICOM fixtures (tests/app/io/dicom-fixtures.py)");
    window_->openPath(file);
    QVERIFY2(window_->lastError().contains("abort-rtdose-no-number-of-frames.dcm"), qPrintable(window_->lastError()));
    QVERIFY2(window_->lastError().contains("SIGABRT"), qPrintable(window_->lastError()));
    QCOMPARE(window_->document()->volume(), before);
  }

  void cancellingALongLoadKeepsTheVolume() {
    const auto before = window_->document()->volume();
    // Press Cancel on every progress dialog as soon as it shows (the scan's, then the read's).
    QTimer poll;
    bool cancelled = false;
    connect(&poll, &QTimer::timeout, [&] {
      for (QWidget* w : QApplication::topLevelWidgets())
        if (auto* d = qobject_cast<QProgressDialog*>(w); d && d->isVisible() && !d->wasCanceled()) {
          d->cancel();
          cancelled = true;
        }
    });
    poll.start(20);
    window_->openPath(kData + "/ct-chest-lidc0314");  // 275 slices: seconds to read
    poll.stop();
    QVERIFY(cancelled);
    QCOMPARE(window_->document()->volume(), before);
  }

  void cancellingThePreparationKeepsTheVolume() {
    // Cancel only the second dialog: the volume has been read, the bricks for the 3D view are being
    // built. Nothing changes: the document keeps its volume and the 3D view its bricks.
    const auto before = window_->document()->volume();
    const int adopted = window_->view3D()->mapper()->GetAdoptedVolumeCount();
    QTimer poll;
    QStringList labels;
    bool cancelled = false;
    connect(&poll, &QTimer::timeout, [&] {
      for (QWidget* w : QApplication::topLevelWidgets())
        if (auto* d = qobject_cast<QProgressDialog*>(w); d && d->isVisible() && !d->wasCanceled()) {
          if (!labels.contains(d->labelText())) labels << d->labelText();
          if (d->labelText().startsWith("Preparing")) {
            d->cancel();
            cancelled = true;
          }
        }
    });
    poll.start(5);
    window_->openPath(kData + "/ct-chest-lidc0314");  // 275 slices: bricking takes a few tenths of a second
    poll.stop();
    QVERIFY2(cancelled, qPrintable(labels.join(" | ")));
    QCOMPARE(window_->document()->volume(), before);
    window_->view3D()->renderNow();
    QCOMPARE(window_->view3D()->mapper()->GetAdoptedVolumeCount(), adopted);
    QCOMPARE(window_->view3D()->mapper()->GetBrickBuildCount(), 0);
  }

  void interactiveFramesKeepTheRate() {
    // The 275-slice chest CT, rotated in 10-degree steps as a drag would: the mapper subsamples so that
    // a frame fits the interactive budget (15 fps), and a still frame afterwards is full quality.
    window_->openPath(kData + "/ct-chest-lidc0314");
    QCOMPARE(window_->document()->volume()->dims().z, 275);
    View3D* view = window_->view3D();
    view->renderNow();  // bricks once
    std::vector<double> ms;
    int subsampling = 1;
    for (int i = 0; i < 24; ++i) {
      view->renderer()->GetActiveCamera()->Azimuth(10.0);
      QElapsedTimer t;
      t.start();
      view->renderInteractiveFrame();
      ms.push_back(double(t.nsecsElapsed()) / 1e6);
      subsampling = std::max(subsampling, view->mapper()->GetLastImageSubsampling());
    }
    std::sort(ms.begin(), ms.end());
    const double median = ms[ms.size() / 2];
    // What the status bar says is what reached the screen (issue 18 item 10): the whole window's frame,
    // at least the raycast, and a rate while frames keep coming.
    FrameTiming last;
    const auto link = connect(view, &View3D::frameRendered, this, [&](const FrameTiming& t) { last = t; });
    for (int i = 0; i < 4; ++i) {
      view->renderer()->GetActiveCamera()->Azimuth(5.0);
      view->renderInteractiveFrame();
    }
    disconnect(link);
    QVERIFY(last.windowMs >= last.raycastMs);
    QVERIFY(last.raycastMs > 0.0);
    QVERIFY(last.framesPerSecond > 0.0);
    QVERIFY(last.framesPerSecond < 2000.0 / last.windowMs);  // no faster than the frames allow
    view->renderNow();
    qInfo() << "interactive frames (" << view->width() << "x" << view->height() << "): median" << median << "ms, max"
            << ms.back() << "ms, subsampling up to" << subsampling << "; still frame"
            << view->mapper()->GetLastFrameMs() << "ms";
    QCOMPARE(view->mapper()->GetLastImageSubsampling(), 1);
    QVERIFY2(median < 1000.0 / 8.0, "interactive frames stay well above 8 fps even on a loaded machine");
  }

  // After several loads every shortcut is bound once, and F5-F8 set their windows (they did nothing once a
  // volume was loaded: each load added the presets again and Qt called the keys ambiguous).
  void windowShortcutsWorkAfterSeveralLoads() {
    loadJ2k();
    loadJ2k();
    QHash<QString, int> bound;
    for (QAction* a : window_->findChildren<QAction*>())
      if (!a->shortcut().isEmpty() && a->isEnabled()) ++bound[a->shortcut().toString()];
    for (auto it = bound.cbegin(); it != bound.cend(); ++it) QVERIFY2(it.value() == 1, qPrintable(it.key() + " is bound twice"));
    window_->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(window_.get()));
    QWidget* focus = QApplication::focusWidget() ? QApplication::focusWidget() : window_.get();
    QTest::keyClick(focus, Qt::Key_F6);  // soft tissue: W 400, L 40
    QCOMPARE(window_->document()->window(), 400.0);
    QCOMPARE(window_->document()->level(), 40.0);
    QTest::keyClick(focus, Qt::Key_F7);  // lung: W 1500, L -600
    QCOMPARE(window_->document()->window(), 1500.0);
    QCOMPARE(window_->document()->level(), -600.0);
  }

  void bareLetterShortcutsActOnlyInTheViews() {
    // P, C, M, T (issue 18 item 11): typed while the transfer-function panel has focus they do nothing;
    // with a view focused they toggle their tool.
    window_->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(window_.get()));
    QAction* crop = nullptr;
    for (QAction* a : window_->findChildren<QAction*>())
      if (a->shortcut() == QKeySequence("C")) crop = a;
    QVERIFY(crop);
    const bool before = crop->isChecked();
    auto* slider = window_->transferPanel()->findChild<QSlider*>(QStringLiteral("shift"));
    QVERIFY(slider);
    slider->setFocus();
    QTest::keyClick(slider, Qt::Key_C);
    QCOMPARE(crop->isChecked(), before);
    SliceView* axial = window_->sliceView(0);
    axial->setFocus();
    QTest::keyClick(axial, Qt::Key_C);
    QCOMPARE(crop->isChecked(), !before);
    QTest::keyClick(axial, Qt::Key_C);
    QCOMPARE(crop->isChecked(), before);
  }

  void aLoadOrAnEditRendersOnce() {
    // Renders are requested and coalesced: a load (volume, preset, crop, camera) is one frame, with
    // the new camera; so is a transfer-function edit; nothing renders before control returns.
    View3D* view = window_->view3D();
    QTest::qWait(50);
    const int before = view->framesRendered();
    loadJ2k();
    QTest::qWait(100);
    QCOMPARE(view->framesRendered() - before, 1);
    VolumeDocument* doc = window_->document();
    const tessera::transfer::TransferFunction original = doc->transfer();
    tessera::transfer::TransferFunction edited = original;
    edited.opacity.push_back({2900.0, 1.0});
    const int beforeEdit = view->framesRendered();
    doc->editTransfer(original, edited, "test edit");
    QCOMPARE(view->framesRendered(), beforeEdit);  // requested, not yet rendered
    QTest::qWait(100);
    QCOMPARE(view->framesRendered() - beforeEdit, 1);
    doc->undoStack()->undo();
    QTest::qWait(100);
  }

  void aDragPreviewsAtInteractiveQualityThenRefines() {
    // A transfer-function drag (previewTransfer, as the editor's curve and shift slider send) renders
    // interactive frames only; once it pauses for View3D::kRefineAfterMs, one full-quality frame follows.
    View3D* view = window_->view3D();
    QTest::qWait(50);
    VolumeDocument* doc = window_->document();
    const tessera::transfer::TransferFunction original = doc->transfer();
    const int interactive = view->interactiveFramesRendered();
    for (int step = 1; step <= 5; ++step) {
      tessera::transfer::TransferFunction moved = original;
      for (auto& p : moved.opacity) p.x += 10.0 * step;
      doc->previewTransfer(moved);
      doc->previewTransfer(moved);  // two moves before the event loop: one frame
      QTest::qWait(20);
    }
    QCOMPARE(view->interactiveFramesRendered() - interactive, 5);
    const int afterDrag = view->framesRendered();
    QTest::qWait(View3D::kRefineAfterMs + 300);
    QCOMPARE(view->framesRendered() - afterDrag, 1);
    QCOMPARE(view->interactiveFramesRendered() - interactive, 5);
    QCOMPARE(view->mapper()->GetLastImageSubsampling(), 1);
    doc->setTransfer(original);
    QTest::qWait(50);
  }

  void viewSettingsAreUndoneInOrder() {
    // Ctrl+Z undoes the last change whatever it was (issue 18 item 11): shading, blend, window / level
    // and the crop box are steps of their own; a drag is one step; a preset's curve and its blend are one.
    VolumeDocument* doc = window_->document();
    QUndoStack* undo = doc->undoStack();
    const tessera::transfer::TransferFunction original = doc->transfer();
    const tessera::render::Appearance look = doc->appearance();
    tessera::transfer::TransferFunction edited = original;
    edited.opacity.push_back({2950.0, 1.0});
    doc->editTransfer(original, edited, "curve");
    auto* shading = window_->transferPanel()->findChild<QCheckBox*>(QStringLiteral("shading"));
    QVERIFY(shading);
    shading->setChecked(!look.shading.enabled);
    QCOMPARE(doc->appearance().shading.enabled, !look.shading.enabled);
    undo->undo();  // the shading, not the older curve edit
    QCOMPARE(doc->appearance().shading.enabled, look.shading.enabled);
    QVERIFY(doc->transfer() == edited);
    undo->undo();
    QVERIFY(doc->transfer() == original);

    // Jittered sampling: on in a new window, one undoable step, and what the 3D view's mapper does.
    auto* jitter = window_->transferPanel()->findChild<QCheckBox*>(QStringLiteral("jitter"));
    QVERIFY(jitter);
    QVERIFY(jitter->isChecked() == doc->appearance().jitter);
    QVERIFY(window_->view3D()->mapper()->GetUseJittering() == doc->appearance().jitter);
    const bool jittered = doc->appearance().jitter;
    jitter->setChecked(!jittered);
    QCOMPARE(doc->appearance().jitter, !jittered);
    QCOMPARE(window_->view3D()->mapper()->GetUseJittering(), !jittered);
    undo->undo();
    QCOMPARE(doc->appearance().jitter, jittered);
    QCOMPARE(jitter->isChecked(), jittered);
    QCOMPARE(window_->view3D()->mapper()->GetUseJittering(), jittered);

    const double w0 = doc->window(), l0 = doc->level();
    const int drag = VolumeDocument::beginDrag();
    for (int i = 1; i <= 5; ++i) doc->editWindowLevel(w0 + 10 * i, l0 - i, "W/L", drag);
    QCOMPARE(doc->window(), w0 + 50);
    doc->editWindowLevel(400, 40, "Soft tissue");  // a preset: a step of its own
    undo->undo();
    QCOMPARE(doc->window(), w0 + 50);
    undo->undo();  // the whole drag at once
    QCOMPARE(doc->window(), w0);
    QCOMPARE(doc->level(), l0);

    const std::array<double, 6> whole = doc->cropBounds();
    std::array<double, 6> box = whole;
    box[1] = 0.5 * (whole[0] + whole[1]);
    doc->editCrop(box, true, "crop");
    QVERIFY(doc->cropEnabled());
    undo->undo();
    QVERIFY(!doc->cropEnabled());
    QVERIFY(doc->cropBounds() == whole);

    QVERIFY(window_->transferPanel()->applyPreset("ct-mip"));
    QCOMPARE(doc->appearance().blend, tessera::render::BlendMode::Maximum);
    const tessera::transfer::TransferFunction mip = doc->transfer();
    undo->undo();  // the preset's curve and blend together
    QVERIFY(doc->transfer() == original);
    QCOMPARE(doc->appearance().blend, look.blend);
    undo->redo();
    QVERIFY(doc->transfer() == mip);
    QCOMPARE(doc->appearance().blend, tessera::render::BlendMode::Maximum);
    undo->undo();
    QTest::qWait(50);
  }

  void closingAsksToSaveUnsavedWork() {
    // Quit asked nothing (issue 18 item 11): now a change since the load or the last save is offered to be
    // saved - Cancel keeps the window, Discard closes; with nothing changed, or just saved, it closes at once.
    MainWindow w(false);
    w.setAutosavePath(dir_.filePath("closing-autosave.tessera-session"));
    w.show();
    w.openPath(kData + "/ct-lung-nrrd/lung1_image.nrrd");
    QVERIFY(w.document()->hasVolume());
    qunsetenv("TESSERA_NO_DIALOGS");  // this test answers the question itself
    auto answer = [](QMessageBox::StandardButton button) {
      QTimer::singleShot(300, [button] {
        if (auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget())) box->button(button)->click();
      });
    };
    QVERIFY(w.close());  // nothing changed since the load
    w.show();
    w.document()->editWindowLevel(400, 40, "W/L");
    answer(QMessageBox::Cancel);
    QVERIFY(!w.close());
    QVERIFY(w.isVisible());
    QVERIFY(w.saveSessionTo(dir_.filePath("closing.tessera-session")));
    QVERIFY(w.close());  // just saved
    w.show();
    w.document()->editWindowLevel(500, 50, "W/L");
    answer(QMessageBox::Discard);
    QVERIFY(w.close());
    qputenv("TESSERA_NO_DIALOGS", "1");
  }

  void presetAndUndo() {
    VolumeDocument* doc = window_->document();
    const tessera::transfer::TransferFunction original = doc->transfer();
    tessera::transfer::TransferFunction edited = original;
    edited.opacity.push_back({3000.0, 1.0});
    doc->editTransfer(original, edited, "test edit");
    QCOMPARE(doc->transfer() == edited, true);
    doc->undoStack()->undo();
    QCOMPARE(doc->transfer() == original, true);
    doc->undoStack()->redo();
    QCOMPARE(doc->transfer() == edited, true);
    doc->undoStack()->undo();
  }

  void sessionRestoresTheSameImage() {
    View3D* view = window_->view3D();
    view->standardView("left");
    const auto before = pixels(view);
    const SessionState saved = window_->currentState();
    const QString path = dir_.filePath("test.tessera-session");
    QVERIFY(window_->saveSessionTo(path));
    // Change everything the session holds.
    view->standardView("superior");
    tessera::transfer::TransferFunction other = window_->document()->transfer();
    other.opacity = {{-1000, 0.0}, {0, 0.3}};
    window_->document()->setTransfer(other);
    window_->document()->setWindowLevel(10, 10);
    QVERIFY(pixels(view) != before);
    window_->openSession(path);
    QCOMPARE(window_->document()->window(), saved.window);
    QCOMPARE(window_->document()->transfer() == saved.scene.transfer, true);
    const auto after = pixels(view);
    QCOMPARE(after.size(), before.size());
    std::size_t differ = 0;
    int maxDiff = 0;
    for (std::size_t i = 0; i < after.size(); ++i) {
      differ += after[i] != before[i];
      maxDiff = std::max(maxDiff, std::abs(int(after[i]) - int(before[i])));
    }
    qInfo() << "session image: values differing" << differ << "of" << after.size() << "max" << maxDiff;
    if (differ) {
      const int* size = view->renderWindow()->GetSize();
      const QString dir = qEnvironmentVariable("TESSERA_TEST_IMAGES");
      if (!dir.isEmpty()) {
        QImage(before.data(), size[0], size[1], size[0] * 3, QImage::Format_RGB888).mirrored().save(dir + "/session-before.png");
        QImage(after.data(), size[0], size[1], size[0] * 3, QImage::Format_RGB888).mirrored().save(dir + "/session-after.png");
      }
    }
    QVERIFY2(after == before, "the restored session renders the same image");
  }

  // A session whose scene asks for a fitted camera ("camera": {"fit": ...}, as a hand-written or
  // scripted session may) gets that fit, as a bare scene does, rather than a default camera.
  void aSessionWithAFittedCameraIsFitted() {
    SessionState s = window_->currentState();
    tessera::io::CameraFit fit;
    fit.view = "left";
    s.scene.cameraFit = fit;
    s.scene.view.camera = tessera::render::Camera();  // looks down -z: not the fit's direction
    const QString path = dir_.filePath("fitted.tessera-session");
    saveSession(path, s);
    window_->openSession(path);
    double dop[3];
    window_->view3D()->renderer()->GetActiveCamera()->GetDirectionOfProjection(dop);
    qInfo() << "direction of projection" << dop[0] << dop[1] << dop[2];
    QVERIFY2(std::abs(dop[0]) > 0.99, "the patient's left view looks along the x axis");
    QVERIFY2(nonBlackFraction(pixels(window_->view3D())) > 0.02, "the 3D view shows the volume");
  }

  void sceneFileOpensItsVolumeAndView() {
    window_->openPath(QString(TESSERA_SOURCE_DIR) + "/tests/scenes/ct-j2k-dicom.json");
    QVERIFY2(window_->lastError().isEmpty() || !window_->lastError().contains("ct-j2k-dicom"), qPrintable(window_->lastError()));
    // The scene's camera: fitted from above (superior), so the view direction is -z.
    double dop[3];
    window_->view3D()->renderer()->GetActiveCamera()->GetDirectionOfProjection(dop);
    QVERIFY2(dop[2] < -0.99, "a superior view looks down the patient's axis");
    QCOMPARE(window_->document()->transfer().opacity.size(), std::size_t(4));
  }

  void presetDragAndUndoThroughThePanel() {
    VolumeDocument* doc = window_->document();
    TransferFunctionEditor* editor = window_->transferPanel()->editor();
    QVERIFY(window_->transferPanel()->applyPreset("ct-soft-tissue"));
    QCOMPARE(doc->presetName(), QString("ct-soft-tissue"));
    const tessera::transfer::TransferFunction preset = doc->transfer();
    const auto before = pixels(window_->view3D());
    // Drag the last opacity point down by a quarter of the curve's height.
    OpacityCurveWidget* curve = editor->opacityCurve();
    const int last = int(curve->points().size()) - 1;
    const QPoint from = curve->pointPosition(last).toPoint();
    const QPoint to = from + QPoint(0, curve->height() / 4);
    QTest::mousePress(curve, Qt::LeftButton, Qt::NoModifier, from);
    QMouseEvent move(QEvent::MouseMove, to, Qt::LeftButton, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(curve, &move);
    QTest::mouseRelease(curve, Qt::LeftButton, Qt::NoModifier, to);
    QVERIFY(doc->transfer().opacity.back().alpha < preset.opacity.back().alpha);
    QVERIFY(pixels(window_->view3D()) != before);  // re-rendered with the new classification
    doc->undoStack()->undo();
    QCOMPARE(doc->transfer() == preset, true);
    QCOMPARE(editor->transferFunction() == preset, true);
    QVERIFY(pixels(window_->view3D()) == before);
  }

  void exportsPngTiffExrWithTheSceneAndRestoresIt() {
    const int w = window_->view3D()->width(), h = window_->view3D()->height();
    struct Case { const char* name; int bits; int channels; bool transparent; };
    for (const Case& c : {Case{"shot.png", 8, 3, false}, Case{"shot-alpha.png", 8, 4, true}, Case{"shot.tif", 16, 3, false},
                          Case{"shot.exr", 32, 4, false}}) {
      tessera::exporting::ExportRequest r;
      r.path = dir_.filePath(c.name).toStdString();
      r.multiplier = 2;
      r.transparent = c.transparent;
      const std::uint64_t bricked = tessera::volume::BrickedVolume::buildCount();
      const QStringList files = window_->exportTo(r);
      QCOMPARE(files.size(), 1);
      QCOMPARE(tessera::volume::BrickedVolume::buildCount(), bricked);  // the 3D view's bricks served it
      auto in = OIIO::ImageInput::open(files.front().toStdString());
      QVERIFY2(in, c.name);
      const OIIO::ImageSpec& spec = in->spec();
      QCOMPARE(spec.width, 2 * w);
      QCOMPARE(spec.height, 2 * h);
      QCOMPARE(spec.nchannels, c.channels);
      QCOMPARE(int(spec.format.size() * 8), c.bits);
      std::vector<float> data(std::size_t(spec.width) * spec.height * spec.nchannels);
      QVERIFY(in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, data.data()));
      double sum = 0.0;
      for (float v : data) sum += v;
      QVERIFY2(sum / double(data.size()) > 0.005, "the exported image is not blank");
      in->close();
    }
    // The background the view shows (its gradient) is what the export composites over: transparent
    // corners of the image come out as the view's top and bottom colours.
    {
      tessera::exporting::ExportRequest g;
      g.path = dir_.filePath("gradient.png").toStdString();
      window_->view3D()->background(g.background, g.backgroundTop);
      QVERIFY2(g.backgroundTop.has_value(), "the 3D view has a gradient background");
      const QStringList files = window_->exportTo(g);
      QCOMPARE(files.size(), 1);
      const QImage img(files.front());
      const QColor top = img.pixelColor(0, 0), bottom = img.pixelColor(0, img.height() - 1);
      QVERIFY2(std::abs(top.blue() - int(std::lround(255.0 * (*g.backgroundTop)[2]))) <= 2, qPrintable(top.name()));
      QVERIFY2(std::abs(bottom.blue() - int(std::lround(255.0 * g.background[2]))) <= 2, qPrintable(bottom.name()));
    }
    // The dialog's defaults: a report-sized multiple of the view, an annotation that is typed is burnt in.
    {
      ExportDialog dialog(dir_.filePath("x.png"), QSize(496, 436));
      QCOMPARE(dialog.request().multiplier, 4);
      auto* text = dialog.findChild<QLineEdit*>(QStringLiteral("annotation"));
      QVERIFY(text);
      QVERIFY(!dialog.request().annotation.enabled);
      QTest::keyClicks(text, "bone preset");
      QVERIFY(dialog.request().annotation.enabled);
      QCOMPARE(QString::fromStdString(dialog.request().annotation.text), QString("bone preset"));
    }
    // Opening the image restores its view.
    window_->view3D()->standardView("posterior");
    const tessera::render::Camera exported = window_->view3D()->camera();
    tessera::exporting::ExportRequest r;
    r.path = dir_.filePath("view.png").toStdString();
    QCOMPARE(window_->exportTo(r).size(), 1);
    window_->view3D()->standardView("inferior");
    window_->openPath(dir_.filePath("view.png"));
    const tessera::render::Camera restored = window_->view3D()->camera();
    QVERIFY(glm::length(restored.position - exported.position) < 1e-6);
    QVERIFY(glm::length(restored.viewUp - exported.viewUp) < 1e-6);
  }

  void rawVolumeOpensThroughTheLoader() {
    const QString path = dir_.filePath("cube.raw");
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    std::vector<std::int16_t> v(20 * 16 * 12);
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = std::int16_t(i % 3000) - 1000;
    f.write(reinterpret_cast<const char*>(v.data()), qint64(v.size() * 2));
    f.close();
    tessera::loaders::RawSpec spec;
    spec.dims = {20, 16, 12};
    spec.type = "i16";
    spec.spacing = {1.0, 1.0, 2.5};
    window_->loader()->openRaw(path, spec);
    QCOMPARE(window_->document()->volume()->dims().z, 12);
    QCOMPARE(QString::fromStdString(window_->document()->source().rawType), QString("int16"));
    QCOMPARE(window_->document()->volume()->geometry().spacing.z, 2.5);
  }

  void autosaveWritesASessionThatLoads() {
    window_->document()->setWindowLevel(123, 45);
    window_->autosaveNow();
    const SessionState s = loadSession(dir_.filePath("autosave.tessera-session"));
    QCOMPARE(s.window, 123.0);
  }

  void cleanupTestCase() { window_.reset(); }
};

int main(int argc, char** argv) { return runGuiTest<MainWindowTest>(argc, argv); }

#include "MainWindowTest.moc"
