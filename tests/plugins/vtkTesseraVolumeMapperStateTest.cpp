// SPDX-License-Identifier: MIT
// What vtkTesseraVolumeMapper rebuilds and when: transfer-function edits reclassify without rebricking,
// data changes rebrick, interactive frames subsample to fit the allotted time, bricking reports
// progress and can be cancelled (keeping the previous volume), a volume bricked ahead of time is used
// instead of bricking, bad input is refused with a message.
#include <algorithm>
#include <thread>
#include <vector>

#include "core/render/PreparedVolume.h"
#include "tests/plugins/support/MapperChecks.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCommand.h"
#include "vtkCellData.h"
#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlane.h"
#include "vtkRectilinearGrid.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

namespace tessera::testing {
namespace {

vtkTesseraVolumeMapper* mapperOf(VtkScene& vs) {
  return vtkTesseraVolumeMapper::SafeDownCast(vs.mapper);
}

// A Render with nothing changed (an expose, another view redrawn) draws the last image again instead of
// raycasting; any change that matters (camera, property, mapper setting, data) raycasts again.
TEST(vtkTesseraVolumeMapperState, ARenderWithNothingChangedDrawsTheLastImageAgain) {
  Scene s = headScene(true, false, 96);
  VtkScene vs(exactMapper(), s.volume, s.tf, s.ap, s.view);
  const render::Image first = vs.renderAndCapture();
  EXPECT_EQ(mapperOf(vs)->GetReusedFrameCount(), 0);
  const render::Image again = vs.renderAndCapture();
  EXPECT_EQ(mapperOf(vs)->GetReusedFrameCount(), 1);
  EXPECT_EQ(compareColor(first, again).maxAbs, 0.0) << "the same pixels";
  vs.renderer->GetActiveCamera()->Azimuth(15.0);
  const render::Image turned = vs.renderAndCapture();
  EXPECT_EQ(mapperOf(vs)->GetReusedFrameCount(), 1);
  EXPECT_LT(compareColor(first, turned).psnr, 40.0);
  vs.volume->GetProperty()->GetScalarOpacity()->AddPoint(250.0, 0.7);  // the live function edited
  vs.renderAndCapture();
  EXPECT_EQ(mapperOf(vs)->GetReusedFrameCount(), 1);
  mapperOf(vs)->SetSampleDistance(0.7);
  vs.renderAndCapture();
  EXPECT_EQ(mapperOf(vs)->GetReusedFrameCount(), 1);
  vs.renderAndCapture();
  EXPECT_EQ(mapperOf(vs)->GetReusedFrameCount(), 2);
}

// A warning is given once per cause, not on every frame, and again when the cause comes back.
// Each error or warning once per cause (an unsupported blend mode here: cropping, which gave the
// warning before, is supported in every region set now).
TEST(vtkTesseraVolumeMapperState, AMessageIsGivenOncePerCause) {
  Scene s = headScene(true, false, 64);
  VtkScene vs(exactMapper(), s.volume, s.tf, s.ap, s.view);
  int messages = 0;
  vtkNew<vtkCallbackCommand> count;
  count->SetClientData(&messages);
  count->SetCallback([](vtkObject*, unsigned long, void* data, void*) { ++*static_cast<int*>(data); });
  vs.mapper->AddObserver(vtkCommand::ErrorEvent, count);
  vs.mapper->AddObserver(vtkCommand::WarningEvent, count);
  vs.mapper->SetBlendModeToSlice();
  for (int i = 0; i < 4; ++i) {
    vs.renderer->GetActiveCamera()->Azimuth(5.0);
    vs.renderAndCapture();
  }
  EXPECT_EQ(messages, 1);
  vs.mapper->SetBlendModeToComposite();
  vs.renderAndCapture();
  vs.mapper->SetBlendModeToSlice();
  vs.renderAndCapture();
  vs.renderAndCapture();
  EXPECT_EQ(messages, 2) << "the cause came back after a frame without it";
}

TEST(vtkTesseraVolumeMapperState, TransferFunctionEditReclassifiesAndKeepsTheBricks) {
  Scene s = headScene(true, false, 128);
  VtkScene vs(exactMapper(), s.volume, s.tf, s.ap, s.view);
  const render::Image first = vs.renderAndCapture();
  EXPECT_EQ(mapperOf(vs)->GetBrickBuildCount(), 1);
  EXPECT_EQ(mapperOf(vs)->GetClassificationCount(), 1);

  // A new opacity curve: new image, same bricks.
  s.tf = softTissueTF();
  vs.volume->SetProperty(toVtkProperty(s.tf, s.ap));
  const render::Image second = vs.renderAndCapture();
  EXPECT_EQ(mapperOf(vs)->GetBrickBuildCount(), 1);
  EXPECT_EQ(mapperOf(vs)->GetClassificationCount(), 2);
  EXPECT_LT(compareColor(first, second).psnr, 30.0);
  expectClose(second, reference(s), "after the edit");

  // Editing a point of the live function (Modified on the function itself) reclassifies too.
  vs.volume->GetProperty()->GetScalarOpacity()->AddPoint(300.0, 0.9);
  vs.renderAndCapture();
  EXPECT_EQ(mapperOf(vs)->GetClassificationCount(), 3);

  // Shading is not classification: no reclassification, no rebrick.
  vs.volume->GetProperty()->ShadeOff();
  vs.renderAndCapture();
  EXPECT_EQ(mapperOf(vs)->GetClassificationCount(), 3);
  EXPECT_EQ(mapperOf(vs)->GetBrickBuildCount(), 1);

  // Camera motion alone rebuilds nothing.
  vs.renderer->GetActiveCamera()->Azimuth(20.0);
  vs.renderAndCapture();
  EXPECT_EQ(mapperOf(vs)->GetClassificationCount(), 3);
  EXPECT_EQ(mapperOf(vs)->GetBrickBuildCount(), 1);

  // New voxel values (Modified on the data) rebrick.
  vtkImageData* img = vtkImageData::SafeDownCast(vs.mapper->GetInput());
  static_cast<short*>(img->GetScalarPointer())[0] = 2000;
  img->Modified();
  vs.renderAndCapture();
  EXPECT_EQ(mapperOf(vs)->GetBrickBuildCount(), 2);
}

// With a small allotted time the mapper subsamples, and the frames it then renders fit the time.
TEST(vtkTesseraVolumeMapperState, InteractiveFramesFitTheAllottedTime) {
  Scene s = headScene(true, false, 400);
  auto mapper = exactMapper();
  mapper->SetAutoAdjustImageSubsampling(true);
  VtkScene vs(mapper, s.volume, s.tf, s.ap, s.view);
  vs.window->SetDesiredUpdateRate(0.0001);  // still: full quality
  vs.window->Render();
  // The full frame's cost: the fastest of three, so that one frame slowed by another process (CI runs
  // tests two at a time) does not set a budget the full-quality frames already meet.
  double fullMs = 1e300;
  for (int i = 0; i < 3; ++i) {
    vs.window->Render();
    EXPECT_EQ(mapper->GetLastImageSubsampling(), 1);
    fullMs = std::min(fullMs, mapper->GetLastFrameMs());
  }
  // A sixteenth: coarser steps alone (the interactive frames take about an eighth) do not meet it, so the
  // image subsampling must come in.
  const double budgetMs = std::max(fullMs / 16.0, 5.0);
  vs.window->SetDesiredUpdateRate(1000.0 / budgetMs);
  std::vector<double> frames;
  int maxFactor = 1;
  for (int i = 0; i < 12; ++i) {
    vs.renderer->GetActiveCamera()->Azimuth(3.0);
    vs.window->Render();
    maxFactor = std::max(maxFactor, mapper->GetLastImageSubsampling());
    if (i >= 2) frames.push_back(mapper->GetLastFrameMs());
  }
  std::sort(frames.begin(), frames.end());
  const double median = frames[frames.size() / 2];
  std::cout << "[ measured ] full " << fullMs << " ms, budget " << budgetMs << " ms, interactive median "
            << median << " ms, factor up to " << maxFactor << "\n";
  EXPECT_GT(maxFactor, 1);
  EXPECT_LE(median, 1.25 * budgetMs) << "the frame rate target must hold";
  vs.window->SetDesiredUpdateRate(0.0001);
  vs.window->Render();
  EXPECT_EQ(mapper->GetLastImageSubsampling(), 1) << "a still render is full quality";
}

struct ProgressLog {
  std::vector<double> values;
  bool cancel = false;
};

void onProgress(vtkObject* caller, unsigned long, void* clientData, void* callData) {
  auto* log = static_cast<ProgressLog*>(clientData);
  log->values.push_back(*static_cast<double*>(callData));
  if (log->cancel) vtkTesseraVolumeMapper::SafeDownCast(caller)->SetAbortBuild(true);
}

TEST(vtkTesseraVolumeMapperState, BrickingReportsProgressAndCanBeCancelled) {
  Scene s = headScene(true, false, 96);
  VtkScene vs(exactMapper(), s.volume, s.tf, s.ap, s.view);
  ProgressLog log;
  auto observer = vtkSmartPointer<vtkCallbackCommand>::New();
  observer->SetCallback(onProgress);
  observer->SetClientData(&log);
  vs.mapper->AddObserver(vtkCommand::ProgressEvent, observer);
  const render::Image before = vs.renderAndCapture();
  ASSERT_GE(log.values.size(), 1u);  // how many depends on how many bricks the calling thread takes
  EXPECT_TRUE(std::is_sorted(log.values.begin(), log.values.end()));
  EXPECT_DOUBLE_EQ(log.values.back(), 1.0);

  // Cancel the next build: the previous volume stays, the reason is kept.
  log.values.clear();
  log.cancel = true;
  vtkImageData* img = vtkImageData::SafeDownCast(vs.mapper->GetInput());
  std::fill_n(static_cast<short*>(img->GetScalarPointer()), img->GetNumberOfPoints(), short(-1000));
  img->Modified();
  const render::Image after = vs.renderAndCapture();
  EXPECT_FALSE(log.values.empty());
  EXPECT_EQ(mapperOf(vs)->GetBrickBuildCount(), 1);
  EXPECT_NE(std::string(mapperOf(vs)->GetLastError()).find("cancelled"), std::string::npos)
      << mapperOf(vs)->GetLastError();
  EXPECT_EQ(compareColor(before, after).pixelsOver, 0u) << "the previous volume must still be drawn";

  // The cancelled data is not rebuilt on the next frame (the user said no); a new change is.
  log.values.clear();
  log.cancel = false;
  vs.renderAndCapture();
  EXPECT_TRUE(log.values.empty());
  EXPECT_EQ(mapperOf(vs)->GetBrickBuildCount(), 1);
  img->Modified();
  const render::Image rebuilt = vs.renderAndCapture();
  EXPECT_EQ(mapperOf(vs)->GetBrickBuildCount(), 2);
  EXPECT_LT(litFraction(rebuilt), 0.01) << "all voxels are air now";
}

// An application bricks on its loading thread and hands the bricks over: the first frame does not
// brick and shows what bricking would have shown. Bricks of other voxels are not used.
TEST(vtkTesseraVolumeMapperState, PreparedVolumeIsUsedInsteadOfBricking) {
  Scene s = headScene(true, false, 96);
  VtkScene vs(exactMapper(), s.volume, s.tf, s.ap, s.view);
  vtkImageData* img = vtkImageData::SafeDownCast(vs.mapper->GetInput());
  // The core volume that the input wraps (as the GUI's image wraps the loaded volume).
  auto input = std::make_shared<volume::Volume>(volume::Volume::wrap(
      s.volume->type(), s.volume->geometry(), nullptr, static_cast<std::byte*>(img->GetScalarPointer())));
  input->updateRange();
  std::shared_ptr<const render::PreparedVolume> prepared;
  std::thread([&] { prepared = render::prepareVolume(input, mapperOf(vs)->GetBrickSize()); }).join();
  mapperOf(vs)->SetPreparedVolume(prepared);
  const render::Image adopted = vs.renderAndCapture();
  EXPECT_EQ(mapperOf(vs)->GetAdoptedVolumeCount(), 1);
  EXPECT_EQ(mapperOf(vs)->GetBrickBuildCount(), 0);
  EXPECT_EQ(mapperOf(vs)->GetLastBrickingMs(), 0.0);
  expectClose(adopted, reference(s), "from the prepared volume");

  VtkScene own(exactMapper(), s.volume, s.tf, s.ap, s.view);
  EXPECT_EQ(compareColor(adopted, own.renderAndCapture()).pixelsOver, 0u) << "the same image as bricking";
  EXPECT_EQ(mapperOf(own)->GetBrickBuildCount(), 1);

  // Bricks of the same values in other memory, or of another brick size, are not taken.
  mapperOf(vs)->SetPreparedVolume(render::prepareVolume(s.volume, mapperOf(vs)->GetBrickSize()));
  img->Modified();
  vs.renderAndCapture();
  EXPECT_EQ(mapperOf(vs)->GetAdoptedVolumeCount(), 1);
  EXPECT_EQ(mapperOf(vs)->GetBrickBuildCount(), 1);
  mapperOf(vs)->SetPreparedVolume(render::prepareVolume(input, mapperOf(vs)->GetBrickSize() / 2));
  img->Modified();
  vs.renderAndCapture();
  EXPECT_EQ(mapperOf(vs)->GetAdoptedVolumeCount(), 1);
  EXPECT_EQ(mapperOf(vs)->GetBrickBuildCount(), 2);

  // Held until the next Render only: a frame without a data change releases it unused, so that it
  // neither keeps its bricks in memory nor stands in for a later input.
  mapperOf(vs)->SetPreparedVolume(render::prepareVolume(input, mapperOf(vs)->GetBrickSize()));
  vs.renderAndCapture();
  img->Modified();
  vs.renderAndCapture();
  EXPECT_EQ(mapperOf(vs)->GetAdoptedVolumeCount(), 1) << "released by the frame before the change";
  EXPECT_EQ(mapperOf(vs)->GetBrickBuildCount(), 3);
}

void abortFromInside(vtkObject*, unsigned long, void* clientData, void*) {
  static_cast<vtkRenderWindow*>(clientData)->SetAbortRender(1);
}

// The render window's abort flag (an interactor sets it from AbortCheckEvent when new events wait)
// stops a frame inside the mapper, which polls it between block lists; here it is raised as the
// raycast starts. The next frame without an abort request is whole again.
TEST(vtkTesseraVolumeMapperState, RenderWindowAbortStopsTheFrame) {
  Scene s = headScene(true, false, 128);
  VtkScene vs(exactMapper(), s.volume, s.tf, s.ap, s.view);
  const render::Image whole = vs.renderAndCapture();
  EXPECT_FALSE(mapperOf(vs)->GetLastFrameAborted());
  auto observer = vtkSmartPointer<vtkCallbackCommand>::New();
  observer->SetCallback(abortFromInside);
  observer->SetClientData(vs.window.GetPointer());
  const unsigned long tag = vs.mapper->AddObserver(vtkCommand::VolumeMapperRenderStartEvent, observer);
  vs.renderer->GetActiveCamera()->Azimuth(10.0);  // a new view (the same one would be drawn again, not cast)
  vs.window->Render();
  EXPECT_TRUE(mapperOf(vs)->GetLastFrameAborted());
  vs.renderer->GetActiveCamera()->Azimuth(-10.0);
  vs.mapper->RemoveObserver(tag);
  vs.window->SetAbortRender(0);
  const render::Image again = vs.renderAndCapture();
  EXPECT_FALSE(mapperOf(vs)->GetLastFrameAborted());
  EXPECT_EQ(compareColor(whole, again).pixelsOver, 0u);
}

// Locked to the spacing, the sample distance is the smallest world spacing (after the vtkVolume's
// scale) and the image is the reference's at that distance.
TEST(vtkTesseraVolumeMapperState, SampleDistanceLockedToTheSpacing) {
  Scene s = headScene(true, false, 128);
  auto mapper = exactMapper();
  mapper->SetSampleDistance(3.0);
  mapper->LockSampleDistanceToInputSpacingOn();
  VtkScene vs(mapper, s.volume, s.tf, s.ap, s.view);
  const render::Image img = vs.renderAndCapture();
  const glm::dvec3 sp = s.volume->geometry().spacing;
  EXPECT_DOUBLE_EQ(mapper->GetEffectiveSampleDistance(vs.volume), std::min({sp.x, sp.y, sp.z}));
  s.ap.sampleDistance = std::min({sp.x, sp.y, sp.z});
  expectClose(img, reference(s), "locked to the spacing");
  vs.volume->SetScale(2.0);
  EXPECT_DOUBLE_EQ(mapper->GetEffectiveSampleDistance(vs.volume), 2.0 * std::min({sp.x, sp.y, sp.z}));
  mapper->LockSampleDistanceToInputSpacingOff();
  EXPECT_DOUBLE_EQ(mapper->GetEffectiveSampleDistance(vs.volume), 3.0);
}

// Without SetSampleDistance, the distance follows the data's spacing (AutoAdjustSampleDistances on, as
// vtkGPUVolumeRayCastMapper): a volume of 0.02 mm voxels is not sampled once per world unit.
TEST(vtkTesseraVolumeMapperState, TheDefaultSampleDistanceFollowsTheSpacing) {
  Scene s = headScene(true, false, 64);
  auto mapper = vtkSmartPointer<vtkTesseraVolumeMapper>::New();
  VtkScene vs(mapper, s.volume, s.tf, s.ap, s.view);
  vs.volume->SetScale(0.02);
  vs.renderAndCapture();
  const glm::dvec3 sp = s.volume->geometry().spacing;
  const double smallest = 0.02 * std::min({sp.x, sp.y, sp.z});
  EXPECT_TRUE(mapper->GetAutoAdjustSampleDistances());
  EXPECT_DOUBLE_EQ(mapper->GetEffectiveSampleDistance(vs.volume), smallest);
  mapper->AutoAdjustSampleDistancesOff();
  EXPECT_DOUBLE_EQ(mapper->GetEffectiveSampleDistance(vs.volume), 1.0);
  mapper->AutoAdjustSampleDistancesOn();
  mapper->SetSampleDistance(0.5 * smallest);  // an explicit distance is honoured
  EXPECT_DOUBLE_EQ(mapper->GetEffectiveSampleDistance(vs.volume), 0.5 * smallest);
}

// What programs written for the other VTK mappers call on theirs: render to image (colour and window
// depth), the final colour window / level, image sample distances, the render-time estimate, jittering,
// IsRenderSupported, and a mask refused once.
TEST(vtkTesseraVolumeMapperState, TheOtherMappersApiBehaves) {
  Scene s = headScene(true, false, 64);
  auto mapper = exactMapper();
  VtkScene vs(mapper, s.volume, s.tf, s.ap, s.view);
  const render::Image onScreen = vs.renderAndCapture();
  EXPECT_GT(mapper->GetEstimatedRenderTime(vs.renderer, vs.volume), 0.0f);
  EXPECT_EQ(mapper->IsRenderSupported(vs.window, vs.volume->GetProperty()), 1);
  mapper->UseJitteringOn();
  EXPECT_TRUE(mapper->GetUseJittering());
  mapper->UseJitteringOff();  // the colour image below is compared with the plain frame on screen
  mapper->SetMaximumImageSampleDistance(4.4f);
  mapper->SetMinimumImageSampleDistance(0.5f);
  EXPECT_EQ(mapper->GetMaximumImageSampleDistance(), 4.0f);
  EXPECT_EQ(mapper->GetMinimumImageSampleDistance(), 1.0f);

  mapper->RenderToImageOn();
  vs.renderer->GetActiveCamera()->Azimuth(1e-9);  // a new frame, not the last one drawn again
  vs.window->Render();
  vtkNew<vtkImageData> color, depth;
  mapper->GetColorImage(color);
  mapper->GetDepthImage(depth);
  int dims[3];
  color->GetDimensions(dims);
  EXPECT_EQ(dims[0], s.view.width);
  EXPECT_EQ(dims[1], s.view.height);
  const auto* rgba = static_cast<const unsigned char*>(color->GetScalarPointer());
  const auto* z = static_cast<const float*>(depth->GetScalarPointer());
  int opaque = 0;
  for (int p = 0; p < dims[0] * dims[1]; ++p) {
    if (rgba[4 * p + 3] > 250) {
      ++opaque;
      EXPECT_GT(z[p], 0.0f);
      EXPECT_LT(z[p], 1.0f);
    }
    if (rgba[4 * p + 3] == 0) EXPECT_EQ(z[p], 1.0f);
  }
  EXPECT_GT(opaque, 50) << "the head's bone is opaque";
  // The colour image is what the window showed (rows from the bottom, premultiplied RGBA).
  std::size_t differ = 0;
  for (int j = 0; j < dims[1]; ++j)
    for (int i = 0; i < dims[0]; ++i) {
      const float* w = onScreen.pixel(i, dims[1] - 1 - j);
      const unsigned char* c = rgba + 4 * (std::size_t(j) * dims[0] + i);
      for (int k = 0; k < 3; ++k) differ += std::abs(w[k] * 255.0f - float(c[k])) > 2.0f ? 1 : 0;
    }
  EXPECT_EQ(differ, 0u);

  // Window 0.5, level 0.5: each colour channel's contrast about 0.5 doubles.
  mapper->SetFinalColorWindow(0.5f);
  vs.window->Render();
  vtkNew<vtkImageData> stretched;
  mapper->GetColorImage(stretched);
  const auto* st = static_cast<const unsigned char*>(stretched->GetScalarPointer());
  for (int p = 0; p < dims[0] * dims[1] * 4; p += 4)
    for (int k = 0; k < 3; ++k) {
      const float expected = std::clamp((rgba[p + k] / 255.0f - 0.5f) / 0.5f + 0.5f, 0.0f, 1.0f) * 255.0f;
      EXPECT_NEAR(float(st[p + k]), expected, 1.5f);
    }
  mapper->SetFinalColorWindow(1.0f);
  mapper->RenderToImageOff();

  int errors = 0;
  vtkNew<vtkCallbackCommand> count;
  count->SetClientData(&errors);
  count->SetCallback([](vtkObject*, unsigned long, void* data, void*) { ++*static_cast<int*>(data); });
  mapper->AddObserver(vtkCommand::ErrorEvent, count);
  vtkNew<vtkImageData> mask;
  mask->SetDimensions(4, 4, 4);
  mask->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  // Masks render (vtkTesseraVolumeMapperMaskTest); this one has other dims: the volume stays, with one
  // warning for two frames.
  mapper->AddObserver(vtkCommand::WarningEvent, count);
  mapper->SetMaskInput(mask);
  EXPECT_EQ(errors, 0);
  vs.window->Render();
  vs.window->Render();
  EXPECT_EQ(errors, 1) << "one message for two frames";
  EXPECT_NE(std::string(mapper->GetLastError()).find("4x4x4"), std::string::npos) << mapper->GetLastError();
  mapper->SetMaskInput(nullptr);
}

// Cell scalars render at the cell centres (as the GPU mapper renders them): an image whose cells hold a
// point image's values, with its points half a spacing around those, gives the same picture.
TEST(vtkTesseraVolumeMapperState, CellScalarsRenderAtTheCellCentres) {
  Scene s = headScene(true, false, 64);
  VtkScene vs(exactMapper(), s.volume, s.tf, s.ap, s.view);
  const render::Image fromPoints = vs.renderAndCapture();
  vtkImageData* points = vtkImageData::SafeDownCast(vs.mapper->GetInput());
  int dims[3];
  double spacing[3];
  points->GetDimensions(dims);
  points->GetSpacing(spacing);
  auto cells = vtkSmartPointer<vtkImageData>::New();
  cells->SetDimensions(dims[0] + 1, dims[1] + 1, dims[2] + 1);
  cells->SetSpacing(spacing);
  double corner[3];  // the points' origin, half a voxel back along each index axis
  points->TransformContinuousIndexToPhysicalPoint(-0.5, -0.5, -0.5, corner);
  cells->SetOrigin(corner);
  cells->SetDirectionMatrix(points->GetDirectionMatrix());
  cells->GetCellData()->SetScalars(points->GetPointData()->GetScalars());
  vs.mapper->SetInputData(cells);
  const render::Image fromCells = vs.renderAndCapture();
  EXPECT_STREQ(mapperOf(vs)->GetLastError(), "");
  EXPECT_EQ(compareColor(fromPoints, fromCells).pixelsOver, 0u);
  EXPECT_EQ(compareColor(fromPoints, fromCells).maxAbs, 0.0);
  // What is not rendered is refused with one clear message: a 2-D transfer function, another grid.
  vs.volume->GetProperty()->SetTransferFunctionMode(vtkVolumeProperty::TF_2D);
  vs.window->Render();
  EXPECT_NE(std::string(mapperOf(vs)->GetLastError()).find("TF_2D"), std::string::npos) << mapperOf(vs)->GetLastError();
  vs.volume->GetProperty()->SetTransferFunctionMode(vtkVolumeProperty::TF_1D);
  vtkNew<vtkRectilinearGrid> grid;
  grid->SetDimensions(4, 4, 4);
  vs.mapper->SetInputDataObject(grid);
  vs.window->Render();
  EXPECT_NE(std::string(mapperOf(vs)->GetLastError()).find("a vtkRectilinearGrid"), std::string::npos)
      << mapperOf(vs)->GetLastError();
}

// The camera's clipping range cuts the volume as it cuts geometry (as FP and GPU do): a near plane
// through the middle gives the image of a clipping plane there, and the far plane likewise.
TEST(vtkTesseraVolumeMapperState, TheCamerasClippingRangeCutsTheVolume) {
  Scene s = headScene(true, false, 64);
  VtkScene vs(exactMapper(), s.volume, s.tf, s.ap, s.view);
  vtkCamera* cam = vs.renderer->GetActiveCamera();
  double eye[3], dop[3];
  cam->GetPosition(eye);
  cam->GetDirectionOfProjection(dop);
  const double* centre = vs.volume->GetCenter();
  const glm::dvec3 e(eye[0], eye[1], eye[2]), d(dop[0], dop[1], dop[2]);
  const double middle = glm::dot(glm::dvec3(centre[0], centre[1], centre[2]) - e, d);
  cam->SetClippingRange(0.1, 1e5);
  const render::Image whole = vs.renderAndCapture();
  cam->SetClippingRange(middle, 1e5);
  const render::Image nearCut = vs.renderAndCapture();
  EXPECT_LT(compareColor(whole, nearCut).psnr, 40.0) << "the near plane cut the head";
  // The same cut by a clipping plane of the mapper.
  cam->SetClippingRange(0.1, 1e5);
  vtkNew<vtkPlane> plane;
  const glm::dvec3 p = e + middle * d;
  plane->SetOrigin(p.x, p.y, p.z);
  plane->SetNormal(d.x, d.y, d.z);
  vs.mapper->AddClippingPlane(plane);
  const render::Image planeCut = vs.renderAndCapture();
  EXPECT_EQ(compareColor(nearCut, planeCut).maxAbs, 0.0);
  vs.mapper->RemoveAllClippingPlanes();
  cam->SetClippingRange(0.1, middle);  // the far plane keeps the near half
  const render::Image farCut = vs.renderAndCapture();
  plane->SetNormal(-d.x, -d.y, -d.z);
  vs.mapper->AddClippingPlane(plane);
  cam->SetClippingRange(0.1, 1e5);
  EXPECT_EQ(compareColor(farCut, vs.renderAndCapture()).maxAbs, 0.0);
}

TEST(vtkTesseraVolumeMapperState, BadInputIsRefusedWithAMessage) {
  Scene s = headScene(false, false, 32);
  VtkScene vs(exactMapper(), s.volume, s.tf, s.ap, s.view);
  auto rgb = vtkSmartPointer<vtkImageData>::New();
  rgb->SetDimensions(8, 8, 8);
  rgb->AllocateScalars(VTK_UNSIGNED_CHAR, 5);
  vs.mapper->SetInputData(rgb);
  vs.window->Render();
  EXPECT_NE(std::string(mapperOf(vs)->GetLastError()).find("5 independent components"), std::string::npos)
      << mapperOf(vs)->GetLastError();

  vs.mapper->SetInputData(toVtkImage(*s.volume));
  vs.mapper->SetBlendModeToSlice();
  vs.window->Render();
  EXPECT_NE(std::string(mapperOf(vs)->GetLastError()).find("not supported"), std::string::npos)
      << mapperOf(vs)->GetLastError();
  vs.mapper->SetBlendModeToComposite();
  vs.window->Render();
  EXPECT_STREQ(mapperOf(vs)->GetLastError(), "");
}

}  // namespace
}  // namespace tessera::testing
