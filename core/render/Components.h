// SPDX-License-Identifier: MIT
#pragma once
// tessera::render::Components - the other components of a multi-component volume, as VTK's mappers
// render them (vtkVolumeProperty::IndependentComponents), and a binary mask. The engine's volume
// (Raycaster::setVolume) is one component; these are the rest, each of its dims and voxel type,
// bricked with it.
//
// Dependent components (IndependentComponentsOff): the volume gives opacity, gradient opacity, the
// gradient for shading and every skip, so every acceleration stays exact; the colour components only
// replace the transfer function's colour at the samples that are drawn (RenderContract.h, "colour from
// components"):
//   MappedColour  two components: the colour function evaluated at component 0 (its own value range),
//                 the opacity from component 1 (the volume) - vtkFixedPointVolumeRayCastMapper's and
//                 vtkGPUVolumeRayCastMapper's two-component dependent mode; `volumes` = {component 0};
//   DirectRgb     four components: RGB straight from components 0, 1, 2 (rgbChannel), the opacity from
//                 component 3 (the volume); `volumes` = {components 0, 1, 2}.
// The gradient comes from the opacity component (as the fixed-point mapper computes it; the GPU mapper
// takes component 0's, which for RGBA data is the red channel).
//
// Independent components (IndependentComponentsOn, VTK's default): 2 to 4 components, each classified,
// gradient-opacity weighted and shaded by its own transfer function (Raycaster::setTransferFunctions)
// and its own gradient, combined per sample by the component weights as the fixed-point mapper
// combines them (RenderContract.h, "independent components"); the volume is component 0, `volumes` =
// {components 1, ...}. Composite blend only.
#include <memory>
#include <vector>

#include "core/volume/Volume.h"

namespace tessera::render {

enum class ComponentMode { Single, MappedColour, DirectRgb, Independent };

struct Components {
  ComponentMode mode = ComponentMode::Single;
  std::vector<std::shared_ptr<const volume::Volume>> volumes;
  // A mask of the volume's dims, any voxel type (RenderContract.h, "masks"); null: none.
  //   Binary  vtkGPUVolumeRayCastMapper's SetMaskTypeToBinary: a sample is taken only where the
  //           mask's voxel nearest to it is > 0, in every blend mode.
  //   Labels  its SetMaskTypeToLabelMap: the nearest voxel's value is the sample's label (truncated,
  //           clamped to [0, 65535]); in composite blend, a label with functions of its own
  //           (Raycaster::setLabelTransferFunctions) blends them with the volume's; one component only.
  enum class MaskKind { Binary, Labels };
  std::shared_ptr<const volume::Volume> mask;
  MaskKind maskKind = MaskKind::Binary;

  bool active() const { return mode != ComponentMode::Single || mask != nullptr; }
  bool dependentColour() const { return mode == ComponentMode::MappedColour || mode == ComponentMode::DirectRgb; }
  // Throws util::Error naming what does not fit `volume` (count, dims, type, an unallocated volume).
  void validate(const volume::Volume& volume) const;
};

}  // namespace tessera::render
