// SPDX-License-Identifier: MIT
#pragma once
// How a series' frames become a volume: the slice order, the geometry and, where the spacing is not
// uniform, which two input slices each output slice interpolates. Pure geometry (no GDCM), so that
// every case is tested directly as well as through written files.
//
// Rules (the tolerances are relative to the median gap between neighbouring slices):
//  * all frames must share the orientation (within 1e-4) and the pixel spacing (within 1e-4 mm);
//  * slices are ordered by their position along the normal row x column;
//  * a gap of zero (below 1% of the median) between distinct frames is refused (two volumes in one);
//  * positions must lie on one line (perpendicular offset from it at most 1% of the median gap plus
//    0.01 mm), otherwise the series is refused;
//  * that line's angle to the normal is the gantry tilt: above 0.01 degrees the k axis takes the line's
//    direction (a sheared, exact geometry) and a warning names the angle;
//  * gaps that differ from the median by more than 1% (plus 0.001 mm) make the stack non-uniform: it is
//    resampled onto the median gap, linearly between the neighbouring input slices, and a warning names
//    the smallest and largest gaps and any missing slices (gaps of about k times the median);
//  * one frame: the k spacing is the slice thickness (else the row spacing).
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/volume/Geometry.h"

namespace tessera::loaders {

struct DicomFrame;

struct StackInput {
  glm::dvec3 position{0.0};
  glm::dvec3 row{1.0, 0.0, 0.0}, column{0.0, 1.0, 0.0};
  glm::dvec2 pixelSpacing{1.0};  // along a row (between columns), along a column (between rows)
  double sliceThickness = 0.0;
  std::string name;  // "IM0042" or "file.dcm frame 3": how messages name it
};

struct StackPlan {
  volume::Geometry geometry;  // dims.x / dims.y from the caller; dims.z = output slices
  std::vector<int> order;     // input indices sorted along the normal
  // Output slice z = (1 - weight[z]) * input order[lower[z]] + weight[z] * input order[lower[z] + 1].
  std::vector<int> lower;
  std::vector<double> weight;
  bool resampled = false;
  double tiltDegrees = 0.0;
  std::vector<std::string> warnings;
};

// A scanned frame as planStack's input (named by its file, and frame number in multi-frame files).
StackInput stackInput(const DicomFrame& frame);

// Throws util::Error(source, "geometry", reason) when the frames do not form one volume.
StackPlan planStack(const std::vector<StackInput>& frames, int columns, int rows, const std::string& source);

}  // namespace tessera::loaders
