// SPDX-License-Identifier: MIT
// SeriesDialog and seriesThumbnail.
#include "app/gui/SeriesDialog.h"

#include <QDialogButtonBox>
#include <QHeaderView>
#include <QImage>
#include <QLabel>
#include <QPixmap>
#include <QTableWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "core/util/Error.h"

namespace tessera::gui {

QImage seriesThumbnail(const loaders::DicomSeries& series, int size) {
  if (!series.notLoadable.empty() || series.frames.empty()) return {};
  loaders::DicomSeries one = series;
  one.frames = {series.frames[series.frames.size() / 2]};
  try {
    const loaders::DicomVolume d = loaders::readDicomSeries(one);
    const volume::Volume& v = d.volume;
    double lo = v.minValue(), hi = v.maxValue();
    if (!d.meta.windows.empty()) {
      lo = d.meta.windows.front().centre - 0.5 * d.meta.windows.front().width;
      hi = d.meta.windows.front().centre + 0.5 * d.meta.windows.front().width;
    }
    QImage img(v.dims().x, v.dims().y, QImage::Format_Grayscale8);
    for (int j = 0; j < v.dims().y; ++j) {
      uchar* row = img.scanLine(j);
      for (int i = 0; i < v.dims().x; ++i)
        row[i] = uchar(std::clamp((v.value(i, j, 0) - lo) / std::max(hi - lo, 1e-9), 0.0, 1.0) * 255.0);
    }
    return img.scaled(size, size, Qt::KeepAspectRatio, Qt::SmoothTransformation);
  } catch (const util::Error&) {
    return {};
  }
}

SeriesDialog::SeriesDialog(const loaders::DicomScan& scan, int preselected, QWidget* parent) : QDialog(parent) {
  setWindowTitle(tr("Choose a series"));
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(new QLabel(tr("%1 holds %2 series. Choose the one to open:")
                                   .arg(QString::fromStdString(scan.root.filename().string()))
                                   .arg(scan.series.size())));
  table_ = new QTableWidget(int(scan.series.size()), 6, this);
  table_->setHorizontalHeaderLabels({tr(""), tr("Series"), tr("Modality"), tr("Images"), tr("Size"), tr("Notes")});
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->verticalHeader()->setVisible(false);
  table_->setIconSize(QSize(72, 72));
  int selectRow = 0;
  for (std::size_t i = 0; i < scan.series.size(); ++i) {
    const loaders::DicomSeries& s = scan.series[i];
    const int row = int(i);
    rowToSeries_.push_back(int(i));
    auto* thumb = new QTableWidgetItem;
    const QImage img = seriesThumbnail(s, 72);
    if (!img.isNull()) thumb->setIcon(QIcon(QPixmap::fromImage(img)));
    table_->setItem(row, 0, thumb);
    const QString desc = QString::fromStdString((s.meta.seriesNumber.empty() ? "" : s.meta.seriesNumber + ": ") +
                                                (s.meta.seriesDescription.empty() ? "(no description)" : s.meta.seriesDescription));
    table_->setItem(row, 1, new QTableWidgetItem(desc));
    table_->setItem(row, 2, new QTableWidgetItem(QString::fromStdString(s.meta.modality)));
    table_->setItem(row, 3, new QTableWidgetItem(QString::number(s.frames.size())));
    table_->setItem(row, 4, new QTableWidgetItem(QString("%1 x %2").arg(s.columns).arg(s.rows)));
    table_->setItem(row, 5, new QTableWidgetItem(QString::fromStdString(s.notLoadable)));
    if (!s.notLoadable.empty())
      for (int c = 0; c < 6; ++c)
        if (auto* it = table_->item(row, c)) it->setFlags(it->flags() & ~(Qt::ItemIsSelectable | Qt::ItemIsEnabled));
    if (int(i) == preselected) selectRow = row;
    table_->setRowHeight(row, 78);
  }
  table_->horizontalHeader()->setSectionResizeMode(1, QHeaderView::Stretch);
  table_->horizontalHeader()->setSectionResizeMode(5, QHeaderView::Stretch);
  table_->selectRow(selectRow);
  layout->addWidget(table_);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Open | QDialogButtonBox::Cancel, this);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  connect(table_, &QTableWidget::cellDoubleClicked, this, [this](int row, int) {
    if (table_->item(row, 1)->flags() & Qt::ItemIsEnabled) accept();
  });
  layout->addWidget(buttons);
  resize(820, 420);
}

int SeriesDialog::chosen() const {
  const int row = table_->currentRow();
  return row >= 0 && row < int(rowToSeries_.size()) ? rowToSeries_[std::size_t(row)] : -1;
}

}  // namespace tessera::gui
