// SPDX-License-Identifier: MIT
#include "app/gui/PresetThumbnails.h"

#include <QCryptographicHash>
#include <QMetaObject>
#include <QtConcurrent/QtConcurrentRun>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <type_traits>

#include "app/gui/TfPhantom.h"
#include "core/render/CameraFit.h"
#include "core/render/Raycaster.h"
#include "core/util/Error.h"

namespace tessera::gui {

// One volume as the jobs see it: the downsampled copy, bricked once, is made by the first job that asks;
// every thumbnail of the volume renders from those bricks.
struct PresetThumbnails::Source {
  quint64 serial = 0;
  bool phantom = false;
  std::weak_ptr<const volume::Volume> identity;  // what setVolume was given
  std::shared_ptr<const volume::Volume> original;
  std::once_flag once;
  std::shared_ptr<const render::PreparedVolume> bricks;

  std::shared_ptr<const render::PreparedVolume> get() {
    std::call_once(once, [this] {
      bricks = prepare(phantom ? tfPhantom() : downsample(original));
      original.reset();  // the caller keeps the full volume alive as long as it needs it
    });
    return bricks;
  }
};

namespace {

constexpr int kMaxCached = 256;
constexpr std::size_t kRecentVolumes = 4;

}  // namespace

PresetThumbnails::PresetThumbnails(QObject* parent)
    : QObject(parent),
      currentSerial_(std::make_shared<std::atomic<quint64>>(0)),
      stopping_(std::make_shared<std::atomic<bool>>(false)) {
  pool_.setMaxThreadCount(1);
  setVolume(nullptr);
}

PresetThumbnails::~PresetThumbnails() {
  *stopping_ = true;
  pool_.clear();
  pool_.waitForDone();
}

void PresetThumbnails::setVolume(std::shared_ptr<const volume::Volume> volume) {
  const bool phantom = volume == nullptr;
  auto same = [&](const std::shared_ptr<Source>& s) {
    return s->phantom == phantom && s->identity.lock() == volume;
  };
  if (source_ && same(source_)) return;
  for (const auto& s : recent_)
    if (same(s)) {
      source_ = s;
      *currentSerial_ = s->serial;
      return;
    }
  auto s = std::make_shared<Source>();
  s->serial = nextSerial_++;
  s->phantom = phantom;
  s->identity = volume;
  s->original = std::move(volume);
  source_ = s;
  *currentSerial_ = s->serial;
  recent_.push_front(s);
  if (recent_.size() > kRecentVolumes) {
    const QString stale = QString::number(recent_.back()->serial) + QLatin1Char('/');
    for (auto it = cache_.begin(); it != cache_.end();)
      it = it.key().startsWith(stale) ? cache_.erase(it) : ++it;
    recent_.pop_back();
  }
}

void PresetThumbnails::setSize(int pixels) {
  size_ = std::clamp(pixels, 16, 512);
}

QString PresetThumbnails::keyOf(const Preset& preset) {
  QByteArray text;
  try {
    text = PresetLibrary::serialise(preset);
  } catch (const util::Error&) {
    text = preset.name.toUtf8();
  }
  return QString::fromLatin1(QCryptographicHash::hash(text, QCryptographicHash::Sha1).toHex());
}

QString PresetThumbnails::cacheKey(const QString& presetKey) const {
  return QString::number(source_->serial) + QLatin1Char('/') + QString::number(size_) + QLatin1Char('/') +
         presetKey;
}

QImage PresetThumbnails::thumbnail(const Preset& preset) {
  const QString presetKey = keyOf(preset), key = cacheKey(presetKey);
  const auto cached = cache_.constFind(key);
  if (cached != cache_.constEnd()) return *cached;
  if (pending_.contains(key)) return {};
  pending_.insert(key);
  const std::shared_ptr<Source> source = source_;
  const auto current = currentSerial_;
  const auto stopping = stopping_;
  const int size = size_;
  QtConcurrent::run(&pool_, [this, source, current, stopping, preset, size, presetKey, key] {
    QImage image;
    // A job for a volume that is no longer shown is dropped (and asked for again if it comes back).
    if (!*stopping && *current == source->serial) {
      try {
        image = render(*source->get(), preset, size, stopping.get());
      } catch (const std::exception&) {
        image = QImage();  // an invalid preset or a failed downsample: no thumbnail
      }
    }
    if (*stopping) return;
    const quint64 serial = *current == source->serial ? source->serial : 0;
    QMetaObject::invokeMethod(
        this, [this, serial, presetKey, key, image] { finished(serial, presetKey, key, image); },
        Qt::QueuedConnection);
  });
  return {};
}

void PresetThumbnails::finished(quint64 serial, const QString& presetKey, const QString& key,
                                const QImage& image) {
  pending_.remove(key);
  if (serial == 0) return;  // dropped: not cached, so it is rendered when asked for again
  if (cache_.size() >= kMaxCached) cache_.clear();
  cache_.insert(key, image);  // a null image marks a preset that cannot be rendered: not retried
  if (serial == source_->serial && !image.isNull()) emit thumbnailReady(presetKey, image);
}

void PresetThumbnails::waitForDone() {
  pool_.waitForDone();
}

std::shared_ptr<const render::PreparedVolume> PresetThumbnails::prepare(std::shared_ptr<const volume::Volume> volume) {
  return render::prepareVolume(std::move(volume), render::EngineOptions().brickSize, 1);
}

QImage PresetThumbnails::render(const render::PreparedVolume& bricks, const Preset& preset, int size,
                                const std::atomic<bool>* cancel) {
  render::EngineOptions options;
  options.threads = 1;
  options.brickSize = bricks.brickSize;
  render::Raycaster raycaster(options);
  // Not owned: the caller keeps the bricks alive for this synchronous call.
  raycaster.setVolume(std::shared_ptr<const render::PreparedVolume>(&bricks, [](const render::PreparedVolume*) {}));
  raycaster.setTransferFunction(preset.transfer);
  const volume::Volume& volume = *bricks.volume;

  render::Appearance appearance;
  if (preset.shading)
    appearance.shading = *preset.shading;
  else
    appearance.shading.enabled = true;
  appearance.blend = preset.blend.value_or(render::BlendMode::Composite);
  const glm::dvec3 sp = volume.geometry().spacing;
  appearance.sampleDistance = 0.7 * std::min({sp.x, sp.y, sp.z});
  render::View view;
  view.width = view.height = size;
  view.camera = render::fitCamera(volume.geometry(), "anterior", 1.4, 0.0, 0.0, false, 30.0);
  const render::Image frame =
      raycaster.render(appearance, view, [cancel] { return cancel && cancel->load(); });
  if (raycaster.lastStats().aborted) return {};

  // Premultiplied colour over a dark background, which suits volume renderings in any theme.
  constexpr float kBackground[3] = {0.09f, 0.09f, 0.1f};
  QImage image(size, size, QImage::Format_RGB32);
  for (int y = 0; y < size; ++y) {
    auto* row = reinterpret_cast<QRgb*>(image.scanLine(y));
    for (int x = 0; x < size; ++x) {
      const float* px = frame.pixel(x, y);
      int c[3];
      for (int k = 0; k < 3; ++k)
        c[k] = int(std::lround(255.0f * std::clamp(px[k] + (1.0f - px[3]) * kBackground[k], 0.0f, 1.0f)));
      row[x] = qRgb(c[0], c[1], c[2]);
    }
  }
  return image;
}

std::shared_ptr<const volume::Volume> PresetThumbnails::downsample(
    std::shared_ptr<const volume::Volume> volume, int targetVoxels) {
  const volume::Geometry& g = volume->geometry();
  const glm::dvec3 extent = g.spacing * glm::dvec3(g.dims);
  // One target spacing for all axes (thick CT slices keep their slices), whole voxels per block.
  const double target = std::max({extent.x, extent.y, extent.z}) / targetVoxels;
  glm::ivec3 f;
  for (int a = 0; a < 3; ++a)
    f[a] = std::clamp(int(std::lround(target / g.spacing[a])), 1, std::max(1, g.dims[a]));
  if (f == glm::ivec3(1)) return volume;

  volume::Geometry out = g;
  out.dims = (g.dims + f - 1) / f;
  out.spacing = g.spacing * glm::dvec3(f);
  // Each output voxel sits at the centre of its block of input voxels.
  out.origin = g.indexToWorld(0.5 * glm::dvec3(f - 1));
  auto small = std::make_shared<volume::Volume>(volume->type(), out, volume::Volume::Uninitialized{});
  volume::dispatchVoxelType(volume->type(), [&](auto zero) {
    using T = decltype(zero);
    const T* in = volume->data<T>();
    T* dst = small->data<T>();
    std::vector<double> sum(std::size_t(out.dims.x));
    std::vector<int> n(std::size_t(out.dims.x));
    for (int k = 0; k < out.dims.z; ++k)
      for (int j = 0; j < out.dims.y; ++j) {
        std::fill(sum.begin(), sum.end(), 0.0);
        std::fill(n.begin(), n.end(), 0);
        for (int kk = k * f.z; kk < std::min(g.dims.z, (k + 1) * f.z); ++kk)
          for (int jj = j * f.y; jj < std::min(g.dims.y, (j + 1) * f.y); ++jj) {
            const T* row = in + volume->linearIndex(0, jj, kk);
            for (int i = 0; i < g.dims.x; ++i) {
              const double v = double(row[i]);
              if (!std::isfinite(v)) continue;
              sum[std::size_t(i / f.x)] += v;
              ++n[std::size_t(i / f.x)];
            }
          }
        T* o = dst + small->linearIndex(0, j, k);
        for (int i = 0; i < out.dims.x; ++i) {
          const double mean = n[std::size_t(i)] ? sum[std::size_t(i)] / n[std::size_t(i)] : 0.0;
          if constexpr (std::is_floating_point_v<T>)
            o[i] = T(mean);
          else
            o[i] = T(std::lround(mean));
        }
      }
  });
  small->updateRange();
  return small;
}

}  // namespace tessera::gui
