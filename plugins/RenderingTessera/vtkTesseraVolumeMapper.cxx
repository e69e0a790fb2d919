// SPDX-License-Identifier: MIT
#include "vtkTesseraVolumeMapper.h"

#include <algorithm>
#include <optional>
#include <set>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>
#include <map>
#include <vector>

#include "TesseraImageDisplay.h"
#include "TesseraVtkBridge.h"
#include "core/render/PreparedVolume.h"
#include "core/render/Raycaster.h"
#include "core/render/RenderContract.h"
#include "core/render/SubsampleController.h"
#include "core/util/Error.h"
#include "vtkCamera.h"
#include "vtkCommand.h"
#include "vtkContourValues.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkPlane.h"
#include "vtkPlaneCollection.h"
#include "vtkProp3D.h"
#include "vtkPropCollection.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

using namespace tessera;

vtkStandardNewMacro(vtkTesseraVolumeMapper);

namespace {

double nowMs() {
  using namespace std::chrono;
  return duration<double, std::milli>(steady_clock::now().time_since_epoch()).count();
}

// Window depth (0..1) of the nearest corner of the bounds, for the depth test of the drawn image.
float nearestDepth(const double bounds[6], const glm::dmat4& worldToNdc) {
  double zmin = 1.0;
  for (int c = 0; c < 8; ++c) {
    const glm::dvec4 p(bounds[c & 1], bounds[2 + ((c >> 1) & 1)], bounds[4 + ((c >> 2) & 1)], 1.0);
    const glm::dvec4 q = worldToNdc * p;
    if (!(q.w > 0.0)) return 1e-6f;  // a corner at or behind the eye: draw in front of everything
    zmin = std::min(zmin, 0.5 * (q.z / q.w) + 0.5);
  }
  return float(std::clamp(zmin, 1e-6, 1.0));
}

// Whether anything but volumes can have written depth: visible 3D props other than vtkVolume. Without
// them the depth buffer is not read back (a read-back costs milliseconds per frame).
bool hasOpaqueGeometry(vtkRenderer* ren) {
  vtkPropCollection* props = ren->GetViewProps();
  vtkCollectionSimpleIterator it;
  props->InitTraversal(it);
  while (vtkProp* p = props->GetNextProp(it))
    if (p->GetVisibility() && vtkProp3D::SafeDownCast(p) && !vtkVolume::SafeDownCast(p)) return true;
  return false;
}

}  // namespace

struct vtkTesseraVolumeMapper::Internals {
  render::EngineOptions options;
  render::Raycaster engine;
  std::shared_ptr<const volume::Volume> volume;
  std::shared_ptr<const render::PreparedVolume> prepared;  // SetPreparedVolume, until the next data change
  // What the engine's volume was built from: a Render whose key differs rebricks.
  struct BuildKey {
    vtkImageData* input = nullptr;
    vtkDataArray* scalars = nullptr;
    vtkMTimeType time = 0;     // of the input and its scalars
    bool independent = true;   // the property's IndependentComponents (several components only)
    vtkImageData* mask = nullptr;  // SetMaskInput
    vtkMTimeType maskTime = 0;
    int maskType = 0;
    bool operator==(const BuildKey& o) const {
      return input == o.input && scalars == o.scalars && time == o.time && independent == o.independent &&
             mask == o.mask && maskTime == o.maskTime && (!mask || maskType == o.maskType);
    }
  };
  BuildKey built;
  // The data whose build last failed or was cancelled: not retried until it changes again.
  BuildKey failed;
  std::string failedReason;
  vtkSmartPointer<vtkImageData> mask;  // SetMaskInput
  vtkMTimeType propertyTime = 0;
  vtkVolumeProperty* classifiedProperty = nullptr;
  std::vector<transfer::TransferFunction> tfs;  // per component (independent components), else one
  std::vector<double> weights;                  // independent components' weights
  int independentComponents = 0;                // of the volume built (0: one or dependent components)
  std::map<int, transfer::TransferFunction> labels;  // a label map's functions (setLabelTransferFunctions)
  float labelBlend = 1.0f;
  vtkMTimeType labelsTime = 0;  // the property and label functions' time they were read at
  vtkVolumeProperty* labelsProperty = nullptr;
  bool haveLabels = false;
  bool haveTf = false;
  render::SubsampleController controller;
  plugin::ImageDisplay display;
  std::vector<float> zbuffer;
  std::vector<unsigned char> pixels;
  std::string lastError;

  // What the last complete frame was made from: a Render with the same key draws it again.
  struct FrameKey {
    const vtkRenderer* renderer = nullptr;
    vtkMTimeType mapperTime = 0, volumeTime = 0;  // the mapper's (clipping planes included), the vtkVolume's
    int builds = 0, classifications = 0;          // (property and matrix included), the data's and the TF's
    int w = 0, h = 0, x0 = 0, y0 = 0, subsampling = 0;
    glm::dmat4 worldToNdc{0.0};
    render::Lighting lighting;  // lights are not part of any time above
    bool operator==(const FrameKey&) const = default;
  };
  std::optional<FrameKey> lastFrame;
  std::vector<float> lastDepth;  // with lastFrame: the opaque geometry's depth limits, when intermixed
  std::vector<float> windowDepth;  // RenderToImage: the frame's window depth, rows from the bottom
  int drawnWidth = 0, drawnHeight = 0, drawnSubsampling = 1;
  float drawnDepth = 1.0f;

  // Each message once per cause: shown again only after a Render without it.
  std::set<std::string> shown, seen;
  bool firstTime(const std::string& message) {
    seen.insert(message);
    return shown.insert(message).second;
  }
  void endFrame() {
    shown.swap(seen);
    seen.clear();
  }

  Internals() : engine(options) {}

  // Per-pixel ray parameter of the opaque geometry already in the depth buffer (+inf where none);
  // empty when nothing is there at all.
  std::vector<float> depthLimits(vtkRenderWindow* win, int x0, int y0, int w, int h, const glm::dmat4& ndcToWorld,
                                 const render::Camera& cam) {
    zbuffer.resize(std::size_t(w) * h);
    if (!win->GetZbufferData(x0, y0, x0 + w - 1, y0 + h - 1, zbuffer.data())) return {};
    if (std::all_of(zbuffer.begin(), zbuffer.end(), [](float z) { return z >= 1.0f; })) return {};
    std::vector<float> limits(zbuffer.size(), std::numeric_limits<float>::infinity());
    const render::RayGenerator rays(cam, w, h);  // the rays' origin and direction, whole projections included
    for (int j = 0; j < h; ++j) {
      const float* row = zbuffer.data() + std::size_t(j) * w;  // GL rows count from the bottom
      float* out = limits.data() + std::size_t(h - 1 - j) * w;
      for (int i = 0; i < w; ++i) {
        if (row[i] >= 1.0f) continue;
        const glm::dvec4 ndc(2.0 * (i + 0.5) / w - 1.0, 2.0 * (j + 0.5) / h - 1.0, 2.0 * row[i] - 1.0, 1.0);
        const glm::dvec4 p = ndcToWorld * ndc;
        const glm::dvec3 world = glm::dvec3(p) / p.w;
        out[i] = float(cam.parallel ? glm::dot(world - rays.eye(), rays.forward()) : glm::length(world - rays.eye()));
      }
    }
    return limits;
  }
};

vtkTesseraVolumeMapper::vtkTesseraVolumeMapper() : Impl(std::make_unique<Internals>()) {}
vtkTesseraVolumeMapper::~vtkTesseraVolumeMapper() = default;

void vtkTesseraVolumeMapper::SetNumberOfThreads(int threads) {
  Impl->options.threads = std::max(threads, 0);
  Impl->engine.setOptions(Impl->options);
  this->Modified();
}
int vtkTesseraVolumeMapper::GetNumberOfThreads() const { return Impl->options.threads; }

void vtkTesseraVolumeMapper::SetBrickSize(int size) {
  render::EngineOptions o = Impl->options;
  o.brickSize = size;
  try {
    o.validate();
  } catch (const util::Error& e) {
    vtkErrorMacro(<< e.what());
    return;
  }
  if (o.brickSize != Impl->options.brickSize && Impl->volume) ++this->BrickBuildCount;
  Impl->options = o;
  Impl->engine.setOptions(o);
  this->Modified();
}
int vtkTesseraVolumeMapper::GetBrickSize() const { return Impl->options.brickSize; }

void vtkTesseraVolumeMapper::SetPreparedVolume(std::shared_ptr<const render::PreparedVolume> prepared) {
  Impl->prepared = std::move(prepared);
}

void vtkTesseraVolumeMapper::SetAccelerations(bool on) {
  render::EngineOptions& o = Impl->options;
  o.entryPoints = o.cellCache = o.brickSkipping = o.gradientCache = on;
  Impl->engine.setOptions(o);
  this->Modified();
}

void vtkTesseraVolumeMapper::SetEarlyRayTermination(bool on) {
  Impl->options.earlyTermination = on;
  Impl->engine.setOptions(Impl->options);
  this->Modified();
}
bool vtkTesseraVolumeMapper::GetEarlyRayTermination() const { return Impl->options.earlyTermination; }

const char* vtkTesseraVolumeMapper::GetLastError() const { return Impl->lastError.c_str(); }

void vtkTesseraVolumeMapper::SetSampleDistance(double distance) {
  const double d = std::clamp(distance, 1e-6, 1e6);
  if (d == this->SampleDistance && this->SampleDistanceSet) return;
  this->SampleDistance = d;
  this->SampleDistanceSet = true;
  this->Modified();
}

double vtkTesseraVolumeMapper::GetEffectiveSampleDistance(vtkVolume* vol) {
  const bool fromSpacing =
      this->LockSampleDistanceToInputSpacing || (this->AutoAdjustSampleDistances && !this->SampleDistanceSet);
  if (!fromSpacing || !Impl->volume) return this->SampleDistance;
  const glm::dmat4 m = vol ? plugin::toGlm(vol->GetMatrix()) : glm::dmat4(1.0);
  const volume::Geometry g = render::placedGeometry(Impl->volume->geometry(), m);
  return std::min({g.spacing.x, g.spacing.y, g.spacing.z});
}

namespace {
int wholePixels(float pixels) { return std::clamp(int(std::lround(pixels)), 1, 16); }
}  // namespace

void vtkTesseraVolumeMapper::SetImageSampleDistance(float pixels) { this->SetImageSubsampling(wholePixels(pixels)); }

void vtkTesseraVolumeMapper::SetMinimumImageSampleDistance(float pixels) {
  if (this->MinimumImageSubsampling == wholePixels(pixels)) return;
  this->MinimumImageSubsampling = wholePixels(pixels);
  this->Modified();
}

void vtkTesseraVolumeMapper::SetMaximumImageSampleDistance(float pixels) { this->SetMaximumImageSubsampling(wholePixels(pixels)); }

int vtkTesseraVolumeMapper::IsRenderSupported(vtkRenderWindow*, vtkVolumeProperty* property) {
  return property && property->GetTransferFunctionMode() == vtkVolumeProperty::TF_1D ? 1 : 0;
}

void vtkTesseraVolumeMapper::SetMaskInput(vtkImageData* mask) {
  if (this->Impl->mask == mask) return;
  this->Impl->mask = mask;
  this->Modified();
}
vtkImageData* vtkTesseraVolumeMapper::GetMaskInput() { return this->Impl->mask; }

void vtkTesseraVolumeMapper::GetColorImage(vtkImageData* out) {
  if (!out) return;
  const Internals& I = *Impl;
  out->SetDimensions(std::max(I.drawnWidth, 1), std::max(I.drawnHeight, 1), 1);
  out->AllocateScalars(VTK_UNSIGNED_CHAR, 4);
  if (I.pixels.size() == std::size_t(I.drawnWidth) * I.drawnHeight * 4)
    std::copy(I.pixels.begin(), I.pixels.end(), static_cast<unsigned char*>(out->GetScalarPointer()));
}

void vtkTesseraVolumeMapper::GetDepthImage(vtkImageData* out) {
  if (!out) return;
  const Internals& I = *Impl;
  out->SetDimensions(std::max(I.drawnWidth, 1), std::max(I.drawnHeight, 1), 1);
  out->AllocateScalars(VTK_FLOAT, 1);
  float* dst = static_cast<float*>(out->GetScalarPointer());
  if (I.windowDepth.size() == std::size_t(I.drawnWidth) * I.drawnHeight)
    std::copy(I.windowDepth.begin(), I.windowDepth.end(), dst);
  else
    std::fill(dst, dst + std::size_t(std::max(I.drawnWidth, 1)) * std::max(I.drawnHeight, 1), 1.0f);
}

void vtkTesseraVolumeMapper::ReleaseGraphicsResources(vtkWindow* win) {
  Impl->display.releaseGraphicsResources(win);
}

void vtkTesseraVolumeMapper::Render(vtkRenderer* ren, vtkVolume* vol) {
  const double start = nowMs();
  Internals& I = *Impl;
  I.lastError.clear();
  this->LastFrameAborted = false;
  struct EndFrame {
    Internals& I;
    ~EndFrame() { I.endFrame(); }
  } endFrame{I};
  auto failed = [&](const std::string& why) {
    I.lastError = why;
    if (I.firstTime(why)) vtkErrorMacro(<< why);
  };
  auto warn = [&](const std::string& why) {
    if (I.firstTime(why)) vtkWarningMacro(<< why);
  };
  if (!ren || !vol) return failed("Render needs a renderer and a volume");

  // 1. Input: rebrick only when the data changed.
  if (vtkAlgorithm* producer = this->GetInputAlgorithm()) producer->UpdateWholeExtent();
  vtkImageData* input = vtkImageData::SafeDownCast(this->GetInput());
  if (!input) {
    vtkDataObject* given = this->GetInputDataObject(0, 0);
    return failed(std::string("the input is ") + (given ? std::string("a ") + given->GetClassName() : "missing") +
                  "; the mapper renders vtkImageData (resample other grids with vtkResampleToImage)");
  }
  int cellFlag = 0;
  vtkDataArray* scalars = vtkAbstractMapper::GetScalars(input, this->ScalarMode, this->ArrayAccessMode, this->ArrayId,
                                                        this->ArrayName, cellFlag);
  if (scalars && cellFlag == 2) return failed("the scalars are field data; the mapper renders point or cell scalars");
  const bool cellScalars = scalars && cellFlag == 1;  // rendered at the cell centres, as the GPU mapper does
  const vtkMTimeType dataTime = std::max(input->GetMTime(), scalars ? scalars->GetMTime() : 0);
  // Which component gives opacity (and colour) depends on the property's IndependentComponents.
  vtkVolumeProperty* property = vol->GetProperty();
  const bool independent = !property || property->GetIndependentComponents() != 0;
  const bool multiComponent = scalars && scalars->GetNumberOfComponents() > 1;
  vtkImageData* mask = I.mask.Get();
  vtkDataArray* maskScalars = mask && mask->GetPointData() ? mask->GetPointData()->GetScalars() : nullptr;
  const Internals::BuildKey build{input, scalars, dataTime, multiComponent ? independent : true, mask,
                                  mask ? std::max(mask->GetMTime(), maskScalars ? maskScalars->GetMTime() : 0) : 0,
                                  this->MaskType};
  bool rebuilt = false;
  const bool changed = !I.volume || !(build == I.built);
  const bool failedBefore = build == I.failed;
  if (changed && failedBefore) {
    if (!I.volume) return failed(I.failedReason);
    I.lastError = I.failedReason;
  } else if (changed) {
    try {
      const double convertStart = nowMs();
      plugin::ComponentVolumes components = plugin::componentsFromImage(input, scalars, cellScalars, independent);
      std::shared_ptr<volume::Volume> v = std::move(components.opacity);
      if (mask) {
        components.colour.mask = plugin::maskFromImage(mask, v->geometry());
        components.colour.maskKind = this->MaskType == LabelMapMaskType ? render::Components::MaskKind::Labels
                                                                         : render::Components::MaskKind::Binary;
      }
      this->LastConversionMs = nowMs() - convertStart;
      const auto prepared = std::move(I.prepared);
      const bool adopt = !components.colour.active() && prepared && prepared->brickSize == I.options.brickSize && prepared->holds(*v);
      if (adopt) {
        I.engine.setVolume(prepared);
        this->LastBrickingMs = 0.0;
      } else {
        this->AbortBuild = false;
        this->InvokeEvent(vtkCommand::StartEvent, nullptr);
        const auto progress = [this](double p) {
          this->UpdateProgress(p);
          return !this->AbortBuild;
        };
        I.engine.setVolume(v, components.colour, progress);
        this->InvokeEvent(vtkCommand::EndEvent, nullptr);
        this->LastBrickingMs = I.engine.lastBrickingMs();
      }
      I.volume = std::move(v);
      I.built = build;
      I.independentComponents =
          components.colour.mode == render::ComponentMode::Independent ? int(components.colour.volumes.size()) + 1 : 0;
      I.haveTf = false;
      I.haveLabels = false;
      I.controller.reset();
      ++(adopt ? this->AdoptedVolumeCount : this->BrickBuildCount);
      rebuilt = true;
    } catch (const util::Error& e) {
      this->InvokeEvent(vtkCommand::EndEvent, nullptr);
      I.failed = build;
      I.failedReason = e.what();
      // A cancelled or failed build keeps the previous volume (if any) on screen.
      if (!I.volume) return failed(e.what());
      I.lastError = e.what();
      warn(std::string("keeping the previous volume: ") + e.what());
    }
  }
  I.prepared.reset();  // used above or not, a prepared volume lives until the next Render only

  // 2. Classification: only when the transfer functions really changed.
  if (property && property->GetTransferFunctionMode() != vtkVolumeProperty::TF_1D)
    return failed("two-dimensional transfer functions (TransferFunctionMode TF_2D) are not supported; use TF_1D "
                  "with a scalar opacity and a gradient opacity function");
  try {
    // A label map's functions: edited in place, they need not touch the property's time.
    const vtkMTimeType propertyTime = property ? std::max(property->GetMTime(), plugin::labelFunctionsTime(property)) : 0;
    // Read again only when the property, a label function or the blend factor changed; sent (and counted
    // as a classification, so the frame is not redrawn from the last one) only when they differ.
    if (I.built.mask && this->MaskType == LabelMapMaskType &&
        (!I.haveLabels || propertyTime != I.labelsTime || property != I.labelsProperty ||
         this->MaskBlendFactor != I.labelBlend)) {
      std::map<int, transfer::TransferFunction> labels = plugin::labelFunctionsFrom(property);
      I.labelsTime = propertyTime;
      I.labelsProperty = property;
      if (!I.haveLabels || labels != I.labels || this->MaskBlendFactor != I.labelBlend) {
        I.engine.setLabelTransferFunctions(labels, this->MaskBlendFactor);
        I.labels = std::move(labels);
        I.labelBlend = this->MaskBlendFactor;
        I.haveLabels = true;
        ++this->ClassificationCount;
      }
    }
    if (!I.haveTf || property != I.classifiedProperty || propertyTime != I.propertyTime) {
      // Independent components: each component's functions and its weight.
      std::vector<transfer::TransferFunction> tfs;
      std::vector<double> weights;
      for (int c = 0; c < I.independentComponents; ++c) {
        tfs.push_back(plugin::transferFunctionFrom(property, c));
        weights.push_back(property ? property->GetComponentWeight(c) : 1.0);
      }
      if (tfs.empty()) tfs.push_back(plugin::transferFunctionFrom(property));
      I.classifiedProperty = property;
      I.propertyTime = propertyTime;
      if (!I.haveTf || tfs != I.tfs || weights != I.weights) {
        I.engine.setTransferFunctions(tfs, weights);
        I.tfs = std::move(tfs);
        I.weights = std::move(weights);
        I.haveTf = true;
        ++this->ClassificationCount;
      }
    }
  } catch (const util::Error& e) {
    return failed(e.what());
  }

  // 3. The view: viewport (tile) size, camera, volume matrix, cropping, clipping, depth buffer.
  int w = 0, h = 0, x0 = 0, y0 = 0;
  ren->GetTiledSizeAndOrigin(&w, &h, &x0, &y0);
  if (w < 1 || h < 1) return;
  vtkCamera* vcam = ren->GetActiveCamera();
  const double aspect = double(w) / double(h);
  render::View view;
  render::Appearance ap;
  try {
    view.camera = plugin::cameraFrom(vcam, aspect);
    // What position, focal point, view-up, angle and window centre do not say - view shear, a stereo
    // eye, an off-axis screen, user, model and eye transforms - comes with VTK's whole projection.
    if (plugin::needsWholeProjection(vcam, ren->GetRenderWindow() && ren->GetRenderWindow()->GetStereoRender())) {
      view.camera.worldToClip = plugin::worldToClip(vcam, aspect);
      view.camera.validate();
    }
    view.width = w;
    view.height = h;
    view.lighting = plugin::lightingFrom(ren);
    view.volumeToWorld = plugin::toGlm(vol->GetMatrix());
    if (this->Cropping) {
      // Every region set: the sub-volume, fence, cross, their inversions, any of the 27 bits.
      view.crop.regions = std::uint32_t(this->CroppingRegionFlags) & render::kCropAllRegions;
      int ext[6];
      input->GetExtent(ext);
      const double* sp = input->GetSpacing();
      const double* org = input->GetOrigin();
      view.crop.enabled = true;
      for (int a = 0; a < 3; ++a) {
        double lo = (this->CroppingRegionPlanes[2 * a] - org[a]) / sp[a] - ext[2 * a];
        double hi = (this->CroppingRegionPlanes[2 * a + 1] - org[a]) / sp[a] - ext[2 * a];
        if (lo > hi) std::swap(lo, hi);
        view.crop.min[a] = lo;
        view.crop.max[a] = hi;
      }
    }
    // The camera's near and far clipping planes cut the volume as they cut geometry (FP and GPU do):
    // planes perpendicular to the view direction at the clipping range's distances from the camera.
    {
      double range[2];
      vcam->GetClippingRange(range);
      glm::dvec3 right, up, fwd;
      view.camera.basis(right, up, fwd);
      view.clipPlanes.push_back({view.camera.position + range[0] * fwd, fwd});
      view.clipPlanes.push_back({view.camera.position + range[1] * fwd, -fwd});
    }
    if (vtkPlaneCollection* planes = this->GetClippingPlanes()) {
      for (int i = 0; i < planes->GetNumberOfItems(); ++i) {
        render::ClipPlane c;
        planes->GetItem(i)->GetOrigin(&c.point[0]);
        planes->GetItem(i)->GetNormal(&c.normal[0]);
        view.clipPlanes.push_back(c);
      }
    }
    plugin::BlendSettings blend;
    blend.mode = this->BlendMode;
    blend.averageClassifiedMean = this->AverageIntensityMode == AVERAGE_CLASSIFIED_MEAN;
    this->GetAverageIPScalarRange(blend.averageRange);
    ap = plugin::appearanceFrom(property, blend, this->GetEffectiveSampleDistance(vol));
    ap.jitter = this->UseJittering;
  } catch (const util::Error& e) {
    return failed(e.what());
  }
  const glm::dmat4 worldToNdc = plugin::worldToClip(vcam, aspect);  // the eye's, in stereo
  vtkRenderWindow* win = ren->GetRenderWindow();
  if (this->IntermixIntersectingGeometry && hasOpaqueGeometry(ren))
    view.depthLimit = I.depthLimits(win, x0, y0, w, h, glm::inverse(worldToNdc), view.camera);

  // 4. Subsampling for the allotted time, then the frame.
  int k = this->ImageSubsampling;
  if (this->AutoAdjustImageSubsampling) {
    I.controller.setMaxFactor(this->MaximumImageSubsampling);
    k = std::max(I.controller.choose(1000.0 * vol->GetAllocatedRenderTime(), w, h), this->MinimumImageSubsampling);
  }
  if (I.options.subsample != k || I.options.upsample) {
    I.options.subsample = k;
    I.options.upsample = false;  // the display helper scales the small image on the GPU
    I.engine.setOptions(I.options);
  }
  // Nothing changed since the last complete frame (an expose, another view redrawn): draw it again.
  // The property's iso values are a sub-object whose edits need not reach the volume's time.
  vtkMTimeType volumeTime = vol->GetMTime();
  if (vol->GetProperty() && vol->GetProperty()->GetIsoSurfaceValues())
    volumeTime = std::max(volumeTime, vol->GetProperty()->GetIsoSurfaceValues()->GetMTime());
  Internals::FrameKey key{ren, this->GetMTime(), volumeTime, this->BrickBuildCount + this->AdoptedVolumeCount,
                          this->ClassificationCount, w, h, x0, y0, k, worldToNdc, view.lighting};
  if (I.lastFrame && *I.lastFrame == key && I.lastDepth == view.depthLimit) {
    if (!this->RenderToImage)
      I.display.draw(ren, w, h, I.pixels.data(), I.drawnWidth, I.drawnHeight, I.drawnSubsampling, I.drawnDepth);
    ++this->ReusedFrameCount;  // the timings stay those of the frame shown (what the next cast will cost)
    return;
  }
  I.lastFrame.reset();
  render::Image image;
  this->InvokeEvent(vtkCommand::VolumeMapperRenderStartEvent, nullptr);
  try {
    image = I.engine.render(ap, view, [win] { return win && win->CheckAbortStatus() != 0; });
  } catch (const util::Error& e) {
    this->InvokeEvent(vtkCommand::VolumeMapperRenderEndEvent, nullptr);
    return failed(e.what());
  }
  this->InvokeEvent(vtkCommand::VolumeMapperRenderEndEvent, nullptr);
  const double raycastMs = I.engine.lastStats().timings.totalMs;
  if (I.engine.lastStats().aborted) {
    this->LastFrameAborted = true;
    return;
  }

  // 5. Draw: premultiplied 8-bit RGBA, rows from the bottom, texel for ray.
  const int rw = image.width, rh = image.height;
  I.pixels.resize(std::size_t(rw) * rh * 4);
  for (int j = 0; j < rh; ++j) {
    const float* src = image.rgba.data() + std::size_t(rh - 1 - j) * rw * 4;
    unsigned char* dst = I.pixels.data() + std::size_t(j) * rw * 4;
    for (int i = 0; i < rw * 4; ++i) dst[i] = static_cast<unsigned char>(std::clamp(src[i], 0.0f, 1.0f) * 255.0f + 0.5f);
  }
  if (this->FinalColorWindow != 1.0f || this->FinalColorLevel != 0.5f) {
    const float window = this->FinalColorWindow != 0.0f ? this->FinalColorWindow : 1e-6f, level = this->FinalColorLevel;
    for (std::size_t p = 0; p < I.pixels.size(); p += 4)
      for (std::size_t c = 0; c < 3; ++c) {
        const float v = (float(I.pixels[p + c]) / 255.0f - level) / window + 0.5f;
        I.pixels[p + c] = static_cast<unsigned char>(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f);
      }
  }
  const float depth = nearestDepth(vol->GetBounds(), worldToNdc);
  if (this->RenderToImage) {  // kept for GetColorImage / GetDepthImage, not drawn
    I.windowDepth.assign(std::size_t(rw) * rh, 1.0f);
    for (int j = 0; j < rh; ++j)
      for (int i = 0; i < rw; ++i) {
        const float t = image.depth[std::size_t(rh - 1 - j) * rw + i];
        if (!std::isfinite(t)) continue;
        const render::Ray r = view.camera.ray(i + 0.5, rh - 1 - j + 0.5, rw, rh);
        const glm::dvec4 q = worldToNdc * glm::dvec4(r.origin + double(t) * r.direction, 1.0);
        if (q.w > 0.0) I.windowDepth[std::size_t(j) * rw + i] = float(std::clamp(0.5 * q.z / q.w + 0.5, 0.0, 1.0));
      }
  } else {
    I.display.draw(ren, w, h, I.pixels.data(), rw, rh, k, depth);
  }
  I.drawnWidth = rw;
  I.drawnHeight = rh;
  I.drawnSubsampling = k;
  I.drawnDepth = depth;
  I.lastDepth = std::move(view.depthLimit);  // the view is not read again
  I.lastFrame = key;

  this->LastImageSubsampling = k;
  this->LastRaycastMs = raycastMs;
  this->LastFrameMs = nowMs() - start;
  if (!rebuilt) I.controller.record(k, w, h, raycastMs, std::max(0.0, this->LastFrameMs - raycastMs));
}

void vtkTesseraVolumeMapper::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SampleDistance: " << this->SampleDistance << "\n"
     << indent << "SampleDistanceSet: " << this->SampleDistanceSet << "\n"
     << indent << "AutoAdjustSampleDistances: " << this->AutoAdjustSampleDistances << "\n"
     << indent << "LockSampleDistanceToInputSpacing: " << this->LockSampleDistanceToInputSpacing << "\n"
     << indent << "AutoAdjustImageSubsampling: " << this->AutoAdjustImageSubsampling << "\n"
     << indent << "ImageSubsampling: " << this->ImageSubsampling << "\n"
     << indent << "MaximumImageSubsampling: " << this->MaximumImageSubsampling << "\n"
     << indent << "IntermixIntersectingGeometry: " << this->IntermixIntersectingGeometry << "\n"
     << indent << "BrickSize: " << Impl->options.brickSize << "\n"
     << indent << "NumberOfThreads: " << Impl->options.threads << "\n"
     << indent << "BrickBuildCount: " << this->BrickBuildCount << "\n"
     << indent << "AdoptedVolumeCount: " << this->AdoptedVolumeCount << "\n"
     << indent << "ClassificationCount: " << this->ClassificationCount << "\n"
     << indent << "ReusedFrameCount: " << this->ReusedFrameCount << "\n"
     << indent << "MinimumImageSubsampling: " << this->MinimumImageSubsampling << "\n"
     << indent << "FinalColorWindow: " << this->FinalColorWindow << "\n"
     << indent << "FinalColorLevel: " << this->FinalColorLevel << "\n"
     << indent << "UseJittering: " << this->UseJittering << "\n"
     << indent << "RenderToImage: " << this->RenderToImage << "\n";
}
