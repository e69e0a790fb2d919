// SPDX-License-Identifier: MIT
// LoadController: worker thread + progress dialog + DICOM series choice.
#include "app/gui/LoadController.h"

#include <QDir>
#include <QFileInfo>

#include "app/gui/BackgroundTask.h"
#include "app/gui/SeriesDialog.h"
#include "plugins/RenderingTessera/TesseraVtkBridge.h"
#include "app/io/Dicom.h"
#include "core/render/PreparedVolume.h"
#include "core/util/Error.h"

namespace tessera::gui {
namespace fs = std::filesystem;

namespace {

// What the window calls a volume: the DICOM series description when there is one, else the name.
QString titleFor(const loaders::LoadedVolume& v, const fs::path& path) {
  for (const auto& [key, value] : v.details)
    if (key == "Series" && !value.empty()) return QString::fromStdString(value);
  return QString::fromStdString(path.filename().string());
}

fs::path normalised(const fs::path& p) { return fs::absolute(p).lexically_normal(); }


}  // namespace

LoadController::LoadController(QWidget* parentWindow) : QObject(parentWindow), window_(parentWindow) {}

bool LoadController::runTask(const QString& label, const std::function<void(const util::Progress&)>& work) {
  busy_ = true;
  const TaskResult r = runWithProgress(window_, label, work);
  busy_ = false;
  if (!r.ok && !r.cancelled) emit failed(r.error);
  return r.ok;
}

bool LoadController::run(const QString& label, const Job& job, loaders::LoadedVolume& out) {
  loaders::LoadedVolume result;
  if (!runTask(label, [&](const util::Progress& progress) { result = job(progress); })) return false;
  out = std::move(result);
  return true;
}

void LoadController::finish(loaders::LoadedVolume v, const io::VolumeSource& source) {
  const QString title = titleFor(v, source.path);
  loaders::showSingleSliceAsSlab(v);  // one slice: a slab of its thickness, never a black 3D view
  std::shared_ptr<const render::PreparedVolume> prepared;
  if (!runTask(tr("Preparing %1 for 3D").arg(title), [&](const util::Progress& progress) {
        prepared = render::prepareVolume(plugin::unplacedVolume(v.volume), brickSize_, 0, progress);
      }))
    return;  // cancelled or failed: the current volume stays
  emit loaded(v, source, title, prepared);
}

void LoadController::open(const QString& path) {
  if (busy_) return;
  // DICOM (a folder, a DICOMDIR, any file with the preamble) goes through the series chooser.
  if (io::detectFormat(path.toStdString()) == io::VolumeFormat::Dicom) {
    openDicom(path);
    return;
  }
  const fs::path p = path.toStdString();
  loaders::LoadedVolume v;
  if (!run(tr("Loading %1").arg(QFileInfo(path).fileName()), [p](const loaders::Progress& pr) {
        return loaders::loadVolumeFile(p, pr);
      }, v))
    return;
  io::VolumeSource source;
  source.path = normalised(p);
  source.format = v.kind;
  finish(std::move(v), source);
}

void LoadController::openDicom(const QString& path) {
  const fs::path p = path.toStdString();
  // Phase 1: the scan (fast: headers only).
  auto scan = std::make_shared<loaders::DicomScan>();
  loaders::LoadedVolume unused;
  if (!run(tr("Scanning %1").arg(QFileInfo(path).fileName()), [p, scan](const loaders::Progress& pr) {
        *scan = loaders::scanDicom(p, pr);
        return loaders::LoadedVolume{};
      }, unused))
    return;
  std::vector<int> loadable;
  for (std::size_t i = 0; i < scan->series.size(); ++i)
    if (scan->series[i].notLoadable.empty()) loadable.push_back(int(i));
  if (loadable.empty()) {
    // The loader's own message, which lists why each series and file was refused.
    try {
      loaders::readDicom(p);
    } catch (const util::Error& e) {
      emit failed(QString::fromStdString(e.what()));
    }
    return;
  }
  int chosen = loaders::defaultSeries(*scan);
  if (loadable.size() > 1) {
    if (seriesChoice_ >= 0) {
      chosen = loadable[std::size_t(std::min<int>(seriesChoice_, int(loadable.size()) - 1))];
    } else {
      SeriesDialog dialog(*scan, chosen, window_);
      if (dialog.exec() != QDialog::Accepted) return;
      chosen = dialog.chosen();
    }
  }
  const loaders::DicomSeries series = scan->series[std::size_t(chosen)];
  loaders::LoadedVolume v;
  if (!run(tr("Loading %1").arg(QString::fromStdString(series.label)), [series](const loaders::Progress& pr) {
        return loaders::loadedFromDicom(loaders::readDicomSeries(series, pr));
      }, v))
    return;
  io::VolumeSource source;
  source.path = normalised(p);
  source.format = io::VolumeFormat::Dicom;
  source.series = series.uid;
  finish(std::move(v), source);
}

void LoadController::openSource(const io::VolumeSource& source) {
  if (busy_) return;
  loaders::LoadedVolume v;
  if (!run(tr("Loading %1").arg(QString::fromStdString(source.path.filename().string())),
           [source](const loaders::Progress& pr) { return loaders::readVolumeSource(source, pr); }, v))
    return;
  finish(std::move(v), source);
}

void LoadController::openRaw(const QString& path, const loaders::RawSpec& spec) {
  io::VolumeSource source;
  source.path = normalised(path.toStdString());
  source.format = io::VolumeFormat::Raw;
  source.dims = spec.dims;
  source.rawType = loaders::rawTypeInfo(spec.type, path.toStdString()).sceneName;
  source.bigEndian = spec.bigEndian;
  source.headerOffset = spec.headerOffset;
  source.spacing = spec.spacing;
  source.origin = spec.origin;
  openSource(source);
}

void LoadController::openStack(const QString& path, const glm::dvec3& spacing) {
  io::VolumeSource source;
  source.path = normalised(path.toStdString());
  source.format = io::VolumeFormat::Stack;
  source.spacing = spacing;
  openSource(source);
}

}  // namespace tessera::gui
