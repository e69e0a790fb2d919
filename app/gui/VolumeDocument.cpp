// SPDX-License-Identifier: MIT
// VolumeDocument: the shared state and its signals; transfer-function edits as QUndoCommands.
#include "app/gui/VolumeDocument.h"

#include <QUndoCommand>
#include <cmath>
#include <functional>
#include <limits>

#include "plugins/RenderingTessera/TesseraVtkBridge.h"
#include "vtkImageData.h"
#include "vtkMatrix4x4.h"

namespace tessera::gui {
namespace {

class TransferEdit : public QUndoCommand {
 public:
  TransferEdit(VolumeDocument* doc, transfer::TransferFunction before, transfer::TransferFunction after,
               const QString& what)
      : QUndoCommand(what), doc_(doc), before_(std::move(before)), after_(std::move(after)) {}
  void undo() override { doc_->setTransfer(before_); }
  void redo() override { doc_->setTransfer(after_); }

 private:
  VolumeDocument* doc_;
  transfer::TransferFunction before_, after_;
};

// One view setting replaced: apply(before) / apply(after). Consecutive steps of the same kind and the
// same drag merge (QUndoStack asks mergeWith for equal ids).
template <typename T>
class SettingEdit : public QUndoCommand {
 public:
  SettingEdit(std::function<void(const T&)> apply, T before, T after, const QString& what, int kind, int drag)
      : QUndoCommand(what), apply_(std::move(apply)), before_(std::move(before)), after_(std::move(after)),
        kind_(kind), drag_(drag) {}
  void undo() override { apply_(before_); }
  void redo() override { apply_(after_); }
  int id() const override { return drag_ == 0 ? -1 : kind_; }
  bool mergeWith(const QUndoCommand* other) override {
    const auto* o = dynamic_cast<const SettingEdit*>(other);
    if (!o || o->kind_ != kind_ || o->drag_ != drag_) return false;
    after_ = o->after_;
    return true;
  }

 private:
  std::function<void(const T&)> apply_;
  T before_, after_;
  int kind_, drag_;
};

enum SettingKind { kAppearanceEdit = 1, kWindowLevelEdit, kCropEdit };

struct WindowLevel {
  double window, level;
};
struct Crop {
  std::array<double, 6> bounds;
  bool enabled;
};

}  // namespace

int VolumeDocument::beginDrag() {
  static int drags = 0;
  return ++drags;
}

void VolumeDocument::editAppearance(const render::Appearance& after, const QString& what) {
  undo_.push(new SettingEdit<render::Appearance>([this](const render::Appearance& a) { setAppearance(a); },
                                                  appearance_, after, what, kAppearanceEdit, 0));
}

void VolumeDocument::editWindowLevel(double window, double level, const QString& what, int drag) {
  undo_.push(new SettingEdit<WindowLevel>([this](const WindowLevel& w) { setWindowLevel(w.window, w.level); },
                                          {window_, level_}, {window, level}, what, kWindowLevelEdit, drag));
}

void VolumeDocument::editCrop(const std::array<double, 6>& bounds, bool enabled, const QString& what, int drag) {
  undo_.push(new SettingEdit<Crop>([this](const Crop& c) { setCropBounds(c.bounds, c.enabled); },
                                   {cropBounds_, cropEnabled_}, {bounds, enabled}, what, kCropEdit, drag));
}

VolumeDocument::VolumeDocument(QObject* parent) : QObject(parent) {
  appearance_.shading.enabled = true;
  appearance_.sampleDistance = 0.5;
  appearance_.jitter = true;  // fine noise rather than wood-grain rings (a session says otherwise when restored)
}

VolumeDocument::~VolumeDocument() = default;

void VolumeDocument::setVolume(loaders::LoadedVolume loaded, const io::VolumeSource& source, const QString& title,
                               std::shared_ptr<const render::PreparedVolume> bricks) {
  vtkSmartPointer<vtkImageData> image = plugin::imageFromVolume(loaded.volume, false);
  vtkSmartPointer<vtkMatrix4x4> matrix = plugin::patientMatrix(loaded.volume->geometry());
  loaded_ = std::move(loaded);
  bricks_ = std::move(bricks);
  source_ = source;
  title_ = title;
  image_ = image;
  patientMatrix_ = matrix;
  cropEnabled_ = false;
  worldBounds(cropBounds_.data());
  crosshair_ = loaded_.volume->geometry().centre();
  // The window the file suggests, else one that spans the data.
  if (!loaded_.windows.empty()) {
    window_ = loaded_.windows.front().width;
    level_ = loaded_.windows.front().centre;
  } else {
    window_ = std::max(1e-6, loaded_.volume->maxValue() - loaded_.volume->minValue());
    level_ = 0.5 * (loaded_.volume->maxValue() + loaded_.volume->minValue());
  }
  // Sample at half the smallest voxel edge: fine enough for thin bone, and what VTK's mappers do.
  const glm::dvec3 s = loaded_.volume->geometry().spacing;
  appearance_.sampleDistance = 0.5 * std::min({s.x, s.y, s.z});
  appearance_.opacityUnitDistance = std::min({s.x, s.y, s.z});
  emit volumeChanged();
  emit appearanceChanged();
  emit windowLevelChanged();
  emit crosshairChanged();
  emit cropChanged();
}

void VolumeDocument::worldBounds(double b[6]) const {
  b[0] = b[2] = b[4] = std::numeric_limits<double>::max();
  b[1] = b[3] = b[5] = -std::numeric_limits<double>::max();
  if (!hasVolume()) return;
  const volume::Geometry& g = loaded_.volume->geometry();
  for (int corner = 0; corner < 8; ++corner) {
    const glm::dvec3 ijk((corner & 1) ? g.dims.x - 1 : 0, (corner & 2) ? g.dims.y - 1 : 0, (corner & 4) ? g.dims.z - 1 : 0);
    const glm::dvec3 w = g.indexToWorld(ijk);
    for (int a = 0; a < 3; ++a) {
      b[2 * a] = std::min(b[2 * a], w[a]);
      b[2 * a + 1] = std::max(b[2 * a + 1], w[a]);
    }
  }
}

double VolumeDocument::valueAt(const glm::dvec3& world) const {
  if (!hasVolume()) return std::numeric_limits<double>::quiet_NaN();
  const volume::Volume& v = *loaded_.volume;
  const glm::dvec3 ijk = v.geometry().worldToIndex(world);
  const glm::ivec3 n(std::lround(ijk.x), std::lround(ijk.y), std::lround(ijk.z));
  for (int a = 0; a < 3; ++a)
    if (n[a] < 0 || n[a] >= v.dims()[a]) return std::numeric_limits<double>::quiet_NaN();
  return v.value(n.x, n.y, n.z);
}

exporting::PatientIdentifiers VolumeDocument::patientIdentifiers() const {
  exporting::PatientIdentifiers p;
  for (const auto& [key, value] : loaded_.details) {
    if (key == "Patient") p.name = value;
    if (key == "Patient ID") p.id = value;
    if (key == "Birth date") p.birthDate = value;
  }
  return p;
}

void VolumeDocument::setIdentifiersShown(bool shown) {
  if (shown == identifiersShown_) return;
  identifiersShown_ = shown;
  emit identifiersShownChanged();
}

QString VolumeDocument::patientLine() const {
  if (!identifiersShown_) return {};
  const exporting::PatientIdentifiers p = patientIdentifiers();
  QStringList parts;
  for (const std::string& part : {p.name, p.id})
    if (!part.empty()) parts << QString::fromStdString(part);
  return parts.join("  ");
}

QString VolumeDocument::modality() const {
  for (const auto& [key, value] : loaded_.details)
    if (key == "Modality" && (value == "CT" || value == "MR")) return QString::fromStdString(value);
  return loaded_.units == "HU" ? QStringLiteral("CT") : QString();
}

QString VolumeDocument::displayTitle() const {
  if (identifiersShown_) return title_;
  const exporting::PatientIdentifiers p = patientIdentifiers();
  return QString::fromStdString(exporting::redactIdentifiers(title_.toStdString(), &p));
}

void VolumeDocument::setTransfer(const transfer::TransferFunction& tf) {
  transfer_ = tf;
  emit transferChanged();
}

void VolumeDocument::previewTransfer(const transfer::TransferFunction& tf) {
  previewing_ = true;
  setTransfer(tf);
  previewing_ = false;
}

void VolumeDocument::setAppearance(const render::Appearance& a) {
  appearance_ = a;
  emit appearanceChanged();
}

void VolumeDocument::editTransfer(const transfer::TransferFunction& before, const transfer::TransferFunction& after,
                                  const QString& what) {
  undo_.push(new TransferEdit(this, before, after, what));
}

void VolumeDocument::setWindowLevel(double window, double level) {
  window_ = std::max(1e-6, window);
  level_ = level;
  emit windowLevelChanged();
}

void VolumeDocument::setCrosshair(const glm::dvec3& world) {
  crosshair_ = world;
  emit crosshairChanged();
}

void VolumeDocument::setSlabThickness(double mm) {
  slab_ = std::max(0.0, mm);
  emit slabChanged();
}

void VolumeDocument::setCropBounds(const std::array<double, 6>& bounds, bool enabled) {
  cropBounds_ = bounds;
  cropEnabled_ = enabled;
  emit cropChanged();
}

std::vector<render::ClipPlane> VolumeDocument::clipPlanes() const {
  if (!cropEnabled_) return {};
  std::vector<render::ClipPlane> planes;
  for (int a = 0; a < 3; ++a) {
    glm::dvec3 n(0.0);
    n[a] = 1.0;
    glm::dvec3 lo(0.0), hi(0.0);
    lo[a] = cropBounds_[2 * a];
    hi[a] = cropBounds_[2 * a + 1];
    planes.push_back({lo, n});
    planes.push_back({hi, -n});
  }
  return planes;
}

}  // namespace tessera::gui
