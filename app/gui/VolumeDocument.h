// SPDX-License-Identifier: MIT
#pragma once
// The state every view and panel shares: the loaded volume (with what the loader said about it), the
// transfer function and appearance, window / level, the crosshair, the crop box and the undo stack.
// Views observe it through signals; only the GUI thread touches it. A load replaces the volume in one
// step (setVolume), so a failed load never leaves it half-changed.
#include <QObject>
#include <QString>
#include <QUndoStack>
#include <array>
#include <memory>
#include <vector>

#include <glm/glm.hpp>

#include "app/export/Privacy.h"
#include "app/io/VolumeLoader.h"
#include "core/render/PreparedVolume.h"
#include "core/io/Scene.h"
#include "core/render/RenderSettings.h"
#include "core/transfer/TransferFunction.h"
#include "vtkImageData.h"
#include "vtkMatrix4x4.h"
#include "vtkSmartPointer.h"

namespace tessera::gui {

class VolumeDocument : public QObject {
  Q_OBJECT
 public:
  explicit VolumeDocument(QObject* parent = nullptr);
  ~VolumeDocument() override;

  // -- the volume
  // `bricks`: the volume bricked once for everyone who renders it (the 3D view, export, ...); nullptr
  // when not bricked ahead of time.
  void setVolume(loaders::LoadedVolume loaded, const io::VolumeSource& source, const QString& title,
                 std::shared_ptr<const render::PreparedVolume> bricks = nullptr);
  bool hasVolume() const { return loaded_.volume != nullptr; }
  std::shared_ptr<const volume::Volume> volume() const { return loaded_.volume; }
  const loaders::LoadedVolume& loaded() const { return loaded_; }
  const std::shared_ptr<const render::PreparedVolume>& bricks() const { return bricks_; }
  const io::VolumeSource& source() const { return source_; }
  const QString& title() const { return title_; }
  vtkImageData* image() const { return image_; }
  vtkMatrix4x4* patientMatrix() const { return patientMatrix_; }
  // The volume's box in world (LPS mm): min and max corner of the voxel centres' bounding box.
  void worldBounds(double bounds[6]) const;
  // The scalar at a world point (nearest voxel), or NaN outside the volume.
  double valueAt(const glm::dvec3& world) const;
  // The patient's identifiers as the loader reported them (DICOM name, ID).
  exporting::PatientIdentifiers patientIdentifiers() const;
  // On screen, the export's identifier rule (Privacy.h) holds too, so that a window grab or a
  // --screenshot carries none unless the user shows them (View > Show patient identifiers): the
  // patient line (name and ID; empty while hidden) and the volume's title (file or folder name, its
  // identifiers redacted while hidden).
  void setIdentifiersShown(bool shown);
  bool identifiersShown() const { return identifiersShown_; }
  QString patientLine() const;
  QString displayTitle() const;
  // "CT" (Hounsfield units or a CT series), "MR" (an MR series), or "" when the file does not say.
  QString modality() const;

  // -- classification
  const transfer::TransferFunction& transfer() const { return transfer_; }
  void setTransfer(const transfer::TransferFunction& tf);
  // The transfer function of an edit still under way (a drag): set as setTransfer does, but
  // previewing() is true while its transferChanged is emitted, so views may draw it at interactive
  // quality. The edit's end commits it (editTransfer), which is not a preview.
  void previewTransfer(const transfer::TransferFunction& tf);
  bool previewing() const { return previewing_; }
  const render::Appearance& appearance() const { return appearance_; }
  void setAppearance(const render::Appearance& a);
  const QString& presetName() const { return presetName_; }
  void setPresetName(const QString& name) { presetName_ = name; }
  // Replaces the transfer function as one undoable step named `what` (redo applies it now).
  void editTransfer(const transfer::TransferFunction& before, const transfer::TransferFunction& after,
                    const QString& what);
  // The view settings as undoable steps too (Ctrl+Z undoes the last change, whatever it was): shading
  // and blend; window / level; the crop box. Steps that share a drag (`drag`: a number that a new drag
  // changes, beginDrag) merge into one; drag 0 never merges.
  void editAppearance(const render::Appearance& after, const QString& what);
  void editWindowLevel(double window, double level, const QString& what, int drag = 0);
  void editCrop(const std::array<double, 6>& bounds, bool enabled, const QString& what, int drag = 0);
  static int beginDrag();
  QUndoStack* undoStack() { return &undo_; }

  // -- slice views
  double window() const { return window_; }
  double level() const { return level_; }
  void setWindowLevel(double window, double level);
  const glm::dvec3& crosshair() const { return crosshair_; }
  void setCrosshair(const glm::dvec3& world);
  double slabThickness() const { return slab_; }  // mm; 0: a single slice
  void setSlabThickness(double mm);

  // -- cropping: an axis-aligned box in world (LPS mm) as six clip planes; off: the whole volume
  const std::array<double, 6>& cropBounds() const { return cropBounds_; }
  bool cropEnabled() const { return cropEnabled_; }
  void setCropBounds(const std::array<double, 6>& bounds, bool enabled);
  std::vector<render::ClipPlane> clipPlanes() const;

 signals:
  void identifiersShownChanged();
  void volumeChanged();
  void transferChanged();
  void appearanceChanged();
  void windowLevelChanged();
  void crosshairChanged();
  void slabChanged();
  void cropChanged();

 private:
  loaders::LoadedVolume loaded_;
  std::shared_ptr<const render::PreparedVolume> bricks_;
  io::VolumeSource source_;
  QString title_;
  bool identifiersShown_ = false;
  vtkSmartPointer<vtkImageData> image_;
  vtkSmartPointer<vtkMatrix4x4> patientMatrix_;
  transfer::TransferFunction transfer_;
  bool previewing_ = false;
  render::Appearance appearance_;
  QString presetName_;
  QUndoStack undo_;
  double window_ = 400.0, level_ = 40.0, slab_ = 0.0;
  glm::dvec3 crosshair_{0.0};
  std::array<double, 6> cropBounds_{};
  bool cropEnabled_ = false;
};

}  // namespace tessera::gui
