// SPDX-License-Identifier: MIT
// Multi-component scalars through vtkTesseraVolumeMapper (issue 17 item 1): VTK's dependent components
// (IndependentComponentsOff) - two components (colour through the colour function, opacity) and four
// (RGB, opacity) - and independent components (each through its own functions, weighted), against the
// reference renderer with the same components and against vtkFixedPointVolumeRayCastMapper and
// vtkGPUVolumeRayCastMapper; what VTK does not render is refused with one clear message.
#include <iostream>
#include <vector>

#include "core/render/Components.h"
#include "core/volume/Fixtures.h"
#include "tests/plugins/support/MapperChecks.h"
#include "vtkGPUVolumeRayCastMapper.h"
#include "vtkImageData.h"
#include "vtkRenderWindow.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

namespace tessera::testing {
namespace {

constexpr glm::ivec3 kDims{64, 60, 56};

std::shared_ptr<volume::Volume> fixtureVolume(const std::string& name, int axis = 0) {
  volume::FixtureSpec s;
  s.name = name;
  s.dims = kDims;
  if (name == "ramp") s.params["axis"] = axis;
  if (name == "sphere") s.params["edge"] = 0.5;
  return std::make_shared<volume::Volume>(volume::makeFixture(s));
}

// The opacity component (a sphere with a wide edge, so shading has gradients) and the colour ramps.
struct Components {
  std::shared_ptr<volume::Volume> opacity = fixtureVolume("sphere");
  render::Components colour;
  vtkSmartPointer<vtkImageData> image;
};

// count 2: (x ramp, sphere); count 4: (x, y, z ramps, sphere), interleaved as VTK holds them.
Components components(int count) {
  Components c;
  c.colour.mode = count == 2 ? render::ComponentMode::MappedColour : render::ComponentMode::DirectRgb;
  for (int k = 0; k + 1 < count; ++k) c.colour.volumes.push_back(fixtureVolume("ramp", k));
  c.image = vtkSmartPointer<vtkImageData>::New();
  c.image->SetDimensions(kDims.x, kDims.y, kDims.z);
  c.image->AllocateScalars(VTK_UNSIGNED_CHAR, count);
  auto* out = static_cast<unsigned char*>(c.image->GetScalarPointer());
  for (std::size_t i = 0; i < c.opacity->voxelCount(); ++i) {
    for (int k = 0; k + 1 < count; ++k) out[i * count + k] = c.colour.volumes[std::size_t(k)]->data<std::uint8_t>()[i];
    out[i * count + count - 1] = c.opacity->data<std::uint8_t>()[i];
  }
  return c;
}

transfer::TransferFunction componentsTF() {
  transfer::TransferFunction tf;
  tf.color = {{0.0, {1.0, 0.15, 0.0}}, {255.0, {0.0, 0.35, 1.0}}};  // over component 0 (two components)
  tf.opacity = {{0.0, 0.0}, {60.0, 0.0}, {160.0, 0.5}, {255.0, 0.9}};
  return tf;
}

Scene componentsScene(bool shaded) {
  Scene s;
  s.volume = fixtureVolume("sphere");
  s.tf = componentsTF();
  s.ap = appearance(shaded, 0.5);
  s.view = orbitView(s.volume->geometry(), 30.0, 20.0, false, 128);
  return s;
}

// The scene in a window of `mapper` with the components' image as input, IndependentComponentsOff.
render::Image renderComponents(vtkVolumeMapper* mapper, const Scene& s, const Components& c) {
  VtkScene vs(mapper, s.volume, s.tf, s.ap, s.view);
  vs.mapper->SetInputData(c.image);
  vs.volume->GetProperty()->IndependentComponentsOff();
  return vs.renderAndCapture();
}

TEST(vtkTesseraVolumeMapperComponents, DependentComponentsMatchTheReferenceAndTheVtkMappers) {
  for (int count : {2, 4})
    for (bool shaded : {false, true}) {
      const std::string what = std::to_string(count) + " components, " + (shaded ? "shaded" : "unshaded");
      const Scene s = componentsScene(shaded);
      const Components c = components(count);
      auto tessera = exactMapper();
      tessera->SetSampleDistance(float(s.ap.sampleDistance));
      const render::Image ours = renderComponents(tessera, s, c);
      expectClose(ours, reference::renderReference(*c.opacity, c.colour, s.tf, s.ap, s.view), what);
      EXPECT_GT(litFraction(ours), 0.1) << what;
      // Not the picture of the opacity component coloured by its own value.
      EXPECT_LT(compareColor(ours, overBlack(reference(s))).psnr, 35.0) << what << ": the colour components show (67 dB to their reference)";

      const render::Image fp = renderComponents(fixedPointMapper(float(s.ap.sampleDistance)), s, c);
      saveForInspection(ours, testName() + "-" + std::to_string(count) + (shaded ? "-shaded" : "") + "-tessera");
      saveForInspection(fp, testName() + "-" + std::to_string(count) + (shaded ? "-shaded" : "") + "-fixedpoint");
      const double againstFp = compareColor(ours, fp).psnr;
      std::cout << "[ measured ] " << what << ": Tessera vs FP " << againstFp << " dB";
      EXPECT_GT(againstFp, 30.0) << what;
      if (!shaded) {
        // The GPU mapper shades dependent data with component 0's gradient (the fixed-point mapper and
        // Tessera with the opacity component's), so it is compared unshaded only.
        auto gpu = vtkSmartPointer<vtkGPUVolumeRayCastMapper>::New();
        gpu->SetAutoAdjustSampleDistances(0);
        gpu->SetSampleDistance(float(s.ap.sampleDistance));
        const render::Image gpuImage = renderComponents(gpu, s, c);
        saveForInspection(gpuImage, testName() + "-" + std::to_string(count) + "-gpu");
        const double againstGpu = compareColor(ours, gpuImage).psnr, spread = compareColor(fp, gpuImage).psnr;
        std::cout << ", Tessera vs GPU " << againstGpu << " dB, FP vs GPU " << spread << " dB";
        EXPECT_GT(againstGpu, spread - 1.0) << what << ": as close to GPU as FP is";
      }
      std::cout << "\n";
    }
}

// Independent components (VTK's default): each component through its own functions, combined by the
// component weights. Three uint8 components - a sphere, an x ramp, a Marschner-Lobb field - against the
// reference with the same functions and weights, and against FP (which combines as the contract says)
// and GPU (which leaves the weights out of the opacity's numerator: equal weights here).
TEST(vtkTesseraVolumeMapperComponents, IndependentComponentsMatchTheReferenceAndTheVtkMappers) {
  const Scene s = componentsScene(false);
  volume::FixtureSpec ml;
  ml.name = "marschner-lobb";
  ml.dims = kDims;
  const std::vector<std::shared_ptr<volume::Volume>> parts = {fixtureVolume("sphere"), fixtureVolume("ramp", 0),
                                                              std::make_shared<volume::Volume>(volume::makeFixture(ml))};
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(kDims.x, kDims.y, kDims.z);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* out = static_cast<unsigned char*>(image->GetScalarPointer());
  for (std::size_t i = 0; i < parts[0]->voxelCount(); ++i)
    for (int k = 0; k < 3; ++k) out[i * 3 + k] = parts[std::size_t(k)]->data<std::uint8_t>()[i];
  std::vector<transfer::TransferFunction> tfs(3, componentsTF());
  tfs[1].color = {{0.0, {0.1, 0.9, 0.2}}, {255.0, {0.9, 0.9, 0.1}}};
  tfs[1].opacity = {{0.0, 0.0}, {128.0, 0.0}, {255.0, 0.2}};
  tfs[2].color = {{0.0, {1.0, 1.0, 1.0}}, {255.0, {1.0, 0.4, 0.0}}};
  tfs[2].opacity = {{0.0, 0.0}, {180.0, 0.0}, {230.0, 0.7}, {255.0, 0.7}};
  for (bool weighted : {false, true}) {
    const std::vector<double> weights = weighted ? std::vector<double>{1.0, 0.4, 0.8} : std::vector<double>{1.0, 1.0, 1.0};
    const std::string what = weighted ? "weighted" : "equal weights";
    auto setUp = [&](vtkVolumeMapper* mapper) {
      VtkScene vs(mapper, s.volume, s.tf, s.ap, s.view);
      vs.mapper->SetInputData(image);
      vtkVolumeProperty* p = vs.volume->GetProperty();
      for (int c = 0; c < 3; ++c) {
        vtkSmartPointer<vtkVolumeProperty> one = toVtkProperty(tfs[std::size_t(c)], s.ap);
        p->SetColor(c, one->GetRGBTransferFunction(0));
        p->SetScalarOpacity(c, one->GetScalarOpacity(0));
        p->SetComponentWeight(c, weights[std::size_t(c)]);
      }
      return vs.renderAndCapture();
    };
    auto tessera = exactMapper();
    tessera->SetSampleDistance(float(s.ap.sampleDistance));
    const render::Image ours = setUp(tessera);
    render::Components components;
    components.mode = render::ComponentMode::Independent;
    components.volumes = {parts[1], parts[2]};
    expectClose(ours, reference::renderReference(*parts[0], components, {tfs, weights}, s.ap, s.view), what);
    EXPECT_STREQ(tessera->GetLastError(), "");
    const render::Image fp = setUp(fixedPointMapper(float(s.ap.sampleDistance)));
    saveForInspection(ours, testName() + "-" + what + "-tessera");
    saveForInspection(fp, testName() + "-" + what + "-fixedpoint");
    const double againstFp = compareColor(ours, fp).psnr;
    std::cout << "[ measured ] independent, " << what << ": Tessera vs FP " << againstFp << " dB";
    EXPECT_GT(againstFp, 30.0) << what;
    if (!weighted) {
      auto gpu = vtkSmartPointer<vtkGPUVolumeRayCastMapper>::New();
      gpu->SetAutoAdjustSampleDistances(0);
      gpu->SetSampleDistance(float(s.ap.sampleDistance));
      const render::Image gpuImage = setUp(gpu);
      saveForInspection(gpuImage, testName() + "-" + what + "-gpu");
      const double againstGpu = compareColor(ours, gpuImage).psnr, spread = compareColor(fp, gpuImage).psnr;
      std::cout << ", Tessera vs GPU " << againstGpu << " dB, FP vs GPU " << spread << " dB";
      EXPECT_GT(againstGpu, spread - 1.0) << what;
    }
    std::cout << "\n";
  }
}

// Refused with one clear message: three dependent components (no VTK mode), and independent ones in
// another blend than composite; switching the property back renders without a new input.
TEST(vtkTesseraVolumeMapperComponents, ComponentSetsVtkDoesNotRenderAreRefused) {
  const Scene s = componentsScene(false);
  const Components c = components(4);
  VtkScene vs(exactMapper(), s.volume, s.tf, s.ap, s.view);
  vs.mapper->SetInputData(c.image);
  auto* mapper = vtkTesseraVolumeMapper::SafeDownCast(vs.mapper);
  vs.mapper->SetBlendModeToMaximumIntensity();
  EXPECT_EQ(litFraction(vs.renderAndCapture()), 0.0);
  EXPECT_NE(std::string(mapper->GetLastError()).find("composite"), std::string::npos) << mapper->GetLastError();
  vs.mapper->SetBlendModeToComposite();
  EXPECT_GT(litFraction(vs.renderAndCapture()), 0.1);
  EXPECT_STREQ(mapper->GetLastError(), "");
  auto three = vtkSmartPointer<vtkImageData>::New();
  three->SetDimensions(8, 8, 8);
  three->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  vs.mapper->SetInputData(three);
  vs.volume->GetProperty()->IndependentComponentsOff();
  vs.window->Render();
  EXPECT_NE(std::string(mapper->GetLastError()).find("3 dependent components"), std::string::npos)
      << mapper->GetLastError();
}

}  // namespace
}  // namespace tessera::testing
