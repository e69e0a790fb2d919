// SPDX-License-Identifier: MIT
// View3D: the mapper, its property and the interaction around it.
#include "app/gui/View3D.h"

#include "app/gui/VolumeDocument.h"
#include "core/render/CameraFit.h"
#include "plugins/RenderingTessera/TesseraVtkBridge.h"
#include "plugins/RenderingTessera/vtkTesseraVolumeMapper.h"
#include "vtkAnnotatedCubeActor.h"
#include "vtkBoxRepresentation.h"
#include "vtkBoxWidget2.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCommand.h"
#include "vtkCornerAnnotation.h"
#include "vtkGenericOpenGLRenderWindow.h"
#include "vtkInteractorStyleTrackballCamera.h"
#include "vtkOrientationMarkerWidget.h"
#include "vtkPlane.h"
#include "vtkPlanes.h"
#include "vtkProperty.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkTextProperty.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

namespace tessera::gui {

View3D::View3D(VolumeDocument* doc, QWidget* parent) : QVTKOpenGLNativeWidget(parent), doc_(doc) {
  setRenderWindow(window_);
  window_->AddRenderer(renderer_);
  renderer_->SetBackground(0.0, 0.0, 0.0);
  renderer_->SetBackground2(0.12, 0.12, 0.16);
  renderer_->GradientBackgroundOn();
  volume_->SetMapper(mapper_);
  volume_->SetProperty(property_);
  mapper_->SetBlendModeToComposite();
  mapper_->SetAverageIntensityModeToClassifiedMean();  // the application's X-ray: the mean through the colour map
  sinceStart_.start();
  renderRequest_.setSingleShot(true);
  renderRequest_.setInterval(0);
  connect(&renderRequest_, &QTimer::timeout, this, [this] {
    if (fullRequested_)
      renderNow();
    else
      renderInteractiveFrame();
  });
  refine_.setSingleShot(true);
  refine_.setInterval(kRefineAfterMs);
  connect(&refine_, &QTimer::timeout, this, &View3D::requestRender);

  vtkRenderWindowInteractor* interactor = window_->GetInteractor();
  vtkNew<vtkInteractorStyleTrackballCamera> style;
  interactor->SetInteractorStyle(style);
  interactor->SetDesiredUpdateRate(15.0);  // the mapper subsamples to keep 15 fps while the mouse moves
  interactor->SetStillUpdateRate(0.0001);

  // Orientation cube in patient terms (LPS: +x left, +y posterior, +z superior).
  vtkNew<vtkAnnotatedCubeActor> cube;
  cube->SetXPlusFaceText("L");
  cube->SetXMinusFaceText("R");
  cube->SetYPlusFaceText("P");
  cube->SetYMinusFaceText("A");
  cube->SetZPlusFaceText("S");
  cube->SetZMinusFaceText("I");
  cube->GetCubeProperty()->SetColor(0.25, 0.3, 0.38);
  cube->GetTextEdgesProperty()->SetColor(0.8, 0.8, 0.8);
  marker_->SetOrientationMarker(cube);
  marker_->SetInteractor(interactor);
  marker_->SetViewport(0.0, 0.0, 0.16, 0.16);
  marker_->SetEnabled(1);
  marker_->InteractiveOff();

  annotation_->GetTextProperty()->SetColor(0.85, 0.85, 0.85);
  annotation_->GetTextProperty()->SetFontSize(14);
  annotation_->SetMaximumFontSize(16);
  renderer_->AddViewProp(annotation_);

  vtkNew<vtkBoxRepresentation> rep;
  rep->SetPlaceFactor(1.0);
  rep->GetOutlineProperty()->SetColor(0.9, 0.7, 0.2);
  box_->SetRepresentation(rep);
  box_->SetInteractor(interactor);
  box_->RotationEnabledOff();
  vtkNew<vtkCallbackCommand> onBox;
  onBox->SetClientData(this);
  onBox->SetCallback([](vtkObject*, unsigned long, void* self, void*) { static_cast<View3D*>(self)->cropFromWidget(); });
  box_->AddObserver(vtkCommand::InteractionEvent, onBox);
  box_->AddObserver(vtkCommand::EndInteractionEvent, onBox);
  vtkNew<vtkCallbackCommand> onBoxStart;
  onBoxStart->SetClientData(this);
  onBoxStart->SetCallback([](vtkObject*, unsigned long, void* self, void*) {
    static_cast<View3D*>(self)->cropDrag_ = VolumeDocument::beginDrag();  // one undo step per drag
  });
  box_->AddObserver(vtkCommand::StartInteractionEvent, onBoxStart);

  // What reaches the screen (issue 18 item 10): the whole window's render, not only the raycast, and
  // how many frames the last second showed.
  vtkNew<vtkCallbackCommand> onRender;
  onRender->SetClientData(this);
  onRender->SetCallback([](vtkObject*, unsigned long event, void* self, void*) {
    auto* v = static_cast<View3D*>(self);
    if (event == vtkCommand::StartEvent) {
      v->frameClock_.start();
      return;
    }
    if (!v->hasVolume_ || !v->frameClock_.isValid()) return;
    FrameTiming t;
    t.raycastMs = v->mapper_->GetLastFrameMs();
    t.windowMs = double(v->frameClock_.nsecsElapsed()) / 1e6;
    t.subsampling = v->mapper_->GetLastImageSubsampling();
    const qint64 now = v->sinceStart_.elapsed();
    v->shown_.push_back(now);
    while (!v->shown_.empty() && v->shown_.front() < now - 1000) v->shown_.pop_front();
    if (v->shown_.size() >= 3 && v->shown_.back() > v->shown_.front())
      t.framesPerSecond = 1000.0 * double(v->shown_.size() - 1) / double(v->shown_.back() - v->shown_.front());
    emit v->frameRendered(t);
  });
  window_->AddObserver(vtkCommand::StartEvent, onRender);
  window_->AddObserver(vtkCommand::EndEvent, onRender);

  connect(doc_, &VolumeDocument::volumeChanged, this, &View3D::onVolumeChanged);
  connect(doc_, &VolumeDocument::transferChanged, this, &View3D::onTransferChanged);
  connect(doc_, &VolumeDocument::appearanceChanged, this, &View3D::onTransferChanged);
  connect(doc_, &VolumeDocument::identifiersShownChanged, this, [this] {
    updateCorners();
    requestRender();
  });
  connect(doc_, &VolumeDocument::cropChanged, this, &View3D::onCropChanged);
}

View3D::~View3D() = default;

// The view a volume opens with: from the front, unless the box is a thin slab (a single slice shown
// with its thickness, or a stack thinner than 5% of its width), which is seen face on - from the feet
// for an axial slab, as the axial slice view shows it.
std::string View3D::firstView(const volume::Geometry& g) {
  glm::dvec3 extent;
  for (int a = 0; a < 3; ++a) extent[a] = double(g.dims[a]) * g.spacing[a];
  int thin = 0;
  for (int a = 1; a < 3; ++a)
    if (extent[a] < extent[thin]) thin = a;
  const double others = std::min(extent[(thin + 1) % 3], extent[(thin + 2) % 3]);
  if (!(g.dims[thin] <= 2 || extent[thin] < 0.05 * others)) return "anterior";  // a stack keeps the front view
  const glm::dvec3 normal = glm::abs(g.direction[thin]);  // the thin axis in patient coordinates (LPS)
  if (normal.z >= normal.x && normal.z >= normal.y) return "inferior";
  return normal.y >= normal.x ? "anterior" : "left";
}

void View3D::onVolumeChanged() {
  mapper_->SetInputData(doc_->image());
  volume_->SetUserMatrix(doc_->patientMatrix());
  if (!hasVolume_) renderer_->AddVolume(volume_);
  hasVolume_ = true;
  onTransferChanged();
  updateCorners();
  double b[6];
  doc_->worldBounds(b);
  box_->GetRepresentation()->PlaceWidget(b);
  standardView(firstView(doc_->volume()->geometry()));
}

void View3D::updateCorners() {
  annotation_->SetText(vtkCornerAnnotation::UpperLeft, doc_->patientLine().toUtf8().constData());
  annotation_->SetText(vtkCornerAnnotation::UpperRight, doc_->displayTitle().toUtf8().constData());
}

void View3D::background(std::array<double, 3>& bottom, std::optional<std::array<double, 3>>& top) const {
  renderer_->GetBackground(bottom.data());
  top.reset();
  if (renderer_->GetGradientBackground()) {
    top.emplace();
    renderer_->GetBackground2(top->data());
  }
}

QString View3D::cornerText(int corner) const { return QString::fromUtf8(annotation_->GetText(corner)); }

void View3D::onTransferChanged() {
  plugin::applyTransfer(property_, doc_->transfer(), doc_->appearance());
  switch (doc_->appearance().blend) {
    case render::BlendMode::Maximum: mapper_->SetBlendModeToMaximumIntensity(); break;
    case render::BlendMode::Minimum: mapper_->SetBlendModeToMinimumIntensity(); break;
    case render::BlendMode::Average: mapper_->SetBlendModeToAverageIntensity(); break;
    default: mapper_->SetBlendModeToComposite();
  }
  mapper_->SetSampleDistance(doc_->appearance().sampleDistance);
  mapper_->SetUseJittering(doc_->appearance().jitter);
  if (doc_->previewing())
    requestInteractiveRender();
  else
    requestRender();
}

void View3D::onCropChanged() {
  const auto& planes = doc_->clipPlanes();
  if (planes.empty()) {
    mapper_->RemoveAllClippingPlanes();
  } else {
    mapper_->RemoveAllClippingPlanes();
    for (const render::ClipPlane& p : planes) {
      vtkNew<vtkPlane> plane;
      plane->SetOrigin(p.point.x, p.point.y, p.point.z);
      plane->SetNormal(p.normal.x, p.normal.y, p.normal.z);
      mapper_->AddClippingPlane(plane);
    }
  }
  // The box follows the document (an undo, a session, removing the crop) unless it is what moved.
  const auto& c = doc_->cropBounds();
  const double* shown = vtkBoxRepresentation::SafeDownCast(box_->GetRepresentation())->GetBounds();
  bool same = true;
  for (int i = 0; i < 6; ++i) same = same && std::abs(shown[i] - c[i]) <= 1e-9 * (1.0 + std::abs(c[i]));
  if (!same) {
    double b[6] = {c[0], c[1], c[2], c[3], c[4], c[5]};
    box_->GetRepresentation()->PlaceWidget(b);
  }
  requestRender();
}

void View3D::cropFromWidget() {
  auto* rep = vtkBoxRepresentation::SafeDownCast(box_->GetRepresentation());
  const double* b = rep->GetBounds();
  doc_->editCrop({b[0], b[1], b[2], b[3], b[4], b[5]}, true, tr("Crop box"), cropDrag_);
}

void View3D::resetView() {
  if (doc_->hasVolume()) standardView(firstView(doc_->volume()->geometry()));
}

void View3D::standardView(const std::string& name) {
  if (!doc_->hasVolume()) return;
  const render::Camera c = render::fitCamera(doc_->volume()->geometry(), name, 1.0, 0.0, 0.0, parallel(),
                                             renderer_->GetActiveCamera()->GetViewAngle());
  setCamera(c);
}

void View3D::setParallel(bool parallel) {
  vtkCamera* cam = renderer_->GetActiveCamera();
  if (parallel && !cam->GetParallelProjection()) {
    // Keep the apparent size: the parallel scale that shows at the focal plane what perspective shows.
    const double d = cam->GetDistance();
    cam->SetParallelScale(d * std::tan(0.5 * cam->GetViewAngle() * 3.14159265358979323846 / 180.0));
  }
  cam->SetParallelProjection(parallel ? 1 : 0);
  renderer_->ResetCameraClippingRange();
  requestRender();
}

bool View3D::parallel() const { return renderer_->GetActiveCamera()->GetParallelProjection() != 0; }

void View3D::setCropBoxVisible(bool visible) {
  if (visible && doc_->hasVolume() && doc_->clipPlanes().empty()) {
    double b[6];
    doc_->worldBounds(b);
    box_->GetRepresentation()->PlaceWidget(b);
  }
  box_->SetEnabled(visible ? 1 : 0);
  requestRender();
}

bool View3D::cropBoxVisible() const { return box_->GetEnabled() != 0; }

render::Camera View3D::camera() const {
  const double aspect = height() > 0 ? double(width()) / double(height()) : 1.0;
  return plugin::cameraFrom(renderer_->GetActiveCamera(), aspect);
}

void View3D::setCamera(const render::Camera& c) {
  plugin::applyCamera(renderer_->GetActiveCamera(), c);
  renderer_->ResetCameraClippingRange();
  requestRender();
}

void View3D::setAnnotationVisible(bool visible) {
  annotation_->SetVisibility(visible ? 1 : 0);
  marker_->SetEnabled(visible ? 1 : 0);
}

void View3D::renderInteractiveFrame() {
  renderRequest_.stop();
  fullRequested_ = false;
  if (!isVisible()) {
    stale_ = true;
    return;
  }
  vtkRenderWindowInteractor* interactor = window_->GetInteractor();
  window_->SetDesiredUpdateRate(interactor->GetDesiredUpdateRate());
  window_->Render();
  ++frames_;
  ++interactiveFrames_;
  window_->SetDesiredUpdateRate(interactor->GetStillUpdateRate());
  refine_.start();  // (re)started: the full frame comes once the drag pauses
}

void View3D::renderNow() {
  renderRequest_.stop();
  refine_.stop();
  fullRequested_ = false;
  if (!isVisible()) {
    stale_ = true;
    return;
  }
  stale_ = false;
  window_->Render();
  ++frames_;
}

void View3D::showEvent(QShowEvent* event) {
  QVTKOpenGLNativeWidget::showEvent(event);
  if (stale_) requestRender();
}

void View3D::requestRender() {
  fullRequested_ = true;
  if (!renderRequest_.isActive()) renderRequest_.start();
}

void View3D::requestInteractiveRender() {
  if (!renderRequest_.isActive()) renderRequest_.start();
}

}  // namespace tessera::gui
