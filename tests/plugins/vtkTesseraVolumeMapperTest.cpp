// SPDX-License-Identifier: MIT
// vtkTesseraVolumeMapper in real render windows (Xvfb, Mesa llvmpipe) against the reference renderer on
// the same scene: appearance (shading, interpolation, blend modes, cropping, clipping, placement) and
// the measured difference to vtkFixedPointVolumeRayCastMapper. Bounds: support/MapperChecks.h.
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "TesseraVtkBridge.h"
#include "core/render/RenderContract.h"
#include "tests/plugins/support/MapperChecks.h"
#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkFixedPointVolumeRayCastMapper.h"
#include "vtkGPUVolumeRayCastMapper.h"
#include "vtkLight.h"
#include "vtkLightKit.h"
#include "vtkMatrix4x4.h"
#include "vtkPlane.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSphereSource.h"
#include "vtkVolume.h"

namespace tessera::testing {
namespace {

TEST(vtkTesseraVolumeMapper, MatchesTheReferenceShadedPerspective) {
  const Scene s = headScene(true, false);
  VtkScene vs(exactMapper(), s.volume, s.tf, s.ap, s.view);
  const render::Image img = vs.renderAndCapture();
  EXPECT_GT(litFraction(img), 0.1) << "the head must be visible";
  expectClose(img, reference(s), "bone, shaded, perspective");
}

TEST(vtkTesseraVolumeMapper, MatchesTheReferenceUnshadedParallel) {
  Scene s = headScene(false, true);
  s.tf = softTissueTF();
  VtkScene vs(exactMapper(), s.volume, s.tf, s.ap, s.view);
  expectClose(vs.renderAndCapture(), reference(s), "soft tissue, unshaded, parallel");
}

// SetUseJittering (vtkGPUVolumeRayCastMapper's): the engine's per-pixel lattice offset
// (RenderContract.h: rayJitter), so the window shows the reference's jittered image - not the plain one.
TEST(vtkTesseraVolumeMapper, JitteringFollowsTheReference) {
  Scene s = headScene(true, false);
  s.ap.sampleDistance *= 3.0;  // coarse, so the offset shows
  auto mapper = exactMapper();
  mapper->SetSampleDistance(s.ap.sampleDistance);
  mapper->UseJitteringOn();
  VtkScene vs(mapper, s.volume, s.tf, s.ap, s.view);
  const render::Image img = vs.renderAndCapture();
  const ColorError plain = compareColor(img, overBlack(reference(s)), kMaxStep);
  s.ap.jitter = true;
  const ColorError jittered = expectClose(img, reference(s), "bone, shaded, jittered");
  std::cout << "[ measured ] against the plain image: PSNR " << plain.psnr << " dB\n";
  EXPECT_GT(plain.rmse, 10.0 * jittered.rmse) << "the window is the jittered image, not the plain one";
}

// The fixed-point mapper differs by design: 15-bit fixed-point compositing, normals quantised to a
// table, its own opacity correction and ray start. The difference is recorded here, and ours must be
// the closer of the two to the reference.
// VTK 9.1's fixed-point mapper ignores direction matrices, so both get the head with its y axis
// flipped into an identity direction (same voxels in the same places).
TEST(vtkTesseraVolumeMapper, CloserToTheReferenceThanTheFixedPointMapper) {
  Scene s = headScene(true, false);
  s.volume = withIdentityDirection(*s.volume);
  const render::Image ref = reference(s);
  VtkScene ours(exactMapper(), s.volume, s.tf, s.ap, s.view);
  auto fp = fixedPointMapper(1.0f);
  VtkScene theirs(fp, s.volume, s.tf, s.ap, s.view);
  const render::Image oursImage = ours.renderAndCapture();
  saveForInspection(oursImage, testName() + "-tessera");
  const ColorError a = compareColor(oursImage, overBlack(ref));
  const render::Image fpImage = theirs.renderAndCapture();
  saveForInspection(fpImage, testName() + "-fixedpoint");
  const ColorError b = compareColor(fpImage, overBlack(ref));
  std::cout << "[ measured ] vs reference: Tessera PSNR " << a.psnr << " dB (max " << a.maxAbs * 255
            << " steps), fixed point PSNR " << b.psnr << " dB (max " << b.maxAbs * 255 << " steps)\n";
  EXPECT_GT(litFraction(fpImage), 0.1) << "the fixed-point mapper must show the head too";
  EXPECT_GT(a.psnr, b.psnr + 10.0);
}

TEST(vtkTesseraVolumeMapper, NearestAndLinearInterpolationEachMatch) {
  Scene s = headScene(true, true);
  s.ap.interpolation = render::Interpolation::Nearest;
  VtkScene nearest(exactMapper(), s.volume, s.tf, s.ap, s.view);
  const render::Image n = nearest.renderAndCapture();
  expectClose(n, reference(s), "nearest");
  s.ap.interpolation = render::Interpolation::Linear;
  VtkScene linear(exactMapper(), s.volume, s.tf, s.ap, s.view);
  const render::Image l = linear.renderAndCapture();
  expectClose(l, reference(s), "linear");
  EXPECT_LT(compareColor(n, l).psnr, 40.0) << "nearest and linear must differ visibly";
}

TEST(vtkTesseraVolumeMapper, EveryBlendModeMatches) {
  for (const render::BlendMode mode :
       {render::BlendMode::Maximum, render::BlendMode::Minimum, render::BlendMode::Average,
        render::BlendMode::Additive, render::BlendMode::OpacityWeightedAverage, render::BlendMode::Isosurface}) {
    Scene s = headScene(false, true, 128);
    s.tf = xrayRampTF(-1000.0, 2000.0);
    s.ap.blend = mode;
    s.ap.isoValues = {-400.0, 500.0};
    if (mode == render::BlendMode::Additive) s.ap.opacityUnitDistance = 40.0;  // a sum that stays below 1
    VtkScene vs(exactMapper(), s.volume, s.tf, s.ap, s.view);
    const render::Image img = vs.renderAndCapture();
    expectClose(img, reference(s), "blend " + std::to_string(int(mode)));
    if (mode == render::BlendMode::OpacityWeightedAverage) {  // a dim grey: the mean of opacity x scalar
      EXPECT_GT(*std::max_element(img.rgba.begin(), img.rgba.end()), 0.99f) << "opaque where the rays sample";
      float brightest = 0.0f;
      for (std::size_t i = 0; i < img.rgba.size(); i += 4) brightest = std::max(brightest, img.rgba[i]);
      EXPECT_GT(brightest, 0.005f);  // the X-ray ramp's opacities are small
    } else if (mode != render::BlendMode::Minimum) {
      EXPECT_GT(litFraction(img), 0.1) << int(mode);
    }
  }
}

// The blend modes vtkFixedPointVolumeRayCastMapper does not have (it composites instead), against
// vtkGPUVolumeRayCastMapper (Mesa llvmpipe) on the same scene: Tessera follows the GPU mapper's
// definitions (RenderContract.h), so the two agree up to sampling (GPU: 8-bit textures of the
// transfer functions, its own ray start on the box face) - bounds from the measured agreement.
TEST(vtkTesseraVolumeMapper, VtkBlendModesAgreeWithTheGpuMapper) {
  struct Case {
    render::BlendMode mode;
    bool shaded;
    double psnr;
  };
  // Measured: composite 59.9 dB, additive 79.5, weighted average 81.2 (the same definition: they differ
  // by the GPU's 8-bit tables), isosurface 31.4 / 31.6 (shaded) - the surfaces coincide; the difference is
  // at the box faces, where the GPU's first sample lies on the face and ours on the lattice.
  for (const Case& c : {Case{render::BlendMode::Composite, false, 50.0}, Case{render::BlendMode::Additive, false, 65.0},
                        Case{render::BlendMode::OpacityWeightedAverage, false, 65.0},
                        Case{render::BlendMode::Isosurface, false, 25.0}, Case{render::BlendMode::Isosurface, true, 25.0}}) {
    Scene s = headScene(c.shaded, true, 128);
    // VTK 9.1's GPU mapper draws nothing for this head's direction matrix (y flipped) on llvmpipe: both
    // get the same voxels with an identity direction.
    s.volume = withIdentityDirection(*s.volume);
    s.tf = xrayRampTF(-1000.0, 2000.0);
    s.ap.blend = c.mode;
    s.ap.sampleDistance = 0.5;
    s.ap.isoValues = {-400.0, 500.0};
    if (c.mode == render::BlendMode::Additive) s.ap.opacityUnitDistance = 40.0;
    if (c.mode == render::BlendMode::Isosurface) s.tf.opacity = {{-1000.0, 0.3}, {2000.0, 0.9}};
    auto tessera = exactMapper();
    tessera->SetSampleDistance(float(s.ap.sampleDistance));
    VtkScene vt(tessera, s.volume, s.tf, s.ap, s.view);
    const render::Image ours = vt.renderAndCapture();
    auto gpu = vtkSmartPointer<vtkGPUVolumeRayCastMapper>::New();
    gpu->SetAutoAdjustSampleDistances(0);
    gpu->SetSampleDistance(float(s.ap.sampleDistance));
    VtkScene vg(gpu, s.volume, s.tf, s.ap, s.view);
    const render::Image theirs = vg.renderAndCapture();
    const std::string what = std::string(render::kBlendModeNames[int(c.mode)]) + (c.shaded ? " shaded" : "");
    saveForInspection(ours, testName() + "-" + what + "-tessera");
    saveForInspection(theirs, testName() + "-" + what + "-gpu");
    const ColorError e = compareColor(ours, theirs);
    std::cout << "[ measured ] " << what << " against the GPU mapper: PSNR " << e.psnr << " dB, RMSE " << e.rmse
              << ", max abs " << e.maxAbs * 255 << " steps, " << e.pixelsOver << " pixels over 8 steps\n";
    float brightest = 0.0f;
    for (std::size_t i = 0; i < theirs.rgba.size(); ++i)
      if (i % 4 != 3) brightest = std::max(brightest, theirs.rgba[i]);
    EXPECT_GT(brightest, 2.5f / 255.0f) << what << ": the GPU mapper draws the scene";
    EXPECT_GE(e.psnr, c.psnr) << what;
  }
}

// VTK's lights (issue 17 item 3). The renderer's lights reach the engine as VTK describes them: the
// mapper's picture is the reference renderer's under the same lights (plugin::lightingFrom), exactly as
// under the headlight. And the pictures follow VTK's own mappers: a grey-diffuse, blue-specular scene
// light with an ambient colour and vtkLightKit against both (FP and the GPU mapper light directional
// lights alike), a positional spot light against the GPU mapper (FP treats every light as directional).
// Measured (128^2, head): scene light Tessera vs GPU 28.7 dB, vs FP 39.4, FP vs GPU 28.5; light kit 28.8,
// 35.5, 28.6; spot light vs GPU 29.5 (the same cone edge) - Tessera is within the two mappers' spread.
TEST(vtkTesseraVolumeMapper, VtkLightsAgreeWithTheVtkMappers) {
  struct Case {
    std::string name;
    std::function<void(vtkRenderer*)> lights;
    bool fixedPoint;  // FP supports the case
  };
  const std::vector<Case> cases = {
      {"scene light",
       [](vtkRenderer* r) {
         auto l = vtkSmartPointer<vtkLight>::New();
         l->SetLightTypeToSceneLight();
         l->SetPosition(400.0, 300.0, 600.0);
         l->SetFocalPoint(0.0, 0.0, 0.0);
         l->SetDiffuseColor(0.5, 0.5, 0.5);
         l->SetSpecularColor(0.2, 0.3, 1.0);
         l->SetAmbientColor(0.6, 0.4, 0.2);
         r->AddLight(l);
       },
       true},
      {"light kit",
       [](vtkRenderer* r) {
         auto kit = vtkSmartPointer<vtkLightKit>::New();
         kit->AddLightsToRenderer(r);
       },
       true},
      {"spot light",
       [](vtkRenderer* r) {
         auto l = vtkSmartPointer<vtkLight>::New();
         l->SetLightTypeToCameraLight();  // follows the camera: the cone stays on the picture
         l->SetPositional(1);
         l->SetPosition(0.2, 0.1, 1.0);
         l->SetFocalPoint(0.0, 0.0, 0.0);
         l->SetConeAngle(6.0);
         l->SetExponent(2.0);
         l->SetColor(1.0, 0.9, 0.7);
         r->AddLight(l);
       },
       false},
  };
  for (const Case& c : cases) {
    Scene s = headScene(true, false, 128);
    s.volume = withIdentityDirection(*s.volume);  // the GPU mapper and FP need it (see above)
    s.ap.sampleDistance = 0.5;
    auto tessera = exactMapper();
    tessera->SetSampleDistance(float(s.ap.sampleDistance));
    VtkScene vt(tessera, s.volume, s.tf, s.ap, s.view);
    c.lights(vt.renderer);
    const render::Image ours = vt.renderAndCapture();
    Scene lit = s;
    lit.view.lighting = plugin::lightingFrom(vt.renderer);
    ASSERT_FALSE(lit.view.lighting == render::Lighting()) << c.name << ": the lights reach the engine";
    expectClose(ours, reference(lit), c.name);
    EXPECT_LT(compareColor(ours, overBlack(reference(s))).psnr, 35.0) << c.name << ": the lights change the picture";

    auto gpu = vtkSmartPointer<vtkGPUVolumeRayCastMapper>::New();
    gpu->SetAutoAdjustSampleDistances(0);
    gpu->SetSampleDistance(float(s.ap.sampleDistance));
    VtkScene vg(gpu, s.volume, s.tf, s.ap, s.view);
    c.lights(vg.renderer);
    const render::Image gpuImage = vg.renderAndCapture();
    saveForInspection(ours, testName() + "-" + c.name + "-tessera");
    saveForInspection(gpuImage, testName() + "-" + c.name + "-gpu");
    const double againstGpu = compareColor(ours, gpuImage).psnr;
    std::cout << "[ measured ] " << c.name << ": Tessera vs GPU " << againstGpu << " dB";
    EXPECT_GT(againstGpu, 26.0) << c.name;
    if (c.fixedPoint) {
      auto fp = fixedPointMapper(float(s.ap.sampleDistance));
      VtkScene vf(fp, s.volume, s.tf, s.ap, s.view);
      c.lights(vf.renderer);
      const render::Image fpImage = vf.renderAndCapture();
      saveForInspection(fpImage, testName() + "-" + c.name + "-fixedpoint");
      const double againstFp = compareColor(ours, fpImage).psnr, spread = compareColor(fpImage, gpuImage).psnr;
      std::cout << ", Tessera vs FP " << againstFp << " dB, FP vs GPU " << spread << " dB";
      EXPECT_GT(againstFp, spread) << c.name << ": closer to FP than GPU is";
      EXPECT_GT(againstGpu, spread - 1.0) << c.name << ": as close to GPU as FP is";
    }
    std::cout << "\n";
  }
}

// Stereo (issue 17 item 11): with the render window's stereo rendering on, each eye is drawn with its own
// projection (VTK shears it by half the eye angle; vtkCamera::GetCompositeProjectionTransformMatrix
// switches stereo off, so the mapper composes the eye's matrix itself, plugin::worldToClip). A small
// opaque ball in front of the focal plane shifts between the eyes as VTK's own geometry does. Measured
// (split viewport 200 x 100, 10-degree eye angle, centroid x of each half): polygonal sphere 2.2 px,
// Tessera 2.0, FP 4.8; before, Tessera drew the left eye's image for both (0 px).
TEST(vtkTesseraVolumeMapper, StereoEyesSeeTheirOwnViews) {
  Scene s;
  auto ball = std::make_shared<volume::Volume>(*fixture("sphere", {64, 64, 64}, volume::VoxelType::UInt8));
  {
    // A ball of radius 5 at (32, 32, 58), near the camera (which looks down -z at the block's centre).
    auto* v = ball->data<std::uint8_t>();
    for (int k = 0; k < 64; ++k)
      for (int j = 0; j < 64; ++j)
        for (int i = 0; i < 64; ++i) {
          const double r2 = (i - 32.0) * (i - 32.0) + (j - 32.0) * (j - 32.0) + (k - 58.0) * (k - 58.0);
          v[(std::size_t(k) * 64 + j) * 64 + i] = r2 <= 25.0 ? 200 : 0;
        }
  }
  s.volume = ball;
  s.tf.color = {{0.0, {1.0, 1.0, 1.0}}};
  s.tf.opacity = {{0.0, 0.0}, {100.0, 0.0}, {101.0, 1.0}};
  s.ap = appearance(false, 0.5);
  s.view = orbitView(s.volume->geometry(), 0.0, 0.0, false, 100);
  // Centroid x of the left eye's half minus the right eye's (split viewport, 200 x 100).
  auto parallax = [&](vtkProp* prop) {
    auto ren = vtkSmartPointer<vtkRenderer>::New();
    ren->AddViewProp(prop);
    auto win = vtkSmartPointer<vtkRenderWindow>::New();
    win->SetOffScreenRendering(1);
    win->SetMultiSamples(0);
    win->SetSize(200, 100);
    win->AddRenderer(ren);
    win->SetStereoTypeToSplitViewportHorizontal();
    win->StereoRenderOn();
    ren->ResetCamera(0.0, 63.0, 0.0, 63.0, 0.0, 63.0);
    ren->GetActiveCamera()->SetEyeAngle(10.0);
    win->Render();
    const render::Image img = captureWindow(win, 0, 0, 200, 100);
    double centre[2] = {0.0, 0.0};
    for (int half = 0; half < 2; ++half) {
      double sum = 0.0, weighted = 0.0;
      for (int y = 0; y < 100; ++y)
        for (int x = 0; x < 100; ++x) {
          const float* p = img.pixel(half * 100 + x, y);
          sum += p[0];
          weighted += p[0] * x;
        }
      centre[half] = sum > 0.0 ? weighted / sum : -1.0;
    }
    saveForInspection(img, testName() + "-" + prop->GetClassName());
    return centre[0] - centre[1];
  };
  auto volumeWith = [&](vtkVolumeMapper* mapper) {
    VtkScene vs(mapper, s.volume, s.tf, s.ap, s.view);  // input and property
    auto volume = vtkSmartPointer<vtkVolume>::New();
    volume->SetMapper(mapper);
    volume->SetProperty(vs.volume->GetProperty());
    return volume;
  };
  auto tessera = exactMapper();
  tessera->SetSampleDistance(0.5f);
  const double ours = parallax(volumeWith(tessera));
  auto sphere = vtkSmartPointer<vtkSphereSource>::New();
  sphere->SetCenter(32.0, 32.0, 58.0);
  sphere->SetRadius(5.0);
  sphere->SetThetaResolution(64);
  sphere->SetPhiResolution(64);
  auto sphereMapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  sphereMapper->SetInputConnection(sphere->GetOutputPort());
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(sphereMapper);
  actor->GetProperty()->SetAmbient(1.0);
  actor->GetProperty()->SetDiffuse(0.0);
  const double geometry = parallax(actor);
  auto fp = fixedPointMapper(0.5f);
  const double fixedPoint = parallax(volumeWith(fp));
  std::cout << "[ measured ] stereo parallax (px): polygonal sphere " << geometry << ", Tessera " << ours
            << ", fixed point " << fixedPoint << "\n";
  EXPECT_GT(geometry, 1.0) << "the scene has parallax";
  EXPECT_NEAR(ours, geometry, 0.6);
  EXPECT_EQ(tessera->GetReusedFrameCount(), 0) << "the right eye is cast, not the left eye's image drawn again";
}

// Silhouette pixels (issue 17 item 7): rays that graze the volume's box near its edges are inside it
// for less than a sample distance. FP and the GPU mapper sample the entry face and light them; a ray
// that took only lattice samples missed them, leaving dashed gaps along the box's edges (hundreds of
// pixels on a 68^3 block at 300x300). A grazing ray takes one sample (RenderContract.h: grazingSample):
// the pixels that both VTK mappers light are lit here too. Measured: 0 of the 46784 pixels both light
// are background here; 327 were with lattice samples only.
TEST(vtkTesseraVolumeMapper, SilhouettePixelsAreLitAsVtkLightsThem) {
  Scene s;
  s.volume = fixture("constant", {68, 68, 68}, volume::VoxelType::UInt8);
  s.tf.color = {{0.0, {1.0, 1.0, 1.0}}};
  s.tf.opacity = {{0.0, 0.5}};
  s.ap = appearance(false, 1.0);
  s.view = orbitView(s.volume->geometry(), 33.0, 21.0, false, 300);
  auto lit = [](const render::Image& img, std::size_t p) {
    return std::max({img.rgba[p * 4], img.rgba[p * 4 + 1], img.rgba[p * 4 + 2]}) > 2.5f / 255.0f;
  };
  VtkScene vt(exactMapper(), s.volume, s.tf, s.ap, s.view);
  const render::Image ours = vt.renderAndCapture();
  auto fp = fixedPointMapper(1.0f);
  VtkScene vf(fp, s.volume, s.tf, s.ap, s.view);
  const render::Image fpImage = vf.renderAndCapture();
  auto gpu = vtkSmartPointer<vtkGPUVolumeRayCastMapper>::New();
  gpu->SetAutoAdjustSampleDistances(0);
  gpu->SetSampleDistance(1.0f);
  VtkScene vg(gpu, s.volume, s.tf, s.ap, s.view);
  const render::Image gpuImage = vg.renderAndCapture();
  std::size_t missed = 0, extra = 0, both = 0;
  for (std::size_t p = 0; p < ours.rgba.size() / 4; ++p) {
    const bool vtk = lit(fpImage, p) && lit(gpuImage, p), vtkAny = lit(fpImage, p) || lit(gpuImage, p);
    both += vtk;
    missed += vtk && !lit(ours, p);
    extra += lit(ours, p) && !vtkAny;
  }
  saveForInspection(ours, testName() + "-tessera");
  saveForInspection(fpImage, testName() + "-fixedpoint");
  saveForInspection(gpuImage, testName() + "-gpu");
  std::cout << "[ measured ] silhouette: " << both << " pixels lit by FP and GPU, " << missed
            << " of them background in Tessera; " << extra << " lit by Tessera only\n";
  EXPECT_GT(both, 10000u);
  EXPECT_LE(missed, 10u);
  EXPECT_LE(extra, 50u);
}

// The camera's whole projection (issue 17 item 11): a view shear (vtkCamera::SetViewShear) follows
// vtkFixedPointVolumeRayCastMapper as closely as the plain view does, and changes the picture.
// Measured: sheared, Tessera vs FP 29.4 dB, while vtkGPUVolumeRayCastMapper (VTK 9.1, llvmpipe) vs FP
// is 12.0 dB - the GPU mapper does not follow the shear, so FP is the one to match here.
TEST(vtkTesseraVolumeMapper, AViewShearFollowsTheFixedPointMapper) {
  Scene s = headScene(false, false, 128);
  s.volume = withIdentityDirection(*s.volume);  // VTK 9.1's FP ignores direction matrices
  s.ap.sampleDistance = 0.5;
  auto render = [&](vtkVolumeMapper* mapper, bool shear) {
    VtkScene vs(mapper, s.volume, s.tf, s.ap, s.view);
    if (shear) vs.renderer->GetActiveCamera()->SetViewShear(0.25, -0.1, 1.0);
    return vs.renderAndCapture();
  };
  auto fp = [&] { return fixedPointMapper(float(s.ap.sampleDistance)); };
  auto ours = [&] {
    auto m = exactMapper();
    m->SetSampleDistance(float(s.ap.sampleDistance));
    return m;
  };
  const render::Image plain = render(ours(), false), sheared = render(ours(), true);
  const render::Image fpPlain = render(fp(), false), fpSheared = render(fp(), true);
  saveForInspection(sheared, testName() + "-tessera");
  saveForInspection(fpSheared, testName() + "-fixedpoint");
  const double plainAgreement = compareColor(plain, fpPlain).psnr, agreement = compareColor(sheared, fpSheared).psnr;
  std::cout << "[ measured ] view shear: PSNR against the fixed-point mapper " << agreement << " dB (plain view "
            << plainAgreement << " dB)\n";
  EXPECT_GT(agreement, plainAgreement - 3.0);
  EXPECT_LT(compareColor(sheared, plain).psnr, 30.0) << "the shear changes the picture";
  EXPECT_LT(compareColor(fpSheared, fpPlain).psnr, 30.0) << "the shear changes FP's picture too";
}

TEST(vtkTesseraVolumeMapper, CroppingSubVolumeMatches) {
  Scene s = headScene(true, false);
  const glm::ivec3 d = s.volume->dims();
  s.view.crop.enabled = true;
  s.view.crop.min = glm::dvec3(0.0, 0.0, 0.0);
  s.view.crop.max = glm::dvec3(d.x * 0.55, d.y - 1, d.z * 0.8);
  VtkScene vs(exactMapper(), s.volume, s.tf, s.ap, s.view);
  const render::Image img = vs.renderAndCapture();
  expectClose(img, reference(s), "cropped");
  Scene whole = s;
  whole.view.crop.enabled = false;
  EXPECT_LT(compareColor(img, overBlack(reference(whole))).psnr, 30.0) << "cropping must remove part of the head";
}

// Every cropping region set (VTK's fence, cross, their inversions, an arbitrary set of the 27 bits):
// Tessera matches the reference, and agrees with vtkFixedPointVolumeRayCastMapper, which crops by the
// same regions, as closely as on the uncropped head (FP's own differences: fixed-point compositing,
// quantised normals), so both remove the same parts.
TEST(vtkTesseraVolumeMapper, CroppingRegionSetsMatch) {
  Scene s = headScene(true, false);
  s.volume = withIdentityDirection(*s.volume);
  const glm::dvec3 d(s.volume->dims());
  auto fpAgreement = [&](const Scene& scene) {
    auto fp = fixedPointMapper(1.0f);
    VtkScene theirs(fp, scene.volume, scene.tf, scene.ap, scene.view);
    VtkScene ours(exactMapper(), scene.volume, scene.tf, scene.ap, scene.view);
    return compareColor(ours.renderAndCapture(), theirs.renderAndCapture()).psnr;
  };
  const double uncropped = fpAgreement(s);
  for (const int flags : {VTK_CROP_FENCE, VTK_CROP_INVERTED_FENCE, VTK_CROP_CROSS, VTK_CROP_INVERTED_CROSS, 0x5a5a5a5}) {
    Scene c = s;
    c.view.crop.enabled = true;
    c.view.crop.min = 0.3 * d;
    c.view.crop.max = 0.7 * d;
    c.view.crop.regions = std::uint32_t(flags);
    VtkScene vs(exactMapper(), c.volume, c.tf, c.ap, c.view);
    char what[32];
    std::snprintf(what, sizeof what, "regions 0x%07x", flags);
    expectClose(vs.renderAndCapture(), reference(c), what);
    EXPECT_STREQ(vtkTesseraVolumeMapper::SafeDownCast(vs.mapper)->GetLastError(), "") << what;
    const double agreement = fpAgreement(c);
    std::cout << "[ measured ] " << what << ": PSNR against the fixed-point mapper " << agreement
              << " dB (uncropped " << uncropped << " dB)\n";
    EXPECT_GT(agreement, uncropped - 3.0) << what;
  }
}

TEST(vtkTesseraVolumeMapper, ClippingPlanesMatch) {
  Scene s = headScene(true, false);
  const glm::dvec3 c = s.volume->geometry().centre();
  s.view.clipPlanes = {{c, glm::normalize(glm::dvec3(1.0, 0.3, 0.2))}, {c + glm::dvec3(0, 0, 40), {0, 0, -1}}};
  auto mapper = exactMapper();
  for (const auto& p : s.view.clipPlanes) {
    auto plane = vtkSmartPointer<vtkPlane>::New();
    plane->SetOrigin(p.point.x, p.point.y, p.point.z);
    plane->SetNormal(p.normal.x, p.normal.y, p.normal.z);
    mapper->AddClippingPlane(plane);
  }
  VtkScene vs(mapper, s.volume, s.tf, s.ap, s.view);
  const render::Image img = vs.renderAndCapture();
  EXPECT_GT(litFraction(img), 0.05);
  expectClose(img, reference(s), "two clipping planes");
}

// A rotated, scaled and moved vtkVolume: its matrix is the engine's volumeToWorld.
TEST(vtkTesseraVolumeMapper, RotatedAndScaledVolumeMatches) {
  Scene s = headScene(true, false);
  VtkScene vs(exactMapper(), s.volume, s.tf, s.ap, s.view);
  vs.volume->SetOrigin(s.volume->geometry().centre().x, s.volume->geometry().centre().y,
                       s.volume->geometry().centre().z);
  vs.volume->SetOrientation(10.0, 25.0, -15.0);
  vs.volume->SetScale(1.1, 0.9, 1.2);
  vs.volume->SetPosition(8.0, -5.0, 3.0);
  vtkMatrix4x4* m = vs.volume->GetMatrix();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) s.view.volumeToWorld[c][r] = m->GetElement(r, c);
  const render::Image img = vs.renderAndCapture();
  expectClose(img, reference(s), "rotated, scaled, moved volume");
  Scene plain = s;
  plain.view.volumeToWorld = glm::dmat4(1.0);
  EXPECT_LT(compareColor(img, overBlack(reference(plain))).psnr, 30.0) << "the transform must show";
}

// A DICOM-like oblique direction matrix on the image data itself.
TEST(vtkTesseraVolumeMapper, ObliqueDirectionMatrixMatches) {
  Scene s = headScene(true, false);
  auto oblique = std::make_shared<volume::Volume>(*s.volume);
  const double a = glm::radians(20.0), b = glm::radians(-12.0);
  const glm::dmat3 rz(std::cos(a), std::sin(a), 0, -std::sin(a), std::cos(a), 0, 0, 0, 1);
  const glm::dmat3 rx(1, 0, 0, 0, std::cos(b), std::sin(b), 0, -std::sin(b), std::cos(b));
  oblique->geometry().direction = rz * rx * s.volume->geometry().direction;
  s.volume = oblique;
  s.view = orbitView(oblique->geometry(), 30.0, 15.0, false, 160);
  VtkScene vs(exactMapper(), s.volume, s.tf, s.ap, s.view);
  expectClose(vs.renderAndCapture(), reference(s), "oblique direction matrix");
}

TEST(vtkTesseraVolumeMapper, AccelerationsOffGiveTheSameWindow) {
  const Scene s = headScene(true, false);
  auto on = exactMapper();
  auto off = exactMapper();
  off->SetAccelerations(false);
  VtkScene a(on, s.volume, s.tf, s.ap, s.view), b(off, s.volume, s.tf, s.ap, s.view);
  const ColorError e = compareColor(a.renderAndCapture(), b.renderAndCapture(), 1.0 / 255);
  EXPECT_EQ(e.pixelsOver, 0u) << "max abs " << e.maxAbs * 255 << " steps";
}

}  // namespace
}  // namespace tessera::testing
