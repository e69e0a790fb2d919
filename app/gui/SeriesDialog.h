// SPDX-License-Identifier: MIT
#pragma once
// The DICOM series chooser, by patient, study and series (as Horos, Slicer and InVesalius list them), so
// that the patient is checked before a series opens: a patient row (name, ID, birth date), its studies
// (date, time, description), and their series (a thumbnail of the middle image, number and description,
// modality, images, matrix, pixel and slice spacing, slice thickness, body part, kernel, series time, and
// why it cannot load when it cannot). Sortable by any column within each level; the default series is
// selected. Series that cannot load are greyed with their reason; files that are not volumes (RT plans,
// structure sets, reports, localizers, damaged files) are listed under their own heading, not dropped.
#include <QDialog>

#include "app/io/Dicom.h"

class QListWidget;
class QTreeWidget;
class QTreeWidgetItem;
class QPushButton;

namespace tessera::gui {

class SeriesDialog : public QDialog {
  Q_OBJECT
 public:
  SeriesDialog(const loaders::DicomScan& scan, int preselected, QWidget* parent = nullptr);
  int chosen() const;  // index into scan.series, or -1 when no loadable series is selected
  QTreeWidget* tree() const { return tree_; }       // for tests
  QListWidget* others() const { return others_; }   // the files that are not volumes, or null

 private:
  QTreeWidget* tree_;
  QListWidget* others_ = nullptr;
  QPushButton* open_;
};

// A greyscale thumbnail of a series' middle image (windowed by its first preset, else its range);
// a null image when it cannot be decoded.
QImage seriesThumbnail(const loaders::DicomSeries& series, int size);

// DICOM DA / TM text for people: "20240105" -> "2024-01-05", "101500.000" -> "10:15:00"; other text as is.
QString dicomDate(const std::string& da);
QString dicomTime(const std::string& tm);

}  // namespace tessera::gui
