// SPDX-License-Identifier: MIT
// The engine-to-VTK half of TesseraVtkBridge.h.
#include "TesseraVtkBridge.h"

#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkCommand.h"
#include "vtkContourValues.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkMatrix4x4.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkVolumeProperty.h"

namespace tessera::plugin {
namespace {

// Releases the volume when VTK deletes the array that borrowed its voxels.
void releaseOnDelete(vtkObject*, unsigned long, void* clientData, void*) {
  delete static_cast<std::shared_ptr<const volume::Volume>*>(clientData);
}

}  // namespace

vtkSmartPointer<vtkImageData> imageFromVolume(const std::shared_ptr<const volume::Volume>& v, bool placed) {
  auto image = vtkSmartPointer<vtkImageData>::New();
  const volume::Geometry& g = v->geometry();
  image->SetDimensions(g.dims.x, g.dims.y, g.dims.z);
  image->SetSpacing(g.spacing.x, g.spacing.y, g.spacing.z);
  image->SetOrigin(0.0, 0.0, 0.0);
  if (placed) {
    image->SetOrigin(g.origin.x, g.origin.y, g.origin.z);
    double d[9];
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) d[r * 3 + c] = g.direction[c][r];
    image->SetDirectionMatrix(d);
  }
  vtkSmartPointer<vtkDataArray> scalars = vtkSmartPointer<vtkDataArray>::Take(vtkDataArray::CreateDataArray(vtkScalarType(v->type())));
  scalars->SetNumberOfComponents(1);
  scalars->SetName("scalars");
  // VTK never writes through the array (the views only read), so lending the const voxels is safe.
  scalars->SetVoidArray(const_cast<std::byte*>(v->bytes()), vtkIdType(v->voxelCount()), 1);
  auto release = vtkSmartPointer<vtkCallbackCommand>::New();
  release->SetCallback(releaseOnDelete);
  release->SetClientData(new std::shared_ptr<const volume::Volume>(v));
  scalars->AddObserver(vtkCommand::DeleteEvent, release);
  image->GetPointData()->SetScalars(scalars);
  return image;
}

std::shared_ptr<const volume::Volume> unplacedVolume(const std::shared_ptr<const volume::Volume>& v) {
  volume::Geometry g;
  g.dims = v->dims();
  g.spacing = v->geometry().spacing;
  return std::make_shared<const volume::Volume>(volume::Volume::placedAs(v, g));
}

vtkSmartPointer<vtkMatrix4x4> patientMatrix(const volume::Geometry& g) {
  auto m = vtkSmartPointer<vtkMatrix4x4>::New();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) m->SetElement(r, c, g.direction[c][r]);
    m->SetElement(r, 3, g.origin[r]);
  }
  return m;
}

void applyTransfer(vtkVolumeProperty* p, const transfer::TransferFunction& tf, const render::Appearance& a) {
  auto color = vtkSmartPointer<vtkColorTransferFunction>::New();
  for (const auto& c : tf.color) color->AddRGBPoint(c.x, c.rgb[0], c.rgb[1], c.rgb[2]);
  if (tf.color.empty()) color->AddRGBPoint(0.0, 1.0, 1.0, 1.0);
  auto opacity = vtkSmartPointer<vtkPiecewiseFunction>::New();
  for (const auto& o : tf.opacity) opacity->AddPoint(o.x, o.alpha);
  p->SetColor(color);
  p->SetScalarOpacity(opacity);
  // No gradient opacity: disabled (VTK's mappers then compute no gradients for it).
  if (tf.usesGradientOpacity()) {
    auto gradient = vtkSmartPointer<vtkPiecewiseFunction>::New();
    for (const auto& o : tf.gradientOpacity) gradient->AddPoint(o.x, o.alpha);
    p->SetGradientOpacity(gradient);
  }
  p->SetDisableGradientOpacity(tf.usesGradientOpacity() ? 0 : 1);
  p->SetScalarOpacityUnitDistance(a.opacityUnitDistance);
  p->SetInterpolationType(a.interpolation == render::Interpolation::Linear ? VTK_LINEAR_INTERPOLATION
                                                                           : VTK_NEAREST_INTERPOLATION);
  p->SetShade(a.shading.enabled ? 1 : 0);
  p->SetAmbient(a.shading.ambient);
  p->SetDiffuse(a.shading.diffuse);
  p->SetSpecular(a.shading.specular);
  p->SetSpecularPower(a.shading.specularPower);
  p->GetIsoSurfaceValues()->SetNumberOfContours(int(a.isoValues.size()));
  for (std::size_t i = 0; i < a.isoValues.size(); ++i) p->GetIsoSurfaceValues()->SetValue(int(i), a.isoValues[i]);
}

void applyCamera(vtkCamera* camera, const render::Camera& c) {
  camera->SetPosition(c.position.x, c.position.y, c.position.z);
  camera->SetFocalPoint(c.focalPoint.x, c.focalPoint.y, c.focalPoint.z);
  camera->SetViewUp(c.viewUp.x, c.viewUp.y, c.viewUp.z);
  camera->SetViewAngle(c.viewAngle);
  camera->SetParallelScale(c.parallelScale);
  camera->SetParallelProjection(c.parallel ? 1 : 0);
  camera->SetWindowCenter(c.windowCenter.x, c.windowCenter.y);
  camera->OrthogonalizeViewUp();
}

}  // namespace tessera::plugin
