// SPDX-License-Identifier: MIT
#include "core/render/ColourComponents.h"

#include <string>

#include "core/util/Error.h"

namespace tessera::render {

void ColourComponents::validate(const volume::Volume& opacity) const {
  auto fail = [](const std::string& reason) { throw util::Error("<engine>", "colour components", reason); };
  const std::size_t wanted = source == ColourSource::MappedComponent ? 1 : source == ColourSource::DirectRgb ? 3 : 0;
  if (volumes.size() != wanted)
    fail("need " + std::to_string(wanted) + " volume(s) for this colour source, got " + std::to_string(volumes.size()));
  for (std::size_t i = 0; i < volumes.size(); ++i) {
    const volume::Volume* v = volumes[i].get();
    const std::string which = "component " + std::to_string(i);
    if (!v || v->voxelCount() == 0 || v->byteSize() != v->voxelCount() * volume::voxelSize(v->type()))
      fail(which + " holds no voxels");
    if (v->dims() != opacity.dims())
      fail(which + " has dims " + std::to_string(v->dims().x) + "x" + std::to_string(v->dims().y) + "x" +
           std::to_string(v->dims().z) + ", the opacity component " + std::to_string(opacity.dims().x) + "x" +
           std::to_string(opacity.dims().y) + "x" + std::to_string(opacity.dims().z));
    if (v->type() != opacity.type())
      fail(which + " is " + std::string(volume::voxelTypeName(v->type())) + ", the opacity component " +
           std::string(volume::voxelTypeName(opacity.type())));
  }
}

}  // namespace tessera::render
