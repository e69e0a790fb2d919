// SPDX-License-Identifier: MIT
#pragma once
// A single slice as a slab that can be rendered. The rendering contract samples the box of voxel
// centres, which has no thickness along an axis with one voxel (a single CT slice, a scout): such a
// volume renders as nothing. asSlab gives each such axis two identical layers, one spacing apart and
// centred on the original one, so the box has the slice's thickness (its spacing along that axis: the
// DICOM loader sets it to Slice Thickness). Every value is unchanged - interpolating between two equal
// layers gives the slice - and the slab lies where the slice is in the world.
#include "core/volume/Volume.h"

namespace tessera::volume {

// Whether some axis of the geometry has a single voxel.
bool hasSingleVoxelAxis(const Geometry& geometry);

// The volume with every single-voxel axis doubled as above (a plain copy when there is none).
Volume asSlab(const Volume& volume);

}  // namespace tessera::volume
