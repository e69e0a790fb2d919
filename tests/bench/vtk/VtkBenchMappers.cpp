// SPDX-License-Identifier: MIT
#include "tests/bench/vtk/VtkBenchMappers.h"

#include <charconv>
#include <cmath>
#include <stdexcept>

#include "tests/bench/BenchReport.h"
#include "vtkFixedPointVolumeRayCastMapper.h"
#include "vtkGPUVolumeRayCastMapper.h"
#include "vtkTesseraVolumeMapper.h"
#include "vtkTesseraVolumeMapperSelector.h"

namespace tessera::vtkbench {

MapperSpec mapperSpec(const std::string& name) {
  MapperSpec s;
  const std::string step = "tessera-step";
  if (name == "tessera" || name == "fixed-point" || name == "gpu") {
    s.kind = name;
  } else if (name == "tessera-noaccel") {
    s.kind = "tessera";
    s.accelerations = false;
  } else if (name.rfind(step, 0) == 0) {
    s.kind = "tessera";
    const std::string f = name.substr(step.size());
    const auto [end, ec] = std::from_chars(f.data(), f.data() + f.size(), s.stepFactor);
    if (ec != std::errc() || end != f.data() + f.size() || !(s.stepFactor > 0.0) || s.stepFactor > 100.0)
      throw std::invalid_argument("mapper " + name + ": tessera-stepF wants a factor in (0, 100]");
  } else {
    throw std::invalid_argument("unknown mapper " + name);
  }
  return s;
}

vtkSmartPointer<vtkVolumeMapper> makeMapper(const std::string& name, double sampleDistance, int threads) {
  const MapperSpec spec = mapperSpec(name);
  sampleDistance *= spec.stepFactor;
  const int kind = vtkTesseraVolumeMapperSelector::KindFromName(spec.kind.c_str());
  auto m = vtkSmartPointer<vtkVolumeMapper>::Take(vtkTesseraVolumeMapperSelector::CreateMapper(kind));
  if (!m) throw std::invalid_argument("unknown mapper " + name);
  // Sample distance in world units, not locked to the spacing; no interactive coarsening (Tessera:
  // image subsampling 1; fixed point: AutoAdjustSampleDistances off, ImageSampleDistance 1; GPU:
  // AutoAdjustSampleDistances off).
  vtkTesseraVolumeMapperSelector::SetSampleDistance(m, sampleDistance);
  vtkTesseraVolumeMapperSelector::SetInteractiveAdjustment(m, false);
  if (auto* t = vtkTesseraVolumeMapper::SafeDownCast(m)) {
    t->SetNumberOfThreads(threads);
    t->SetAccelerations(spec.accelerations);
  } else if (auto* f = vtkFixedPointVolumeRayCastMapper::SafeDownCast(m)) {
    f->SetNumberOfThreads(threads);
    f->SetImageSampleDistance(1.0f);
  } else if (auto* g = vtkGPUVolumeRayCastMapper::SafeDownCast(m)) {
    g->SetImageSampleDistance(1.0f);
    g->SetUseJittering(0);
  }
  return m;
}

std::string mapperSettings(const std::string& name) {
  const MapperSpec spec = mapperSpec(name);
  if (name != spec.kind)
    return mapperLabel(name) + ": as Tessera below, with the sample distance x " +
           bench::fixed(spec.stepFactor, 2) + (spec.accelerations ? "" : ", every acceleration off");
  if (name == "tessera")
    return "vtkTesseraVolumeMapper: SampleDistance = the sample distance, LockSampleDistanceToInputSpacing "
           "off, "
           "AutoAdjustImageSubsampling off, ImageSubsampling 1, NumberOfThreads = --threads, all "
           "accelerations "
           "on (the default), float arithmetic, trilinear interpolation, gradients from central differences";
  if (name == "fixed-point")
    return "vtkFixedPointVolumeRayCastMapper: SampleDistance = the sample distance, "
           "LockSampleDistanceToInputSpacing off, AutoAdjustSampleDistances off, ImageSampleDistance 1, "
           "NumberOfThreads = --threads; VTK's own choices stay: fixed-point ray positions and compositing "
           "(15 "
           "fractional bits), colour and opacity tabulated at up to 32768 entries over the scalar range, "
           "gradient magnitudes in 8 bits, shading from normals computed once per volume and quantised to "
           "VTK's 2-byte direction encoding, lit per encoded direction";
  if (name == "gpu")
    return "vtkOpenGLGPUVolumeRayCastMapper (OpenGL, here Mesa's software rasteriser): SampleDistance = the "
           "sample distance, LockSampleDistanceToInputSpacing off, AutoAdjustSampleDistances off, "
           "ImageSampleDistance 1, UseJittering off; ray marching in a fragment shader over a 3D texture, "
           "gradients from central differences in the shader, transfer functions in 1D textures";
  return name;
}

std::string mapperLabel(const std::string& name) {
  const MapperSpec spec = mapperSpec(name);
  if (!spec.accelerations) return "Tessera no accel.";
  if (spec.kind == "tessera" && name != "tessera")
    return "Tessera step " + bench::fixed(spec.stepFactor, 2) + "x";
  if (name == "tessera") return "Tessera";
  if (name == "fixed-point") return "FixedPoint";
  if (name == "gpu") return "GPU";
  return name;
}

double tesseraRaycastMs(vtkVolumeMapper* mapper) {
  auto* t = vtkTesseraVolumeMapper::SafeDownCast(mapper);
  return t ? t->GetLastRaycastMs() : std::nan("");
}

int tesseraBrickBuilds(vtkVolumeMapper* mapper) {
  auto* t = vtkTesseraVolumeMapper::SafeDownCast(mapper);
  return t ? t->GetBrickBuildCount() : -1;
}

}  // namespace tessera::vtkbench
