// SPDX-License-Identifier: MIT
// vtkTesseraVolumeMapper in real render windows (Xvfb, Mesa llvmpipe), against the reference renderer
// on the same scene. The window holds 8-bit colour, so "the same image" means: every pixel within
// kMaxStep (two 8-bit steps: the drawn image and the window are both quantised) and PSNR >= kPsnrBound.
// Measured on the CT head: max abs 0.5 step, PSNR 65-66 dB. Tests with other bounds say why.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include "core/render/Raycaster.h"
#include "core/render/RenderContract.h"
#include "tests/plugins/support/VtkScene.h"
#include "tests/reference/ReferenceRenderer.h"
#include "tests/support/TestScenes.h"
#include "vtkActor.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCommand.h"
#include "vtkFixedPointVolumeRayCastMapper.h"
#include "vtkImageData.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPlane.h"
#include "vtkPlaneCollection.h"
#include "vtkPlaneSource.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTesseraVolumeMapper.h"
#include "vtkTesseraVolumeMapperSelector.h"
#include "vtkTransform.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkWindowToImageFilter.h"
#include "vtkPointData.h"
#include "vtkUnsignedCharArray.h"

namespace tessera::testing {
namespace {

using render::Appearance;
using render::View;

constexpr double kPsnrBound = 55.0;     // dB over the whole image, RGB over black
constexpr double kMaxStep = 2.0 / 255;  // per pixel
constexpr double kOverFraction = 0.0;   // share of pixels allowed above kMaxStep

struct Scene {
  std::shared_ptr<const volume::Volume> volume;
  transfer::TransferFunction tf;
  Appearance ap;
  View view;
};

Scene headScene(bool shaded, bool parallel, int size = 192) {
  Scene s;
  s.volume = ctHead();
  s.tf = boneTF();
  s.ap = appearance(shaded, 1.0);
  s.view = orbitView(s.volume->geometry(), 30.0, 15.0, parallel, size);
  return s;
}

vtkTesseraVolumeMapper* newMapper() {
  auto* m = vtkTesseraVolumeMapper::New();
  m->SetSampleDistance(1.0);
  m->SetAutoAdjustImageSubsampling(false);
  return m;
}

render::Image reference(const Scene& s) { return reference::renderReference(*s.volume, s.tf, s.ap, s.view); }

// The reference composited over black, as the window shows it.
render::Image overBlack(render::Image img) {
  for (std::size_t p = 0; p < img.rgba.size() / 4; ++p) img.rgba[p * 4 + 3] = 1.0f;
  return img;
}

void expectClose(const render::Image& window, const render::Image& ref, const char* what,
                 double psnr = kPsnrBound, double maxStep = kMaxStep, double overFraction = kOverFraction) {
  const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
  saveForInspection(window, name + "-window");
  saveForInspection(overBlack(ref), name + "-reference");
  const ColorError e = compareColor(window, overBlack(ref), maxStep);
  const double over = double(e.pixelsOver) / double(std::size_t(ref.width) * ref.height);
  EXPECT_GE(e.psnr, psnr) << what << ": PSNR " << e.psnr << " dB, max abs " << e.maxAbs;
  EXPECT_LE(over, overFraction) << what << ": " << e.pixelsOver << " pixels over " << maxStep * 255
                                << " steps (max abs " << e.maxAbs * 255 << " steps)";
  std::cout << "[ measured ] " << what << ": PSNR " << e.psnr << " dB, RMSE " << e.rmse << ", max abs "
            << e.maxAbs << ", over " << over * 100 << "%\n";
}

double litFraction(const render::Image& img) {
  std::size_t lit = 0;
  for (std::size_t p = 0; p < img.rgba.size() / 4; ++p)
    if (img.rgba[p * 4] + img.rgba[p * 4 + 1] + img.rgba[p * 4 + 2] > 0.02f) ++lit;
  return double(lit) / double(img.rgba.size() / 4);
}

TEST(vtkTesseraVolumeMapper, MatchesTheReferenceShadedPerspective) {
  const Scene s = headScene(true, false);
  VtkScene vs(vtkSmartPointer<vtkTesseraVolumeMapper>::Take(newMapper()), s.volume, s.tf, s.ap, s.view);
  const render::Image img = vs.renderAndCapture();
  EXPECT_GT(litFraction(img), 0.1) << "the head must be visible";
  expectClose(img, reference(s), "bone, shaded, perspective");
}

TEST(vtkTesseraVolumeMapper, MatchesTheReferenceUnshadedParallel) {
  Scene s = headScene(false, true);
  s.tf = softTissueTF();
  VtkScene vs(vtkSmartPointer<vtkTesseraVolumeMapper>::Take(newMapper()), s.volume, s.tf, s.ap, s.view);
  expectClose(vs.renderAndCapture(), reference(s), "soft tissue, unshaded, parallel");
}

}  // namespace
}  // namespace tessera::testing
