// SPDX-License-Identifier: MIT
#pragma once
// The 3D view: our mapper (vtkTesseraVolumeMapper) in VTK's Qt widget. Trackball rotation (left),
// pan (middle or shift-left), zoom (right or wheel). While the mouse moves the interactor asks for
// 15 frames a second and the mapper subsamples the image to keep that rate; when it stops, a full
// frame follows. Standard patient views, parallel / perspective, an orientation cube (L/R, A/P, S/I),
// a crop box (six world-space clip planes) and an overlay with the patient line and the frame time.
#include <QElapsedTimer>
#include <QTimer>
#include <QVTKOpenGLNativeWidget.h>

#include <array>
#include <deque>
#include <optional>
#include <string>

#include "core/volume/Geometry.h"
#include "vtkNew.h"
#include "vtkSmartPointer.h"

class vtkBoxWidget2;
class vtkCornerAnnotation;
class vtkGenericOpenGLRenderWindow;
class vtkOrientationMarkerWidget;
class vtkRenderer;
class vtkTesseraVolumeMapper;
class vtkVolume;
class vtkVolumeProperty;

namespace tessera::render {
struct Camera;
}

namespace tessera::gui {

class VolumeDocument;

// One frame as it reached the screen: the whole window's render and, of it, the raycast; frames shown
// per second over the last second (0 when fewer than 3 frames came in it: a still frame has no rate).
struct FrameTiming {
  double windowMs = 0.0, raycastMs = 0.0, framesPerSecond = 0.0;
  int subsampling = 1;
};

class View3D : public QVTKOpenGLNativeWidget {
  Q_OBJECT
 public:
  explicit View3D(VolumeDocument* doc, QWidget* parent = nullptr);
  ~View3D() override;

  // "anterior", "posterior", "left", "right", "superior", "inferior" (core/render/CameraFit.h).
  // "anterior", or face on for a thin slab (a single slice): the standard view a volume opens with.
  static std::string firstView(const volume::Geometry& geometry);
  void standardView(const std::string& name);
  void resetView();
  void setParallel(bool parallel);
  bool parallel() const;
  void setCropBoxVisible(bool visible);
  bool cropBoxVisible() const;
  // The camera as the engine's (for sessions and exports) and back.
  render::Camera camera() const;
  void setCamera(const render::Camera& c);
  void setAnnotationVisible(bool visible);
  // Renders now (a pending request included). Changes request a render instead (requestRender):
  // every request made before control returns to the event loop is served by one frame, so a load
  // or a preset that changes volume, transfer function, crop and camera renders once, with the new
  // camera (F3D's RequestRender).
  void renderNow();
  void requestRender();
  // A frame at the interactive quality (a transfer-function drag: the mapper subsamples to the
  // interactive rate), requested and coalesced as requestRender; when no further request has come for
  // kRefineAfterMs, a full-quality frame follows. A full request made beside it wins.
  void requestInteractiveRender();
  static constexpr int kRefineAfterMs = 300;
  // Frames rendered, for tests: each load, preset or edit should add one; of them, at the
  // interactive quality.
  int framesRendered() const { return frames_; }
  int interactiveFramesRendered() const { return interactiveFrames_; }
  // One frame at the interactive rate (what a mouse drag renders): the mapper subsamples to fit it.
  void renderInteractiveFrame();

  vtkTesseraVolumeMapper* mapper() const { return mapper_; }
  // The text of an overlay corner (vtkCornerAnnotation::UpperLeft, ...), for tests.
  QString cornerText(int corner) const;
  // The background behind the volume: the bottom colour, and the top one when it is a gradient.
  void background(std::array<double, 3>& bottom, std::optional<std::array<double, 3>>& top) const;
  vtkRenderer* renderer() const { return renderer_; }

 signals:
  void frameRendered(const tessera::gui::FrameTiming& timing);

 protected:
  // A render skipped while the view was hidden (another layout, a maximised slice view) is made when
  // it shows again, so it never shows a frame older than the document.
  void showEvent(QShowEvent* event) override;

 private:
  void onVolumeChanged();
  void onTransferChanged();
  void onCropChanged();
  void updateCorners();  // patient line and title, as VolumeDocument shows them
  void cropFromWidget();

  VolumeDocument* doc_;
  QTimer renderRequest_;  // single shot, 0 ms: the next turn of the event loop
  QTimer refine_;         // single shot: the full-quality frame after interactive ones
  bool fullRequested_ = false;  // with renderRequest_ active: a full-quality frame is asked for
  int frames_ = 0, interactiveFrames_ = 0;
  vtkNew<vtkGenericOpenGLRenderWindow> window_;
  vtkNew<vtkRenderer> renderer_;
  vtkNew<vtkTesseraVolumeMapper> mapper_;
  vtkNew<vtkVolume> volume_;
  vtkNew<vtkVolumeProperty> property_;
  vtkNew<vtkBoxWidget2> box_;
  vtkNew<vtkOrientationMarkerWidget> marker_;
  vtkNew<vtkCornerAnnotation> annotation_;
  bool hasVolume_ = false;
  bool stale_ = false;  // a render was skipped while hidden
  int cropDrag_ = 0;  // VolumeDocument::beginDrag of the crop-box drag under way
  QElapsedTimer frameClock_, sinceStart_;
  std::deque<qint64> shown_;  // when the frames of the last second ended (ms since sinceStart_)
};

}  // namespace tessera::gui
