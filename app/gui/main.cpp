// SPDX-License-Identifier: MIT
// tessera: the application. Sets the OpenGL format VTK's Qt widget needs, the dark theme, and opens the
// files given on the command line.
#include <QApplication>
#include <QCommandLineParser>
#include <QSurfaceFormat>
#include <QTimer>

#include "QVTKOpenGLNativeWidget.h"
#include "app/gui/MainWindow.h"
#include "app/gui/ViewGrid.h"
#include "app/gui/Theme.h"

int main(int argc, char** argv) {
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication::setAttribute(Qt::AA_EnableHighDpiScaling);
  QApplication::setAttribute(Qt::AA_UseHighDpiPixmaps);
  QApplication app(argc, argv);
  QApplication::setApplicationName("Tessera");
  QApplication::setOrganizationName("Tessera");
  QApplication::setApplicationVersion(TESSERA_VERSION);
  tessera::gui::applyDarkTheme(app);

  QCommandLineParser parser;
  parser.setApplicationDescription("Direct volume rendering of CT and MR scans");
  parser.addHelpOption();
  parser.addVersionOption();
  QCommandLineOption preset("preset", "the transfer-function preset to start with (e.g. ct-bone)", "name");
  QCommandLineOption session("session", "restore a saved session", "file");
  QCommandLineOption screenshot("screenshot", "after opening the files, save the window to a PNG and quit", "file.png");
  QCommandLineOption layout("layout", "the view layout: 1x1, 2x2 or 1+3", "layout");
  parser.addOption(preset);
  parser.addOption(session);
  parser.addOption(screenshot);
  parser.addOption(layout);
  parser.addPositionalArgument("files", "volumes to open: DICOM folders or files, NRRD, NIfTI, MetaImage, or an "
                                        "image exported by Tessera (restores its view)");
  parser.process(app);

  tessera::gui::MainWindow window;
  window.show();
  if (parser.isSet(session)) window.openSession(parser.value(session));
  for (const QString& f : parser.positionalArguments()) window.openPath(f);
  if (parser.isSet(preset)) window.applyPresetByName(parser.value(preset));
  if (parser.isSet(layout)) window.viewGrid()->setLayoutMode(tessera::gui::layoutFromName(parser.value(layout)));
  if (parser.isSet(screenshot)) {
    // Documentation and checks: the window as it looks once everything has been drawn.
    QTimer::singleShot(1500, &window, [&] {
      const bool ok = window.grab().save(parser.value(screenshot));
      QApplication::exit(ok ? 0 : 1);
    });
  }
  return app.exec();
}
