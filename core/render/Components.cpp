// SPDX-License-Identifier: MIT
#include "core/render/Components.h"

#include <string>

#include "core/util/Error.h"

namespace tessera::render {

void Components::validate(const volume::Volume& opacity) const {
  auto fail = [](const std::string& reason) { throw util::Error("<engine>", "components", reason); };
  switch (mode) {
    case ComponentMode::Single:
      if (!volumes.empty()) fail("a single component has no other volumes, got " + std::to_string(volumes.size()));
      break;
    case ComponentMode::MappedColour:
    case ComponentMode::DirectRgb: {
      const std::size_t wanted = mode == ComponentMode::MappedColour ? 1 : 3;
      if (volumes.size() != wanted)
        fail("need " + std::to_string(wanted) + " colour volume(s) for this mode, got " + std::to_string(volumes.size()));
      break;
    }
    case ComponentMode::Independent:
      if (volumes.empty() || volumes.size() > 3)
        fail("independent components are 2 to 4, got " + std::to_string(volumes.size() + 1));
      break;
  }
  if (mask && maskKind == MaskKind::Labels && mode != ComponentMode::Single)
    fail("a label-map mask needs a single component (as vtkGPUVolumeRayCastMapper renders it)");
  if (mask) {
    if (mask->voxelCount() == 0 || mask->byteSize() != mask->voxelCount() * volume::voxelSize(mask->type()))
      fail("the mask holds no voxels");
    if (mask->dims() != opacity.dims())
      fail("the mask has dims " + std::to_string(mask->dims().x) + "x" + std::to_string(mask->dims().y) + "x" +
           std::to_string(mask->dims().z) + ", the volume " + std::to_string(opacity.dims().x) + "x" +
           std::to_string(opacity.dims().y) + "x" + std::to_string(opacity.dims().z));
  }
  for (std::size_t i = 0; i < volumes.size(); ++i) {
    const volume::Volume* v = volumes[i].get();
    const std::string which = "component " + std::to_string(mode == ComponentMode::Independent ? i + 1 : i);
    if (!v || v->voxelCount() == 0 || v->byteSize() != v->voxelCount() * volume::voxelSize(v->type()))
      fail(which + " holds no voxels");
    if (v->dims() != opacity.dims())
      fail(which + " has dims " + std::to_string(v->dims().x) + "x" + std::to_string(v->dims().y) + "x" +
           std::to_string(v->dims().z) + ", the volume " + std::to_string(opacity.dims().x) + "x" +
           std::to_string(opacity.dims().y) + "x" + std::to_string(opacity.dims().z));
    if (v->type() != opacity.type())
      fail(which + " is " + std::string(volume::voxelTypeName(v->type())) + ", the volume " +
           std::string(volume::voxelTypeName(opacity.type())));
  }
}

}  // namespace tessera::render
