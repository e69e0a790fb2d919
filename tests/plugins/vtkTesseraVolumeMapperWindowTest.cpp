// SPDX-License-Identifier: MIT
// vtkTesseraVolumeMapper and the render window: opaque geometry through the volume (with and without
// MSAA), a viewport that does not start at (0, 0), tiled rendering (vtkWindowToImageFilter with a
// scale), a 1x1 window and a window resized between frames. Bounds: support/MapperChecks.h.
#include <cmath>

#include "core/render/Camera.h"
#include "tests/plugins/support/MapperChecks.h"
#include "vtkActor.h"
#include "vtkImageData.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkWindowToImageFilter.h"

namespace tessera::testing {
namespace {

// A flat green square across the whole view, perpendicular to the view direction, halfway through the
// head, at a ray parameter between two lattice samples (so float depth cannot move a sample across it).
// Expected: the reference clipped at the square's plane, composited over green.
void opaquePlaneThroughTheHead(int multiSamples) {
  Scene s = headScene(true, true);
  const render::Camera& cam = s.view.camera;
  const glm::dvec3 fwd = cam.forward();
  const double d = std::floor(glm::dot(s.volume->geometry().centre() - cam.position, fwd)) + 0.5;
  const glm::dvec3 p = cam.position + d * fwd;
  glm::dvec3 right, up, f;
  cam.basis(right, up, f);
  const double half = 4.0 * cam.parallelScale;
  auto square = vtkSmartPointer<vtkPlaneSource>::New();
  const glm::dvec3 o = p - half * right - half * up, p1 = p + half * right - half * up, p2 = p - half * right + half * up;
  square->SetOrigin(o.x, o.y, o.z);
  square->SetPoint1(p1.x, p1.y, p1.z);
  square->SetPoint2(p2.x, p2.y, p2.z);
  auto pm = vtkSmartPointer<vtkPolyDataMapper>::New();
  pm->SetInputConnection(square->GetOutputPort());
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(pm);
  actor->GetProperty()->SetColor(0.0, 1.0, 0.0);
  actor->GetProperty()->LightingOff();

  VtkScene vs(exactMapper(), s.volume, s.tf, s.ap, s.view);
  vs.window->SetMultiSamples(multiSamples);
  vs.renderer->AddActor(actor);
  vs.renderer->ResetCameraClippingRange();
  const render::Image img = vs.renderAndCapture();

  Scene clipped = s;
  clipped.view.clipPlanes = {{p, -fwd}};
  render::Image expected = reference(clipped);
  for (std::size_t q = 0; q < expected.rgba.size() / 4; ++q) expected.rgba[q * 4 + 1] += 1.0f - expected.rgba[q * 4 + 3];
  expectClose(img, expected, "opaque square through the head, MSAA " + std::to_string(multiSamples));
}

TEST(vtkTesseraVolumeMapperWindow, OpaqueGeometryStopsTheRays) { opaquePlaneThroughTheHead(0); }
TEST(vtkTesseraVolumeMapperWindow, OpaqueGeometryStopsTheRaysInAMultisampledWindow) { opaquePlaneThroughTheHead(4); }

// A renderer in the middle of a larger window: rays and drawing use the renderer's own viewport.
TEST(vtkTesseraVolumeMapperWindow, ViewportNotAtTheOrigin) {
  Scene s = headScene(true, false);
  VtkScene vs(exactMapper(), s.volume, s.tf, s.ap, s.view);
  vs.window->SetSize(300, 240);
  vs.renderer->SetViewport(0.2, 0.25, 0.8, 0.9);
  vs.window->Render();
  int w = 0, h = 0, x0 = 0, y0 = 0;
  vs.renderer->GetTiledSizeAndOrigin(&w, &h, &x0, &y0);
  ASSERT_GT(x0, 0);
  ASSERT_GT(y0, 0);
  const render::Image img = captureWindow(vs.window, x0, y0, w, h);
  s.view.width = w;
  s.view.height = h;
  expectClose(img, reference(s), "viewport offset");
}

// vtkWindowToImageFilter with a scale renders tiles with a moved window centre and a narrower view.
TEST(vtkTesseraVolumeMapperWindow, TiledRenderingThroughWindowToImage) {
  Scene s = headScene(true, false, 96);
  VtkScene vs(exactMapper(), s.volume, s.tf, s.ap, s.view);
  vs.window->SetSize(120, 90);
  vs.window->Render();
  auto grab = vtkSmartPointer<vtkWindowToImageFilter>::New();
  grab->SetInput(vs.window);
  grab->SetScale(2);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  vtkImageData* out = grab->GetOutput();
  int dims[3];
  out->GetDimensions(dims);
  ASSERT_EQ(dims[0], 240);
  ASSERT_EQ(dims[1], 180);
  render::Image img(dims[0], dims[1]);
  auto* px = vtkUnsignedCharArray::SafeDownCast(out->GetPointData()->GetScalars());
  for (int j = 0; j < dims[1]; ++j)
    for (int i = 0; i < dims[0]; ++i)
      for (int c = 0; c < 3; ++c) img.pixel(i, dims[1] - 1 - j)[c] = px->GetValue((std::size_t(j) * dims[0] + i) * 3 + c) / 255.0f;
  s.view.width = dims[0];
  s.view.height = dims[1];
  expectClose(img, reference(s), "2x2 tiles");
}

TEST(vtkTesseraVolumeMapperWindow, OneByOneWindow) {
  Scene s = headScene(true, false, 1);
  VtkScene vs(exactMapper(), s.volume, s.tf, s.ap, s.view);
  const render::Image img = vs.renderAndCapture();
  ASSERT_EQ(img.width, 1);
  expectClose(img, reference(s), "1x1 window");
}

TEST(vtkTesseraVolumeMapperWindow, ResizedBetweenFrames) {
  Scene s = headScene(true, false, 160);
  VtkScene vs(exactMapper(), s.volume, s.tf, s.ap, s.view);
  for (const auto& [w, h] : {std::pair{160, 120}, std::pair{100, 150}, std::pair{173, 61}}) {
    s.view.width = w;
    s.view.height = h;
    vs.setView(s.view);
    expectClose(vs.renderAndCapture(), reference(s), std::to_string(w) + "x" + std::to_string(h));
  }
}

}  // namespace
}  // namespace tessera::testing
