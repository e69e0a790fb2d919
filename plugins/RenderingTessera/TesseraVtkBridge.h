// SPDX-License-Identifier: MIT
#pragma once
// tessera::plugin - the one bridge between VTK's objects and the engine's plain types, both ways (and
// nothing else: no rendering here). VTK to engine (TesseraVtkToEngine.cxx) is what the mapper renders
// from and what app/io's VTK-based readers load through; engine to VTK (TesseraEngineToVtk.cxx) is what
// the application's views are made of. Both use one voxel-type mapping.
// VTK-to-engine functions throw tessera::util::Error with a reason a user can read when the VTK object
// cannot be represented (wrong component count, unsupported blend mode, ...).
// For Tessera's own code (app/ links the module in the build tree); not installed with the module,
// because it speaks core/'s types, which are no installed API.
#include <glm/glm.hpp>

#include <map>
#include <memory>

#include "core/render/Camera.h"
#include "core/render/Components.h"
#include "core/render/RenderSettings.h"
#include "core/transfer/TransferFunction.h"
#include "core/volume/Volume.h"
#include "tesseraVTKModule.h"  // export macro: app/ calls these through the module's library
#include "vtkSmartPointer.h"
#include "vtkType.h"

class vtkCamera;
class vtkDataArray;
class vtkImageData;
class vtkMatrix4x4;
class vtkRenderer;
class vtkVolumeProperty;

namespace tessera::plugin {

// ---- Voxel types: the engine's four and the VTK scalar types they are.

// VTK_UNSIGNED_CHAR, VTK_SHORT, VTK_UNSIGNED_SHORT or VTK_FLOAT.
TESSERAVTK_EXPORT int vtkScalarType(volume::VoxelType type);
// The engine's type for VTK scalars: those four as themselves, (signed) char as Int16, anything else
// Float32 (converted).
TESSERAVTK_EXPORT volume::VoxelType voxelTypeFor(int vtkType);

// ---- VTK to engine.

// The image's point scalars as an engine volume: extent, spacing (negative spacing flips the
// direction column), origin of the first voxel of the extent, direction matrix. unsigned char, short,
// unsigned short and float in a standard (contiguous) array are used in place, without a copy (the
// volume keeps the array alive); (signed) char becomes short, anything else float.
// Cell scalars (cellScalars true, as vtkGPUVolumeRayCastMapper renders them): one voxel per cell, at
// the cell's centre (half a spacing inside the points' box on each axis with more than one point), so
// the volume rendered is the box of cell centres.
TESSERAVTK_EXPORT std::shared_ptr<volume::Volume> volumeFromImage(vtkImageData* image, vtkDataArray* scalars,
                                                                  bool cellScalars = false);

// Several components as VTK's mappers render them (render::Components). Dependent components
// (vtkVolumeProperty::IndependentComponents off): two - component 1 the volume, component 0 the colour
// through the colour function; four - component 3 the volume, components 0-2 its RGB (8-bit: / 255).
// Independent components (on, VTK's default): 2 to 4, component 0 the volume, the others beside it.
// Each component is copied into a volume of its own (converted as volumeFromImage converts). One
// component: volumeFromImage's volume and no other components. Throws util::Error for other counts
// (3 dependent, as VTK's GPU mapper; more than 4 independent).
struct ComponentVolumes {
  std::shared_ptr<volume::Volume> opacity;
  render::Components colour;
};
TESSERAVTK_EXPORT ComponentVolumes componentsFromImage(vtkImageData* image, vtkDataArray* scalars, bool cellScalars,
                                                       bool independent);

// A mask image (vtkGPUVolumeRayCastMapper::SetMaskInput) as a volume placed as the input `g` is: its
// point scalars' first component, copied (converted as volumeFromImage converts). Throws util::Error
// when it has no point scalars or other dimensions than the input.
TESSERAVTK_EXPORT std::shared_ptr<volume::Volume> maskFromImage(vtkImageData* mask, const volume::Geometry& g);

// A label map's functions (vtkVolumeProperty::GetLabelMapLabels): per label its colour, scalar opacity
// and gradient opacity; a label without a colour or opacity function takes component 0's.
TESSERAVTK_EXPORT std::map<int, transfer::TransferFunction> labelFunctionsFrom(vtkVolumeProperty* property);
// The latest modification time of those functions (edits in place do not touch the property's).
TESSERAVTK_EXPORT vtkMTimeType labelFunctionsTime(vtkVolumeProperty* property);

// Colour (RGB or grey), scalar opacity and gradient opacity of a component (0 unless independent). Functions whose nodes are
// all linear (midpoint 0.5, sharpness 0, RGB space, linear scale) are copied node by node; others are
// resampled at kSamplesPerSegment points per segment with VTK's own evaluation. Clamping off becomes
// zero outside the node range. A gradient opacity that is 1 everywhere is dropped (no gradients needed).
TESSERAVTK_EXPORT transfer::TransferFunction transferFunctionFrom(vtkVolumeProperty* property, int component = 0);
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
TESSERAVTK_EXPORT render::Appearance appearanceFrom(vtkVolumeProperty* property, const BlendSettings& blend, double sampleDistance);

// Whether the camera's projection goes beyond what render::Camera's own fields say (view shear,
// stereo - the render window's stereo rendering on -, off-axis, user / model / eye transforms): then
// the mapper passes VTK's whole matrix.
TESSERAVTK_EXPORT bool needsWholeProjection(vtkCamera* camera, bool stereo);

// The camera as the engine's: aspect is the viewport's (width / height), used to turn a horizontal
// view angle into the vertical one. Window centre (tiled rendering) is kept.
TESSERAVTK_EXPORT render::Camera cameraFrom(vtkCamera* camera, double aspect);

TESSERAVTK_EXPORT glm::dmat4 toGlm(vtkMatrix4x4* m);

// The camera's world-to-clip matrix as VTK renders with it (projection for the aspect ratio times the
// model-view): with the render window's stereo on, the current eye's (VTK shears the projection by
// half the eye angle each way). vtkCamera::GetCompositeProjectionTransformMatrix switches stereo off
// (it serves picking), so both eyes would see the centre view.
TESSERAVTK_EXPORT glm::dmat4 worldToClip(vtkCamera* camera, double aspect);

// The renderer's lights that are switched on, in world space (vtkLight: headlights follow the camera,
// camera lights through their transform; positional lights with attenuation, a spot below a 90-degree
// cone), colours times intensity, and the renderer's two-sided lighting. The ambient light is the sum of
// the lights' ambient colours - except under a headlight alone (VTK's default lighting), where it is
// white, as vtkGPUVolumeRayCastMapper lights it (the fixed-point mapper takes the headlight's black
// ambient colour and so drops the property's ambient term).
TESSERAVTK_EXPORT render::Lighting lightingFrom(vtkRenderer* renderer);

// ---- Engine to VTK.

// The volume as vtkImageData without copying the voxels (the image keeps `volume` alive for as long as
// VTK holds its scalars; VTK never writes through them). placed: origin and direction in the image, as
// a VTK program places an image; not placed: spacing only, origin 0, no direction - the application's
// views put the patient placement into the props' user matrix (patientMatrix), so that the 3D view and
// the slice views share one world, patient millimetres.
TESSERAVTK_EXPORT vtkSmartPointer<vtkImageData> imageFromVolume(const std::shared_ptr<const volume::Volume>& volume,
                                                                bool placed);
// The voxels as the mapper sees the unplaced image (spacing only, no copy): what to brick ahead of
// time (render::prepareVolume) for a view of imageFromVolume(volume, false).
TESSERAVTK_EXPORT std::shared_ptr<const volume::Volume> unplacedVolume(const std::shared_ptr<const volume::Volume>& volume);
// world (LPS mm) = matrix * (spacing-scaled index, 1): the direction columns and the origin.
TESSERAVTK_EXPORT vtkSmartPointer<vtkMatrix4x4> patientMatrix(const volume::Geometry& geometry);

// The transfer function and appearance on component 0 of the property: colour, scalar opacity,
// gradient opacity (disabled when the function has none), interpolation, shading, the opacity unit
// distance and the iso values. transferFunctionFrom / appearanceFrom read back what this sets.
TESSERAVTK_EXPORT void applyTransfer(vtkVolumeProperty* property, const transfer::TransferFunction& tf,
                                     const render::Appearance& appearance);

// The engine camera onto a vtkCamera (view up orthogonalised, as VTK keeps it).
TESSERAVTK_EXPORT void applyCamera(vtkCamera* camera, const render::Camera& c);

}  // namespace tessera::plugin
