// SPDX-License-Identifier: MIT
#pragma once
// The application window: the views (ViewGrid: 3D + axial / coronal / sagittal), the transfer-function
// dock, menus and toolbar with shortcuts, the status bar (frame time, quality, memory, the value under
// the cursor), opening (dialogs, recent files, drag and drop, command line), sessions with autosave,
// and image export.
#include <QMainWindow>
#include <QString>
#include <QTimer>
#include <glm/glm.hpp>
#include <memory>

#include "app/export/ImageExport.h"
#include "app/gui/SessionFile.h"
#include "app/io/VolumeLoader.h"

class QAction;
class QDockWidget;
class QActionGroup;
class QLabel;
class QMenu;

namespace tessera::render {
struct PreparedVolume;
}

namespace tessera::gui {

class LoadController;
class SliceView;
class View3D;
struct FrameTiming;
class ViewGrid;
class VolumeDocument;
class TransferPanel;

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  // askToRestore: offer the autosaved session of a run that did not end normally (off in tests).
  explicit MainWindow(bool askToRestore = true, QWidget* parent = nullptr);
  ~MainWindow() override;

  void openPath(const QString& path);
  void openSession(const QString& path);
  // A scene file (docs/scene-format.md): its volume, transfer function, shading and camera.
  void openScene(const QString& path);
  // An image Tessera exported: its embedded scene (transfer function, shading, camera) is restored.
  void openExportedImage(const QString& path);
  // Exports as the dialog would (tests call it directly); the files written, or none on failure.
  QStringList exportTo(const exporting::ExportRequest& request);
  bool saveSessionTo(const QString& path);
  void applyPresetByName(const QString& name);

  SessionState currentState() const;
  void restoreState(const SessionState& state);
  // Loads the state's volume unless it is the one open, then restores the rest.
  void restoreWithVolume(const SessionState& state);

  // For tests and the help dialog.
  VolumeDocument* document() const { return doc_; }
  View3D* view3D() const { return view3d_; }
  SliceView* sliceView(int i) const { return slices_[i]; }
  ViewGrid* viewGrid() const { return grid_; }
  LoadController* loader() const { return loader_; }
  TransferPanel* transferPanel() const { return panel_; }
  const QString& lastError() const { return lastError_; }
  QList<QAction*> shortcutActions() const;
  void setAutosavePath(const QString& path) { autosavePath_ = path; }
  void autosaveNow();

 protected:
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;
  void closeEvent(QCloseEvent* event) override;

 private:
  void restoreCamera(const io::Scene& scene);  // the scene's camera, or its fit to the open volume
  void createActions();
  void createMenus();
  void onLoaded(const loaders::LoadedVolume& v, const io::VolumeSource& source, const QString& title,
                std::shared_ptr<const render::PreparedVolume> prepared);
  void onFailed(const QString& message);
  void onHover(const glm::dvec3& world, double value);
  void onFrame(const FrameTiming& timing);
  void addRecent(const QString& path);
  void rebuildRecentMenu();
  void rebuildWindowMenu();
  void showShortcuts();
  void exportImage();
  void openFileDialog();
  void openFolderDialog();
  void openRawDialog();
  void openStackDialog();
  bool saveSessionDialog();  // false: cancelled or failed
  QString askSessionPath();   // empty: cancelled
  void openSessionDialog();
  void markDirty() { dirty_ = true; }

  VolumeDocument* doc_;
  View3D* view3d_;
  SliceView* slices_[3];
  ViewGrid* grid_;
  LoadController* loader_;
  TransferPanel* panel_;
  QLabel *frameLabel_, *qualityLabel_, *memoryLabel_, *valueLabel_;
  QMenu *recentMenu_ = nullptr, *windowMenu_ = nullptr;
  QList<QAction*> ctWindowActions_;  // the CT window presets (F5-F8), made once
  QList<QAction*> actions_;
  QAction *cropAction_ = nullptr, *rulerAction_ = nullptr, *slabAction_ = nullptr, *parallelAction_ = nullptr;
  QAction* identifiersAction_ = nullptr;
  QList<QAction*> volumeActions_;
  QDockWidget* transferDock_ = nullptr;  // disabled until a volume is open
  QString lastError_, autosavePath_;
  QTimer autosave_;
  bool dirty_ = false;
  SessionState pendingRestore_;
  bool restorePending_ = false;
};

}  // namespace tessera::gui
