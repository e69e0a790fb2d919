// SPDX-License-Identifier: MIT
#pragma once
// The three mappers under test, set up alike: every frame at full resolution (no interactive
// adjustment), the same sample distance in world units, all cores. The selector
// (vtkTesseraVolumeMapperSelector) sets what they share; the rest is set here per mapper.
#include <string>

#include "vtkSmartPointer.h"

class vtkVolumeMapper;

namespace tessera::vtkbench {

// name: tessera, fixed-point, gpu. threads > 0.
vtkSmartPointer<vtkVolumeMapper> makeMapper(const std::string& name, double sampleDistance, int threads);
// The settings makeMapper applied, in words (for the summary).
std::string mapperSettings(const std::string& name);
// "Tessera", "FixedPoint", "GPU".
std::string mapperLabel(const std::string& name);
// Milliseconds of Tessera's raycast in its last frame, NaN for the other mappers.
double tesseraRaycastMs(vtkVolumeMapper* mapper);
// Tessera's brick builds so far, -1 for the other mappers.
int tesseraBrickBuilds(vtkVolumeMapper* mapper);

}  // namespace tessera::vtkbench
