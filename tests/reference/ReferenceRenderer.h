// SPDX-License-Identifier: MIT
#pragma once
// tessera::reference::renderReference - the ground truth every fast path is measured against.
//
// A deliberately plain raycaster that follows core/render/RenderContract.h to the letter and nothing
// else: double precision throughout, the linear source volume read voxel by voxel (no bricking, no
// tables), the transfer function evaluated exactly (TransferFunction::evalColor / evalOpacity /
// evalGradientOpacity), one ray per pixel centre from render::RayGenerator, every lattice sample of
// the sampling box taken (no entry points, no empty-space or cell skipping), gradients recomputed from
// the voxels at every sample. Rows are spread over plain std::threads; every pixel is computed the same
// way on any thread count, so the image does not depend on it.
//
// Semantics in short (the contract's details are in RenderContract.h and in the .cpp):
//   ray in index space   o' = worldToIndex(origin), d' = inverse(indexToWorldMatrix) * direction, so the
//                        ray parameter t stays a world distance; sample n at t_n = n * sampleDistance;
//   composite            front to back, premultiplied, a' = correctOpacity(opacity(s) * gradOpacity(|g|),
//                        dt / unit), stop once alpha >= terminationThreshold; depth = t of the first
//                        sample with a' > 0;
//   maximum / minimum    the extreme scalar (first occurrence) classified once by colour and opacity,
//                        no opacity correction, no gradient opacity, no shading; pixel (rgb * a, a);
//                        depth = t of that sample;
//   average              the mean scalar classified the same way; depth = t of the first sample.
// A ray without samples gives rgba 0 and depth +infinity.
//
// Limits: slow by design (tens of gradient voxel reads per shaded sample); the volume's scalar range
// (Volume::minValue / maxValue, used to map non-finite voxels) must be current (Volume::updateRange).
// Throws util::Error for invalid settings, transfer function or an unallocated volume.
#include "core/render/Components.h"
#include "core/render/Image.h"
#include "core/render/RenderSettings.h"
#include "core/transfer/TransferFunction.h"
#include "core/volume/Volume.h"

#include <map>
#include <vector>

namespace tessera::reference {

// threads: 0 means one per hardware thread.
render::Image renderReference(const volume::Volume& volume, const transfer::TransferFunction& tf,
                              const render::Appearance& appearance, const render::View& view,
                              int threads = 0);
// With other components (Components.h; validated against `volume`, the opacity
// component): read voxel by voxel as the scalar is.
render::Image renderReference(const volume::Volume& volume, const render::Components& colour,
                              const transfer::TransferFunction& tf, const render::Appearance& appearance,
                              const render::View& view, int threads = 0);
// The functions of a volume with other components or a label map, as the engine takes them:
// per component (Raycaster::setTransferFunctions: a component without one takes component 0's, a
// missing weight is 1) and per label (setLabelTransferFunctions).
struct Functions {
  std::vector<transfer::TransferFunction> components;  // at least one
  std::vector<double> weights;
  std::map<int, transfer::TransferFunction> labels;
  double labelBlend = 1.0;
};
render::Image renderReference(const volume::Volume& volume, const render::Components& components,
                              const Functions& functions, const render::Appearance& appearance,
                              const render::View& view, int threads = 0);

}  // namespace tessera::reference
