// SPDX-License-Identifier: MIT
// Multi-component scalars through vtkTesseraVolumeMapper (issue 17 item 1): VTK's dependent components
// (IndependentComponentsOff) - two components (colour through the colour function, opacity) and four
// (RGB, opacity) - against the reference renderer with the same components, and against
// vtkFixedPointVolumeRayCastMapper and vtkGPUVolumeRayCastMapper; independent components refused with
// one clear message.
#include <iostream>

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

// Independent components (VTK's default) are not rendered: one clear error, nothing drawn; switching
// the property to dependent components renders without a new input.
TEST(vtkTesseraVolumeMapperComponents, IndependentComponentsAreRefusedOnce) {
  const Scene s = componentsScene(false);
  const Components c = components(4);
  VtkScene vs(exactMapper(), s.volume, s.tf, s.ap, s.view);
  vs.mapper->SetInputData(c.image);
  auto* mapper = vtkTesseraVolumeMapper::SafeDownCast(vs.mapper);
  EXPECT_EQ(litFraction(vs.renderAndCapture()), 0.0);
  EXPECT_NE(std::string(mapper->GetLastError()).find("4 independent components"), std::string::npos)
      << mapper->GetLastError();
  EXPECT_NE(std::string(mapper->GetLastError()).find("IndependentComponentsOff"), std::string::npos);
  vs.volume->GetProperty()->IndependentComponentsOff();
  EXPECT_GT(litFraction(vs.renderAndCapture()), 0.1);
  EXPECT_STREQ(mapper->GetLastError(), "");
  // Three dependent components are no VTK mode either.
  auto three = vtkSmartPointer<vtkImageData>::New();
  three->SetDimensions(8, 8, 8);
  three->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  vs.mapper->SetInputData(three);
  vs.window->Render();
  EXPECT_NE(std::string(mapper->GetLastError()).find("3 dependent components"), std::string::npos)
      << mapper->GetLastError();
}

}  // namespace
}  // namespace tessera::testing
