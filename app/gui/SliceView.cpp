// SPDX-License-Identifier: MIT
// SliceView: reslice mapper, camera per orientation, crosshair lines, edge letters, ruler, slab.
#include "app/gui/SliceView.h"

#include <QStringList>
#include <QTimer>
#include <cmath>

#include "app/gui/SliceInteractorStyle.h"
#include "app/gui/VolumeDocument.h"
#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCoordinate.h"
#include "vtkCornerAnnotation.h"
#include "vtkDistanceRepresentation2D.h"
#include "vtkDistanceWidget.h"
#include "vtkGenericOpenGLRenderWindow.h"
#include "vtkImageProperty.h"
#include "vtkImageResliceMapper.h"
#include "vtkImageSlice.h"
#include "vtkLineSource.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkProperty2D.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkTextActor.h"
#include "vtkTextProperty.h"

namespace tessera::gui {
namespace {

// Camera direction of projection and view-up per orientation (LPS), radiological convention.
void axesFor(SliceOrientation o, glm::dvec3& forward, glm::dvec3& up) {
  switch (o) {
    case SliceOrientation::Axial: forward = {0, 0, 1}; up = {0, -1, 0}; break;     // from the feet, anterior up
    case SliceOrientation::Coronal: forward = {0, 1, 0}; up = {0, 0, 1}; break;    // from the front
    case SliceOrientation::Sagittal: forward = {-1, 0, 0}; up = {0, 0, 1}; break;  // from the left
  }
}

// The patient direction a world vector points to most: L/R, P/A, S/I.
QString letterFor(const glm::dvec3& v) {
  int a = 0;
  for (int i = 1; i < 3; ++i)
    if (std::abs(v[i]) > std::abs(v[a])) a = i;
  static const char* plus[3] = {"L", "P", "S"};
  static const char* minus[3] = {"R", "A", "I"};
  return v[a] >= 0 ? plus[a] : minus[a];
}

const char* nameOf(SliceOrientation o) {
  switch (o) {
    case SliceOrientation::Axial: return "Axial";
    case SliceOrientation::Coronal: return "Coronal";
    case SliceOrientation::Sagittal: return "Sagittal";
  }
  return "";
}

}  // namespace

SliceView::SliceView(VolumeDocument* doc, SliceOrientation orientation, QWidget* parent)
    : QVTKOpenGLNativeWidget(parent), doc_(doc), orientation_(orientation) {
  setRenderWindow(window_);
  window_->AddRenderer(renderer_);
  renderer_->SetBackground(0.0, 0.0, 0.0);
  mapper_->SliceFacesCameraOn();
  mapper_->SliceAtFocalPointOn();
  mapper_->SetSlabTypeToMax();
  slice_->SetMapper(mapper_);
  slice_->GetProperty()->SetInterpolationTypeToLinear();
  renderer_->GetActiveCamera()->ParallelProjectionOn();

  for (vtkActor* a : {horizontalActor_.Get(), verticalActor_.Get()}) {
    vtkNew<vtkPolyDataMapper> m;
    m->SetInputConnection(a == horizontalActor_.Get() ? horizontal_->GetOutputPort() : vertical_->GetOutputPort());
    a->SetMapper(m);
    a->GetProperty()->SetColor(0.95, 0.75, 0.2);
    a->GetProperty()->SetOpacity(0.6);
    a->GetProperty()->SetLineWidth(1.0);
    a->PickableOff();
  }
  for (auto& t : letters_) {
    t = vtkSmartPointer<vtkTextActor>::New();
    t->GetTextProperty()->SetFontSize(18);
    t->GetTextProperty()->SetBold(1);
    t->GetTextProperty()->SetColor(0.9, 0.85, 0.4);
    t->GetTextProperty()->SetJustificationToCentered();
    t->GetTextProperty()->SetVerticalJustificationToCentered();
    t->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
    renderer_->AddViewProp(t);
  }
  letters_[0]->SetPosition(0.03, 0.5);
  letters_[1]->SetPosition(0.97, 0.5);
  letters_[2]->SetPosition(0.5, 0.96);
  letters_[3]->SetPosition(0.5, 0.04);
  annotation_->GetTextProperty()->SetColor(0.8, 0.8, 0.8);
  annotation_->SetMaximumFontSize(14);
  renderer_->AddViewProp(annotation_);

  vtkRenderWindowInteractor* interactor = window_->GetInteractor();
  vtkNew<SliceInteractorStyle> style;
  style->setView(this);
  interactor->SetInteractorStyle(style);
  vtkNew<vtkDistanceRepresentation2D> rep;
  rep->SetLabelFormat("%-#6.1f mm");
  ruler_->SetRepresentation(rep);
  ruler_->SetInteractor(interactor);
  ruler_->CreateDefaultRepresentation();

  connect(doc_, &VolumeDocument::volumeChanged, this, &SliceView::onVolumeChanged);
  connect(doc_, &VolumeDocument::crosshairChanged, this, &SliceView::onCrosshairChanged);
  connect(doc_, &VolumeDocument::windowLevelChanged, this, &SliceView::onWindowLevelChanged);
  connect(doc_, &VolumeDocument::slabChanged, this, &SliceView::onSlabChanged);
}

SliceView::~SliceView() = default;

glm::dvec3 SliceView::normal() const {
  glm::dvec3 f, u;
  axesFor(orientation_, f, u);
  return f;
}

void SliceView::onVolumeChanged() {
  mapper_->SetInputData(doc_->image());
  slice_->SetUserMatrix(doc_->patientMatrix());
  if (!hasVolume_) {
    renderer_->AddViewProp(slice_);
    renderer_->AddActor(horizontalActor_);
    renderer_->AddActor(verticalActor_);
  }
  hasVolume_ = true;
  onWindowLevelChanged();
  onSlabChanged();
  placeCamera(true);
}

void SliceView::placeCamera(bool reset) {
  if (!hasVolume_) return;
  glm::dvec3 f, u;
  axesFor(orientation_, f, u);
  double b[6];
  doc_->worldBounds(b);
  const glm::dvec3 lo(b[0], b[2], b[4]), hi(b[1], b[3], b[5]);
  const glm::dvec3 centre = 0.5 * (lo + hi);
  const glm::dvec3 c = doc_->crosshair();
  // The focal point lies on the crosshair's plane, centred on the volume's projection.
  const glm::dvec3 focal = centre + f * glm::dot(c - centre, f);
  vtkCamera* cam = renderer_->GetActiveCamera();
  const double distance = glm::length(hi - lo) + 100.0;
  const glm::dvec3 eye = focal - f * distance;
  if (!reset) {
    // Keep the user's pan and zoom: move only along the normal.
    double fp[3], pos[3];
    cam->GetFocalPoint(fp);
    cam->GetPosition(pos);
    const glm::dvec3 oldFocal(fp[0], fp[1], fp[2]);
    const glm::dvec3 shift = f * glm::dot(c - oldFocal, f);
    cam->SetFocalPoint(fp[0] + shift.x, fp[1] + shift.y, fp[2] + shift.z);
    cam->SetPosition(pos[0] + shift.x, pos[1] + shift.y, pos[2] + shift.z);
  } else {
    cam->SetFocalPoint(focal.x, focal.y, focal.z);
    cam->SetPosition(eye.x, eye.y, eye.z);
    cam->SetViewUp(u.x, u.y, u.z);
    fitScale_ = fitScale();
    cam->SetParallelScale(fitScale_);
  }
  renderer_->ResetCameraClippingRange();
  updateCrosshairLines();
  updateLetters();
  updateOverlay();
  renderNow();
}

double SliceView::fitScale() const {
  glm::dvec3 f, u;
  axesFor(orientation_, f, u);
  double b[6];
  doc_->worldBounds(b);
  const glm::dvec3 extent(b[1] - b[0], b[3] - b[2], b[5] - b[4]);
  const double halfHeight = 0.5 * std::abs(glm::dot(extent, u));
  const double halfWidth = 0.5 * std::abs(glm::dot(extent, glm::cross(f, u)));
  const double aspect = height() > 0 ? double(width()) / double(height()) : 1.0;
  return 1.05 * std::max(halfHeight, halfWidth / aspect);
}

void SliceView::resizeEvent(QResizeEvent* event) {
  QVTKOpenGLNativeWidget::resizeEvent(event);
  if (!hasVolume_ || fitScale_ <= 0.0) return;
  vtkCamera* cam = renderer_->GetActiveCamera();
  const double zoom = cam->GetParallelScale() / fitScale_;
  fitScale_ = fitScale();
  cam->SetParallelScale(zoom * fitScale_);
  renderNow();
}

void SliceView::showEvent(QShowEvent* event) {
  QVTKOpenGLNativeWidget::showEvent(event);
  if (stale_) QTimer::singleShot(0, this, &SliceView::renderNow);  // once the show (and its resize) is through
}

// DICOM-viewer corners: the view and slice (number, position along the view's patient axis) upper left,
// window / level lower left, slice thickness (or the thick slab) lower right.
void SliceView::updateOverlay() {
  if (!hasVolume_) return;
  const volume::Geometry& g = doc_->volume()->geometry();
  const int axis = sliceAxis();
  const glm::dvec3 c = doc_->crosshair();
  const int k = int(std::lround(g.worldToIndex(c)[axis]));
  const int patientAxis = orientation_ == SliceOrientation::Axial ? 2 : orientation_ == SliceOrientation::Coronal ? 1 : 0;
  const char* axisName = patientAxis == 2 ? "z" : patientAxis == 1 ? "y" : "x";
  const QString upper = QString("%1\nSlice %2 / %3\n%4 = %5 mm")
                            .arg(nameOf(orientation_))
                            .arg(std::clamp(k, 0, g.dims[axis] - 1) + 1)
                            .arg(g.dims[axis])
                            .arg(axisName)
                            .arg(c[patientAxis], 0, 'f', 1);
  annotation_->SetText(vtkCornerAnnotation::UpperLeft, upper.toUtf8().constData());
  annotation_->SetText(vtkCornerAnnotation::LowerLeft,
                       QString("W %1  L %2").arg(doc_->window(), 0, 'f', 0).arg(doc_->level(), 0, 'f', 0).toUtf8().constData());
  const double along = g.spacing[axis] * std::abs(glm::dot(g.direction[axis], normal()));
  const QString thickness = doc_->slabThickness() > 0.0
                                ? QString("MIP slab %1 mm").arg(doc_->slabThickness(), 0, 'g', 3)
                                : QString("Slice spacing %1 mm").arg(along, 0, 'g', 3);
  annotation_->SetText(vtkCornerAnnotation::LowerRight, thickness.toUtf8().constData());
}

void SliceView::resetZoom() { placeCamera(true); }

void SliceView::onCrosshairChanged() { placeCamera(false); }

void SliceView::onWindowLevelChanged() {
  slice_->GetProperty()->SetColorWindow(doc_->window());
  slice_->GetProperty()->SetColorLevel(doc_->level());
  updateOverlay();
  renderNow();
}

void SliceView::onSlabChanged() {
  mapper_->SetSlabThickness(doc_->slabThickness());
  updateOverlay();
  renderNow();
}

void SliceView::updateCrosshairLines() {
  glm::dvec3 f, u;
  axesFor(orientation_, f, u);
  const glm::dvec3 r = glm::cross(f, u);
  double b[6];
  doc_->worldBounds(b);
  const double reach = glm::length(glm::dvec3(b[1] - b[0], b[3] - b[2], b[5] - b[4]));
  // Slightly in front of the slice so that the lines are never hidden by it.
  const glm::dvec3 c = doc_->crosshair() - f * 0.5;
  const glm::dvec3 h0 = c - r * reach, h1 = c + r * reach, v0 = c - u * reach, v1 = c + u * reach;
  horizontal_->SetPoint1(h0.x, h0.y, h0.z);
  horizontal_->SetPoint2(h1.x, h1.y, h1.z);
  vertical_->SetPoint1(v0.x, v0.y, v0.z);
  vertical_->SetPoint2(v1.x, v1.y, v1.z);
}

QStringList SliceView::orientationLetters() const {
  glm::dvec3 f, u;
  axesFor(orientation_, f, u);
  const glm::dvec3 r = glm::cross(f, u);
  return {letterFor(-r), letterFor(r), letterFor(u), letterFor(-u)};
}

void SliceView::updateLetters() {
  const QStringList l = orientationLetters();
  for (int i = 0; i < 4; ++i) letters_[i]->SetInput(l[i].toUtf8().constData());
}

glm::dvec3 SliceView::worldAt(int x, int y) const {
  renderer_->SetDisplayPoint(x, y, 0.0);
  renderer_->DisplayToWorld();
  const double* w = renderer_->GetWorldPoint();
  const glm::dvec3 p = glm::dvec3(w[0], w[1], w[2]) / (w[3] != 0.0 ? w[3] : 1.0);
  const glm::dvec3 f = normal();
  // Onto the slice plane through the crosshair.
  return p + f * glm::dot(doc_->crosshair() - p, f);
}

QString SliceView::cornerText(int corner) const {
  const char* text = annotation_->GetText(corner);
  return text ? QString::fromUtf8(text) : QString();
}

int SliceView::sliceAxis() const {
  const volume::Geometry& g = doc_->volume()->geometry();
  const glm::dvec3 n = normal();
  int axis = 0;
  for (int a = 1; a < 3; ++a)
    if (std::abs(glm::dot(g.direction[a], n)) > std::abs(glm::dot(g.direction[axis], n))) axis = a;
  return axis;
}

void SliceView::scroll(int slices) {
  if (!hasVolume_) return;
  // Step by the acquired slices: along the index axis closest to the view's normal, from the nearest
  // slice plane to the one `slices` further on (never to interpolated planes between them), moving the
  // crosshair along the normal only.
  const volume::Geometry& g = doc_->volume()->geometry();
  const glm::dvec3 n = normal();
  const int axis = sliceAxis();
  glm::dvec3 index = g.worldToIndex(doc_->crosshair());
  const double towards = glm::dot(g.direction[axis], n) >= 0.0 ? 1.0 : -1.0;  // +1 index = +normal?
  index[axis] = std::round(index[axis]) + towards * slices;
  const glm::dvec3 target = g.indexToWorld(index);
  glm::dvec3 c = doc_->crosshair() + n * glm::dot(target - doc_->crosshair(), n);
  double b[6];
  doc_->worldBounds(b);
  for (int a = 0; a < 3; ++a) c[a] = std::clamp(c[a], b[2 * a], b[2 * a + 1]);
  doc_->setCrosshair(c);
}

void SliceView::beginWindowLevel() {
  dragWindow_ = doc_->window();
  dragLevel_ = doc_->level();
  dragStep_ = VolumeDocument::beginDrag();  // the whole drag is one undo step
}

void SliceView::windowLevelDrag(int dx, int dy) {
  // Right widens the window, up raises the level; the rate scales with the window (fine at narrow
  // windows, fast at wide ones).
  const double rate = std::max(1.0, dragWindow_) / 300.0;
  doc_->editWindowLevel(dragWindow_ * std::exp(dx / 300.0), dragLevel_ + dy * rate, tr("Window / level"), dragStep_);
}

void SliceView::clickAt(int x, int y) {
  if (!hasVolume_) return;
  beforeClick_ = doc_->crosshair();
  clickPending_ = true;
  doc_->setCrosshair(worldAt(x, y));
}

void SliceView::takeBackClick() {
  if (hasVolume_ && clickPending_) doc_->setCrosshair(beforeClick_);
  clickPending_ = false;
}

void SliceView::hoverAt(int x, int y) {
  if (!hasVolume_) return;
  const glm::dvec3 w = worldAt(x, y);
  emit hovered(w, doc_->valueAt(w));
}

void SliceView::setRulerEnabled(bool on) {
  ruler_->SetEnabled(on ? 1 : 0);
  renderNow();
}

bool SliceView::rulerEnabled() const { return ruler_->GetEnabled() != 0; }

double SliceView::rulerLength() const {
  auto* rep = vtkDistanceRepresentation2D::SafeDownCast(ruler_->GetRepresentation());
  return rep ? rep->GetDistance() : 0.0;
}

void SliceView::renderNow() {
  stale_ = !isVisible();
  if (!stale_) window_->Render();
}

}  // namespace tessera::gui
