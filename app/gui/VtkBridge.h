// SPDX-License-Identifier: MIT
#pragma once
// The engine's plain types to VTK's, for the views (the plugin converts the other way):
//  * an engine volume as vtkImageData without copying the voxels: index space scaled by the spacing,
//    origin 0, identity direction; the patient placement (direction and origin, LPS) goes into the
//    props' user matrix, so that the 3D view and the slice views share one world: patient millimetres;
//  * a transfer function and appearance as a vtkVolumeProperty;
//  * an engine camera onto a vtkCamera.
#include <memory>

#include "core/render/Camera.h"
#include "core/render/RenderSettings.h"
#include "core/transfer/TransferFunction.h"
#include "core/volume/Volume.h"
#include "vtkSmartPointer.h"

class vtkCamera;
class vtkImageData;
class vtkMatrix4x4;
class vtkVolumeProperty;

namespace tessera::gui {

// The image keeps `volume` alive for as long as VTK holds its scalars. It has the volume's spacing, origin
// 0 and no direction: patientMatrix places it.
vtkSmartPointer<vtkImageData> wrapVolume(const std::shared_ptr<const volume::Volume>& volume);
// The voxels as the mapper sees the wrapped image (spacing only; no copy): what to brick ahead of time
// (render::prepareVolume) for the 3D view.
std::shared_ptr<const volume::Volume> imageVolume(const std::shared_ptr<const volume::Volume>& volume);

// world (LPS mm) = matrix * (spacing-scaled index, 1): the direction columns and the origin.
vtkSmartPointer<vtkMatrix4x4> patientMatrix(const volume::Geometry& geometry);

void applyTransfer(vtkVolumeProperty* property, const transfer::TransferFunction& tf,
                   const render::Appearance& appearance);

void applyCamera(vtkCamera* camera, const render::Camera& c);

}  // namespace tessera::gui
