// SPDX-License-Identifier: MIT
// The VTK-to-engine half of TesseraVtkBridge.h, and the voxel-type mapping.
#include "TesseraVtkBridge.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>

#include "core/util/Error.h"
#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkContourValues.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkVolumeMapper.h"
#include "vtkVolumeProperty.h"

namespace tessera::plugin {
namespace {

[[noreturn]] void fail(const std::string& what, const std::string& reason) {
  throw util::Error("<vtk>", what, reason);
}

template <typename Src, typename Dst>
void convertVoxels(const Src* src, Dst* dst, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) dst[i] = Dst(src[i]);
}

// Copies or converts the scalars into the volume's storage.
void copyScalars(vtkDataArray* scalars, volume::Volume& v) {
  const std::size_t n = v.voxelCount();
  void* src = scalars->GetVoidPointer(0);
  switch (v.type()) {
    case volume::VoxelType::UInt8:
    case volume::VoxelType::UInt16:
      std::memcpy(v.bytes(), src, v.byteSize());
      return;
    case volume::VoxelType::Int16:
      if (scalars->GetDataType() == VTK_SHORT) std::memcpy(v.bytes(), src, v.byteSize());
      else convertVoxels(static_cast<const signed char*>(src), v.data<std::int16_t>(), n);
      return;
    case volume::VoxelType::Float32:
      switch (scalars->GetDataType()) {
        vtkTemplateMacro(convertVoxels(static_cast<const VTK_TT*>(src), v.data<float>(), n));
      }
      return;
  }
}


// The array's memory is the engine's layout already: one contiguous block of the same scalar type.
bool wrappable(vtkDataArray* scalars, volume::VoxelType type) {
  return scalars->HasStandardMemoryLayout() && scalars->GetDataType() == vtkScalarType(type);
}


// Node-by-node copy when every segment is linear, otherwise VTK's own evaluation at fine steps.
template <typename Eval>
void resample(int nodes, bool linear, const double* xs, Eval eval) {
  for (int i = 0; i < nodes; ++i) {
    eval(xs[i]);
    if (linear || i + 1 == nodes) continue;
    for (int s = 1; s < kSamplesPerSegment; ++s) eval(xs[i] + (xs[i + 1] - xs[i]) * s / kSamplesPerSegment);
  }
}

// The node positions of a VTK function (node values: x first, midpoint and sharpness last) and
// whether every segment is linear (midpoint 0.5, sharpness 0).
template <int NodeSize, typename Function>
std::vector<double> nodePositions(Function* f, bool& linear) {
  std::vector<double> xs(std::size_t(f->GetSize()), 0.0);
  for (int i = 0; i < f->GetSize(); ++i) {
    double node[NodeSize];
    f->GetNodeValue(i, node);
    xs[std::size_t(i)] = node[0];
    linear = linear && node[NodeSize - 2] == 0.5 && node[NodeSize - 1] == 0.0;
  }
  return xs;
}

// f as control points (node by node when linear, resampled otherwise); clamping off adds zero points
// just outside the node range.
template <int NodeSize, typename Point, typename Function, typename MakePoint>
std::vector<Point> controlPoints(Function* f, bool linear, MakePoint point, const Point& zeroAt) {
  std::vector<Point> out;
  if (!f || f->GetSize() == 0) return out;
  const std::vector<double> xs = nodePositions<NodeSize>(f, linear);
  resample(f->GetSize(), linear, xs.data(), [&](double x) { out.push_back(point(x)); });
  if (!f->GetClamping()) {
    Point before = zeroAt, after = zeroAt;
    before.x = std::nextafter(out.front().x, -HUGE_VAL);
    after.x = std::nextafter(out.back().x, HUGE_VAL);
    out.insert(out.begin(), before);
    out.push_back(after);
  }
  return out;
}

std::vector<transfer::OpacityPoint> opacityPoints(vtkPiecewiseFunction* f) {
  return controlPoints<4>(
      f, true, [&](double x) { return transfer::OpacityPoint{x, std::clamp(f->GetValue(x), 0.0, 1.0)}; },
      transfer::OpacityPoint{0.0, 0.0});
}

std::vector<transfer::ColorPoint> colorPoints(vtkColorTransferFunction* f) {
  const bool linear = f && f->GetColorSpace() == VTK_CTF_RGB && f->GetScale() == VTK_CTF_LINEAR;
  return controlPoints<6>(
      f, linear,
      [&](double x) {
        double rgb[3];
        f->GetColor(x, rgb);
        return transfer::ColorPoint{
            x, {std::clamp(rgb[0], 0.0, 1.0), std::clamp(rgb[1], 0.0, 1.0), std::clamp(rgb[2], 0.0, 1.0)}};
      },
      transfer::ColorPoint{0.0, {0.0, 0.0, 0.0}});
}

}  // namespace

int vtkScalarType(volume::VoxelType type) {
  switch (type) {
    case volume::VoxelType::UInt8: return VTK_UNSIGNED_CHAR;
    case volume::VoxelType::Int16: return VTK_SHORT;
    case volume::VoxelType::UInt16: return VTK_UNSIGNED_SHORT;
    case volume::VoxelType::Float32: return VTK_FLOAT;
  }
  return VTK_FLOAT;
}

volume::VoxelType voxelTypeFor(int vtkType) {
  switch (vtkType) {
    case VTK_UNSIGNED_CHAR: return volume::VoxelType::UInt8;
    case VTK_SHORT:
    case VTK_CHAR:
    case VTK_SIGNED_CHAR: return volume::VoxelType::Int16;
    case VTK_UNSIGNED_SHORT: return volume::VoxelType::UInt16;
    default: return volume::VoxelType::Float32;
  }
}

namespace {

// The image's geometry as the engine places its voxels (volumeFromImage's rules).
volume::Geometry geometryFrom(vtkImageData* image, vtkDataArray* scalars, bool cellScalars) {
  if (!image) fail("input", "no vtkImageData input");
  if (!scalars) fail("input", "the image has no scalars");
  int ext[6];
  image->GetExtent(ext);
  volume::Geometry g;
  g.dims = glm::ivec3(ext[1] - ext[0] + 1, ext[3] - ext[2] + 1, ext[5] - ext[4] + 1);
  if (g.dims.x < 1 || g.dims.y < 1 || g.dims.z < 1) fail("input", "the image's extent is empty");
  glm::dvec3 first(ext[0], ext[2], ext[4]);  // the first voxel's index (continuous for cells)
  if (cellScalars)
    for (int a = 0; a < 3; ++a)
      if (g.dims[a] > 1) {
        g.dims[a] -= 1;
        first[a] += 0.5;
      }
  if (vtkIdType(g.voxelCount()) != scalars->GetNumberOfTuples())
    fail("input", "the scalars hold " + std::to_string(scalars->GetNumberOfTuples()) + " values for " +
                      std::to_string(g.voxelCount()) + (cellScalars ? " cells" : " points"));
  const double* sp = image->GetSpacing();
  vtkMatrix3x3* dir = image->GetDirectionMatrix();
  for (int a = 0; a < 3; ++a) {
    if (!(sp[a] != 0.0) || !std::isfinite(sp[a])) fail("input", "the image's spacing must be finite and non-zero");
    g.spacing[a] = std::abs(sp[a]);
    const double sign = sp[a] < 0.0 ? -1.0 : 1.0;
    for (int r = 0; r < 3; ++r) g.direction[a][r] = sign * dir->GetElement(r, a);
  }
  if (!(std::abs(glm::determinant(g.direction)) > 1e-12)) fail("input", "the image's direction matrix is singular");
  image->TransformContinuousIndexToPhysicalPoint(first.x, first.y, first.z, &g.origin[0]);
  return g;
}

template <typename Src, typename Dst>
void copyComponent(const Src* src, int components, int c, Dst* dst, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) dst[i] = Dst(src[i * std::size_t(components) + std::size_t(c)]);
}

// Component c of interleaved scalars as a volume of its own (a copy, converted as volumeFromImage
// converts).
std::shared_ptr<volume::Volume> componentVolume(vtkDataArray* scalars, int c, const volume::Geometry& g) {
  const volume::VoxelType type = voxelTypeFor(scalars->GetDataType());
  auto v = std::make_shared<volume::Volume>(type, g, volume::Volume::Uninitialized{});
  const int nc = scalars->GetNumberOfComponents();
  const std::size_t n = v->voxelCount();
  volume::dispatchVoxelType(type, [&](auto tag) {
    using Dst = decltype(tag);
    Dst* dst = v->data<Dst>();
    if (scalars->HasStandardMemoryLayout()) {
      switch (scalars->GetDataType()) {
        vtkTemplateMacro(copyComponent(static_cast<const VTK_TT*>(scalars->GetVoidPointer(0)), nc, c, dst, n));
      }
    } else {
      for (std::size_t i = 0; i < n; ++i) dst[i] = Dst(scalars->GetComponent(vtkIdType(i), c));
    }
  });
  v->updateRange();
  return v;
}

}  // namespace

std::shared_ptr<volume::Volume> volumeFromImage(vtkImageData* image, vtkDataArray* scalars, bool cellScalars) {
  if (scalars && scalars->GetNumberOfComponents() != 1)
    fail("input", "the scalars have " + std::to_string(scalars->GetNumberOfComponents()) +
                      " components; this reads one-component volumes (componentsFromImage reads more)");
  const volume::Geometry g = geometryFrom(image, scalars, cellScalars);
  const volume::VoxelType type = voxelTypeFor(scalars->GetDataType());
  std::shared_ptr<volume::Volume> v;
  if (wrappable(scalars, type)) {
    // The engine reads VTK's own array (kept alive by the volume): no copy of hundreds of MiB.
    auto owner = std::make_shared<vtkSmartPointer<vtkDataArray>>(scalars);
    v = std::make_shared<volume::Volume>(
        volume::Volume::wrap(type, g, owner, static_cast<std::byte*>(scalars->GetVoidPointer(0))));
  } else {
    v = std::make_shared<volume::Volume>(type, g, volume::Volume::Uninitialized{});
    copyScalars(scalars, *v);
  }
  v->updateRange();
  return v;
}

ComponentVolumes componentsFromImage(vtkImageData* image, vtkDataArray* scalars, bool cellScalars, bool independent) {
  const int nc = scalars ? scalars->GetNumberOfComponents() : 1;
  ComponentVolumes out;
  if (nc == 1) {
    out.opacity = volumeFromImage(image, scalars, cellScalars);
    return out;
  }
  if (independent && nc > 4)
    fail("input", "the scalars have " + std::to_string(nc) + " independent components; VTK's mappers render up to 4");
  if (independent) {
    const volume::Geometry g = geometryFrom(image, scalars, cellScalars);
    out.opacity = componentVolume(scalars, 0, g);
    out.colour.mode = render::ComponentMode::Independent;
    for (int c = 1; c < nc; ++c) out.colour.volumes.push_back(componentVolume(scalars, c, g));
    return out;
  }
  if (nc != 2 && nc != 4)
    fail("input", "the scalars have " + std::to_string(nc) +
                      " dependent components; dependent components are two (colour, opacity) or four (RGB, opacity), "
                      "as VTK's mappers render them");
  const volume::Geometry g = geometryFrom(image, scalars, cellScalars);
  out.opacity = componentVolume(scalars, nc - 1, g);
  out.colour.mode = nc == 2 ? render::ComponentMode::MappedColour : render::ComponentMode::DirectRgb;
  for (int c = 0; c + 1 < nc; ++c) out.colour.volumes.push_back(componentVolume(scalars, c, g));
  return out;
}

std::shared_ptr<volume::Volume> maskFromImage(vtkImageData* mask, const volume::Geometry& g) {
  if (!mask) fail("mask", "no mask image");
  vtkDataArray* scalars = mask->GetPointData() ? mask->GetPointData()->GetScalars() : nullptr;
  if (!scalars) fail("mask", "the mask image has no point scalars");
  int dims[3];
  mask->GetDimensions(dims);
  if (glm::ivec3(dims[0], dims[1], dims[2]) != g.dims)
    fail("mask", "the mask is " + std::to_string(dims[0]) + "x" + std::to_string(dims[1]) + "x" + std::to_string(dims[2]) +
                     ", the input " + std::to_string(g.dims.x) + "x" + std::to_string(g.dims.y) + "x" +
                     std::to_string(g.dims.z) + " (a mask has the input's dimensions; for cell scalars, one value per cell)");
  return componentVolume(scalars, 0, g);
}

transfer::TransferFunction transferFunctionFrom(vtkVolumeProperty* p, int c) {
  transfer::TransferFunction tf;
  if (!p) return tf;
  if (c < 0 || c >= VTK_MAX_VRCOMP) fail("component", "must lie in [0, " + std::to_string(VTK_MAX_VRCOMP - 1) + "]");
  if (p->GetColorChannels(c) == 1) {
    for (const auto& g : opacityPoints(p->GetGrayTransferFunction(c))) tf.color.push_back({g.x, {g.alpha, g.alpha, g.alpha}});
  } else {
    tf.color = colorPoints(p->GetRGBTransferFunction(c));
  }
  tf.opacity = opacityPoints(p->GetScalarOpacity(c));
  if (p->HasGradientOpacity(c) && !p->GetDisableGradientOpacity(c)) {
    tf.gradientOpacity = opacityPoints(p->GetStoredGradientOpacity(c));
    if (std::all_of(tf.gradientOpacity.begin(), tf.gradientOpacity.end(),
                    [](const transfer::OpacityPoint& q) { return q.alpha == 1.0; }))
      tf.gradientOpacity.clear();
  }
  tf.validate();
  return tf;
}

std::map<int, transfer::TransferFunction> labelFunctionsFrom(vtkVolumeProperty* p) {
  std::map<int, transfer::TransferFunction> out;
  if (!p) return out;
  const transfer::TransferFunction standard = transferFunctionFrom(p, 0);
  for (int label : p->GetLabelMapLabels()) {
    if (label < 1 || label > 65535) continue;  // VTK refuses label 0 itself
    transfer::TransferFunction tf = standard;
    tf.gradientOpacity.clear();
    if (vtkColorTransferFunction* c = p->GetLabelColor(label)) tf.color = colorPoints(c);
    if (vtkPiecewiseFunction* o = p->GetLabelScalarOpacity(label)) tf.opacity = opacityPoints(o);
    if (vtkPiecewiseFunction* g = p->GetLabelGradientOpacity(label)) tf.gradientOpacity = opacityPoints(g);
    if (tf.color.empty()) tf.color = standard.color;
    if (tf.opacity.empty()) tf.opacity = standard.opacity;
    tf.validate();
    out[label] = std::move(tf);
  }
  return out;
}

vtkMTimeType labelFunctionsTime(vtkVolumeProperty* p) {
  vtkMTimeType t = 0;
  if (!p) return t;
  for (int label : p->GetLabelMapLabels()) {
    if (vtkColorTransferFunction* c = p->GetLabelColor(label)) t = std::max(t, c->GetMTime());
    if (vtkPiecewiseFunction* o = p->GetLabelScalarOpacity(label)) t = std::max(t, o->GetMTime());
    if (vtkPiecewiseFunction* g = p->GetLabelGradientOpacity(label)) t = std::max(t, g->GetMTime());
  }
  return t;
}

render::Appearance appearanceFrom(vtkVolumeProperty* p, const BlendSettings& blend, double sampleDistance) {
  render::Appearance ap;
  switch (blend.mode) {
    case vtkVolumeMapper::COMPOSITE_BLEND: ap.blend = render::BlendMode::Composite; break;
    case vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND: ap.blend = render::BlendMode::Maximum; break;
    case vtkVolumeMapper::MINIMUM_INTENSITY_BLEND: ap.blend = render::BlendMode::Minimum; break;
    case vtkVolumeMapper::AVERAGE_INTENSITY_BLEND:
      ap.blend = blend.averageClassifiedMean ? render::BlendMode::Average : render::BlendMode::OpacityWeightedAverage;
      break;
    case vtkVolumeMapper::ADDITIVE_BLEND: ap.blend = render::BlendMode::Additive; break;
    case vtkVolumeMapper::ISOSURFACE_BLEND: ap.blend = render::BlendMode::Isosurface; break;
    default:
      fail("BlendMode", "blend mode " + std::to_string(blend.mode) +
                            " is not supported (composite, maximum, minimum, average intensity, additive and "
                            "isosurface are)");
  }
  const double lo = blend.averageRange[0], hi = blend.averageRange[1];
  if (std::isnan(lo) || std::isnan(hi) || lo > hi)
    fail("AverageIPScalarRange", "needs min <= max, got [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  // VTK's default range is [VTK_DOUBLE_MIN, VTK_DOUBLE_MAX]: every sample counts.
  ap.averageRange = {lo <= -1e299 ? -std::numeric_limits<double>::infinity() : lo,
                     hi >= 1e299 ? std::numeric_limits<double>::infinity() : hi};
  if (ap.blend == render::BlendMode::Isosurface && p) {
    vtkContourValues* iso = p->GetIsoSurfaceValues();
    for (int i = 0; iso && i < iso->GetNumberOfContours(); ++i) {
      const double v = iso->GetValue(i);
      if (!std::isfinite(v)) fail("IsoSurfaceValues", "value " + std::to_string(i) + " is not finite");
      ap.isoValues.push_back(v);
    }
  }
  ap.sampleDistance = sampleDistance;
  if (p) {
    ap.shading.enabled = p->GetShade(0) != 0;
    ap.shading.ambient = std::clamp(p->GetAmbient(0), 0.0, 1.0);
    ap.shading.diffuse = std::clamp(p->GetDiffuse(0), 0.0, 1.0);
    ap.shading.specular = std::clamp(p->GetSpecular(0), 0.0, 1.0);
    ap.shading.specularPower = std::clamp(p->GetSpecularPower(0), 1.0, 128.0);
    ap.interpolation = p->GetInterpolationType() == VTK_NEAREST_INTERPOLATION ? render::Interpolation::Nearest
                                                                               : render::Interpolation::Linear;
    ap.opacityUnitDistance = p->GetScalarOpacityUnitDistance(0);
  }
  ap.validate();
  return ap;
}

render::Lighting lightingFrom(vtkRenderer* renderer) {
  render::Lighting out;
  out.lights.clear();
  out.ambient = glm::dvec3(0.0);
  out.twoSided = renderer->GetTwoSidedLighting() != 0;
  vtkLightCollection* lights = renderer->GetLights();
  vtkCollectionSimpleIterator it;
  lights->InitTraversal(it);
  int headlights = 0;
  while (vtkLight* l = lights->GetNextLight(it)) {
    if (!l->GetSwitch() || out.lights.size() == render::Lighting::kMaxLights) continue;
    const double intensity = l->GetIntensity();
    glm::dvec3 colour;
    render::Light light;
    l->GetDiffuseColor(&colour[0]);
    light.diffuse = glm::max(intensity * colour, 0.0);
    l->GetSpecularColor(&colour[0]);
    light.specular = glm::max(intensity * colour, 0.0);
    l->GetAmbientColor(&colour[0]);
    out.ambient += glm::max(intensity * colour, 0.0);
    glm::dvec3 position, focal;
    l->GetTransformedPosition(&position[0]);
    l->GetTransformedFocalPoint(&focal[0]);
    if (l->LightTypeIsHeadlight()) {
      light.kind = render::LightKind::Headlight;
      ++headlights;
    } else if (l->GetPositional()) {
      light.kind = render::LightKind::Positional;
      light.position = position;
      light.direction = focal - position;
      if (!(glm::length(light.direction) > 0.0)) light.direction = {0.0, 0.0, -1.0};
      l->GetAttenuationValues(&light.attenuation[0]);
      light.attenuation = glm::max(light.attenuation, 0.0);
      if (!(light.attenuation.x + light.attenuation.y + light.attenuation.z > 0.0)) light.attenuation = {1.0, 0.0, 0.0};
      light.coneAngle = std::clamp(l->GetConeAngle(), 1e-3, 180.0);
      light.exponent = std::clamp(l->GetExponent(), 0.0, 128.0);
    } else {
      light.kind = render::LightKind::Directional;
      light.direction = position - focal;
      if (!(glm::length(light.direction) > 0.0)) continue;  // no direction: VTK lights nothing with it either
    }
    out.lights.push_back(light);
  }
  if (out.lights.size() == 1 && headlights == 1) out.ambient = glm::dvec3(1.0);
  return out;
}

render::Camera cameraFrom(vtkCamera* c, double aspect) {
  render::Camera cam;
  c->GetPosition(&cam.position[0]);
  c->GetFocalPoint(&cam.focalPoint[0]);
  c->GetViewUp(&cam.viewUp[0]);
  cam.parallel = c->GetParallelProjection() != 0;
  cam.parallelScale = c->GetParallelScale();
  double angle = c->GetViewAngle();
  if (c->GetUseHorizontalViewAngle())
    angle = glm::degrees(2.0 * std::atan(std::tan(glm::radians(angle) * 0.5) / aspect));
  cam.viewAngle = angle;
  c->GetWindowCenter(&cam.windowCenter[0]);
  cam.validate();
  return cam;
}

bool needsWholeProjection(vtkCamera* c, bool stereo) {
  auto identity = [](vtkMatrix4x4* m) { return !m || m->IsIdentity(); };
  const double* shear = c->GetViewShear();
  return shear[0] != 0.0 || shear[1] != 0.0 || c->GetUseOffAxisProjection() || stereo || c->GetStereo() ||
         c->GetUserViewTransform() || c->GetUserTransform() || !identity(c->GetModelTransformMatrix()) ||
         !identity(c->GetEyeTransformMatrix());
}

glm::dmat4 worldToClip(vtkCamera* c, double aspect) {
  return toGlm(c->GetProjectionTransformMatrix(aspect, -1.0, 1.0)) * toGlm(c->GetModelViewTransformMatrix());
}

glm::dmat4 toGlm(vtkMatrix4x4* m) {
  glm::dmat4 out(1.0);
  if (!m) return out;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) out[c][r] = m->GetElement(r, c);
  return out;
}

}  // namespace tessera::plugin
