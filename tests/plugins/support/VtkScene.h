// SPDX-License-Identifier: MIT
#pragma once
// tessera::testing - an engine scene (volume, transfer function, appearance, view) built as VTK objects,
// so that the same scene can be rendered by the reference renderer and by any VTK volume mapper in a
// real render window; and the window read back as a premultiplied RGBA image over black.
// Shared by the mapper tests and the mapper benchmark.
#include <memory>
#include <string>

#include "core/render/Image.h"
#include "core/render/RenderSettings.h"
#include "core/transfer/TransferFunction.h"
#include "core/volume/Volume.h"
#include "vtkSmartPointer.h"

class vtkCamera;
class vtkImageData;
class vtkRenderWindow;
class vtkRenderer;
class vtkVolume;
class vtkVolumeMapper;
class vtkVolumeProperty;

namespace tessera::testing {

// The volume as a placed vtkImageData (TesseraVtkBridge.h's imageFromVolume), with its own copy of the
// voxels: the tests write through it.
vtkSmartPointer<vtkImageData> toVtkImage(const volume::Volume& v);
// The same voxels in the same world places with an identity direction matrix, for mappers that ignore
// direction matrices (vtkFixedPointVolumeRayCastMapper in VTK 9.1): axes whose direction is -1 are
// flipped. The direction must be diagonal with entries +-1 (throws std::invalid_argument otherwise).
std::shared_ptr<volume::Volume> withIdentityDirection(const volume::Volume& v);
// A new property with the bridge's applyTransfer.
vtkSmartPointer<vtkVolumeProperty> toVtkProperty(const transfer::TransferFunction& tf, const render::Appearance& ap);
// vtkVolumeMapper blend mode constant for the appearance's blend.
int toVtkBlend(render::BlendMode b);

// A window with one renderer (black background) holding one vtkVolume with the mapper.
struct VtkScene {
  vtkSmartPointer<vtkRenderWindow> window;
  vtkSmartPointer<vtkRenderer> renderer;
  vtkSmartPointer<vtkVolume> volume;
  vtkSmartPointer<vtkVolumeMapper> mapper;

  // Sets input, property, blend, camera and window size from the engine scene; multisamples 0.
  VtkScene(vtkVolumeMapper* mapper, const std::shared_ptr<const volume::Volume>& v, const transfer::TransferFunction& tf,
           const render::Appearance& ap, const render::View& view);
  void setView(const render::View& view);
  // Renders and reads the window back: RGB over black as premultiplied colour, alpha 1 where any
  // colour arrived (the window has no usable alpha), rows from the top.
  render::Image renderAndCapture();
};

// The window's pixels (rows from the top) of the region x0, y0 (from the bottom, GL style), w x h.
render::Image captureWindow(vtkRenderWindow* win, int x0, int y0, int w, int h);

// Compares colour only (alpha of a window capture is not meaningful): max abs and PSNR over RGB of the
// premultiplied images composited over black.
struct ColorError {
  double maxAbs = 0.0;
  double rmse = 0.0;
  double psnr = 0.0;
  std::size_t pixelsOver = 0;  // pixels whose max channel error exceeds the threshold given
};
ColorError compareColor(const render::Image& a, const render::Image& b, double threshold = 8.0 / 255.0);

// Writes the image over black as binary PPM when $TESSERA_TEST_IMAGES names a folder (for looking at
// test scenes); does nothing otherwise.
void saveForInspection(const render::Image& img, const std::string& name);

}  // namespace tessera::testing
