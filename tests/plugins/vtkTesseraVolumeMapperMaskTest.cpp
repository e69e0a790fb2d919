// SPDX-License-Identifier: MIT
// Masks through vtkTesseraVolumeMapper, as vtkGPUVolumeRayCastMapper takes them (issue 17 item 9):
// a binary mask (SetMaskInput, SetMaskTypeToBinary) against the reference renderer with the same mask
// and against the GPU mapper with it; mask edits rebrick; label maps refused once, rendered unmasked.
#include <iostream>

#include "core/render/Components.h"
#include "tests/plugins/support/MapperChecks.h"
#include "vtkGPUVolumeRayCastMapper.h"
#include "vtkImageData.h"
#include "vtkRenderWindow.h"
#include "vtkVolume.h"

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

TEST(vtkTesseraVolumeMapperMask, MaskEditsRebrickAndLabelMapsAreRefusedOnce) {
  Scene s = headScene(false, false, 64);
  VtkScene vs(exactMapper(), s.volume, s.tf, s.ap, s.view);
  auto* mapper = vtkTesseraVolumeMapper::SafeDownCast(vs.mapper);
  const render::Image plain = vs.renderAndCapture();
  const auto mask = ballMask(*s.volume);
  const vtkSmartPointer<vtkImageData> image = maskImage(*mask);
  mapper->SetMaskInput(image);
  EXPECT_EQ(mapper->GetMaskType(), vtkTesseraVolumeMapper::LabelMapMaskType);  // the GPU mapper's default
  const render::Image labelled = vs.renderAndCapture();
  EXPECT_NE(std::string(mapper->GetLastError()).find("label-map masks"), std::string::npos) << mapper->GetLastError();
  EXPECT_EQ(compareColor(labelled, plain).maxAbs, 0.0) << "rendered unmasked";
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

}  // namespace
}  // namespace tessera::testing
