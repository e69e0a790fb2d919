// SPDX-License-Identifier: MIT
// The raw dialog checks the settings against the file size as they are typed.
#include <QApplication>
#include <QDialogButtonBox>
#include <QFile>
#include <QPushButton>
#include <QTemporaryDir>
#include <QtTest>

#include "app/gui/RawDialog.h"

using namespace tessera;

class RawDialogTest : public QObject {
  Q_OBJECT
 private slots:
  void openIsEnabledOnlyWhenTheSizeMatches() {
    QTemporaryDir dir;
    const QString path = dir.filePath("v.raw");
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(QByteArray(16 + 4 * 3 * 2 * 2, '\0'));  // 16-byte header + 4x3x2 int16
    f.close();
    gui::RawDialog dialog(path);
    QPushButton* open = dialog.findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Open);
    QVERIFY(!dialog.sizeProblem().isEmpty());
    QVERIFY(!open->isEnabled());
    loaders::RawSpec s;
    s.dims = {4, 3, 2};
    s.type = "i16";
    s.headerOffset = 16;
    s.spacing = {0.5, 0.5, 2.0};
    dialog.setSpec(s);
    QVERIFY2(dialog.sizeProblem().isEmpty(), qPrintable(dialog.sizeProblem()));
    QVERIFY(open->isEnabled());
    QCOMPARE(dialog.spec().spacing.z, 2.0);
    s.type = "f32";  // twice the bytes: 48 too many needed
    dialog.setSpec(s);
    QVERIFY(dialog.sizeProblem().contains("48"));
    QVERIFY(!open->isEnabled());
  }
};

QTEST_MAIN(RawDialogTest)
#include "RawDialogTest.moc"
