// SPDX-License-Identifier: MIT
#include "tests/plugins/support/VtkScene.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <stdexcept>

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkContourValues.h"
#include "vtkImageData.h"
#include "vtkMatrix3x3.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVolume.h"
#include "vtkVolumeMapper.h"
#include "vtkVolumeProperty.h"
#include "vtkTesseraVolumeMapper.h"
#include "TesseraVtkBridge.h"

namespace tessera::testing {

vtkSmartPointer<vtkImageData> toVtkImage(const volume::Volume& v) {
  // The bridge's placed image, deep-copied: the tests write through their images' scalars.
  const std::shared_ptr<const volume::Volume> borrowed(&v, [](const volume::Volume*) {});
  auto img = vtkSmartPointer<vtkImageData>::New();
  img->DeepCopy(plugin::imageFromVolume(borrowed, true));
  return img;
}

std::shared_ptr<volume::Volume> withIdentityDirection(const volume::Volume& v) {
  const volume::Geometry& g = v.geometry();
  glm::ivec3 flip(0);
  for (int a = 0; a < 3; ++a)
    for (int r = 0; r < 3; ++r) {
      const double e = g.direction[a][r];
      if (r == a && std::abs(e) == 1.0) flip[a] = e < 0.0;
      else if (r != a && e != 0.0) throw std::invalid_argument("withIdentityDirection: direction is not diagonal");
    }
  volume::Geometry out = g;
  out.direction = glm::dmat3(1.0);
  out.origin = g.indexToWorld(glm::dvec3(flip) * glm::dvec3(g.dims - 1));
  auto result = std::make_shared<volume::Volume>(v.type(), out);
  const std::size_t bytes = volume::voxelSize(v.type());
  for (int k = 0; k < g.dims.z; ++k)
    for (int j = 0; j < g.dims.y; ++j)
      for (int i = 0; i < g.dims.x; ++i) {
        const int si = flip.x ? g.dims.x - 1 - i : i, sj = flip.y ? g.dims.y - 1 - j : j;
        const int sk = flip.z ? g.dims.z - 1 - k : k;
        std::memcpy(result->bytes() + result->linearIndex(i, j, k) * bytes, v.bytes() + v.linearIndex(si, sj, sk) * bytes,
                    bytes);
      }
  result->updateRange();
  return result;
}

vtkSmartPointer<vtkVolumeProperty> toVtkProperty(const transfer::TransferFunction& tf, const render::Appearance& ap) {
  auto p = vtkSmartPointer<vtkVolumeProperty>::New();
  plugin::applyTransfer(p, tf, ap);
  return p;
}

int toVtkBlend(render::BlendMode b) {
  switch (b) {
    case render::BlendMode::Composite: return vtkVolumeMapper::COMPOSITE_BLEND;
    case render::BlendMode::Maximum: return vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND;
    case render::BlendMode::Minimum: return vtkVolumeMapper::MINIMUM_INTENSITY_BLEND;
    case render::BlendMode::Average:
    case render::BlendMode::OpacityWeightedAverage: return vtkVolumeMapper::AVERAGE_INTENSITY_BLEND;
    case render::BlendMode::Additive: return vtkVolumeMapper::ADDITIVE_BLEND;
    case render::BlendMode::Isosurface: return vtkVolumeMapper::ISOSURFACE_BLEND;
  }
  return vtkVolumeMapper::COMPOSITE_BLEND;
}

VtkScene::VtkScene(vtkVolumeMapper* m, const std::shared_ptr<const volume::Volume>& v,
                   const transfer::TransferFunction& tf, const render::Appearance& ap, const render::View& view)
    : window(vtkSmartPointer<vtkRenderWindow>::New()), renderer(vtkSmartPointer<vtkRenderer>::New()),
      volume(vtkSmartPointer<vtkVolume>::New()), mapper(m) {
  window->SetMultiSamples(0);
  window->AddRenderer(renderer);
  renderer->SetBackground(0.0, 0.0, 0.0);
  mapper->SetInputData(toVtkImage(*v));
  mapper->SetBlendMode(toVtkBlend(ap.blend));
  // VTK's range is finite: an open end becomes the largest double.
  const double big = std::numeric_limits<double>::max();
  mapper->SetAverageIPScalarRange(std::clamp(ap.averageRange[0], -big, big), std::clamp(ap.averageRange[1], -big, big));
  if (auto* tessera = vtkTesseraVolumeMapper::SafeDownCast(m)) {
    if (ap.blend == render::BlendMode::Average) tessera->SetAverageIntensityModeToClassifiedMean();
    else tessera->SetAverageIntensityModeToOpacityWeighted();
  }
  if (view.crop.enabled) {
    const volume::Geometry& g = v->geometry();
    double planes[6];
    for (int a = 0; a < 3; ++a) {
      planes[2 * a] = g.origin[a] + view.crop.min[a] * g.spacing[a];
      planes[2 * a + 1] = g.origin[a] + view.crop.max[a] * g.spacing[a];
    }
    mapper->SetCropping(1);
    mapper->SetCroppingRegionPlanes(planes);
    mapper->SetCroppingRegionFlags(int(view.crop.regions));
  }
  volume->SetMapper(mapper);
  volume->SetProperty(toVtkProperty(tf, ap));
  renderer->AddVolume(volume);
  setView(view);
}

void VtkScene::setView(const render::View& view) {
  window->SetSize(view.width, view.height);
  plugin::applyCamera(renderer->GetActiveCamera(), view.camera);
  renderer->ResetCameraClippingRange();
}

render::Image VtkScene::renderAndCapture() {
  window->Render();
  const int* size = window->GetSize();
  return captureWindow(window, 0, 0, size[0], size[1]);
}

render::Image captureWindow(vtkRenderWindow* win, int x0, int y0, int w, int h) {
  auto data = vtkSmartPointer<vtkUnsignedCharArray>::New();
  win->GetRGBACharPixelData(x0, y0, x0 + w - 1, y0 + h - 1, 0, data);
  render::Image img(w, h);
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      const unsigned char* src = data->GetPointer(0) + (std::size_t(j) * w + i) * 4;
      float* dst = img.pixel(i, h - 1 - j);
      for (int c = 0; c < 3; ++c) dst[c] = src[c] / 255.0f;
      dst[3] = (src[0] | src[1] | src[2]) ? 1.0f : 0.0f;
    }
  return img;
}

ColorError compareColor(const render::Image& a, const render::Image& b, double threshold) {
  ColorError e;
  if (a.width != b.width || a.height != b.height) {
    e.maxAbs = std::numeric_limits<double>::infinity();
    return e;
  }
  double sum = 0.0;
  const std::size_t n = std::size_t(a.width) * a.height;
  for (std::size_t p = 0; p < n; ++p) {
    double worst = 0.0;
    for (int c = 0; c < 3; ++c) {
      const double d = std::abs(double(std::clamp(a.rgba[p * 4 + c], 0.0f, 1.0f)) -
                                double(std::clamp(b.rgba[p * 4 + c], 0.0f, 1.0f)));
      worst = std::max(worst, d);
      sum += d * d;
    }
    e.maxAbs = std::max(e.maxAbs, worst);
    if (worst > threshold) ++e.pixelsOver;
  }
  e.rmse = std::sqrt(sum / double(3 * n));
  e.psnr = e.rmse > 0.0 ? 20.0 * std::log10(1.0 / e.rmse) : std::numeric_limits<double>::infinity();
  return e;
}

void saveForInspection(const render::Image& img, const std::string& name) {
  const char* dir = std::getenv("TESSERA_TEST_IMAGES");
  if (!dir || !*dir) return;
  std::ofstream out(std::string(dir) + "/" + name + ".ppm", std::ios::binary);
  out << "P6\n" << img.width << " " << img.height << "\n255\n";
  for (std::size_t p = 0; p < std::size_t(img.width) * img.height; ++p)
    for (int c = 0; c < 3; ++c) out.put(char(std::lround(std::clamp(img.rgba[p * 4 + c], 0.0f, 1.0f) * 255.0f)));
}

}  // namespace tessera::testing
