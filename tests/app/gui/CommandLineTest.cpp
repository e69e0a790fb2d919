// SPDX-License-Identifier: MIT
// tessera's command line as --help documents it, run as a user runs it: `tessera --session FILE` (and
// --session=FILE) restores the session - Qt's X11 session management used to take the option for
// itself, so the program opened empty - and takeSessionArgument leaves every other argument alone.
#include <QApplication>
#include <QDir>
#include <QImage>
#include <QProcess>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <QtTest>

#include <string>
#include <vector>

#include "QVTKOpenGLNativeWidget.h"
#include "app/gui/CommandLine.h"
#include "app/gui/MainWindow.h"
#include "app/gui/Theme.h"
#include "app/gui/VolumeDocument.h"
#include "tests/app/gui/GuiTestSupport.h"

using namespace tessera::gui;

namespace {

// Runs takeSessionArgument on the words; returns the file and what is left.
std::pair<std::optional<QString>, QStringList> take(std::vector<std::string> words) {
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  int argc = int(words.size());
  const std::optional<QString> file = takeSessionArgument(argc, argv.data());
  QStringList rest;
  for (int i = 0; i < argc; ++i) rest << QString::fromLocal8Bit(argv[std::size_t(i)]);
  return {file, rest};
}

// The share of pixels brighter than the window's dark theme.
double brightFraction(const QImage& image) {
  std::size_t bright = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) bright += qGray(image.pixel(x, y)) > 90;
  return double(bright) / double(std::max(1, image.width() * image.height()));
}

}  // namespace

class CommandLineTest : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;

 private slots:
  void takesEveryFormOfTheSessionOption() {
    auto [file, rest] = take({"tessera", "--session", "a.tessera-session", "scan.nrrd"});
    QCOMPARE(file.value_or(""), QString("a.tessera-session"));
    QCOMPARE(rest, (QStringList{"tessera", "scan.nrrd"}));
    std::tie(file, rest) = take({"tessera", "--preset", "bone", "--session=b.tessera-session"});
    QCOMPARE(file.value_or(""), QString("b.tessera-session"));
    QCOMPARE(rest, (QStringList{"tessera", "--preset", "bone"}));
    std::tie(file, rest) = take({"tessera", "-session", "c"});
    QCOMPARE(file.value_or(""), QString("c"));
    std::tie(file, rest) = take({"tessera", "--", "--session", "d"});  // file names after "--"
    QVERIFY(!file);
    QCOMPARE(rest.size(), 4);
    std::tie(file, rest) = take({"tessera", "--session"});  // no value: left for the parser to report
    QVERIFY(!file);
    QCOMPARE(rest.size(), 2);
  }

  void theDocumentedFormRestoresTheSession() {
    const QString session = dir_.filePath("lung.tessera-session");
    {
      MainWindow window;
      window.show();
      window.openPath(QStringLiteral(TESSERA_SHARED_DATA_DIR) + "/ct-lung-nrrd/lung1_image.nrrd");
      QVERIFY(window.document()->hasVolume());
      QVERIFY(window.saveSessionTo(session));
    }
    auto screenshot = [&](const QStringList& args, const QString& name) {
      const QString png = dir_.filePath(name);
      QProcess tessera;
      tessera.setProcessChannelMode(QProcess::ForwardedChannels);
      tessera.start(QStringLiteral(TESSERA_GUI_BINARY), args + QStringList{"--screenshot", png});
      if (!tessera.waitForFinished(120000)) tessera.kill();
      [&] { QCOMPARE(tessera.exitCode(), 0); }();
      const QImage image(png);
      const QString inspect = qEnvironmentVariable("TESSERA_TEST_IMAGES");
      if (!inspect.isEmpty() && QDir().mkpath(inspect)) image.save(inspect + "/CommandLineTest-" + name);
      return image;
    };
    const QImage empty = screenshot({}, "empty.png");
    const QImage spaced = screenshot({"--session", session}, "spaced.png");
    const QImage joined = screenshot({"--session=" + session}, "joined.png");
    QVERIFY(!empty.isNull() && !spaced.isNull() && !joined.isNull());
    const double none = brightFraction(empty), a = brightFraction(spaced), b = brightFraction(joined);
    qInfo() << "bright pixels: no session" << none << ", --session FILE" << a << ", --session=FILE" << b;
    QVERIFY2(a > none + 0.05, "--session FILE shows the session's scan");
    QVERIFY2(b > none + 0.05, "--session=FILE shows the session's scan");
  }
};

int main(int argc, char** argv) { return tessera::gui::testing::runGuiTest<CommandLineTest>(argc, argv); }

#include "CommandLineTest.moc"
