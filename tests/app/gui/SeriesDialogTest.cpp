// SPDX-License-Identifier: MIT
// The series chooser keeps patients apart: a folder of three patients (two series without a description,
// one patient with two studies) and an RT plan is shown as patient -> study -> series with names, IDs,
// birth dates, study dates, kernels and spacing; the plan is listed, not dropped; only a series row can be
// chosen, and the chosen row is the series it shows.
#include <QApplication>
#include <QDialogButtonBox>
#include <QDir>
#include <QListWidget>
#include <QPushButton>
#include <QTreeWidget>
#include <QtTest>

#include "app/gui/SeriesDialog.h"

using namespace tessera;

namespace {

const QString kFixtures = TESSERA_DICOM_FIXTURES;

QString rowsOf(const QTreeWidgetItem* item, int depth = 0) {
  QString text = QString(depth * 2, ' ');
  for (int c = 0; c < item->columnCount(); ++c) text += item->text(c) + " | ";
  text += "\n";
  for (int i = 0; i < item->childCount(); ++i) text += rowsOf(item->child(i), depth + 1);
  return text;
}

}  // namespace

class SeriesDialogTest : public QObject {
  Q_OBJECT
 private slots:
  void patientsStudiesAndSeriesAreKeptApart() {
    const QString folder = kFixtures + "/three-patients";
    QVERIFY2(QDir(folder).exists(), "the build writes the DICOM fixtures (tests/app/io/dicom-fixtures.py)");
    const loaders::DicomScan scan = loaders::scanDicom(folder.toStdString());
    QCOMPARE(int(scan.series.size()), 4);
    gui::SeriesDialog dialog(scan, loaders::defaultSeries(scan));
    QTreeWidget* tree = dialog.tree();
    QCOMPARE(tree->topLevelItemCount(), 3);  // three patients
    QString all;
    for (int i = 0; i < tree->topLevelItemCount(); ++i) all += rowsOf(tree->topLevelItem(i));
    for (const char* shown : {"DOE, JANE   ID P-0001   born 1961-02-03", "ROE, RICHARD   ID P-0002", "POE, EDGAR   ID P-0003",
                              "Study 2024-01-05 10:15", "Study 2024-06-18 09:00", "3.0 B30f", "(no description)",
                              "0.661 x 0.661 x 2", "5 mm"})
      QVERIFY2(all.contains(shown), qPrintable(QString("'%1' not in:\n%2").arg(shown, all)));
    // Richard Roe: two studies under one patient row.
    for (int i = 0; i < tree->topLevelItemCount(); ++i)
      if (tree->topLevelItem(i)->text(0).startsWith("ROE")) QCOMPARE(tree->topLevelItem(i)->childCount(), 2);
    // The RT plan beside them is listed with what it is.
    QVERIFY(dialog.others());
    QCOMPARE(dialog.others()->count(), 1);
    QVERIFY2(dialog.others()->item(0)->text().contains("rtplan.dcm: RT Plan"), qPrintable(dialog.others()->item(0)->text()));
    // A patient or study row cannot be opened; a series row opens its own series.
    QPushButton* open = dialog.findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Open);
    tree->setCurrentItem(tree->topLevelItem(0));
    QCOMPARE(dialog.chosen(), -1);
    QVERIFY(!open->isEnabled());
    QTreeWidgetItem* series = tree->topLevelItem(0)->child(0)->child(0);
    tree->setCurrentItem(series);
    QVERIFY(open->isEnabled());
    const int chosen = dialog.chosen();
    QVERIFY(chosen >= 0);
    const loaders::DicomMetadata& m = scan.series[std::size_t(chosen)].meta;
    QVERIFY2(tree->topLevelItem(0)->text(0).contains(QString::fromStdString(m.patientId)), "the row's patient is the series'");
    dialog.show();
    QVERIFY(QTest::qWaitForWindowExposed(&dialog));
    if (const QByteArray dir = qgetenv("TESSERA_TEST_IMAGES"); !dir.isEmpty()) {
      QDir().mkpath(QString::fromLocal8Bit(dir));
      dialog.grab().save(QString::fromLocal8Bit(dir) + "/series-dialog-three-patients.png");
    }
  }

  void dicomDatesAndTimesReadAsPeopleWriteThem() {
    QCOMPARE(gui::dicomDate("20240105"), QString("2024-01-05"));
    QCOMPARE(gui::dicomDate("2024"), QString("2024"));
    QCOMPARE(gui::dicomTime("101500.000000"), QString("10:15:00"));
    QCOMPARE(gui::dicomTime("0930"), QString("09:30"));
    QCOMPARE(gui::dicomTime(""), QString());
  }
};

QTEST_MAIN(SeriesDialogTest)
#include "SeriesDialogTest.moc"
