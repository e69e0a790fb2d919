// SPDX-License-Identifier: MIT
// SeriesDialog and seriesThumbnail.
#include "app/gui/SeriesDialog.h"

#include <QDialogButtonBox>
#include <QHeaderView>
#include <QImage>
#include <QLabel>
#include <QPixmap>
#include <QPushButton>
#include <QListWidget>
#include <QTreeWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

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

QString dicomDate(const std::string& da) {
  const QString d = QString::fromStdString(da).trimmed();
  if (d.size() == 8 && std::all_of(da.begin(), da.begin() + 8, [](char c) { return c >= '0' && c <= '9'; }))
    return d.left(4) + "-" + d.mid(4, 2) + "-" + d.mid(6, 2);
  return d;
}

QString dicomTime(const std::string& tm) {
  const QString t = QString::fromStdString(tm).trimmed();
  if (t.size() >= 4 && t[0].isDigit() && t[1].isDigit() && t[2].isDigit() && t[3].isDigit())
    return t.left(2) + ":" + t.mid(2, 2) + (t.size() >= 6 ? ":" + t.mid(4, 2) : QString());
  return t;
}

namespace {

// Column 0 holds the tree: patient, study, and for a series its thumbnail, number and description.
enum Column { Name, Modality, Images, Matrix, Spacing, Thickness, BodyPart, Kernel, Time, Notes, Columns };
constexpr int kSeriesRole = Qt::UserRole;  // the series index on a series row; -1 elsewhere

// Pixel spacing and the median distance between consecutive frames along the slice normal, in mm.
QString spacingText(const loaders::DicomSeries& s) {
  if (s.frames.empty()) return {};
  const loaders::DicomFrame& f = s.frames.front();
  const glm::dvec3 n = glm::normalize(glm::cross(f.row, f.column));
  std::vector<double> along;
  for (const loaders::DicomFrame& g : s.frames)
    if (g.hasPosition) along.push_back(glm::dot(g.position, n));
  std::sort(along.begin(), along.end());
  std::vector<double> gaps;
  for (std::size_t i = 1; i < along.size(); ++i) gaps.push_back(along[i] - along[i - 1]);
  QString text = QString("%1 x %2").arg(f.pixelSpacing.x, 0, 'g', 3).arg(f.pixelSpacing.y, 0, 'g', 3);
  if (!gaps.empty()) {
    std::nth_element(gaps.begin(), gaps.begin() + gaps.size() / 2, gaps.end());
    text += QString(" x %1").arg(gaps[gaps.size() / 2], 0, 'g', 3);
  }
  return text;
}

QTreeWidgetItem* groupItem(QTreeWidgetItem* parent, QTreeWidget* tree, const QString& text) {
  auto* item = parent ? new QTreeWidgetItem(parent) : new QTreeWidgetItem(tree);
  item->setText(Name, text);
  item->setData(Name, kSeriesRole, -1);
  QFont bold = item->font(Name);
  bold.setBold(true);
  item->setFont(Name, bold);
  item->setFlags(Qt::ItemIsEnabled);
  item->setFirstColumnSpanned(true);
  return item;
}

}  // namespace

SeriesDialog::SeriesDialog(const loaders::DicomScan& scan, int preselected, QWidget* parent) : QDialog(parent) {
  setWindowTitle(tr("Choose a series"));
  auto* layout = new QVBoxLayout(this);
  std::map<std::string, std::map<std::string, std::vector<int>>> byPatient;  // patient -> study -> series
  std::map<std::string, const loaders::DicomMetadata*> firstOf;
  for (std::size_t i = 0; i < scan.series.size(); ++i) {
    const loaders::DicomMetadata& m = scan.series[i].meta;
    const std::string patient = m.patientId + "|" + m.patientName;
    const std::string study = m.studyUid.empty() ? m.studyDate + "|" + m.studyDescription : m.studyUid;
    byPatient[patient][study].push_back(int(i));
    firstOf.emplace(patient, &m);
    firstOf.emplace(patient + "#" + study, &m);
  }
  layout->addWidget(new QLabel(tr("%1 holds %2 series of %3 patient(s). Check the patient, then choose the series:")
                                   .arg(QString::fromStdString(scan.root.filename().string()))
                                   .arg(scan.series.size())
                                   .arg(byPatient.size())));
  tree_ = new QTreeWidget(this);
  tree_->setColumnCount(Columns);
  tree_->setHeaderLabels({tr("Patient / study / series"), tr("Modality"), tr("Images"), tr("Matrix"),
                          tr("Spacing (mm)"), tr("Thickness"), tr("Body part"), tr("Kernel"), tr("Time"), tr("Notes")});
  tree_->setIconSize(QSize(64, 64));
  tree_->setSelectionMode(QAbstractItemView::SingleSelection);
  tree_->setRootIsDecorated(true);
  QTreeWidgetItem* select = nullptr;
  for (const auto& [patient, studies] : byPatient) {
    const loaders::DicomMetadata& p = *firstOf.at(patient);
    QString who = QString::fromStdString(p.patientName.empty() ? "(no name)" : p.patientName).replace('^', ", ");
    who += tr("   ID %1").arg(QString::fromStdString(p.patientId.empty() ? "?" : p.patientId));
    if (!p.patientBirthDate.empty()) who += tr("   born %1").arg(dicomDate(p.patientBirthDate));
    QTreeWidgetItem* patientItem = groupItem(nullptr, tree_, who);
    for (const auto& [study, members] : studies) {
      const loaders::DicomMetadata& st = *firstOf.at(patient + "#" + study);
      QString what = tr("Study %1 %2").arg(dicomDate(st.studyDate), dicomTime(st.studyTime));
      if (!st.studyDescription.empty()) what += "   " + QString::fromStdString(st.studyDescription);
      QTreeWidgetItem* studyItem = groupItem(patientItem, nullptr, what.simplified());
      for (const int i : members) {
        const loaders::DicomSeries& s = scan.series[std::size_t(i)];
        auto* item = new QTreeWidgetItem(studyItem);
        item->setData(Name, kSeriesRole, i);
        const QImage img = seriesThumbnail(s, 64);
        if (!img.isNull()) item->setIcon(Name, QIcon(QPixmap::fromImage(img)));
        item->setText(Name, QString::fromStdString((s.meta.seriesNumber.empty() ? "" : s.meta.seriesNumber + ": ") +
                                                     (s.meta.seriesDescription.empty() ? "(no description)"
                                                                                       : s.meta.seriesDescription)));
        item->setText(Modality, QString::fromStdString(s.meta.modality));
        item->setData(Images, Qt::DisplayRole, int(s.frames.size()));
        item->setText(Matrix, QString("%1 x %2").arg(s.columns).arg(s.rows));
        item->setText(Spacing, spacingText(s));
        if (!s.frames.empty() && s.frames.front().sliceThickness > 0.0)
          item->setText(Thickness, QString("%1 mm").arg(s.frames.front().sliceThickness, 0, 'g', 3));
        item->setText(BodyPart, QString::fromStdString(s.meta.bodyPart));
        item->setText(Kernel, QString::fromStdString(s.meta.kernel));
        item->setText(Time, dicomTime(s.meta.seriesTime));
        item->setText(Notes, QString::fromStdString(s.notLoadable));
        if (!s.notLoadable.empty()) item->setFlags(Qt::NoItemFlags);  // greyed, not choosable
        if (i == preselected || (!select && s.notLoadable.empty())) select = item;
      }
    }
  }
  tree_->expandAll();
  tree_->setSortingEnabled(true);
  tree_->sortByColumn(Name, Qt::AscendingOrder);
  for (int c = 0; c < Columns; ++c) tree_->resizeColumnToContents(c);
  if (select) tree_->setCurrentItem(select);
  layout->addWidget(tree_, 1);
  if (!scan.skipped.empty()) {  // listed, not dropped: an RT plan or structure set beside the CT
    layout->addWidget(new QLabel(tr("Also here, not volumes (%1 files):").arg(scan.skipped.size())));
    others_ = new QListWidget(this);
    for (std::size_t i = 0; i < scan.skipped.size() && i < 500; ++i)
      others_->addItem(QString::fromStdString(scan.skipped[i]));
    if (scan.skipped.size() > 500) others_->addItem(tr("... and %1 more").arg(scan.skipped.size() - 500));
    others_->setSelectionMode(QAbstractItemView::NoSelection);
    others_->setMaximumHeight(std::min<int>(6, int(scan.skipped.size())) * 20 + 8);
    layout->addWidget(others_);
  }
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Open | QDialogButtonBox::Cancel, this);
  open_ = buttons->button(QDialogButtonBox::Open);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  connect(tree_, &QTreeWidget::currentItemChanged, this, [this] { open_->setEnabled(chosen() >= 0); });
  connect(tree_, &QTreeWidget::itemDoubleClicked, this, [this](QTreeWidgetItem*, int) {
    if (chosen() >= 0) accept();
  });
  open_->setEnabled(chosen() >= 0);
  layout->addWidget(buttons);
  resize(1100, 520);
}

int SeriesDialog::chosen() const {
  const QTreeWidgetItem* item = tree_->currentItem();
  if (!item || !(item->flags() & Qt::ItemIsSelectable)) return -1;
  return item->data(Name, kSeriesRole).toInt();
}

}  // namespace tessera::gui
