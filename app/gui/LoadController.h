// SPDX-License-Identifier: MIT
#pragma once
// Loading off the GUI thread: a modal progress dialog with Cancel while a loader runs on a worker
// (QtConcurrent), then `loaded` on the GUI thread, or `failed` with the loader's message (the caller
// keeps its current volume). DICOM folders are scanned first; when they hold more than one series
// that loads, the series chooser asks which (thumbnail, description, images, size). A loaded volume
// is then bricked for the 3D view on the worker too (render::prepareVolume, its own dialog and
// Cancel), so that the mapper's first frame does not brick on the GUI thread.
#include <QObject>
#include <QString>
#include <functional>
#include <memory>

#include "app/io/VolumeLoader.h"
#include "core/io/Scene.h"

class QWidget;

namespace tessera::render {
struct PreparedVolume;
}

namespace tessera::gui {

class LoadController : public QObject {
  Q_OBJECT
 public:
  explicit LoadController(QWidget* parentWindow);

  // Any path loadVolumeFile takes (DICOM folders and files, NRRD, NIfTI, MetaImage).
  void open(const QString& path);
  // What a scene or session names (any format, the DICOM series by UID).
  void openSource(const io::VolumeSource& source);
  void openRaw(const QString& path, const loaders::RawSpec& spec);
  void openStack(const QString& path, const glm::dvec3& spacing);
  bool busy() const { return busy_; }
  // The brick size of the 3D view's mapper, which the prepared bricks must have (default 32).
  void setBrickSize(int size) { brickSize_ = size; }
  // Tests: choose the series without a dialog (index into the scan's loadable series; -1: ask).
  void setSeriesChoiceForTests(int index) { seriesChoice_ = index; }

 signals:
  // `prepared`: the volume bricked for the 3D view (vtkTesseraVolumeMapper::SetPreparedVolume).
  void loaded(const tessera::loaders::LoadedVolume& volume, const tessera::io::VolumeSource& source,
              const QString& title, std::shared_ptr<const tessera::render::PreparedVolume> prepared);
  void failed(const QString& message);

 private:
  using Job = std::function<loaders::LoadedVolume(const loaders::Progress&)>;
  // Runs job on a worker behind a progress dialog; true with `out` filled, false when it failed or
  // was cancelled (`failed` has been emitted for a failure).
  bool run(const QString& label, const Job& job, loaders::LoadedVolume& out);
  // Runs work behind the dialog; true when it succeeded (a failure emits `failed`, Cancel is silent).
  bool runTask(const QString& label, const std::function<void(const std::function<bool(double)>&)>& work);
  void openDicom(const QString& path);
  void finish(loaders::LoadedVolume v, const io::VolumeSource& source);

  QWidget* window_;
  bool busy_ = false;
  int seriesChoice_ = -1;
  int brickSize_ = 32;
};

}  // namespace tessera::gui
