// SPDX-License-Identifier: MIT
#pragma once
// tessera::render::ColourComponents - a multi-component volume whose colour comes from other components
// than the one that gives opacity (VTK's dependent components, vtkVolumeProperty::IndependentComponentsOff).
//
// The engine renders the opacity component as its volume (Raycaster::setVolume): opacity, gradient
// opacity, the gradient for shading and every skip come from it alone, so every acceleration stays
// exact. The colour components only replace the transfer function's colour at the samples that are
// drawn (RenderContract.h, "colour from components"):
//   MappedComponent  two components: the colour function evaluated at component 0 (its own value
//                    range), the opacity from component 1 - vtkFixedPointVolumeRayCastMapper's and
//                    vtkGPUVolumeRayCastMapper's two-component dependent mode;
//   DirectRgb        four components: RGB straight from components 0, 1, 2 (rgbChannel), opacity from
//                    component 3 - their RGBA mode.
// The gradient comes from the opacity component (as the fixed-point mapper computes it; the GPU mapper
// takes component 0's, which for RGBA data is the red channel).
#include <memory>
#include <vector>

#include "core/volume/Volume.h"

namespace tessera::render {

enum class ColourSource { TransferFunction, MappedComponent, DirectRgb };

struct ColourComponents {
  ColourSource source = ColourSource::TransferFunction;
  // MappedComponent: one volume, DirectRgb: three; each of the opacity volume's dims and voxel type.
  std::vector<std::shared_ptr<const volume::Volume>> volumes;

  bool active() const { return source != ColourSource::TransferFunction; }
  // Throws util::Error naming what does not fit `opacity` (count, dims, type, an unallocated volume).
  void validate(const volume::Volume& opacity) const;
};

}  // namespace tessera::render
