// SPDX-License-Identifier: MIT
#pragma once
// The raw-file dialog: dimensions, voxel type, byte order, header offset and spacing, checked against
// the file's size as they are typed (Open stays disabled until offset + voxels x size equals it, and
// the line under the fields says by how much it differs).
#include <QDialog>
#include <cstdint>

#include "app/io/VolumeLoader.h"

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSpinBox;

namespace tessera::gui {

class RawDialog : public QDialog {
  Q_OBJECT
 public:
  RawDialog(const QString& path, QWidget* parent = nullptr);
  loaders::RawSpec spec() const;
  void setSpec(const loaders::RawSpec& spec);
  // The size check as shown: "" when the file size matches.
  QString sizeProblem() const;

 private:
  void check();
  std::uint64_t fileSize_ = 0;
  QSpinBox* dims_[3];
  QDoubleSpinBox* spacing_[3];
  QComboBox* type_;
  QComboBox* endian_;
  QSpinBox* offset_;
  QLabel* status_;
  QPushButton* open_;
};

}  // namespace tessera::gui
