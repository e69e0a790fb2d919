// SPDX-License-Identifier: MIT
#pragma once
// tessera::gui::tfPhantom - a small synthetic chest CT in HU (int16, 80 x 64 x 80 voxels of 4 mm, LPS)
// that preset thumbnails are rendered on while no volume is loaded: air -1000, a fat layer -100 under
// the skin, soft tissue 40, two lungs -850, a contrast-filled aorta and heart chambers 300, a spine
// 700 with a 1200 cortex, and ribs 900. Edges are anti-aliased (2 x 2 x 2 samples per voxel), so the
// values between tissues occur as in a real scan's partial-volume voxels. Built once, then shared.
#include <memory>

#include "core/volume/Volume.h"

namespace tessera::gui {

std::shared_ptr<const volume::Volume> tfPhantom();

}  // namespace tessera::gui
