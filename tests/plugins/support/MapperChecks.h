// SPDX-License-Identifier: MIT
#pragma once
// Shared by the mapper tests: the standard scenes, a mapper configured for exact comparisons and the
// "same image as the reference" check with its stated bounds. The window holds 8-bit colour, so "the
// same image" means: every pixel within kMaxStep (two 8-bit steps: the drawn image and the window
// are both quantised) and PSNR >= kPsnrBound. Measured on the CT head: max abs 0.5 step, 65-66 dB.
#include <gtest/gtest.h>

#include <iostream>
#include <memory>
#include <string>

#include "core/render/RenderSettings.h"
#include "core/transfer/TransferFunction.h"
#include "core/volume/Volume.h"
#include "tests/plugins/support/VtkScene.h"
#include "tests/reference/ReferenceRenderer.h"
#include "tests/support/TestScenes.h"
#include "vtkFixedPointVolumeRayCastMapper.h"
#include "vtkSmartPointer.h"
#include "vtkTesseraVolumeMapper.h"

namespace tessera::testing {

constexpr double kPsnrBound = 55.0;     // dB over the whole image, RGB over black
constexpr double kMaxStep = 2.0 / 255;  // per pixel

struct Scene {
  std::shared_ptr<const volume::Volume> volume;
  transfer::TransferFunction tf;
  render::Appearance ap;
  render::View view;
};

inline Scene headScene(bool shaded, bool parallel, int size = 160) {
  Scene s;
  s.volume = ctHead();
  s.tf = boneTF();
  s.ap = appearance(shaded, 1.0);
  s.view = orbitView(s.volume->geometry(), 30.0, 15.0, parallel, size);
  return s;
}

// vtkFixedPointVolumeRayCastMapper at a fixed sample distance and full image resolution (no automatic
// adjustment of either), as the comparisons need it.
inline vtkSmartPointer<vtkFixedPointVolumeRayCastMapper> fixedPointMapper(float sampleDistance) {
  auto m = vtkSmartPointer<vtkFixedPointVolumeRayCastMapper>::New();
  m->SetSampleDistance(sampleDistance);
  m->SetAutoAdjustSampleDistances(0);
  m->SetImageSampleDistance(1.0f);
  return m;
}

// Full resolution on every frame, all cores.
inline vtkSmartPointer<vtkTesseraVolumeMapper> exactMapper() {
  auto m = vtkSmartPointer<vtkTesseraVolumeMapper>::New();
  m->SetSampleDistance(1.0);
  m->SetAutoAdjustImageSubsampling(false);
  return m;
}

inline render::Image reference(const Scene& s) { return reference::renderReference(*s.volume, s.tf, s.ap, s.view); }

// Premultiplied colour over black with alpha 1, as a window shows it.
inline render::Image overBlack(render::Image img) {
  for (std::size_t p = 0; p < img.rgba.size() / 4; ++p) img.rgba[p * 4 + 3] = 1.0f;
  return img;
}

inline std::string testName() { return ::testing::UnitTest::GetInstance()->current_test_info()->name(); }

inline ColorError expectClose(const render::Image& window, const render::Image& expected, const std::string& what,
                              double psnr = kPsnrBound, double maxStep = kMaxStep) {
  saveForInspection(window, testName() + "-window");
  saveForInspection(expected, testName() + "-expected");
  const ColorError e = compareColor(window, overBlack(expected), maxStep);
  EXPECT_GE(e.psnr, psnr) << what << ": PSNR " << e.psnr << " dB, max abs " << e.maxAbs;
  EXPECT_EQ(e.pixelsOver, 0u) << what << ": " << e.pixelsOver << " pixels over " << maxStep * 255
                              << " steps (max abs " << e.maxAbs * 255 << " steps)";
  std::cout << "[ measured ] " << what << ": PSNR " << e.psnr << " dB, RMSE " << e.rmse << ", max abs "
            << e.maxAbs * 255 << " steps\n";
  return e;
}

// Share of pixels with visible colour.
inline double litFraction(const render::Image& img) {
  std::size_t lit = 0;
  for (std::size_t p = 0; p < img.rgba.size() / 4; ++p)
    if (img.rgba[p * 4] + img.rgba[p * 4 + 1] + img.rgba[p * 4 + 2] > 0.02f) ++lit;
  return double(lit) / double(img.rgba.size() / 4);
}

}  // namespace tessera::testing
