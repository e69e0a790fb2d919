// SPDX-License-Identifier: MIT
#pragma once
// The scenes of tessera-vtk-bench: the volumes, the presets and the orbit of views.
// Volumes (kinds): ct - the CT head, the head resampled to 512x512x432 ("big", tessera-bench's
// resampling, tests/bench/BenchScenes.h), the chest series and the chest resampled to 1024x1024x512
// int16 ("chest-big", 1 GiB; tests/bench/BenchSharedData.h); field - Marschner-Lobb 128^3 float32, whose
// ground truth is the exact field; scivis - bonsai, engine, heptane, fuel (uint8).
// Presets: bone, soft-tissue (shaded), xray (an unshaded ramp) and mip; CT scenes use the test presets
// of tests/support/TestScenes.h, the other kinds transfer functions of their own under the same names
// (presetDescription says which).
// Orbit: testing::orbitView about the vertical axis (the bounding sphere fits the image at zoom 1), or
// tessera-bench's orbit about y, x, z and a skewed axis (the box fits the image).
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
  std::string kind;  // ct, field, scivis
  std::shared_ptr<const volume::Volume> volume;
  double dataLo = 0.0, dataHi = 0.0;  // the source volume's scalar range: the X-ray ramp spans it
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

const std::vector<std::string>& allSceneNames();
bool knownScene(const std::string& name);

// head: the NRRD of the sample data (dataDir); big: the head resampled trilinearly on `threads` threads;
// chest, scivis: sharedDir; chest-big: the chest resampled; ml: the fixture.
SceneData loadScene(const std::string& name, const std::filesystem::path& dataDir,
                    const std::filesystem::path& sharedDir, int threads);

// The volume the ground truth is rendered from: for ml the exact field sampled on a grid `factor`
// times finer over the same box (so the difference to it includes the 128^3 grid's own error), for
// every other scene the scene's volume.
std::shared_ptr<const volume::Volume> truthVolume(const SceneData& scene, int factor);

struct Preset {
  std::string name;  // bone, soft-tissue, xray, mip
  transfer::TransferFunction tf;
  render::Appearance appearance;
  bool shaded() const { return appearance.shading.enabled; }
};

// bone and soft tissue shaded; xray: a ramp over the data range, unshaded; mip: maximum intensity.
Preset makePreset(const std::string& name, const SceneData& scene, double sampleDistance);
std::string presetDescription(const std::string& name, const std::string& kind);

struct OrbitStep {
  int index = 0;
  std::string segment = "y";              // y, x, z, skew
  double azimuth = 0.0, elevation = 0.0;  // degrees (with all segments: the angle within the segment, 0)
  render::View view;
};

struct OrbitSpec {
  int views = 12;                  // per segment
  std::vector<double> elevations;  // segment y only: view i at elevations[i % count]
  bool allSegments = false;
  bool parallel = false;
  int size = 512;
  double zoom = 1.0;
};

// y only: azimuths 360/views apart about the vertical axis (starting anterior); all segments:
// bench::makeOrbit's four turns.
std::vector<OrbitStep> makeOrbit(const volume::Geometry& g, const OrbitSpec& spec);

}  // namespace tessera::vtkbench
