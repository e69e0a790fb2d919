// SPDX-License-Identifier: MIT
#pragma once
// tessera::plugin - VTK objects to the engine's plain types (and nothing else: no rendering here).
// Every function throws tessera::util::Error with a reason a user can read when the VTK object cannot
// be represented (wrong component count, unsupported blend mode, ...).
#include <glm/glm.hpp>

#include <memory>

#include "core/render/Camera.h"
#include "core/render/RenderSettings.h"
#include "core/transfer/TransferFunction.h"
#include "core/volume/Volume.h"
#include "tesseraVTKModule.h"  // for export macro (app/io's VTK-based loaders use volumeFromImage too)

class vtkCamera;
class vtkDataArray;
class vtkImageData;
class vtkMatrix4x4;
class vtkRenderer;
class vtkVolumeProperty;

namespace tessera::plugin {

// The image's point scalars as an engine volume: extent, spacing (negative spacing flips the
// direction column), origin of the first voxel of the extent, direction matrix. unsigned char, short,
// unsigned short and float in a standard (contiguous) array are used in place, without a copy (the
// volume keeps the array alive); (signed) char becomes short, anything else float.
// Cell scalars (cellScalars true, as vtkGPUVolumeRayCastMapper renders them): one voxel per cell, at
// the cell's centre (half a spacing inside the points' box on each axis with more than one point), so
// the volume rendered is the box of cell centres.
TESSERAVTK_EXPORT std::shared_ptr<volume::Volume> volumeFromImage(vtkImageData* image, vtkDataArray* scalars,
                                                                  bool cellScalars = false);

// Colour (RGB or grey), scalar opacity and gradient opacity of component 0. Functions whose nodes are
// all linear (midpoint 0.5, sharpness 0, RGB space, linear scale) are copied node by node; others are
// resampled at kSamplesPerSegment points per segment with VTK's own evaluation. Clamping off becomes
// zero outside the node range. A gradient opacity that is 1 everywhere is dropped (no gradients needed).
transfer::TransferFunction transferFunctionFrom(vtkVolumeProperty* property);
inline constexpr int kSamplesPerSegment = 64;

// What the mapper says about blending: vtkVolumeMapper::*_BLEND, the average's convention
// (vtkTesseraVolumeMapper::AverageIntensityMode) and its AverageIPScalarRange.
struct BlendSettings {
  int mode = 0;
  bool averageClassifiedMean = false;
  double averageRange[2] = {-1e300, 1e300};
};

// Shading, interpolation and opacity unit distance of component 0, the blend mode with the property's
// iso values, and the sample distance.
render::Appearance appearanceFrom(vtkVolumeProperty* property, const BlendSettings& blend, double sampleDistance);

// Whether the camera's projection goes beyond what render::Camera's own fields say (view shear,
// stereo - the render window's stereo rendering on -, off-axis, user / model / eye transforms): then
// the mapper passes VTK's whole matrix.
bool needsWholeProjection(vtkCamera* camera, bool stereo);

// The camera as the engine's: aspect is the viewport's (width / height), used to turn a horizontal
// view angle into the vertical one. Window centre (tiled rendering) is kept.
render::Camera cameraFrom(vtkCamera* camera, double aspect);

glm::dmat4 toGlm(vtkMatrix4x4* m);

// The camera's world-to-clip matrix as VTK renders with it (projection for the aspect ratio times the
// model-view): with the render window's stereo on, the current eye's (VTK shears the projection by
// half the eye angle each way). vtkCamera::GetCompositeProjectionTransformMatrix switches stereo off
// (it serves picking), so both eyes would see the centre view.
glm::dmat4 worldToClip(vtkCamera* camera, double aspect);

// The renderer's lights that are switched on, in world space (vtkLight: headlights follow the camera,
// camera lights through their transform; positional lights with attenuation, a spot below a 90-degree
// cone), colours times intensity, and the renderer's two-sided lighting. The ambient light is the sum of
// the lights' ambient colours - except under a headlight alone (VTK's default lighting), where it is
// white, as vtkGPUVolumeRayCastMapper lights it (the fixed-point mapper takes the headlight's black
// ambient colour and so drops the property's ambient term).
render::Lighting lightingFrom(vtkRenderer* renderer);

}  // namespace tessera::plugin
