// SPDX-License-Identifier: MIT
#pragma once
// What the application's Qt Test programs share: the shared test data folder, the test window with a
// scan open, screenshots for people to look at (saved when TESSERA_TEST_IMAGES names a folder, as CTest
// sets it), and the programs' main.
#include <QApplication>
#include <QDir>
#include <QFileInfo>
#include <QStandardPaths>
#include <QString>
#include <QSurfaceFormat>
#include <QWidget>
#include <QtTest>

#include <memory>

#include "QVTKOpenGLNativeWidget.h"
#include "app/gui/MainWindow.h"
#include "app/gui/Theme.h"
#include "app/gui/VolumeDocument.h"

namespace tessera::gui::testing {

inline const QString kData = TESSERA_SHARED_DATA_DIR;

inline void saveScreenshot(QWidget* w, const QString& name) {
  const QString dir = qEnvironmentVariable("TESSERA_TEST_IMAGES");
  if (dir.isEmpty()) return;
  QDir().mkpath(dir);
  w->grab().save(dir + "/" + name + ".png");
}

// A shown 1400 x 900 main window in test mode (no dialogs, its own settings), autosaving to `autosave`.
inline std::unique_ptr<MainWindow> testWindow(const QString& autosave) {
  QStandardPaths::setTestModeEnabled(true);
  qputenv("TESSERA_NO_DIALOGS", "1");
  auto window = std::make_unique<MainWindow>(false);
  window->setAutosavePath(autosave);
  window->resize(1400, 900);
  window->show();
  return window;
}

// Opens the 20-slice JPEG 2000 CT of the shared data (a Qt Test check: call through QVERIFY-friendly code).
inline void openJ2k(MainWindow* window) {
  const QString path = kData + "/ct-j2k-siemens20";
  QVERIFY2(QFileInfo::exists(path), "the shared test data (../shared/data) must be present");
  window->openPath(path);
  QVERIFY(window->document()->hasVolume());
}

// main() of a test program whose windows hold VTK views, in the application's theme.
template <typename Test>
int runGuiTest(int argc, char** argv) {
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication app(argc, argv);
  applyDarkTheme(app);
  Test test;
  return QTest::qExec(&test, argc, argv);
}

}  // namespace tessera::gui::testing
