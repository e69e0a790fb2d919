// SPDX-License-Identifier: MIT
#pragma once
// The views' arrangement: the 3D view alone (1x1), 3D + axial + coronal + sagittal in a 2x2 grid, or
// the 3D view large with the three slice views stacked beside it (1+3). Double-clicking a view
// maximises it; double-clicking again restores the layout. The double-click itself never reaches the
// view (viewDoubleClicked tells it, so a slice view can take back the click that began it).
#include <QWidget>
#include <vector>

class QGridLayout;

namespace tessera::gui {

enum class Layout { Single, Grid, OnePlusThree };

class ViewGrid : public QWidget {
  Q_OBJECT
 public:
  // views[0] is the 3D view; views[1..3] the slice views.
  ViewGrid(std::vector<QWidget*> views, QWidget* parent = nullptr);
  void setLayoutMode(Layout layout);
  Layout layoutMode() const { return layout_; }
  void toggleMaximised(QWidget* view);
  QWidget* maximised() const { return maximised_; }

 signals:
  void layoutChanged();
  void viewDoubleClicked(QWidget* view);  // before the layout changes

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void arrange();
  std::vector<QWidget*> views_;
  QGridLayout* grid_;
  Layout layout_ = Layout::Grid;
  QWidget* maximised_ = nullptr;
};

QString layoutName(Layout l);
Layout layoutFromName(const QString& name);

}  // namespace tessera::gui
