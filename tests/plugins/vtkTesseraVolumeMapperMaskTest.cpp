// SPDX-License-Identifier: MIT
// Masks through vtkTesseraVolumeMapper, as vtkGPUVolumeRayCastMapper takes them (issue 17 item 9):
// a binary mask (SetMaskInput, SetMaskTypeToBinary) against the reference renderer with the same mask
// and against the GPU mapper with it; mask edits rebrick; a label map with per-label functions.
#include <iostream>
#include <map>

#include "core/render/Components.h"
#include "tests/plugins/support/MapperChecks.h"
#include "vtkGPUVolumeRayCastMapper.h"
#include "vtkColorTransferFunction.h"
#include "vtkImageData.h"
#include "vtkRenderWindow.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

namespace tessera::testing {
namespace {

// Inside (255) within a ball around the volume's centre and below a slanted plane, 0 elsewhere.
std::shared_ptr<volume::Volume> ballMask(const volume::Volume& v) {
  volume::Geometry g = v.geometry();
  auto m = std::make_shared<volume::Volume>(volume::VoxelType::UInt8, g);
  const glm::dvec3 c = glm::dvec3(g.dims - 1) * 0.5;
  for (int k = 0; k < g.dims.z; ++k)
    for (int j = 0; j < g.dims.y; ++j)
      for (int i = 0; i < g.dims.x; ++i) {
        const glm::dvec3 d = (glm::dvec3(i, j, k) - c) / c;
        m->setValue(i, j, k, glm::dot(d, d) < 0.6 && d.x + 0.5 * d.z < 0.3 ? 255.0 : 0.0);
      }
  m->updateRange();
  return m;
}

// The mask as the GPU mapper takes it: an image of the input's dimensions (placed anywhere).
vtkSmartPointer<vtkImageData> maskImage(const volume::Volume& mask) {
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(mask.dims().x, mask.dims().y, mask.dims().z);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  std::copy(mask.data<std::uint8_t>(), mask.data<std::uint8_t>() + mask.voxelCount(),
            static_cast<std::uint8_t*>(image->GetScalarPointer()));
  return image;
}

TEST(vtkTesseraVolumeMapperMask, BinaryMaskMatchesTheReferenceAndTheGpuMapper) {
  for (render::BlendMode blend : {render::BlendMode::Composite, render::BlendMode::Maximum}) {
    Scene s = headScene(true, false, 128);
    s.volume = withIdentityDirection(*s.volume);  // the GPU mapper's placement (see vtkTesseraVolumeMapperTest)
    s.ap.blend = blend;
    s.ap.sampleDistance = 0.5;
    const std::string what = blend == render::BlendMode::Composite ? "composite" : "maximum";
    const auto mask = ballMask(*s.volume);
    const vtkSmartPointer<vtkImageData> image = maskImage(*mask);
    auto render = [&](vtkVolumeMapper* m, bool masked) {
      VtkScene vs(m, s.volume, s.tf, s.ap, s.view);
      if (auto* t = vtkTesseraVolumeMapper::SafeDownCast(m)) {
        t->SetMaskTypeToBinary();
        if (masked) t->SetMaskInput(image);
      } else if (auto* g = vtkGPUVolumeRayCastMapper::SafeDownCast(m)) {
        g->SetMaskTypeToBinary();
        if (masked) g->SetMaskInput(image);
      }
      return vs.renderAndCapture();
    };
    auto tessera = exactMapper();
    tessera->SetSampleDistance(float(s.ap.sampleDistance));
    const render::Image ours = render(tessera, true);
    EXPECT_STREQ(tessera->GetLastError(), "") << what;
    render::Components components;
    components.mask = mask;
    expectClose(ours, reference::renderReference(*s.volume, components, s.tf, s.ap, s.view), what);
    const render::Image unmasked = render(exactMapper(), false);
    EXPECT_LT(compareColor(ours, unmasked).psnr, 30.0) << what << ": the mask changes the picture";

    auto gpuMapper = [&] {
      auto gpu = vtkSmartPointer<vtkGPUVolumeRayCastMapper>::New();
      gpu->SetAutoAdjustSampleDistances(0);
      gpu->SetSampleDistance(float(s.ap.sampleDistance));
      return gpu;
    };
    const render::Image gpu = render(gpuMapper(), true), gpuUnmasked = render(gpuMapper(), false);
    saveForInspection(ours, testName() + "-" + what + "-tessera");
    saveForInspection(gpu, testName() + "-" + what + "-gpu");
    const double masked = compareColor(ours, gpu).psnr, plain = compareColor(unmasked, gpuUnmasked).psnr;
    std::cout << "[ measured ] binary mask, " << what << ": Tessera vs GPU " << masked << " dB (unmasked " << plain
              << " dB)\n";
    EXPECT_GT(masked, plain - 1.0) << what << ": masked as close to GPU as unmasked";
  }
}

TEST(vtkTesseraVolumeMapperMask, MaskEditsRebrick) {
  Scene s = headScene(false, false, 64);
  VtkScene vs(exactMapper(), s.volume, s.tf, s.ap, s.view);
  auto* mapper = vtkTesseraVolumeMapper::SafeDownCast(vs.mapper);
  const render::Image plain = vs.renderAndCapture();
  const auto mask = ballMask(*s.volume);
  const vtkSmartPointer<vtkImageData> image = maskImage(*mask);
  mapper->SetMaskInput(image);
  EXPECT_EQ(mapper->GetMaskType(), vtkTesseraVolumeMapper::LabelMapMaskType);  // the GPU mapper's default
  // A label map without label functions: every label uses the volume's functions.
  EXPECT_EQ(compareColor(vs.renderAndCapture(), plain).maxAbs, 0.0) << "labels without functions";
  EXPECT_STREQ(mapper->GetLastError(), "");
  mapper->SetMaskTypeToBinary();
  const int builds = mapper->GetBrickBuildCount();
  const render::Image masked = vs.renderAndCapture();
  EXPECT_STREQ(mapper->GetLastError(), "");
  EXPECT_EQ(mapper->GetBrickBuildCount(), builds + 1);
  EXPECT_LT(compareColor(masked, plain).psnr, 30.0);
  // Clearing the mask's inside (Modified) rebricks; everything outside draws nothing.
  std::fill_n(static_cast<std::uint8_t*>(image->GetScalarPointer()), mask->voxelCount(), std::uint8_t(0));
  image->Modified();
  EXPECT_EQ(litFraction(vs.renderAndCapture()), 0.0);
  EXPECT_EQ(mapper->GetBrickBuildCount(), builds + 2);
  // A mask of other dimensions: refused naming both, the previous volume kept.
  auto small = vtkSmartPointer<vtkImageData>::New();
  small->SetDimensions(4, 4, 4);
  small->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  mapper->SetMaskInput(small);
  vs.window->Render();
  EXPECT_NE(std::string(mapper->GetLastError()).find("4x4x4"), std::string::npos) << mapper->GetLastError();
  mapper->SetMaskInput(nullptr);
  EXPECT_EQ(compareColor(vs.renderAndCapture(), plain).maxAbs, 0.0) << "no mask";
}

// A label map (labels 0, 1, 2) with functions for labels 1 and 2 - opaque steps, so that the GPU
// mapper's uncorrected label opacities and ours agree - against the reference and the GPU mapper.
TEST(vtkTesseraVolumeMapperMask, LabelMapMatchesTheReferenceAndTheGpuMapper) {
  Scene s = headScene(true, false, 128);
  s.volume = withIdentityDirection(*s.volume);
  s.ap.sampleDistance = 0.5;
  const volume::Geometry& g = s.volume->geometry();
  auto labels = std::make_shared<volume::Volume>(volume::VoxelType::UInt8, g);
  for (int k = 0; k < g.dims.z; ++k)
    for (int j = 0; j < g.dims.y; ++j)
      for (int i = 0; i < g.dims.x; ++i) labels->setValue(i, j, k, i < g.dims.x / 3 ? 0.0 : j < g.dims.y / 2 ? 1.0 : 2.0);
  labels->updateRange();
  const vtkSmartPointer<vtkImageData> image = maskImage(*labels);
  std::map<int, transfer::TransferFunction> functions;
  functions[1].color = {{-1000.0, {0.2, 1.0, 0.3}}, {3000.0, {0.2, 1.0, 0.3}}};
  functions[1].opacity = {{-1000.0, 0.0}, {-200.0, 0.0}, {-199.0, 1.0}, {3000.0, 1.0}};  // skin and more, opaque
  functions[2].color = {{-1000.0, {1.0, 0.3, 0.9}}, {3000.0, {1.0, 0.3, 0.9}}};
  functions[2].opacity = {{-1000.0, 0.0}, {299.0, 0.0}, {300.0, 1.0}, {3000.0, 1.0}};    // bone, opaque
  auto render = [&](vtkVolumeMapper* m) {
    VtkScene vs(m, s.volume, s.tf, s.ap, s.view);
    vtkVolumeProperty* p = vs.volume->GetProperty();
    for (const auto& [label, tf] : functions) {
      vtkSmartPointer<vtkVolumeProperty> one = toVtkProperty(tf, s.ap);
      p->SetLabelColor(label, one->GetRGBTransferFunction(0));
      p->SetLabelScalarOpacity(label, one->GetScalarOpacity(0));
    }
    if (auto* t = vtkTesseraVolumeMapper::SafeDownCast(m)) t->SetMaskInput(image);
    if (auto* gpu = vtkGPUVolumeRayCastMapper::SafeDownCast(m)) gpu->SetMaskInput(image);
    return vs.renderAndCapture();
  };
  auto tessera = exactMapper();
  tessera->SetSampleDistance(float(s.ap.sampleDistance));
  const render::Image ours = render(tessera);
  EXPECT_STREQ(tessera->GetLastError(), "");
  render::Components components;
  components.mask = labels;
  components.maskKind = render::Components::MaskKind::Labels;
  reference::Functions f;
  f.components = {s.tf};
  f.labels = functions;
  expectClose(ours, reference::renderReference(*s.volume, components, f, s.ap, s.view), "label map");
  EXPECT_LT(compareColor(ours, overBlack(reference(s))).psnr, 25.0) << "the labels show";
  auto gpu = vtkSmartPointer<vtkGPUVolumeRayCastMapper>::New();
  gpu->SetAutoAdjustSampleDistances(0);
  gpu->SetSampleDistance(float(s.ap.sampleDistance));
  const render::Image gpuImage = render(gpu);
  saveForInspection(ours, testName() + "-tessera");
  saveForInspection(gpuImage, testName() + "-gpu");
  const double againstGpu = compareColor(ours, gpuImage).psnr;
  std::cout << "[ measured ] label map: Tessera vs GPU " << againstGpu << " dB\n";
  EXPECT_GT(againstGpu, 28.0);
  // Blend factor 0: the volume's functions alone.
  tessera->SetMaskBlendFactor(0.0f);
  const render::Image unblended = render(tessera);
  auto plainMapper = exactMapper();
  plainMapper->SetSampleDistance(float(s.ap.sampleDistance));
  VtkScene plain(plainMapper, s.volume, s.tf, s.ap, s.view);
  EXPECT_EQ(compareColor(unblended, plain.renderAndCapture()).maxAbs, 0.0);
}

// A label's function edited in place (no property Modified) is rendered on the next frame, not the last
// frame drawn again; reading the functions happens only when something changed.
TEST(vtkTesseraVolumeMapperMask, LabelFunctionsEditedInPlaceRenderAnew) {
  Scene s = headScene(false, false, 64);
  VtkScene vs(exactMapper(), s.volume, s.tf, s.ap, s.view);
  auto* mapper = vtkTesseraVolumeMapper::SafeDownCast(vs.mapper);
  const auto labels = ballMask(*s.volume);  // 255 inside: label 255
  transfer::TransferFunction own = s.tf;
  own.color = {{-1000.0, {0.1, 1.0, 0.1}}, {3000.0, {0.1, 1.0, 0.1}}};
  vtkSmartPointer<vtkVolumeProperty> one = toVtkProperty(own, s.ap);
  vs.volume->GetProperty()->SetLabelColor(255, one->GetRGBTransferFunction(0));
  mapper->SetMaskInput(maskImage(*labels));
  const render::Image green = vs.renderAndCapture();
  const int classifications = mapper->GetClassificationCount();
  EXPECT_EQ(compareColor(vs.renderAndCapture(), green).maxAbs, 0.0);
  EXPECT_EQ(mapper->GetClassificationCount(), classifications) << "nothing changed, nothing reread";
  one->GetRGBTransferFunction(0)->AddRGBPoint(300.0, 1.0, 0.0, 1.0);  // in place: the property is not Modified
  const render::Image edited = vs.renderAndCapture();
  EXPECT_GT(mapper->GetClassificationCount(), classifications);
  EXPECT_GT(compareColor(edited, green).maxAbs, 0.1) << "the edit shows";
}

}  // namespace
}  // namespace tessera::testing
