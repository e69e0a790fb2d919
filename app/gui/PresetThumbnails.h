// SPDX-License-Identifier: MIT
#pragma once
// tessera::gui::PresetThumbnails - small renderings of presets, made by the engine (render::Raycaster)
// off the GUI thread, for the editor's preset list.
//
// Thumbnails show the current volume, downsampled (box filter) to about 80 voxels along its longest
// world extent, or the built-in phantom (TfPhantom.h) while no volume is set, from the anterior view,
// over a dark background, at size() x size() pixels (96: crisp as a 48-point icon at 2x DPI). Jobs run
// one at a time on a private one-thread pool with a one-thread raycaster, so they never compete with
// the main view for more than one core; a job for a volume that is no longer current is dropped. The
// downsampled copy is made once per volume, by the first job that needs it.
// The cache is keyed by (volume, preset content): a preset edited and saved again gets a new
// thumbnail, switching back to a recent volume reuses its thumbnails.
#include <QHash>
#include <QImage>
#include <QObject>
#include <QSet>
#include <QThreadPool>

#include <atomic>
#include <deque>
#include <memory>

#include "app/gui/PresetLibrary.h"
#include "core/render/PreparedVolume.h"
#include "core/volume/Volume.h"

namespace tessera::gui {

class PresetThumbnails : public QObject {
  Q_OBJECT
 public:
  explicit PresetThumbnails(QObject* parent = nullptr);
  ~PresetThumbnails() override;  // waits for the job in progress (one small render)

  // nullptr: the built-in phantom.
  void setVolume(std::shared_ptr<const volume::Volume> volume);
  void setSize(int pixels);
  int size() const { return size_; }

  // The cached thumbnail, or a null image after queueing its rendering (thumbnailReady follows).
  QImage thumbnail(const Preset& preset);
  // Identifies a preset's content (name, transfer function, shading, blend mode).
  static QString keyOf(const Preset& preset);
  // Blocks until every queued job is done (tests).
  void waitForDone();

  // The rendering itself, synchronous, from bricks made once per volume (prepare): usable from any thread.
  static std::shared_ptr<const render::PreparedVolume> prepare(std::shared_ptr<const volume::Volume> volume);
  static QImage render(const render::PreparedVolume& bricks, const Preset& preset, int size,
                       const std::atomic<bool>* cancel = nullptr);
  // The box-filtered copy thumbnails are rendered from (the volume itself when it is already small).
  static std::shared_ptr<const volume::Volume> downsample(std::shared_ptr<const volume::Volume> volume,
                                                          int targetVoxels = 80);

 signals:
  // key is keyOf(preset) of the thumbnail's preset, for the current volume.
  void thumbnailReady(const QString& key, const QImage& image);

 private:
  struct Source;
  QString cacheKey(const QString& presetKey) const;
  void finished(quint64 serial, const QString& presetKey, const QString& cacheKey, const QImage& image);

  QThreadPool pool_;
  std::shared_ptr<Source> source_;
  std::deque<std::shared_ptr<Source>> recent_;  // sources of recent volumes, to reuse their cache
  std::shared_ptr<std::atomic<quint64>> currentSerial_;
  std::shared_ptr<std::atomic<bool>> stopping_;
  quint64 nextSerial_ = 1;
  int size_ = 96;
  QHash<QString, QImage> cache_;
  QSet<QString> pending_;
};

}  // namespace tessera::gui
