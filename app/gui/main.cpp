// SPDX-License-Identifier: MIT
// tessera: the application. Sets the OpenGL format VTK's Qt widget needs, the dark theme, and opens the
// files given on the command line. --help and --version are answered before the QApplication exists:
// they print and exit, so they work without a display (packaging checks, shell completion, SSH).
#include <QApplication>
#include <QCommandLineParser>
#include <QCoreApplication>
#include <QSurfaceFormat>
#include <QTimer>
#include <string_view>

#include "QVTKOpenGLNativeWidget.h"
#include "app/gui/CommandLine.h"
#include "app/gui/MainWindow.h"
#include "app/gui/Theme.h"
#include "app/gui/ViewGrid.h"

namespace {

struct Options {
  QCommandLineOption preset{"preset", "the transfer-function preset to start with (e.g. ct-bone)", "name"};
  QCommandLineOption session{"session", "restore a saved session (.tessera-session)", "file"};
  QCommandLineOption screenshot{"screenshot", "after opening the files, save the window to a PNG and quit",
                                "file.png"};
  QCommandLineOption layout{"layout", "the view layout: 1x1, 2x2 or 1+3", "layout"};
};

void describe(QCommandLineParser& parser, const Options& o) {
  QCoreApplication::setApplicationName("Tessera");
  QCoreApplication::setOrganizationName("Tessera");
  QCoreApplication::setApplicationVersion(TESSERA_VERSION);
  parser.setApplicationDescription("Direct volume rendering of CT and MR scans");
  parser.addHelpOption();
  parser.addVersionOption();
  parser.addOption(o.preset);
  parser.addOption(o.session);
  parser.addOption(o.screenshot);
  parser.addOption(o.layout);
  parser.addPositionalArgument("files",
                               "what to open: DICOM folders or files, NRRD, NIfTI, MetaImage, scene "
                               "files (.json), sessions (.tessera-session), or an image exported by "
                               "Tessera (restores its view)");
}

// True when the command line asks only for text that QCommandLineParser prints before it exits.
bool onlyPrints(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string_view a = argv[i];
    if (a == "--") break;  // what follows is a file name
    if (a == "-h" || a == "-?" || a == "--help" || a == "--help-all" || a == "-v" || a == "--version")
      return true;
  }
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  const Options options;
  if (onlyPrints(argc, argv)) {
    QCoreApplication app(argc, argv);  // no display needed
    QCommandLineParser parser;
    describe(parser, options);
    parser.process(app);  // prints the help or the version and exits
    return 0;
  }

  // Before QApplication: Qt's X11 session management would take --session FILE for itself.
  const std::optional<QString> session = tessera::gui::takeSessionArgument(argc, argv);
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication::setAttribute(Qt::AA_EnableHighDpiScaling);
  QApplication::setAttribute(Qt::AA_UseHighDpiPixmaps);
  QApplication app(argc, argv);
  QGuiApplication::setDesktopFileName("tessera");  // packaging/tessera.desktop: its icon on Wayland
  tessera::gui::applyDarkTheme(app);

  QCommandLineParser parser;
  describe(parser, options);
  parser.process(app);

  tessera::gui::MainWindow window;
  window.show();
  if (session) window.openSession(*session);
  for (const QString& f : parser.positionalArguments()) window.openPath(f);
  if (parser.isSet(options.preset)) window.applyPresetByName(parser.value(options.preset));
  if (parser.isSet(options.layout))
    window.viewGrid()->setLayoutMode(tessera::gui::layoutFromName(parser.value(options.layout)));
  if (parser.isSet(options.screenshot)) {
    // Documentation and checks: the window as it looks once everything has been drawn.
    QTimer::singleShot(1500, &window, [&] {
      const bool ok = window.grab().save(parser.value(options.screenshot));
      QApplication::exit(ok ? 0 : 1);
    });
  }
  return app.exec();
}
