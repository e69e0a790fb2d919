// SPDX-License-Identifier: MIT
#pragma once
// The DICOM series chooser: one row per series of a scan (a thumbnail of its middle image, number,
// description, modality, images, size, and why it cannot load when it cannot), the default series
// selected. Rows that cannot load are shown greyed with their reason and cannot be chosen.
#include <QDialog>

#include "app/io/Dicom.h"

class QTableWidget;

namespace tessera::gui {

class SeriesDialog : public QDialog {
  Q_OBJECT
 public:
  SeriesDialog(const loaders::DicomScan& scan, int preselected, QWidget* parent = nullptr);
  int chosen() const;  // index into scan.series

 private:
  QTableWidget* table_;
  std::vector<int> rowToSeries_;
};

// A greyscale thumbnail of a series' middle image (windowed by its first preset, else its range);
// a null image when it cannot be decoded.
QImage seriesThumbnail(const loaders::DicomSeries& series, int size);

}  // namespace tessera::gui
