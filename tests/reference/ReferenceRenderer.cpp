// SPDX-License-Identifier: MIT
#include "tests/reference/ReferenceRenderer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "core/render/Camera.h"
#include "core/render/RenderContract.h"
#include "core/util/Error.h"

namespace tessera::reference {
namespace {

using glm::dvec3;
using glm::ivec3;

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// The voxels as the contract reads them: the typed linear array, each value sanitized (non-finite
// voxels become the volume's finite minimum / maximum) and widened to double.
template <typename T>
class ScalarField {
 public:
  explicit ScalarField(const volume::Volume& v)
      : data_(v.data<T>()), dims_(v.dims()), min_(v.minValue()), max_(v.maxValue()) {}

  const ivec3& dims() const { return dims_; }

  double at(int i, int j, int k) const {
    const std::size_t n =
        std::size_t(i) + std::size_t(dims_.x) * (std::size_t(j) + std::size_t(dims_.y) * std::size_t(k));
    return render::sanitizeScalar(data_[n], min_, max_);
  }

  // Central differences in index space; the borders replicate the edge voxel, so on the first and
  // last layer this is half the one-sided difference, and 0 on an axis with a single voxel.
  dvec3 gradientAt(int i, int j, int k) const {
    const int ip = std::min(i + 1, dims_.x - 1), im = std::max(i - 1, 0);
    const int jp = std::min(j + 1, dims_.y - 1), jm = std::max(j - 1, 0);
    const int kp = std::min(k + 1, dims_.z - 1), km = std::max(k - 1, 0);
    return {(at(ip, j, k) - at(im, j, k)) / 2.0, (at(i, jp, k) - at(i, jm, k)) / 2.0,
            (at(i, j, kp) - at(i, j, km)) / 2.0};
  }

 private:
  const T* data_;
  ivec3 dims_;
  double min_, max_;
};

// The trilinear cell of an index-space position: base corner clamp(floor(p), 0, dims-2) per axis, so
// positions on the last voxel plane interpolate inside the volume; an axis with one voxel has base 0,
// weight 0 (its "next" corner is the same voxel, never weighted).
struct Cell {
  ivec3 base, next;
  dvec3 weight;
};

Cell cellAt(const dvec3& p, const ivec3& dims) {
  Cell c;
  for (int a = 0; a < 3; ++a) {
    if (dims[a] == 1) {
      c.base[a] = c.next[a] = 0;
      c.weight[a] = 0.0;
      continue;
    }
    const double b = std::clamp(std::floor(p[a]), 0.0, double(dims[a] - 2));
    c.base[a] = int(b);
    c.next[a] = c.base[a] + 1;
    c.weight[a] = p[a] - b;
  }
  return c;
}

// The voxel nearest to p (halves round up), clamped to the volume.
ivec3 nearestVoxel(const dvec3& p, const ivec3& dims) {
  ivec3 v;
  for (int a = 0; a < 3; ++a) v[a] = int(std::clamp(std::floor(p[a] + 0.5), 0.0, double(dims[a] - 1)));
  return v;
}

// Blends f(corner) over the 8 corners of the cell with the trilinear weights.
template <typename Value, typename F>
Value trilinear(const Cell& c, F f) {
  Value sum = Value(0.0);
  for (int corner = 0; corner < 8; ++corner) {
    const bool x = corner & 1, y = corner & 2, z = corner & 4;
    const double w = (x ? c.weight.x : 1.0 - c.weight.x) * (y ? c.weight.y : 1.0 - c.weight.y) *
                     (z ? c.weight.z : 1.0 - c.weight.z);
    sum += w * f(x ? c.next.x : c.base.x, y ? c.next.y : c.base.y, z ? c.next.z : c.base.z);
  }
  return sum;
}

// Reconstruction of the scalar and of the index-space gradient at a sample position.
template <typename T>
class Sampler {
 public:
  Sampler(const ScalarField<T>& field, render::Interpolation interpolation)
      : field_(field), linear_(interpolation == render::Interpolation::Linear) {}

  double scalar(const dvec3& p) const {
    if (!linear_) {
      const ivec3 v = nearestVoxel(p, field_.dims());
      return field_.at(v.x, v.y, v.z);
    }
    return trilinear<double>(cellAt(p, field_.dims()),
                             [&](int i, int j, int k) { return field_.at(i, j, k); });
  }

  // The colour components' samplers (Components.h), reconstructed the same way.
  void setChannels(const std::vector<Sampler<T>>* channels) { channels_ = channels; }
  double channel(int k, const dvec3& p) const { return (*channels_)[std::size_t(k)].scalar(p); }
  dvec3 channelGradient(int k, const dvec3& p) const { return (*channels_)[std::size_t(k)].gradient(p); }

  // Trilinear blend of the cell's 8 grid-point gradients (nearest: the nearest grid point's).
  dvec3 gradient(const dvec3& p) const {
    if (!linear_) {
      const ivec3 v = nearestVoxel(p, field_.dims());
      return field_.gradientAt(v.x, v.y, v.z);
    }
    return trilinear<dvec3>(cellAt(p, field_.dims()),
                            [&](int i, int j, int k) { return field_.gradientAt(i, j, k); });
  }

 private:
  const ScalarField<T>& field_;
  bool linear_;
  const std::vector<Sampler<T>>* channels_ = nullptr;
};

// What is the same for every ray of the frame.
struct Frame {
  Frame(const volume::Geometry& g, const transfer::TransferFunction& t, const render::Appearance& a,
        const render::View& view)
      : geometry(&g), tf(&t), appearance(&a), view(&view), rays(view.camera, view.width, view.height) {}

  const volume::Geometry* geometry;
  const transfer::TransferFunction* tf;
  const render::Appearance* appearance;
  const render::View* view;
  render::RayGenerator rays;
  glm::dmat3 worldToIndex{1.0};     // inverse of the index-to-world matrix, for ray directions
  glm::dmat3 gradientToWorld{1.0};  // its transpose: index-space gradients to world space
  bool box = false;                 // false: the sampling box is empty
  dvec3 lo{0.0}, hi{0.0};           // the sampling box in index space
  bool gradients = false;           // shading or gradient opacity needs them
  double unshaded = 0.0;            // world gradient magnitude below which a sample stays unlit
  double stepOverUnit = 1.0;        // dt / opacity unit distance
  double rangeLo = 0.0, rangeHi = 0.0;  // the volume's value range (normalisedScalar)
  std::vector<double> isoValues;    // isosurface: the values with non-zero opacity, ascending
  render::ComponentMode componentMode = render::ComponentMode::Single;
  double rgbScale[3] = {0.0, 0.0, 0.0}, rgbOffset[3] = {0.0, 0.0, 0.0};  // DirectRgb's channel maps
  std::vector<transfer::TransferFunction> tfs;  // independent components: each one's function,
  std::vector<double> weights, unshadedOf;      // weight and unlit threshold

  const volume::Volume* mask = nullptr;  // a binary Components::mask
  const volume::Volume* labelMask = nullptr;  // a label map in composite blend, with its functions
  const std::map<int, transfer::TransferFunction>* labels = nullptr;
  double labelBlend = 1.0;

  // The label map's function for the sample at p (null: the volume's own).
  const transfer::TransferFunction* labelFunction(const dvec3& p) const {
    if (!labelMask) return nullptr;
    const ivec3 v = nearestVoxel(p, labelMask->dims());
    const double value = labelMask->value(v.x, v.y, v.z);
    if (!(value >= 1.0)) return nullptr;
    const auto it = labels->find(int(std::min(value, 65535.0)));
    return it == labels->end() ? nullptr : &it->second;
  }

  // Whether sample point p (index space) is taken: the crop keeps it (cropping by regions; the
  // sub-volume is the box) and the mask's nearest voxel is inside (> 0; NaN is not).
  bool kept(const dvec3& p) const {
    if (render::cropByRegions(view->crop) && !render::cropKeeps(view->crop.regions, p, view->crop.min, view->crop.max))
      return false;
    if (!mask) return true;
    const ivec3 v = nearestVoxel(p, mask->dims());
    return mask->value(v.x, v.y, v.z) > 0.0;
  }
};

// The light model (RenderContract.h) in double: the lit colour of a sample at world position x with
// world gradient g (|g| = gLength, at least Frame::unshaded) seen along the unit ray direction.
void shade(const Frame& f, double rgb[3], const dvec3& g, double gLength, const dvec3& x, const dvec3& direction) {
  const render::Shading& sh = f.appearance->shading;
  const render::Lighting& lighting = f.view->lighting;
  const render::Camera& camera = f.view->camera;
  const dvec3 v = -direction;
  const dvec3 normal = render::litNormalSign(glm::dot(g, v), lighting.twoSided) * g / gLength;
  const double power = sh.specularPower;
  auto pow = [power](double t) { return std::pow(t, power); };
  double diffuse[3], specular[3] = {0.0, 0.0, 0.0};
  for (int c = 0; c < 3; ++c) diffuse[c] = sh.ambient * lighting.ambient[c];
  for (const render::Light& light : lighting.lights) {
    dvec3 l = light.kind == render::LightKind::Headlight ? glm::normalize(camera.position - camera.focalPoint)
                                                          : glm::normalize(light.direction);
    double attenuation = 1.0;
    if (light.kind == render::LightKind::Positional) {
      const dvec3 toLight = light.position - x;
      const double d = glm::length(toLight);
      if (!(d > 0.0)) continue;
      const dvec3 axis = l;
      l = toLight / d;
      attenuation = render::lightAttenuation(d, glm::dot(-l, axis), light.attenuation, light.coneAngle < 90.0,
                                             std::cos(glm::radians(light.coneAngle)), light.exponent);
    }
    double fd, fs;
    render::lightFactors(glm::dot(normal, l), glm::dot(normal, render::halfwayVector(l, v)), pow, fd, fs);
    for (int c = 0; c < 3; ++c) {
      diffuse[c] += sh.diffuse * light.diffuse[c] * attenuation * fd;
      specular[c] += sh.specular * light.specular[c] * attenuation * fs;
    }
  }
  render::shadeColor(rgb, diffuse, specular);
}

// The colour of a sample at p with scalar s: the transfer function's at s, or from the colour
// components (RenderContract.h, "colour from components").
template <typename T>
std::array<double, 3> colourAt(const Frame& f, const Sampler<T>& sampler, const dvec3& p, double s) {
  switch (f.componentMode) {
    case render::ComponentMode::Single:
    case render::ComponentMode::Independent: break;  // each component's colour is its own function's
    case render::ComponentMode::MappedColour: return f.tf->evalColor(sampler.channel(0, p));
    case render::ComponentMode::DirectRgb: {
      std::array<double, 3> rgb;
      for (int k = 0; k < 3; ++k) rgb[std::size_t(k)] = render::rgbChannel(sampler.channel(k, p), f.rgbScale[k], f.rgbOffset[k]);
      return rgb;
    }
  }
  return f.tf->evalColor(s);
}

// Independent components (RenderContract.h): each weighted component's scalar, gradient, opacity and lit
// colour by its own function, combined into a premultiplied sample; false when nothing is composited.
template <typename T>
bool independentSample(const Frame& f, const Sampler<T>& sampler, const dvec3& p, double s, const dvec3& x,
                       const dvec3& direction, double out[4]) {
  double a[4], c[4][3];
  int count = 0;
  for (std::size_t i = 0; i < f.tfs.size(); ++i) {
    if (!(f.weights[i] > 0.0)) continue;
    const transfer::TransferFunction& tf = f.tfs[i];
    const double si = i == 0 ? s : sampler.channel(int(i) - 1, p);
    const dvec3 g = f.gradients ? f.gradientToWorld * (i == 0 ? sampler.gradient(p) : sampler.channelGradient(int(i) - 1, p))
                                : dvec3(0.0);
    const double gLength = glm::length(g);
    double opacity = tf.evalOpacity(si);
    if (tf.usesGradientOpacity()) opacity *= tf.evalGradientOpacity(gLength);
    const std::array<double, 3> rgb = tf.evalColor(si);
    double lit[3] = {rgb[0], rgb[1], rgb[2]};
    if (f.appearance->shading.enabled && gLength >= f.unshadedOf[i]) shade(f, lit, g, gLength, x, direction);
    a[count] = f.weights[i] * render::correctOpacity(opacity, f.stepOverUnit);
    for (int k = 0; k < 3; ++k) c[count][k] = lit[k];
    ++count;
  }
  return render::combineIndependent(count, a, c, out);
}

struct Pixel {
  double rgba[4] = {0.0, 0.0, 0.0, 0.0};
  double depth = kInfinity;
};

template <typename T>
void composite(const Frame& f, const Sampler<T>& sampler, const render::Ray& ray, const dvec3& o,
               const dvec3& d, std::int64_t first, std::int64_t last, Pixel& px) {
  const render::Appearance& ap = *f.appearance;
  const render::Shading& sh = ap.shading;
  const double dt = ap.sampleDistance;
  double color[3] = {0.0, 0.0, 0.0}, alpha = 0.0;
  for (std::int64_t n = first; n <= last; ++n) {
    const double t = double(n) * dt;
    const dvec3 p = o + t * d;
    if (!f.kept(p)) continue;
    const double s = sampler.scalar(p);
    if (f.componentMode == render::ComponentMode::Independent) {
      double sample[4];
      if (!independentSample(f, sampler, p, s, ray.origin + t * ray.direction, ray.direction, sample)) continue;
      if (px.depth == kInfinity) px.depth = t;
      for (int k = 0; k < 3; ++k) color[k] += (1.0 - alpha) * sample[k];
      alpha += (1.0 - alpha) * sample[3];
      if (alpha >= ap.terminationThreshold) break;
      continue;
    }
    dvec3 g(0.0);
    double gLength = 0.0;
    if (f.gradients) {
      g = f.gradientToWorld * sampler.gradient(p);
      gLength = glm::length(g);
    }
    double a = f.tf->evalOpacity(s);
    if (f.tf->usesGradientOpacity()) a *= f.tf->evalGradientOpacity(gLength);
    std::array<double, 3> c = colourAt(f, sampler, p, s);
    if (const transfer::TransferFunction* own = f.labelFunction(p)) {  // a label's own functions, blended
      double b = own->evalOpacity(s);
      if (own->usesGradientOpacity()) b *= own->evalGradientOpacity(gLength);
      const std::array<double, 3> cl = own->evalColor(s);
      a = (1.0 - f.labelBlend) * a + f.labelBlend * b;
      for (int k = 0; k < 3; ++k) c[std::size_t(k)] = (1.0 - f.labelBlend) * c[std::size_t(k)] + f.labelBlend * cl[std::size_t(k)];
    }
    const double ac = render::correctOpacity(a, f.stepOverUnit);
    double rgb[3] = {c[0], c[1], c[2]};
    if (sh.enabled && gLength >= f.unshaded) shade(f, rgb, g, gLength, ray.origin + t * ray.direction, ray.direction);
    if (ac > 0.0 && px.depth == kInfinity) px.depth = t;
    for (int k = 0; k < 3; ++k) color[k] += (1.0 - alpha) * ac * rgb[k];
    alpha += (1.0 - alpha) * ac;
    if (alpha >= ap.terminationThreshold) break;
  }
  px.rgba[0] = color[0];
  px.rgba[1] = color[1];
  px.rgba[2] = color[2];
  px.rgba[3] = alpha;
}

bool inAverageRange(const render::Appearance& ap, double s) { return s >= ap.averageRange[0] && s <= ap.averageRange[1]; }

// Maximum, minimum and average: one scalar per ray, classified once by colour and opacity only.
template <typename T>
void projection(const Frame& f, const Sampler<T>& sampler, const dvec3& o, const dvec3& d, std::int64_t first,
                std::int64_t last, Pixel& px) {
  const render::BlendMode blend = f.appearance->blend;
  const double dt = f.appearance->sampleDistance;
  double best = 0.0, sum = 0.0;
  double tBest = kInfinity, tFirstCounted = kInfinity;
  dvec3 pBest(0.0);
  std::int64_t counted = 0;
  bool any = false;
  for (std::int64_t n = first; n <= last; ++n) {
    const double t = double(n) * dt;
    const dvec3 p = o + t * d;
    if (!f.kept(p)) continue;
    const double s = sampler.scalar(p);
    if (blend == render::BlendMode::Average && inAverageRange(*f.appearance, s)) {
      sum += s;
      if (counted++ == 0) tFirstCounted = t;
    }
    if (!any || (blend == render::BlendMode::Maximum && s > best) || (blend == render::BlendMode::Minimum && s < best)) {
      best = s;
      tBest = t;
      pBest = p;
    }
    any = true;
  }
  if (!any) return;  // every sample cropped away
  if (blend == render::BlendMode::Average) {
    if (counted == 0) return;  // no sample in the average's range: the pixel stays empty
    best = sum / double(counted);
    tBest = tFirstCounted;
  }
  const double a = f.tf->evalOpacity(best);
  // The average's colour is its mean's; an extreme's, with colour components, its sample's.
  const std::array<double, 3> c = blend == render::BlendMode::Average ? f.tf->evalColor(best) : colourAt(f, sampler, pBest, best);
  px.rgba[0] = c[0] * a;
  px.rgba[1] = c[1] * a;
  px.rgba[2] = c[2] * a;
  px.rgba[3] = a;
  px.depth = tBest;
}

// Additive and the opacity-weighted average (VTK's GPU mapper): a grey level from the opacity-weighted
// normalised scalars, opaque wherever the ray samples.
template <typename T>
void weightedSum(const Frame& f, const Sampler<T>& sampler, const dvec3& o, const dvec3& d, std::int64_t first,
                 std::int64_t last, Pixel& px) {
  const render::Appearance& ap = *f.appearance;
  const bool additive = ap.blend == render::BlendMode::Additive;
  double sum = 0.0;
  std::int64_t counted = 0;
  for (std::int64_t n = first; n <= last; ++n) {
    const double t = double(n) * ap.sampleDistance;
    const dvec3 p = o + t * d;
    if (!f.kept(p)) continue;
    const double s = sampler.scalar(p);
    if (!additive && !inAverageRange(ap, s)) continue;
    const double w = f.tf->evalOpacity(s) * render::normalisedScalar(s, f.rangeLo, f.rangeHi);
    if (additive) {
      if (!(w > 0.0)) continue;
      if (px.depth == kInfinity) px.depth = t;
      sum += w * f.stepOverUnit;
    } else {
      if (counted++ == 0) px.depth = t;
      sum += w;
    }
  }
  if (!additive && counted == 0) return;
  const double g = std::clamp(additive ? sum : sum / double(counted), 0.0, 1.0);
  px.rgba[0] = px.rgba[1] = px.rgba[2] = g;
  px.rgba[3] = 1.0;
}

// Isosurface: every iso value crossed between consecutive samples, in the order the ray meets them,
// with the colour and (uncorrected) opacity at the value, shaded with the gradient at the later sample.
template <typename T>
void isosurfaces(const Frame& f, const Sampler<T>& sampler, const render::Ray& ray, const dvec3& o, const dvec3& d,
                 std::int64_t first, std::int64_t last, Pixel& px) {
  const render::Appearance& ap = *f.appearance;
  const render::Shading& sh = ap.shading;
  double color[3] = {0.0, 0.0, 0.0}, alpha = 0.0, prev = 0.0;
  bool any = false;  // a previous sample was taken
  std::vector<double> crossed;
  for (std::int64_t n = first; n <= last && alpha < ap.terminationThreshold; ++n) {
    const double t = double(n) * ap.sampleDistance;
    const dvec3 p = o + t * d;
    if (!f.kept(p)) continue;
    const double s = sampler.scalar(p);
    crossed.clear();
    if (any)
      for (double v : f.isoValues)
        if (render::isoCrossed(prev, s, v)) crossed.push_back(v);
    if (s < prev) std::reverse(crossed.begin(), crossed.end());
    prev = s;
    any = true;
    dvec3 g(0.0);
    if (sh.enabled && !crossed.empty()) g = f.gradientToWorld * sampler.gradient(p);
    const double gLength = glm::length(g);
    for (double v : crossed) {
      const double a = f.tf->evalOpacity(v);
      const std::array<double, 3> c = f.componentMode == render::ComponentMode::Single ? f.tf->evalColor(v)
                                                                                             : colourAt(f, sampler, p, v);
      double rgb[3] = {c[0], c[1], c[2]};
      if (sh.enabled && gLength >= f.unshaded) shade(f, rgb, g, gLength, ray.origin + t * ray.direction, ray.direction);
      if (px.depth == kInfinity) px.depth = t;
      for (int k = 0; k < 3; ++k) color[k] += (1.0 - alpha) * a * rgb[k];
      alpha += (1.0 - alpha) * a;
      if (alpha >= ap.terminationThreshold) break;
    }
  }
  for (int k = 0; k < 3; ++k) px.rgba[k] = color[k];
  px.rgba[3] = alpha;
}

template <typename T>
Pixel renderPixel(const Frame& f, const Sampler<T>& sampler, int x, int y) {
  Pixel px;
  if (!f.box) return px;
  const render::Ray rayLattice = f.rays.ray(x + 0.5, y + 0.5);
  // Index space; the parameter t stays the world distance along the (unit) world direction.
  const dvec3 oLattice = f.geometry->worldToIndex(rayLattice.origin);
  const dvec3 d = f.worldToIndex * rayLattice.direction;
  double tEnter = 0.0, tExit = 0.0;
  if (!render::clipToBox(oLattice, d, f.lo, f.hi, tEnter, tExit) ||
      !render::clipToPlanes(rayLattice.origin, rayLattice.direction, f.view->clipPlanes, tEnter, tExit))
    return px;
  tExit = std::min(tExit, render::depthLimitAt(*f.view, x + 0.5, y + 0.5));
  std::int64_t first = 0, last = -1;
  const double dt = f.appearance->sampleDistance;
  dvec3 o = oLattice;
  render::Ray ray = rayLattice;
  // The integrators take sample n at n dt from (o, ray.origin): both are moved by the ray's lattice
  // offset j dt (and a grazing ray's shift onto its midpoint); depths get j dt back below.
  const double j = f.appearance->jitter ? render::rayJitter(x + 0.5, y + 0.5) : 0.0;
  double shift = j * dt;
  if (!render::sampleRange(tEnter, tExit, dt, j, first, last)) {
    // A grazing ray: one sample at the segment's midpoint, taken as lattice sample n.
    double tMid = 0.0;
    if (!render::grazingSample(tEnter, tExit, dt, j, tMid, first)) return px;
    last = first;
    shift = tMid - double(first) * dt;
  }
  o += shift * d;
  ray.origin += shift * ray.direction;
  switch (f.appearance->blend) {
    case render::BlendMode::Composite: composite(f, sampler, ray, o, d, first, last, px); break;
    case render::BlendMode::Maximum:
    case render::BlendMode::Minimum:
    case render::BlendMode::Average: projection(f, sampler, o, d, first, last, px); break;
    case render::BlendMode::Additive:
    case render::BlendMode::OpacityWeightedAverage: weightedSum(f, sampler, o, d, first, last, px); break;
    case render::BlendMode::Isosurface: isosurfaces(f, sampler, ray, o, d, first, last, px); break;
  }
  if (px.depth != kInfinity) px.depth += j * dt;  // t_n = (n + j) dt
  return px;
}

template <typename T>
void renderRows(const Frame& f, const ScalarField<T>& field, const std::vector<ScalarField<T>>& channelFields,
                render::Image& image, int firstRow, int rowStep) {
  Sampler<T> sampler(field, f.appearance->interpolation);
  std::vector<Sampler<T>> channels;
  for (const ScalarField<T>& c : channelFields) channels.emplace_back(c, f.appearance->interpolation);
  sampler.setChannels(&channels);
  for (int y = firstRow; y < image.height; y += rowStep) {
    for (int x = 0; x < image.width; ++x) {
      const Pixel px = renderPixel(f, sampler, x, y);
      float* out = image.pixel(x, y);
      for (int c = 0; c < 4; ++c) out[c] = float(px.rgba[c]);
      image.depth[std::size_t(y) * image.width + x] = float(px.depth);
    }
  }
}

}  // namespace

render::Image renderReference(const volume::Volume& volume, const transfer::TransferFunction& tf,
                              const render::Appearance& appearance, const render::View& view, int threads) {
  return renderReference(volume, render::Components(), tf, appearance, view, threads);
}

render::Image renderReference(const volume::Volume& volume, const render::Components& colour,
                              const transfer::TransferFunction& tf, const render::Appearance& appearance,
                              const render::View& view, int threads) {
  Functions functions;
  functions.components = {tf};
  return renderReference(volume, colour, functions, appearance, view, threads);
}

render::Image renderReference(const volume::Volume& volume, const render::Components& colour,
                              const Functions& functions, const render::Appearance& appearance,
                              const render::View& view, int threads) {
  const std::vector<transfer::TransferFunction>& tfs = functions.components;
  const std::vector<double>& weights = functions.weights;
  if (tfs.empty()) throw util::Error("<reference>", "transfer functions", "none given");
  const transfer::TransferFunction& tf = tfs[0];
  for (const transfer::TransferFunction& t : tfs) t.validate();
  appearance.validate();
  view.validate();
  tf.validate();
  if (threads < 0)
    throw util::Error("<reference>", "threads",
                      "must be >= 0 (0: one per hardware thread), got " + std::to_string(threads));
  if (volume.voxelCount() == 0 || volume.byteSize() != volume.voxelCount() * volume::voxelSize(volume.type()))
    throw util::Error("<reference>", "volume", "holds no voxels (nothing was loaded)");
  const volume::Geometry geometry = render::placedGeometry(volume.geometry(), view.volumeToWorld);
  const glm::dmat3 indexToWorld = geometry.indexToWorldMatrix();
  const double det = glm::determinant(indexToWorld);
  if (!(det != 0.0) || !std::isfinite(det))
    throw util::Error("<reference>", "volume.direction", "the index-to-world matrix is not invertible");

  Frame f(geometry, tf, appearance, view);
  f.worldToIndex = glm::inverse(indexToWorld);
  f.gradientToWorld = glm::transpose(f.worldToIndex);
  f.box = render::samplingBox(volume.dims(), view.crop, f.lo, f.hi);
  f.gradients = appearance.shading.enabled || tf.usesGradientOpacity();
  const dvec3& sp = geometry.spacing;
  f.unshaded = render::unshadedGradient(volume.maxValue() - volume.minValue(), std::min({sp.x, sp.y, sp.z}));
  f.stepOverUnit = appearance.sampleDistance / appearance.opacityUnitDistance;
  f.rangeLo = volume.minValue();
  f.rangeHi = volume.maxValue();
  for (double v : appearance.isoValues)
    if (tf.evalOpacity(v) > 0.0) f.isoValues.push_back(v);
  std::sort(f.isoValues.begin(), f.isoValues.end());
  f.isoValues.erase(std::unique(f.isoValues.begin(), f.isoValues.end()), f.isoValues.end());

  colour.validate(volume);
  f.componentMode = colour.mode;
  const bool labelMap = colour.mask && colour.maskKind == render::Components::MaskKind::Labels;
  if (!labelMap) f.mask = colour.mask.get();
  if (labelMap && appearance.blend == render::BlendMode::Composite && functions.labelBlend > 0.0 &&
      !functions.labels.empty()) {
    f.labelMask = colour.mask.get();
    f.labels = &functions.labels;
    f.labelBlend = functions.labelBlend;
    for (const auto& l : functions.labels) f.gradients = f.gradients || l.second.usesGradientOpacity();
  }
  if (colour.mode == render::ComponentMode::Independent) {
    if (appearance.blend != render::BlendMode::Composite)
      throw util::Error("<reference>", "blend", "independent components are rendered in composite blend only");
    for (std::size_t i = 0; i <= colour.volumes.size(); ++i) {
      f.tfs.push_back(i < tfs.size() ? tfs[i] : tfs[0]);
      f.weights.push_back(i < weights.size() ? weights[i] : 1.0);
      const volume::Volume& v = i == 0 ? volume : *colour.volumes[i - 1];
      f.unshadedOf.push_back(render::unshadedGradient(v.maxValue() - v.minValue(), std::min({sp.x, sp.y, sp.z})));
      f.gradients = f.gradients || f.tfs.back().usesGradientOpacity();
    }
  }
  for (std::size_t c = 0; c < colour.volumes.size(); ++c)
    render::rgbChannelMapping(colour.volumes[c]->type() == volume::VoxelType::UInt8, colour.volumes[c]->minValue(),
                              colour.volumes[c]->maxValue(), f.rgbScale[c], f.rgbOffset[c]);

  render::Image image(view.width, view.height);
  int workers = threads > 0 ? threads : int(std::thread::hardware_concurrency());
  workers = std::clamp(workers, 1, view.height);
  volume::dispatchVoxelType(volume.type(), [&](auto tag) {
    using T = decltype(tag);
    const ScalarField<T> field(volume);
    std::vector<ScalarField<T>> channels;
    for (const auto& c : colour.volumes) channels.emplace_back(*c);
    if (workers == 1) {
      renderRows(f, field, channels, image, 0, 1);
      return;
    }
    // Row y goes to worker y % workers: each pixel is written by exactly one thread.
    std::vector<std::thread> pool;
    pool.reserve(std::size_t(workers));
    for (int w = 0; w < workers; ++w) pool.emplace_back([&, w] { renderRows(f, field, channels, image, w, workers); });
    for (std::thread& t : pool) t.join();
  });
  return image;
}

}  // namespace tessera::reference
