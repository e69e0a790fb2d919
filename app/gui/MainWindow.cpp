// SPDX-License-Identifier: MIT
// MainWindow: construction, actions and menus, loading, status bar, sessions and autosave.
#include "app/gui/MainWindow.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDialog>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QInputDialog>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QPushButton>
#include <QSettings>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTableWidget>
#include <QToolBar>
#include <QUndoStack>
#include <QVBoxLayout>
#include <cmath>

#include "app/gui/BackgroundTask.h"
#include "app/gui/ExportDialog.h"
#include "app/gui/LoadController.h"
#include "app/gui/RawDialog.h"
#include "app/gui/SliceView.h"
#include "app/gui/TransferPanel.h"
#include "app/gui/View3D.h"
#include "app/gui/ViewGrid.h"
#include "app/gui/VolumeDocument.h"
#include "app/export/SceneRestore.h"
#include "core/render/CameraFit.h"
#include "core/util/Error.h"
#include "plugins/RenderingTessera/vtkTesseraVolumeMapper.h"

namespace tessera::gui {

namespace {

struct WindowPresetDef {
  const char* name;
  double width, centre;
  const char* shortcut;
};
// Common CT windows (width / level in HU).
constexpr WindowPresetDef kCtWindows[] = {
    {"Brain", 80, 40, "F5"},        {"Soft tissue", 400, 40, "F6"}, {"Lung", 1500, -600, "F7"},
    {"Bone", 2500, 480, "F8"},      {"Abdomen", 350, 50, ""},      {"Mediastinum", 350, 40, ""},
};

QString mebibytes(double bytes) { return QString::number(bytes / (1024.0 * 1024.0), 'f', 0) + " MiB"; }

}  // namespace

MainWindow::MainWindow(bool askToRestore, QWidget* parent) : QMainWindow(parent) {
  setWindowTitle("Tessera");
  setAcceptDrops(true);
  doc_ = new VolumeDocument(this);
  view3d_ = new View3D(doc_);
  slices_[0] = new SliceView(doc_, SliceOrientation::Axial);
  slices_[1] = new SliceView(doc_, SliceOrientation::Coronal);
  slices_[2] = new SliceView(doc_, SliceOrientation::Sagittal);
  grid_ = new ViewGrid({view3d_, slices_[0], slices_[1], slices_[2]}, this);
  for (SliceView* s : slices_)
    connect(grid_, &ViewGrid::viewDoubleClicked, s, [s](QWidget* w) {
      if (w == s) s->takeBackClick();
    });
  setCentralWidget(grid_);
  loader_ = new LoadController(this);
  loader_->setBrickSize(view3d_->mapper()->GetBrickSize());
  panel_ = new TransferPanel(doc_, this);
  auto* dock = new QDockWidget(tr("Transfer function"), this);
  dock->setObjectName("transferDock");
  dock->setWidget(panel_);
  // Closable (View > Transfer-function panel, F9, brings it back): on a small screen the views get
  // the whole width.
  dock->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable | QDockWidget::DockWidgetClosable);
  addDockWidget(Qt::RightDockWidgetArea, dock);
  transferDock_ = dock;

  frameLabel_ = new QLabel(this);
  qualityLabel_ = new QLabel(this);
  memoryLabel_ = new QLabel(this);
  valueLabel_ = new QLabel(this);
  for (QLabel* l : {valueLabel_, frameLabel_, qualityLabel_, memoryLabel_}) {
    l->setMinimumWidth(l == valueLabel_ ? 300 : 130);
    l->setAlignment(Qt::AlignCenter);
    statusBar()->addPermanentWidget(l);
  }
  statusBar()->showMessage(tr("Open a DICOM folder or a volume file (Ctrl+O), or drop one here."));

  connect(loader_, &LoadController::loaded, this, &MainWindow::onLoaded);
  connect(loader_, &LoadController::failed, this, &MainWindow::onFailed);
  connect(view3d_, &View3D::frameRendered, this, &MainWindow::onFrame);
  for (SliceView* s : slices_) connect(s, &SliceView::hovered, this, &MainWindow::onHover);
  for (auto signal : {&VolumeDocument::transferChanged, &VolumeDocument::windowLevelChanged,
                      &VolumeDocument::cropChanged, &VolumeDocument::crosshairChanged})
    connect(doc_, signal, this, &MainWindow::markDirty);
  connect(grid_, &ViewGrid::layoutChanged, this, &MainWindow::markDirty);

  createActions();
  createMenus();
  resize(1500, 950);

  autosavePath_ = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + "/autosave.tessera-session";
  connect(&autosave_, &QTimer::timeout, this, &MainWindow::autosaveNow);
  autosave_.start(60 * 1000);  // a crash loses at most a minute of editing
  if (askToRestore && QFileInfo::exists(autosavePath_)) {
    const auto answer = QMessageBox::question(
        this, tr("Restore the last session?"),
        tr("Tessera did not close normally last time. Restore the session it saved automatically?"));
    if (answer == QMessageBox::Yes) QTimer::singleShot(0, this, [this] { openSession(autosavePath_); });
  }
}

MainWindow::~MainWindow() = default;

// ---- actions and menus ----------------------------------------------------------------------------

void MainWindow::createActions() {}

void MainWindow::createMenus() {
  const auto action = [this](QMenu* menu, const QString& text, const QKeySequence& key, auto slot) {
    QAction* a = menu->addAction(text);
    if (!key.isEmpty()) a->setShortcut(key);
    connect(a, &QAction::triggered, this, slot);
    actions_ << a;
    // Shortcuts work while the menu bar is hidden. A bare letter (P, C, M, T) acts only while a view
    // has focus, so typing elsewhere - a number into the transfer-function panel, a slider - does not
    // toggle a tool by accident.
    const bool bareKey = key.count() == 1 && (key[0] & Qt::KeyboardModifierMask) == 0 && (key[0] & ~Qt::KeyboardModifierMask) >= Qt::Key_A &&
                         (key[0] & ~Qt::KeyboardModifierMask) <= Qt::Key_Z;
    if (bareKey) {
      a->setShortcutContext(Qt::WidgetWithChildrenShortcut);
      grid_->addAction(a);
    } else {
      addAction(a);
    }
    return a;
  };

  QMenu* file = menuBar()->addMenu(tr("&File"));
  action(file, tr("&Open file..."), QKeySequence::Open, [this] { openFileDialog(); });
  action(file, tr("Open DICOM &folder..."), QKeySequence("Ctrl+Shift+O"), [this] { openFolderDialog(); });
  action(file, tr("Open &raw volume..."), QKeySequence(), [this] { openRawDialog(); });
  action(file, tr("Open image &stack..."), QKeySequence(), [this] { openStackDialog(); });
  recentMenu_ = file->addMenu(tr("Open &recent"));
  rebuildRecentMenu();
  file->addSeparator();
  action(file, tr("Open &session..."), QKeySequence("Ctrl+Shift+S"), [this] { openSessionDialog(); });
  // What needs a volume is disabled until one is open (onLoaded): a crop box, ruler, slab or export of
  // nothing does nothing useful.
  const auto needsVolume = [this](QAction* a) {
    volumeActions_ << a;
    a->setEnabled(false);
    return a;
  };
  needsVolume(action(file, tr("&Save session..."), QKeySequence::Save, [this] { saveSessionDialog(); }));
  file->addSeparator();
  needsVolume(action(file, tr("&Export image..."), QKeySequence("Ctrl+E"), [this] { exportImage(); }));
  file->addSeparator();
  action(file, tr("&Quit"), QKeySequence::Quit, [this] { close(); });

  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  QAction* undo = doc_->undoStack()->createUndoAction(this, tr("&Undo"));
  undo->setShortcut(QKeySequence::Undo);
  QAction* redo = doc_->undoStack()->createRedoAction(this, tr("&Redo"));
  redo->setShortcuts({QKeySequence::Redo, QKeySequence("Ctrl+Y")});
  edit->addAction(undo);
  edit->addAction(redo);
  actions_ << undo << redo;

  QMenu* view = menuBar()->addMenu(tr("&View"));
  auto* layouts = new QActionGroup(this);
  for (const auto& [text, mode, key] : {std::tuple{tr("Layout 1x1 (3D)"), Layout::Single, "Alt+1"},
                                        std::tuple{tr("Layout 2x2"), Layout::Grid, "Alt+2"},
                                        std::tuple{tr("Layout 1+3"), Layout::OnePlusThree, "Alt+3"}}) {
    QAction* a = action(view, text, QKeySequence(key), [this, m = mode] { grid_->setLayoutMode(m); });
    a->setCheckable(true);
    a->setChecked(mode == Layout::Grid);
    layouts->addAction(a);
  }
  view->addSeparator();
  QAction* panel = transferDock_->toggleViewAction();
  panel->setText(tr("Transfer-function panel"));
  panel->setShortcut(QKeySequence(Qt::Key_F9));
  view->addAction(panel);
  addAction(panel);
  actions_ << panel;
  view->addSeparator();
  int n = 1;
  for (const char* name : {"anterior", "posterior", "left", "right", "superior", "inferior"}) {
    QString label = QString(name);
    label[0] = label[0].toUpper();
    needsVolume(action(view, tr("%1 view").arg(label), QKeySequence(QString("Ctrl+%1").arg(n++)),
                       [this, name] { view3d_->standardView(name); }));
  }
  needsVolume(action(view, tr("Reset views"), QKeySequence("Ctrl+R"), [this] {
    view3d_->resetView();
    for (SliceView* s : slices_) s->resetZoom();
  }));
  parallelAction_ = action(view, tr("Parallel projection"), QKeySequence("P"), [this] {
    view3d_->setParallel(parallelAction_->isChecked());
  });
  parallelAction_->setCheckable(true);
  needsVolume(parallelAction_);
  identifiersAction_ = action(view, tr("Show patient identifiers"), QKeySequence("Ctrl+Shift+I"),
                              [this] { doc_->setIdentifiersShown(identifiersAction_->isChecked()); });
  identifiersAction_->setCheckable(true);
  identifiersAction_->setToolTip(tr("Patient name and ID in the 3D view's corner and the file name unredacted; "
                                    "off, a window grab or screenshot carries no identifier (as exports)"));
  identifiersAction_->setChecked(QSettings().value("showIdentifiers", false).toBool());
  doc_->setIdentifiersShown(identifiersAction_->isChecked());
  connect(doc_, &VolumeDocument::identifiersShownChanged, this, [this] {
    QSettings().setValue("showIdentifiers", doc_->identifiersShown());
    if (doc_->hasVolume()) setWindowTitle(tr("%1 - Tessera").arg(doc_->displayTitle()));
  });
  view->addSeparator();
  cropAction_ = action(view, tr("Crop box"), QKeySequence("C"), [this] {
    view3d_->setCropBoxVisible(cropAction_->isChecked());
  });
  cropAction_->setCheckable(true);
  needsVolume(cropAction_);
  needsVolume(action(view, tr("Remove crop"), QKeySequence("Shift+C"), [this] {
    double b[6];
    doc_->worldBounds(b);
    doc_->editCrop({b[0], b[1], b[2], b[3], b[4], b[5]}, false, tr("Remove crop"));
  }));
  rulerAction_ = action(view, tr("Distance ruler"), QKeySequence("M"), [this] {
    for (SliceView* s : slices_) s->setRulerEnabled(rulerAction_->isChecked());
  });
  rulerAction_->setCheckable(true);
  needsVolume(rulerAction_);
  slabAction_ = action(view, tr("Thick-slab MIP (10 mm)"), QKeySequence("T"), [this] {
    doc_->setSlabThickness(slabAction_->isChecked() ? 10.0 : 0.0);
  });
  slabAction_->setCheckable(true);
  needsVolume(slabAction_);
  needsVolume(action(view, tr("Next slice"), QKeySequence(Qt::Key_PageUp), [this] { slices_[0]->scroll(1); }));
  needsVolume(action(view, tr("Previous slice"), QKeySequence(Qt::Key_PageDown), [this] { slices_[0]->scroll(-1); }));

  windowMenu_ = menuBar()->addMenu(tr("&Window / level"));
  rebuildWindowMenu();

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  action(help, tr("&Keyboard shortcuts"), QKeySequence::HelpContents, [this] { showShortcuts(); });
  action(help, tr("&About Tessera"), QKeySequence(), [this] {
    QMessageBox::about(this, tr("About Tessera"),
                       tr("<b>Tessera %1</b><p>Direct volume rendering of CT and MR scans with a bricked CPU "
                          "raycaster.</p><p>Not a medical device: not for diagnosis.</p>")
                           .arg(QApplication::applicationVersion()));
  });

  QToolBar* bar = addToolBar(tr("Main"));
  bar->setObjectName("mainToolbar");
  bar->setMovable(false);
  for (QAction* a : actions_)
    if (a->text().startsWith(tr("&Open file")) || a->text().startsWith(tr("Open DICOM")) ||
        a->text().startsWith(tr("&Export")) || a == cropAction_ || a == rulerAction_ || a == slabAction_)
      bar->addAction(a);
  bar->addSeparator();
  bar->addAction(undo);
  bar->addAction(redo);
}

QList<QAction*> MainWindow::shortcutActions() const { return actions_; }

void MainWindow::rebuildWindowMenu() {
  // The CT presets are made once: they carry F5-F8 and live on the window too (so the keys work with the
  // menu closed); made again per load, Qt would see each key twice and call it ambiguous. The file's
  // presets belong to the menu alone, and clear() deletes them.
  if (ctWindowActions_.isEmpty()) {
    for (const WindowPresetDef& w : kCtWindows) {
      auto* a = new QAction(tr("%1 (W %2, L %3)").arg(w.name).arg(w.width).arg(w.centre), this);
      if (*w.shortcut) a->setShortcut(QKeySequence(w.shortcut));
      connect(a, &QAction::triggered, this,
              [this, w] { doc_->editWindowLevel(w.width, w.centre, tr("Window: %1").arg(tr(w.name))); });
      addAction(a);
      ctWindowActions_ << a;
    }
  }
  windowMenu_->clear();
  windowMenu_->addActions(ctWindowActions_);
  if (doc_->hasVolume() && !doc_->loaded().windows.empty()) {
    windowMenu_->addSection(tr("From the file"));
    for (const loaders::WindowPreset& w : doc_->loaded().windows) {
      const QString name = w.name.empty() ? tr("File preset") : QString::fromStdString(w.name);
      QAction* a = windowMenu_->addAction(tr("%1 (W %2, L %3)").arg(name).arg(w.width).arg(w.centre));
      connect(a, &QAction::triggered, this, [this, w, name] { doc_->editWindowLevel(w.width, w.centre, tr("Window: %1").arg(name)); });
    }
  }
}

void MainWindow::showShortcuts() {
  QDialog dialog(this);
  dialog.setWindowTitle(tr("Keyboard shortcuts"));
  auto* layout = new QVBoxLayout(&dialog);
  QList<QAction*> all = actions_;
  for (QAction* a : windowMenu_->actions()) all << a;
  QList<QPair<QString, QString>> rows;
  for (QAction* a : all)
    if (!a->shortcut().isEmpty()) rows << qMakePair(a->shortcut().toString(QKeySequence::NativeText), QString(a->text()).remove('&'));
  rows << qMakePair(tr("Left drag (slice)"), tr("Window / level")) << qMakePair(tr("Click (slice)"), tr("Move the crosshair"))
       << qMakePair(tr("Wheel, Up / Down (slice)"), tr("Next / previous acquired slice")) << qMakePair(tr("Left drag (3D)"), tr("Rotate"))
       << qMakePair(tr("Middle drag"), tr("Pan")) << qMakePair(tr("Right drag / wheel (3D)"), tr("Zoom"))
       << qMakePair(tr("Double-click a view"), tr("Maximise / restore"));
  auto* table = new QTableWidget(rows.size(), 2, &dialog);
  table->setHorizontalHeaderLabels({tr("Key"), tr("Action")});
  table->verticalHeader()->setVisible(false);
  table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  for (int r = 0; r < rows.size(); ++r) {
    table->setItem(r, 0, new QTableWidgetItem(rows[r].first));
    table->setItem(r, 1, new QTableWidgetItem(rows[r].second));
  }
  table->horizontalHeader()->setStretchLastSection(true);
  table->resizeColumnToContents(0);
  layout->addWidget(table);
  dialog.resize(520, 640);
  dialog.exec();
}

// ---- opening ------------------------------------------------------------------------------------

void MainWindow::openPath(const QString& path) {
  const QString lower = path.toLower();
  if (lower.endsWith(".tessera-session")) {
    openSession(path);
    return;
  }
  if (lower.endsWith(".json")) {
    openScene(path);
    return;
  }
  if (lower.endsWith(".png") || lower.endsWith(".tif") || lower.endsWith(".tiff") || lower.endsWith(".exr")) {
    openExportedImage(path);
    return;
  }
  loader_->open(path);
}

void MainWindow::openFileDialog() {
  const QString path = QFileDialog::getOpenFileName(
      this, tr("Open a volume"), QSettings().value("lastFolder").toString(),
      tr("Volumes, sessions and exported images (%1 *.tessera-session *.json *.png *.tif *.tiff *.exr);;All files (*)")
          .arg(QString::fromStdString(io::nameFilters())));
  if (path.isEmpty()) return;
  QSettings().setValue("lastFolder", QFileInfo(path).absolutePath());
  openPath(path);
}

void MainWindow::openFolderDialog() {
  const QString dir = QFileDialog::getExistingDirectory(this, tr("Open a DICOM folder"),
                                                        QSettings().value("lastFolder").toString());
  if (dir.isEmpty()) return;
  QSettings().setValue("lastFolder", dir);
  openPath(dir);
}

void MainWindow::openRawDialog() {
  const QString path = QFileDialog::getOpenFileName(this, tr("Open a raw volume"), QSettings().value("lastFolder").toString());
  if (path.isEmpty()) return;
  RawDialog dialog(path, this);
  if (dialog.exec() != QDialog::Accepted) return;
  loader_->openRaw(path, dialog.spec());
}

void MainWindow::openStackDialog() {
  const QString path = QFileDialog::getExistingDirectory(this, tr("Open a folder of slices"),
                                                         QSettings().value("lastFolder").toString());
  if (path.isEmpty()) return;
  QDialog dialog(this);
  dialog.setWindowTitle(tr("Slice spacing"));
  auto* form = new QFormLayout(&dialog);
  QDoubleSpinBox* s[3];
  for (int a = 0; a < 3; ++a) {
    s[a] = new QDoubleSpinBox(&dialog);
    s[a]->setRange(1e-4, 1e4);
    s[a]->setDecimals(4);
    s[a]->setValue(1.0);
    s[a]->setSuffix(" mm");
    form->addRow(QString("xyz"[a]), s[a]);
  }
  auto* ok = new QPushButton(tr("Open"), &dialog);
  connect(ok, &QPushButton::clicked, &dialog, &QDialog::accept);
  form->addRow(ok);
  if (dialog.exec() != QDialog::Accepted) return;
  loader_->openStack(path, {s[0]->value(), s[1]->value(), s[2]->value()});
}

void MainWindow::onLoaded(const loaders::LoadedVolume& v, const io::VolumeSource& source, const QString& title,
                          std::shared_ptr<const render::PreparedVolume> prepared) {
  const bool first = !doc_->hasVolume();
  for (QAction* a : volumeActions_) a->setEnabled(true);
  view3d_->mapper()->SetPreparedVolume(prepared);  // the first frame shows it without bricking
  doc_->setVolume(v, source, title, std::move(prepared));  // and export renders from the same bricks
  setWindowTitle(tr("%1 - Tessera").arg(doc_->displayTitle()));
  addRecent(QString::fromStdString(source.path.string()));
  rebuildWindowMenu();
  const glm::ivec3 d = v.volume->dims();
  memoryLabel_->setText(tr("%1x%2x%3  %4").arg(d.x).arg(d.y).arg(d.z).arg(mebibytes(double(v.volume->byteSize()))));
  QString message = tr("Loaded %1 (%2)").arg(doc_->displayTitle(), QString::fromStdString(v.format));
  for (const std::string& w : v.warnings) message += "  -  " + QString::fromStdString(w);
  statusBar()->showMessage(message, 15000);
  if (!v.warnings.empty() && !qEnvironmentVariableIsSet("TESSERA_NO_DIALOGS")) {
    // A notice that does not block: the volume is already on screen behind it.
    QStringList lines;
    for (const std::string& w : v.warnings) lines << QString::fromStdString(w);
    auto* box = new QMessageBox(QMessageBox::Warning, tr("Loaded with corrections"), lines.join("\n"), QMessageBox::Ok, this);
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->setModal(false);
    box->show();
  }
  if (restorePending_) {
    restorePending_ = false;
    restoreState(pendingRestore_);
    return;
  }
  if (first || doc_->transfer().opacity.empty()) {
    const bool ct = v.units == "HU" || v.volume->minValue() <= -900.0;
    applyPresetByName(ct ? "ct-bone" : "mr-default");
  }
  doc_->undoStack()->clear();
  dirty_ = true;
}

void MainWindow::onFailed(const QString& message) {
  lastError_ = message;
  statusBar()->showMessage(tr("Could not open: %1").arg(message), 15000);
  // A test drives the window without anyone to close a dialog.
  if (qEnvironmentVariableIsSet("TESSERA_NO_DIALOGS")) return;
  QMessageBox::critical(this, tr("Could not open"), message);
}

void MainWindow::addRecent(const QString& path) {
  QSettings settings;
  QStringList recent = settings.value("recent").toStringList();
  recent.removeAll(path);
  recent.prepend(path);
  while (recent.size() > 10) recent.removeLast();
  settings.setValue("recent", recent);
  rebuildRecentMenu();
}

void MainWindow::rebuildRecentMenu() {
  recentMenu_->clear();
  const QStringList recent = QSettings().value("recent").toStringList();
  for (const QString& p : recent) {
    QAction* a = recentMenu_->addAction(p);
    connect(a, &QAction::triggered, this, [this, p] { openPath(p); });
  }
  recentMenu_->setEnabled(!recent.isEmpty());
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
  if (event->mimeData()->hasUrls()) event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event) {
  const QList<QUrl> urls = event->mimeData()->urls();
  if (!urls.isEmpty() && urls.front().isLocalFile()) openPath(urls.front().toLocalFile());
}

void MainWindow::applyPresetByName(const QString& name) {
  if (panel_->applyPreset(name)) return;
  statusBar()->showMessage(tr("No preset named %1").arg(name), 8000);
  qWarning("tessera: no preset named %s", qUtf8Printable(name));  // for scripts and package checks
}

// ---- status --------------------------------------------------------------------------------------

void MainWindow::onHover(const glm::dvec3& w, double value) {
  const QString units = QString::fromStdString(doc_->loaded().units);
  valueLabel_->setText(std::isnan(value) ? tr("(%1, %2, %3) mm").arg(w.x, 0, 'f', 1).arg(w.y, 0, 'f', 1).arg(w.z, 0, 'f', 1)
                                         : tr("(%1, %2, %3) mm: %4 %5")
                                               .arg(w.x, 0, 'f', 1)
                                               .arg(w.y, 0, 'f', 1)
                                               .arg(w.z, 0, 'f', 1)
                                               .arg(value, 0, 'g', 5)
                                               .arg(units));
}

void MainWindow::onFrame(const FrameTiming& t) {
  // The frame as the screen got it; the raycast is part of it; a rate only while frames keep coming.
  QString text = tr("frame %1 ms (raycast %2 ms)").arg(t.windowMs, 0, 'f', 0).arg(t.raycastMs, 0, 'f', 0);
  if (t.framesPerSecond > 0.0) text += tr(", %1 fps shown").arg(t.framesPerSecond, 0, 'f', 1);
  frameLabel_->setText(text);
  qualityLabel_->setText(t.subsampling > 1 ? tr("interactive 1/%1").arg(t.subsampling) : tr("full quality"));
}

// ---- sessions ------------------------------------------------------------------------------------

SessionState MainWindow::currentState() const {
  SessionState s;
  s.scene.volume = doc_->source();
  s.scene.transfer = doc_->transfer();
  s.scene.appearance = doc_->appearance();
  s.scene.view.camera = view3d_->camera();
  s.scene.view.width = std::max(1, view3d_->width());
  s.scene.view.height = std::max(1, view3d_->height());
  s.scene.view.clipPlanes = doc_->clipPlanes();
  s.layout = layoutName(grid_->layoutMode());
  s.window = doc_->window();
  s.level = doc_->level();
  s.cropBounds = doc_->cropBounds();
  s.cropEnabled = doc_->cropEnabled();
  s.crosshair = doc_->crosshair();
  s.slab = doc_->slabThickness();
  s.preset = doc_->presetName();
  return s;
}

void MainWindow::restoreState(const SessionState& s) {
  doc_->setTransfer(s.scene.transfer);
  doc_->setAppearance(s.scene.appearance);
  if (!s.hasUi) {  // a bare scene: its view, and the volume's own defaults for the rest
    if (!s.scene.view.clipPlanes.empty()) statusBar()->showMessage(tr("The scene's clip planes are not shown as a crop box"), 8000);
    restoreCamera(s.scene);
    doc_->undoStack()->clear();
    return;
  }
  doc_->setPresetName(s.preset);
  doc_->setWindowLevel(s.window, s.level);
  doc_->setCropBounds(s.cropBounds, s.cropEnabled);
  doc_->setCrosshair(s.crosshair);
  doc_->setSlabThickness(s.slab);
  slabAction_->setChecked(s.slab > 0.0);
  grid_->setLayoutMode(layoutFromName(s.layout));
  restoreCamera(s.scene);
  doc_->undoStack()->clear();
}

void MainWindow::restoreCamera(const io::Scene& scene) {
  if (const auto& f = scene.cameraFit)  // "fit": fitted to the volume now that it is in
    view3d_->setCamera(render::fitCamera(doc_->volume()->geometry(), f->view, f->zoom, f->azimuth, f->elevation,
                                         f->parallel, f->viewAngle));
  else
    view3d_->setCamera(scene.view.camera);
}

bool MainWindow::saveSessionTo(const QString& path) {
  if (!doc_->hasVolume()) return false;
  try {
    saveSession(path, currentState());
    doc_->undoStack()->setClean();  // nothing unsaved to ask about on quit
    statusBar()->showMessage(tr("Session saved to %1").arg(path), 8000);
    return true;
  } catch (const util::Error& e) {
    onFailed(QString::fromStdString(e.what()));
    return false;
  }
}

void MainWindow::restoreWithVolume(const SessionState& s) {
  const bool sameVolume = doc_->hasVolume() && doc_->source().path == s.scene.volume.path &&
                          doc_->source().series == s.scene.volume.series;
  if (sameVolume) {
    restoreState(s);
    return;
  }
  pendingRestore_ = s;
  restorePending_ = true;
  loader_->openSource(s.scene.volume);
  restorePending_ = false;  // loaded and restored, or failed / cancelled: nothing is pending now
}

void MainWindow::openSession(const QString& path) {
  try {
    restoreWithVolume(loadSession(path));
  } catch (const util::Error& e) {
    onFailed(QString::fromStdString(e.what()));
  }
}

void MainWindow::openScene(const QString& path) {
  try {
    SessionState s;
    s.scene = io::loadScene(path.toStdString());
    s.hasUi = false;
    if (s.scene.volume.format == io::VolumeFormat::Fixture) throw util::Error(path.toStdString(), "volume", "a fixture scene has no volume file to open");
    restoreWithVolume(s);
  } catch (const util::Error& e) {
    onFailed(QString::fromStdString(e.what()));
  }
}

QString MainWindow::askSessionPath() {
  QString path = QFileDialog::getSaveFileName(this, tr("Save session"), QSettings().value("lastFolder").toString(),
                                              tr("Tessera sessions (*.tessera-session)"));
  if (!path.isEmpty() && !path.endsWith(".tessera-session")) path += ".tessera-session";
  return path;
}

bool MainWindow::saveSessionDialog() {
  const QString path = askSessionPath();
  return !path.isEmpty() && saveSessionTo(path);
}

void MainWindow::openSessionDialog() {
  const QString path = QFileDialog::getOpenFileName(this, tr("Open session"), QSettings().value("lastFolder").toString(),
                                                    tr("Tessera sessions (*.tessera-session)"));
  if (!path.isEmpty()) openSession(path);
}

void MainWindow::autosaveNow() {
  if (!dirty_ || !doc_->hasVolume() || autosavePath_.isEmpty()) return;
  QDir().mkpath(QFileInfo(autosavePath_).absolutePath());
  try {
    saveSession(autosavePath_, currentState());
    dirty_ = false;
  } catch (const util::Error& e) {
    statusBar()->showMessage(tr("Autosave failed: %1").arg(QString::fromStdString(e.what())), 8000);
  }
}

void MainWindow::closeEvent(QCloseEvent* event) {
  // Unsaved work - an edit since the load, the last session opened or saved (the undo stack is clean
  // at each) - is offered to be saved first. A test (TESSERA_NO_DIALOGS) has no one to answer.
  if (doc_->hasVolume() && !doc_->undoStack()->isClean() && !qEnvironmentVariableIsSet("TESSERA_NO_DIALOGS")) {
    QMessageBox ask(QMessageBox::Question, tr("Save the session?"),
                    tr("The transfer function, window / level, shading or crop of %1 changed since it was "
                       "opened or last saved.")
                        .arg(doc_->title()),
                    QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, this);
    ask.setInformativeText(tr("Save them as a session before closing?"));
    ask.setDefaultButton(QMessageBox::Save);
    const int answer = ask.exec();
    if (answer == QMessageBox::Cancel) {
      event->ignore();
      return;
    }
    if (answer == QMessageBox::Save && !saveSessionDialog()) {  // not saved: not closed either
      event->ignore();
      return;
    }
  }
  // A normal exit: nothing to restore next time.
  QFile::remove(autosavePath_);
  event->accept();
}

QStringList MainWindow::exportTo(const exporting::ExportRequest& request) {
  if (!doc_->hasVolume()) return {};
  io::Scene scene = currentState().scene;
  const auto volume = doc_->volume();
  const auto bricks = doc_->bricks();  // read here, on this thread: a load may replace them meanwhile
  const exporting::PatientIdentifiers patient = doc_->patientIdentifiers();
  std::vector<std::filesystem::path> written;
  const TaskResult r = runWithProgress(this, tr("Exporting %1").arg(QString::fromStdString(request.path.filename().string())),
                                       [&](const util::Progress& progress) {
                                         written = exporting::exportImages(bricks, volume, scene, request, &patient,
                                                                           progress);
                                       });
  if (!r.ok) {
    if (!r.cancelled) onFailed(r.error);
    return {};
  }
  QStringList files;
  for (const auto& f : written) files << QString::fromStdString(f.string());
  statusBar()->showMessage(files.size() == 1 ? tr("Exported %1").arg(files.front())
                                             : tr("Exported %1 frames: %2 ...").arg(files.size()).arg(files.front()),
                           10000);
  return files;
}

void MainWindow::exportImage() {
  if (!doc_->hasVolume()) return;
  // Images go where images went last, else the user's pictures folder - never beside the scan (a
  // DICOM folder, often on a PACS share or a CD); named after the volume as the title shows it.
  QString folder = QSettings().value("lastExportFolder").toString();
  if (folder.isEmpty()) folder = QStandardPaths::writableLocation(QStandardPaths::PicturesLocation);
  if (folder.isEmpty()) folder = QDir::homePath();
  const QString suggested = folder + "/" + QFileInfo(doc_->displayTitle()).completeBaseName() + ".png";
  ExportDialog dialog(suggested, view3d_->size(), this);
  if (dialog.exec() != QDialog::Accepted) return;
  exporting::ExportRequest request = dialog.request();
  view3d_->background(request.background, request.backgroundTop);  // what the view shows behind the volume
  if (!exportTo(request).isEmpty())
    QSettings().setValue("lastExportFolder", QFileInfo(QString::fromStdString(request.path.string())).absolutePath());
}

void MainWindow::openExportedImage(const QString& path) {
  try {
    const auto restored = exporting::restoreSceneFromImage(path.toStdString());
    if (!restored) throw util::Error(path.toStdString(), "", "the image carries no Tessera scene (was it exported by Tessera?)");
    SessionState s;
    s.scene = restored->scene;
    s.hasUi = false;
    if (restored->volumeResolved && restored->scene.volume.format != io::VolumeFormat::Fixture) {
      restoreWithVolume(s);
    } else if (doc_->hasVolume()) {
      // The image names its volume without a folder (privacy): apply its view to the open one.
      restoreState(s);
      statusBar()->showMessage(tr("Applied the view of %1 to the open volume").arg(QFileInfo(path).fileName()), 10000);
    } else {
      throw util::Error(path.toStdString(), "volume",
                        "the image was rendered from '" + restored->scene.volume.path.filename().string() +
                            "', which is not open: open that volume first, then the image");
    }
  } catch (const util::Error& e) {
    onFailed(QString::fromStdString(e.what()));
  }
}

}  // namespace tessera::gui
