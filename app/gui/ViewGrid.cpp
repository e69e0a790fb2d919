// SPDX-License-Identifier: MIT
// ViewGrid: the three layouts and maximise-on-double-click.
#include "app/gui/ViewGrid.h"

#include <QEvent>
#include <QGridLayout>

namespace tessera::gui {

ViewGrid::ViewGrid(std::vector<QWidget*> views, QWidget* parent) : QWidget(parent), views_(std::move(views)) {
  grid_ = new QGridLayout(this);
  grid_->setContentsMargins(0, 0, 0, 0);
  grid_->setSpacing(2);
  for (QWidget* v : views_) {
    v->setParent(this);
    v->installEventFilter(this);
  }
  arrange();
}

void ViewGrid::setLayoutMode(Layout layout) {
  layout_ = layout;
  maximised_ = nullptr;
  arrange();
  emit layoutChanged();
}

void ViewGrid::toggleMaximised(QWidget* view) {
  maximised_ = maximised_ == view ? nullptr : view;
  arrange();
  emit layoutChanged();
}

bool ViewGrid::eventFilter(QObject* watched, QEvent* event) {
  if (event->type() == QEvent::MouseButtonDblClick) {
    if (auto* w = qobject_cast<QWidget*>(watched)) {
      emit viewDoubleClicked(w);
      toggleMaximised(w);
      return true;
    }
  }
  return QWidget::eventFilter(watched, event);
}

void ViewGrid::arrange() {
  for (QWidget* v : views_) {
    grid_->removeWidget(v);
    v->hide();
  }
  for (int r = 0; r < 3; ++r) grid_->setRowStretch(r, 0);
  for (int c = 0; c < 2; ++c) grid_->setColumnStretch(c, 0);
  const auto place = [&](QWidget* w, int row, int col, int rowSpan = 1, int colSpan = 1) {
    grid_->addWidget(w, row, col, rowSpan, colSpan);
    w->show();
  };
  if (maximised_) {
    place(maximised_, 0, 0);
    return;
  }
  switch (layout_) {
    case Layout::Single: place(views_[0], 0, 0); break;
    case Layout::Grid:
      place(views_[0], 0, 0);
      place(views_[1], 0, 1);
      place(views_[2], 1, 0);
      place(views_[3], 1, 1);
      grid_->setRowStretch(0, 1);
      grid_->setRowStretch(1, 1);
      grid_->setColumnStretch(0, 1);
      grid_->setColumnStretch(1, 1);
      break;
    case Layout::OnePlusThree:
      place(views_[0], 0, 0, 3, 1);
      place(views_[1], 0, 1);
      place(views_[2], 1, 1);
      place(views_[3], 2, 1);
      grid_->setColumnStretch(0, 3);
      grid_->setColumnStretch(1, 1);
      for (int r = 0; r < 3; ++r) grid_->setRowStretch(r, 1);
      break;
  }
}

QString layoutName(Layout l) {
  switch (l) {
    case Layout::Single: return "1x1";
    case Layout::Grid: return "2x2";
    case Layout::OnePlusThree: return "1+3";
  }
  return "2x2";
}

Layout layoutFromName(const QString& name) {
  if (name == "1x1") return Layout::Single;
  if (name == "1+3") return Layout::OnePlusThree;
  return Layout::Grid;
}

}  // namespace tessera::gui
