// SPDX-License-Identifier: MIT
#pragma once
// The three mappers under test, set up alike: every frame at full resolution (no interactive
// adjustment), the same sample distance in world units, all cores. The selector
// (vtkTesseraVolumeMapperSelector) sets what they share; the rest is set here per mapper.
#include <string>

#include "vtkSmartPointer.h"

class vtkVolumeMapper;

namespace tessera::vtkbench {

// A mapper name of the command line: a kind (tessera, fixed-point, gpu) and, for Tessera, a setting:
// "tessera-stepF" samples at F x the run's sample distance, "tessera-noaccel" turns every acceleration
// off (SetAccelerations(false): the same image, the time without them).
struct MapperSpec {
  std::string kind;
  double stepFactor = 1.0;
  bool accelerations = true;
};
// Throws std::invalid_argument for an unknown name.
MapperSpec mapperSpec(const std::string& name);

// name: as above. threads > 0.
vtkSmartPointer<vtkVolumeMapper> makeMapper(const std::string& name, double sampleDistance, int threads);
// The settings makeMapper applied, in words (for the summary).
std::string mapperSettings(const std::string& name);
// "Tessera", "Tessera step 0.5x", "Tessera no accel.", "FixedPoint", "GPU".
std::string mapperLabel(const std::string& name);
// Milliseconds of Tessera's raycast in its last frame, NaN for the other mappers.
double tesseraRaycastMs(vtkVolumeMapper* mapper);
// Tessera's brick builds so far, -1 for the other mappers.
int tesseraBrickBuilds(vtkVolumeMapper* mapper);

}  // namespace tessera::vtkbench
