// SPDX-License-Identifier: MIT
#pragma once
// What the application's Qt Test programs share: the shared test data folder and screenshots for people
// to look at (saved when TESSERA_TEST_IMAGES names a folder, as CTest sets it).
#include <QDir>
#include <QString>
#include <QWidget>

namespace tessera::gui::testing {

inline const QString kData = TESSERA_SHARED_DATA_DIR;

inline void saveScreenshot(QWidget* w, const QString& name) {
  const QString dir = qEnvironmentVariable("TESSERA_TEST_IMAGES");
  if (dir.isEmpty()) return;
  QDir().mkpath(dir);
  w->grab().save(dir + "/" + name + ".png");
}

}  // namespace tessera::gui::testing
