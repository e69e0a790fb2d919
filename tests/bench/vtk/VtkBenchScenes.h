// SPDX-License-Identifier: MIT
#pragma once
// The scenes of tessera-vtk-bench: the volumes (the CT head, and the head resampled to 512x512x432 with
// tessera-bench's resampling, tests/bench/BenchScenes.h), the presets (the test presets of
// tests/support/TestScenes.h) and the orbit of views (testing::orbitView: the bounding sphere fits the
// image at zoom 1).
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/render/RenderSettings.h"
#include "core/transfer/TransferFunction.h"
#include "core/volume/Volume.h"

namespace tessera::vtkbench {

struct SceneData {
  std::string name, description, preparation;
  std::shared_ptr<const volume::Volume> volume;
  double headLo = 0.0, headHi = 0.0;  // the head's scalar range (HU): the X-ray ramp spans it
  double preparationMs = 0.0;
  bool reoriented = false;  // the head's voxels were reordered to an identity direction (see below)
};

// The same voxels at the same world positions, stored so that the direction matrix is the identity:
// reversed axes have their voxel order reversed and the origin moved to the other end. With the head's
// direction diag(1, -1, 1) (LPS) as vtkImageData's direction matrix, VTK 9.1's fixed-point mapper renders
// the volume mirrored (it ignores the matrix) and its GPU mapper draws next to nothing, so every mapper
// and the reference get the volume in this form. Throws std::invalid_argument unless the direction is
// diagonal with entries +-1.
volume::Volume withIdentityDirection(const volume::Volume& v);

// head: the NRRD of the sample data; big: the head resampled trilinearly on `threads` threads.
SceneData loadScene(const std::string& name, const std::filesystem::path& dataDir, int threads);

struct Preset {
  std::string name;  // bone, soft-tissue, xray
  transfer::TransferFunction tf;
  render::Appearance appearance;
  bool shaded() const { return appearance.shading.enabled; }
};

// bone and soft tissue shaded; xray: xrayRampTF over the head's range, unshaded.
Preset makePreset(const std::string& name, const SceneData& scene, double sampleDistance);
std::string presetDescription(const std::string& name);

struct OrbitStep {
  int index = 0;
  double azimuth = 0.0, elevation = 0.0;  // degrees
  render::View view;
};

// views azimuths 360/views apart about the vertical axis (starting anterior), view i at elevation
// elevations[i % count]; zoom 1.
std::vector<OrbitStep> makeOrbit(const volume::Geometry& g, int views, const std::vector<double>& elevations,
                                 bool parallel, int size);

}  // namespace tessera::vtkbench
