// SPDX-License-Identifier: MIT
#pragma once
// An axial, coronal or sagittal view of the volume: VTK's reslice mapper cuts the volume in patient
// space (so oblique scans show true patient planes), in radiological convention (axial from the feet,
// coronal from the front: the patient's left on the screen's right; sagittal from the left, anterior to
// the left). Left drag: window / level; left click: move the crosshair (all views follow); wheel or
// Page Up / Down: next slice; right drag: zoom; middle drag: pan. Orientation letters at the edges come
// from the camera's axes in patient coordinates. Optional distance ruler (mm) and thick-slab MIP.
#include <QVTKOpenGLNativeWidget.h>

#include <glm/glm.hpp>

#include "vtkNew.h"
#include "vtkSmartPointer.h"

class vtkActor;
class vtkCornerAnnotation;
class vtkDistanceWidget;
class vtkGenericOpenGLRenderWindow;
class vtkImageResliceMapper;
class vtkImageSlice;
class vtkLineSource;
class vtkRenderer;
class vtkTextActor;

namespace tessera::gui {

class VolumeDocument;

enum class SliceOrientation { Axial, Coronal, Sagittal };

class SliceView : public QVTKOpenGLNativeWidget {
  Q_OBJECT
 public:
  SliceView(VolumeDocument* doc, SliceOrientation orientation, QWidget* parent = nullptr);
  ~SliceView() override;

  SliceOrientation orientation() const { return orientation_; }
  // The unit normal of the slice plane, pointing away from the camera, in LPS.
  glm::dvec3 normal() const;
  void scroll(int slices);
  void setRulerEnabled(bool on);
  bool rulerEnabled() const;
  // The distance the ruler measures, in mm (0 when none is drawn).
  double rulerLength() const;
  void resetZoom();
  // Edge letters (left, right, top, bottom), e.g. "R", "L", "A", "P" for axial.
  QStringList orientationLetters() const;
  // World point under a widget position (on the current slice plane).
  glm::dvec3 worldAt(int x, int y) const;
  void renderNow();
  vtkRenderer* renderer() const { return renderer_; }
  // The text of an overlay corner (vtkCornerAnnotation::UpperLeft, ...), for tests.
  QString cornerText(int corner) const;

  // Called by the interactor style; dx, dy: pixels from where the drag began.
  void beginWindowLevel();
  void windowLevelDrag(int dx, int dy);
  void clickAt(int x, int y);
  void hoverAt(int x, int y);
  // A double-click on the view (ViewGrid maximises it): the click that began it puts the crosshair
  // back where it was, so maximising a view never moves the crosshair. A left press forgets the last
  // click (a double-click's first press may become a drag instead), so only that click is taken back.
  void takeBackClick();
  void forgetClick() { clickPending_ = false; }

 protected:
  // Refit on a resize (a layout change, maximise, the window): the image keeps the user's zoom
  // relative to the fit, so a narrower view never cuts the slice off.
  void resizeEvent(QResizeEvent* event) override;
  // A view hidden while the slice, crosshair or W/L changed (another layout, a maximised view, a
  // session restored) renders when it shows again rather than showing its last frame.
  void showEvent(QShowEvent* event) override;

 signals:
  void hovered(const glm::dvec3& world, double value);

 private:
  void onVolumeChanged();
  void onCrosshairChanged();
  void onWindowLevelChanged();
  void onSlabChanged();
  void placeCamera(bool resetZoom);
  // The parallel scale that fits the volume's projection into the view at its current size.
  double fitScale() const;
  void updateCrosshairLines();
  void updateLetters();
  void updateOverlay();
  // The index axis closest to the view's normal: the one the slices are stacked along.
  int sliceAxis() const;

  VolumeDocument* doc_;
  SliceOrientation orientation_;
  vtkNew<vtkGenericOpenGLRenderWindow> window_;
  vtkNew<vtkRenderer> renderer_;
  vtkNew<vtkImageResliceMapper> mapper_;
  vtkNew<vtkImageSlice> slice_;
  vtkNew<vtkLineSource> horizontal_, vertical_;
  vtkNew<vtkActor> horizontalActor_, verticalActor_;
  vtkSmartPointer<vtkTextActor> letters_[4];
  vtkNew<vtkCornerAnnotation> annotation_;
  vtkNew<vtkDistanceWidget> ruler_;
  bool hasVolume_ = false;
  bool stale_ = false;     // a render was skipped while hidden
  double fitScale_ = 0.0;  // fitScale() when the camera was last fitted or the view resized
  glm::dvec3 beforeClick_{0.0};
  bool clickPending_ = false;  // the last left press was a click, not taken back yet
  double dragWindow_ = 0.0, dragLevel_ = 0.0;
  int dragStep_ = 0;  // VolumeDocument::beginDrag of the window / level drag under way
};

}  // namespace tessera::gui
