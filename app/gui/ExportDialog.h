// SPDX-License-Identifier: MIT
#pragma once
// The export dialog: file (PNG, 16-bit TIFF, EXR), resolution multiplier (rendered at that size, not
// upscaled), transparent background, an optional annotation, an orbit of N frames, and whether the
// patient's identifiers may appear (off by default: they never do unless this is ticked).
#include <QDialog>

#include "app/export/ImageExport.h"

class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QSpinBox;

namespace tessera::gui {

class ExportDialog : public QDialog {
  Q_OBJECT
 public:
  ExportDialog(const QString& suggestedPath, const QSize& viewSize, QWidget* parent = nullptr);
  exporting::ExportRequest request() const;

 private:
  void updateSize();
  QSize viewSize_;
  QLineEdit* path_;
  QComboBox* multiplier_;
  QCheckBox *transparent_, *annotate_, *identifiers_;
  QLineEdit* annotation_;
  QSpinBox* orbit_;
  QLabel* size_;
};

}  // namespace tessera::gui
