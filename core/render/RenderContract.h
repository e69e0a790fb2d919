// SPDX-License-Identifier: MIT
#pragma once
// The rendering contract (shared/DESIGN.md, "What the renderer computes"), written once.
//
// Every renderer - the engine's kernels in float, the reference renderer in double - calls these, so
// that they differ only by precision and by the engine's table lookups. Summary:
//  * The volume's world placement is its geometry followed by View::volumeToWorld (placedGeometry).
//  * The rendered box spans voxel centres: index space [0, dims-1] (intersected with the crop box; a
//    crop by other region sets than the sub-volume takes only the samples in kept regions, cropKeeps);
//    the ray is further clipped by View::clipPlanes in world space (clipToPlanes) and ends at the
//    opaque-geometry depth View::depthLimit of its pixel (depthLimitAt): t_n <= limit.
//  * Sample n of a ray sits at t_n = (n + j) * dt from the ray origin, j its lattice offset: 0, or
//    with Appearance::jitter a fixed offset in [0, 1) per pixel (rayJitter: an integer hash of the
//    pixel, the same on every machine), which turns the rings of a fixed lattice - shells at equal
//    distances from the eye - into fine noise; the lattice stays fixed per ray, so what follows holds
//    for it unchanged. A ray takes the samples with t_n in [tEnter, tExit] (sampleRange); the depth of
//    sample n is t_n. Skipping never changes which n are taken. A ray whose segment holds no lattice
//    sample - it grazes the box at the volume's silhouette, inside for less than dt - takes one, at the
//    segment's midpoint, as sample n = round(midpoint / dt - j) (its depth t_n; grazingSample): its
//    lattice is shifted onto the midpoint, so the edges of the box are drawn where VTK's mappers (which
//    sample the entry face) draw them, instead of dashed gaps.
//  * Reconstruction: trilinear over the cell whose base is clamp(floor(p), 0, dims-2) (so positions on
//    the last voxel plane interpolate inside the volume); nearest rounds to the closest voxel.
//  * Gradient at a grid point: central differences in index space with clamped (replicated) borders;
//    at a sample: the trilinear blend of its cell's 8 grid-point gradients; to world space through the
//    inverse transpose of the index-to-world matrix.
//  * Opacity: a' = 1 - (1 - a)^(dt / unitDistance), a = opacity(s) * gradientOpacity(|g|).
//  * Shading: Blinn-Phong under View::lighting, VTK's light model (vtkLight's lights as VTK's FP and GPU
//    mappers apply them). With g the world gradient and V the unit vector towards the eye (-ray
//    direction): the lit normal N = -g / |g| (outward from bright matter), turned towards the viewer
//    (N.V < 0: -N) when lighting is two-sided (litNormalSign). Per light i: L_i the unit vector towards
//    it (Headlight: from the focal point to the camera position; Directional: its direction;
//    Positional: from the sample to its position), H_i = normalize(L_i + V) (halfwayVector), a_i its
//    attenuation (1 for directional lights; lightAttenuation). Then, per channel,
//      c = clamp(rgb * (ka A + kd sum a_i D_i max(N.L_i, 0)) + ks sum a_i S_i [N.L_i > 0] max(N.H_i, 0)^p, 0, 1)
//    with A the ambient light and D_i, S_i the light's diffuse and specular colours (lightFactors,
//    shadeColor). Samples whose world gradient magnitude is below unshadedGradient() keep rgb unlit.
//  * Compositing front to back in premultiplied colour; stop once alpha >= terminationThreshold.
//  * Non-finite voxels (NaN, +-Inf in float data) are read as the volume's finite minimum / maximum:
//    NaN and -Inf as the minimum, +Inf as the maximum (sanitizeScalar), once, when bricking.
//  * Maximum / minimum / average blend: the extreme (or mean) scalar along the ray is classified once,
//    without opacity correction; the pixel is (rgb * a, a). Average counts only the samples whose scalar
//    lies in Appearance::averageRange (none counted: the pixel stays empty).
//  * The blend modes of VTK's GPU mapper, as it computes them (vtkVolumeShaderComposer.h), with
//    w(s) = opacity(s) * normalisedScalar(s) (scalar normalised to the volume's value range) and no
//    colour or gradient opacity: Additive, g = clamp(sum of w(s) * dt / unitDistance, 0, 1);
//    OpacityWeightedAverage, g = clamp(mean of w(s) over the samples in averageRange, 0, 1), empty
//    when none counts. The pixel is (g, g, g, 1) wherever the ray takes a sample; depth: the first
//    sample with w > 0 (additive) or counted (average).
//  * Isosurface: iso value v is crossed between consecutive samples a (sample n-1) and b (sample n)
//    when (a < v) != (b < v) (isoCrossed); every value crossed is composited, in the order the ray
//    meets them (ascending when b > a), with the colour and opacity at v (no opacity correction: a
//    surface's opacity does not depend on the step) shaded with the gradient at sample n; early
//    termination and depth as in compositing. Values with zero opacity draw nothing and are dropped.
//  * Colour from components (Components.h; VTK's dependent components): the colour components
//    are reconstructed at the sample's position like the scalar (the same cell, weights, nearest voxel;
//    non-finite voxels sanitised with each component's own range) and replace the transfer function's
//    colour - MappedComponent: colour(c0), the colour function at component 0's value; DirectRgb: rgb =
//    rgbChannel of components 0, 1, 2. Opacity, gradient opacity, gradient and shading stay the opacity
//    component's. Composite takes them at every drawn sample, isosurface at sample n (where it shades),
//    maximum / minimum at the extreme's sample (the first occurrence); the average, opacity-weighted
//    average and additive modes read the opacity component only.
//  * Independent components (Components.h; composite only): component i's scalar s_i reconstructed at
//    the sample, classified by its own transfer function with its own gradient g_i (gradient opacity,
//    opacity correction and shading as for one component), a_i = weight_i * a'_i; with A = sum a_i the
//    sample is skipped when A = 0, otherwise composited as premultiplied colour min(sum a_i c_i, 1) and
//    opacity min(sum a_i^2 / A, 1) (vtkFixedPointVolumeRayCastMapper's combination: weights as given,
//    not normalised; the GPU mapper leaves the weights out of the opacity's numerator); depth: the first
//    sample composited. Components of weight 0 are not sampled.
//  * Masks (Components.h). Binary: a sample is taken only where the mask's voxel nearest to it (halves
//    round up, clamped, as nearest reconstruction picks it) is > 0 - vtkGPUVolumeRayCastMapper's binary
//    mask, in every blend mode; a sample not taken is as a sample cropped away. Label map (composite
//    only): that voxel's value, truncated and clamped to [0, 65535], is the sample's label L; with L > 0
//    and functions of its own (colour c_L, opacity o_L, gradient opacity G_L; 1 without one) and the
//    blend factor f, the sample's colour is (1 - f) c(s) + f c_L(s) and its opacity before correction
//    (1 - f) o(s) G(|g|) + f o_L(s) G_L(|g|), then corrected and shaded as any sample (the GPU mapper
//    blends after shading and does not correct label opacities); other samples as without a mask.
//  * A ray takes at most kMaxSamplesPerRay samples (the first ones); a finer sample distance is clamped
//    to that budget per ray rather than hanging the program.
#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "core/render/RenderSettings.h"
#include "core/util/Inline.h"
#include "core/transfer/OpacityCorrection.h"
#include "core/volume/Geometry.h"
#include "core/volume/ScalarSanitizing.h"

namespace tessera::render {

inline constexpr std::int64_t kMaxSamplesPerRay = 1 << 20;

// The opacity correction and the non-finite rule are defined by the layers that apply them (transfer/,
// volume/) and stated here under the contract's names, so that every renderer calls the same code.
using transfer::correctOpacity;
using volume::sanitizeScalar;

// Unlit below this world-space gradient magnitude: a millionth of the scalar range per smallest
// voxel spacing - a gradient that would not change the volume's values visibly over a voxel.
inline double unshadedGradient(double scalarRange, double minSpacing) {
  return 1e-6 * std::max(scalarRange, 1e-30) / minSpacing;
}

// The scalar normalised to the volume's value range [lo, hi] (additive and opacity-weighted average);
// 0 for a constant volume.
template <typename Real>
inline Real normalisedScalar(Real s, Real lo, Real hi) {
  return hi > lo ? (s - lo) / (hi - lo) : Real(0);
}

// Independent components: the premultiplied colour and opacity of a sample from the components'
// weighted opacities a_i and (lit) colours c_i; false when they sum to zero (nothing to composite).
template <typename Real>
TESSERA_ALWAYS_INLINE bool combineIndependent(int count, const Real* a, const Real (*c)[3], Real out[4]) {
  Real sum = 0, squares = 0, rgb[3] = {0, 0, 0};
  for (int i = 0; i < count; ++i) {
    sum += a[i];
    squares += a[i] * a[i];
    for (int k = 0; k < 3; ++k) rgb[k] += a[i] * c[i][k];
  }
  if (!(sum > Real(0))) return false;
  for (int k = 0; k < 3; ++k) out[k] = std::min(rgb[k], Real(1));
  out[3] = std::min(squares / sum, Real(1));
  return true;
}

// A DirectRgb colour channel's value v as a colour in [0, 1]: clamp((v - offset) * scale, 0, 1) with
// rgbChannelMapping's scale and offset - 8-bit channels v / 255 (as vtkFixedPointVolumeRayCastMapper
// reads RGBA bytes), other types normalised over the channel's own value range [lo, hi] (as
// vtkGPUVolumeRayCastMapper scales its texture); a constant channel of another type reads 0.
template <typename Real>
inline Real rgbChannel(Real v, Real scale, Real offset) {
  return std::clamp((v - offset) * scale, Real(0), Real(1));
}
inline void rgbChannelMapping(bool eightBit, double lo, double hi, double& scale, double& offset) {
  if (eightBit) {
    scale = 1.0 / 255.0;
    offset = 0.0;
  } else {
    scale = hi > lo ? 1.0 / (hi - lo) : 0.0;
    offset = lo;
  }
}

// Whether the scalar crosses iso value v between consecutive samples a and b.
template <typename Real>
inline bool isoCrossed(Real a, Real b, Real v) {
  return (a < v) != (b < v);
}

// The sign that turns the world gradient g into the lit normal N = sign * g / |g|: the outward normal
// -g, turned towards the viewer (g.V > 0, V towards the eye) when lighting is two-sided.
template <typename Real>
inline Real litNormalSign(Real gDotView, bool twoSided) {
  return twoSided && gDotView > Real(0) ? Real(1) : Real(-1);
}

// Blinn-Phong's halfway vector of the unit vectors l (towards the light) and v (towards the eye); zero
// where they are opposite (no highlight can be seen).
template <typename Vec>
inline Vec halfwayVector(const Vec& l, const Vec& v) {
  const Vec h = l + v;
  const auto length = std::sqrt(h.x * h.x + h.y * h.y + h.z * h.z);
  return length > 0 ? h / length : Vec(0);
}

// One light's diffuse and specular factors at a unit normal with n.l = nl and n.h = nh: max(nl, 0) (at
// most 1), and max(nh, 0)^p only where the light reaches the lit side (nl > 0); pow via a caller
// callback so the engine can use its table and the reference std::pow.
template <typename Real, typename Pow>
inline void lightFactors(Real nl, Real nh, Pow powFn, Real& diffuse, Real& specular) {
  diffuse = std::clamp(nl, Real(0), Real(1));
  specular = nl > Real(0) ? powFn(std::clamp(nh, Real(0), Real(1))) : Real(0);
}

// A positional light's attenuation at distance d from it, where cosAxis is the cosine between its spot
// axis and the direction from the light to the sample: 1 / (c + l d + q d^2), and for a spot (cone angle
// below 90 degrees) times cosAxis^exponent inside the cone (cosAxis >= cosCone), 0 outside.
template <typename Real, typename Vec>
inline Real lightAttenuation(Real d, Real cosAxis, const Vec& coefficients, bool spot, Real cosCone, Real exponent) {
  const Real a = Real(1) / (coefficients.x + coefficients.y * d + coefficients.z * d * d);
  if (!spot) return a;
  return cosAxis >= cosCone ? a * Real(std::pow(cosAxis, exponent)) : Real(0);
}

// The lit colour from the summed diffuse (ambient included) and specular terms of each channel.
template <typename Real>
TESSERA_ALWAYS_INLINE void shadeColor(Real rgb[3], const Real diffuse[3], const Real specular[3]) {
  for (int c = 0; c < 3; ++c) rgb[c] = std::clamp(rgb[c] * diffuse[c] + specular[c], Real(0), Real(1));
}

// Slab intersection of a ray (index space) with the box [lo, hi]; returns false if it misses.
// Zero direction components are handled exactly (inside the slab or not), so axis-aligned rays work.
inline bool clipToBox(const glm::dvec3& o, const glm::dvec3& d, const glm::dvec3& lo, const glm::dvec3& hi,
                      double& tEnter, double& tExit) {
  double t0 = -std::numeric_limits<double>::infinity(), t1 = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) {
    if (d[a] == 0.0) {
      if (o[a] < lo[a] || o[a] > hi[a]) return false;
      continue;
    }
    double ta = (lo[a] - o[a]) / d[a], tb = (hi[a] - o[a]) / d[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  tEnter = t0;
  tExit = t1;
  return t0 <= t1;
}

// The lattice offset j of the ray through continuous image position (px, py) of a full-resolution
// image with jittering on: Roberts' R2 sequence over the pixel that contains it, frac(x a1 + y a2)
// with a1 = 1/phi_2, a2 = 1/phi_2^2 (phi_2 the plastic number), in 32-bit fixed point, so it is exact
// and the same on every machine; neighbouring pixels get well-spread offsets (a blue-noise-like
// dither, finer than white noise). 24 bits of it: j = k / 2^24, k in [0, 2^24).
inline double rayJitter(double px, double py) {
  const std::uint32_t x = std::uint32_t(std::int64_t(std::floor(px))), y = std::uint32_t(std::int64_t(std::floor(py)));
  const std::uint32_t h = x * 3242174889u + y * 2447445413u;  // round(2^32 a1), round(2^32 a2)
  return double(h >> 8) * (1.0 / 16777216.0);
}

// The lattice samples a ray takes inside [tEnter, tExit] (tEnter clamped to 0: nothing behind the
// origin) with lattice offset j (t_n = (n + j) dt): n in [first, last], at most kMaxSamplesPerRay of
// them. Returns false if there are none.
inline bool sampleRange(double tEnter, double tExit, double dt, double j, std::int64_t& first, std::int64_t& last) {
  tEnter = std::max(tEnter, 0.0);
  if (!(tExit >= tEnter)) return false;
  const double f = std::ceil(tEnter / dt - j), l = std::floor(tExit / dt - j);
  if (!(l >= f) || f > 9.0e15) return false;
  first = std::int64_t(f);
  last = std::min(std::int64_t(l), first + kMaxSamplesPerRay - 1);
  return true;
}

// A grazing ray (RenderContract: sampleRange found no lattice sample in a segment that is not empty):
// the midpoint of [max(tEnter, 0), tExit] and the lattice index n it is taken as (lattice offset j);
// false when the segment is empty.
inline bool grazingSample(double tEnter, double tExit, double dt, double j, double& tMid, std::int64_t& n) {
  tEnter = std::max(tEnter, 0.0);
  if (!(tExit >= tEnter)) return false;
  tMid = 0.5 * (tEnter + tExit);
  const double k = std::round(tMid / dt - j);
  if (!(k <= 9.0e15)) return false;
  n = std::int64_t(k);
  return true;
}

// The box a renderer samples, in index space: the voxel-centre box, intersected with the crop box.
inline bool samplingBox(const glm::ivec3& dims, bool crop, const glm::dvec3& cropMin, const glm::dvec3& cropMax,
                        glm::dvec3& lo, glm::dvec3& hi) {
  lo = glm::dvec3(0.0);
  hi = glm::dvec3(dims - 1);
  if (crop) {
    lo = glm::max(lo, cropMin);
    hi = glm::min(hi, cropMax);
  }
  return lo.x <= hi.x && lo.y <= hi.y && lo.z <= hi.z;
}

// Cropping by regions (CropBox): the region of index-space point p, x + 3y + 9z with each part 0 below
// min, 1 in [min, max], 2 above max; whether the crop keeps it.
template <typename Vec>
inline int cropRegion(const Vec& p, const Vec& min, const Vec& max) {
  int region = 0, scale = 1;
  for (int a = 0; a < 3; ++a, scale *= 3) region += scale * (p[a] < min[a] ? 0 : p[a] <= max[a] ? 1 : 2);
  return region;
}
template <typename Vec>
inline bool cropKeeps(std::uint32_t regions, const Vec& p, const Vec& min, const Vec& max) {
  return (regions >> cropRegion(p, min, max)) & 1u;
}
// Whether a crop needs the per-sample region test: any crop but the sub-volume (which is the sampling box).
inline bool cropByRegions(const CropBox& crop) { return crop.enabled && crop.regions != kCropSubVolume; }

// The box a frame samples: the sub-volume crop's box (samplingBox), or for other region sets the
// bounding box of the kept regions (closed: its faces may lie in dropped regions, which the per-sample
// test removes); false when nothing is sampled.
inline bool samplingBox(const glm::ivec3& dims, const CropBox& crop, glm::dvec3& lo, glm::dvec3& hi) {
  if (!cropByRegions(crop)) return samplingBox(dims, crop.enabled, crop.min, crop.max, lo, hi);
  if (crop.regions == 0) return false;
  const glm::dvec3 end(dims - 1);
  for (int a = 0; a < 3; ++a) {
    // Which parts of axis a any kept region uses.
    bool part[3] = {false, false, false};
    for (int r = 0; r < 27; ++r)
      if ((crop.regions >> r) & 1u) part[(a == 0 ? r : a == 1 ? r / 3 : r / 9) % 3] = true;
    const double from[3] = {0.0, crop.min[a], crop.max[a]}, to[3] = {crop.min[a], crop.max[a], end[a]};
    lo[a] = part[0] ? from[0] : part[1] ? from[1] : from[2];
    hi[a] = part[2] ? to[2] : part[1] ? to[1] : to[0];
    lo[a] = std::max(lo[a], 0.0);
    hi[a] = std::min(hi[a], end[a]);
  }
  return lo.x <= hi.x && lo.y <= hi.y && lo.z <= hi.z;
}

// The geometry a frame renders: the volume's own geometry placed by the view's volumeToWorld matrix.
// Axis lengths go into the spacing and the unit axes into the direction (which need not stay
// orthonormal under shear), so the index-to-world matrix is volumeToWorld's linear part times the
// geometry's, and the origin is mapped as a point.
inline volume::Geometry placedGeometry(const volume::Geometry& g, const glm::dmat4& volumeToWorld) {
  if (volumeToWorld == glm::dmat4(1.0)) return g;
  const glm::dmat3 L = glm::dmat3(volumeToWorld) * g.indexToWorldMatrix();
  volume::Geometry p = g;
  for (int a = 0; a < 3; ++a) {
    p.spacing[a] = glm::length(L[a]);
    p.direction[a] = L[a] / p.spacing[a];
  }
  p.origin = glm::dvec3(volumeToWorld * glm::dvec4(g.origin, 1.0));
  return p;
}

// Clips the ray parameter range [tEnter, tExit] by half-spaces dot(n, x - p) >= 0 (world space; t is
// shared with the index-space ray). Returns false when nothing is left.
inline bool clipToPlanes(const glm::dvec3& origin, const glm::dvec3& direction, const std::vector<ClipPlane>& planes,
                         double& tEnter, double& tExit) {
  for (const ClipPlane& c : planes) {
    const double s0 = glm::dot(c.normal, origin - c.point), ds = glm::dot(c.normal, direction);
    if (ds == 0.0) {
      if (s0 < 0.0) return false;
      continue;
    }
    const double t = -s0 / ds;
    if (ds > 0.0) tEnter = std::max(tEnter, t);
    else tExit = std::min(tExit, t);
  }
  return tEnter <= tExit;
}

// The opaque-geometry depth for the ray through continuous image position (px, py): the limit of the
// pixel that contains it (clamped to the image), or +infinity without a depth limit.
inline double depthLimitAt(const View& view, double px, double py) {
  if (view.depthLimit.empty()) return std::numeric_limits<double>::infinity();
  const int x = std::clamp(int(std::floor(px)), 0, view.width - 1);
  const int y = std::clamp(int(std::floor(py)), 0, view.height - 1);
  const double limit = view.depthLimit[std::size_t(y) * std::size_t(view.width) + std::size_t(x)];
  return std::isnan(limit) ? std::numeric_limits<double>::infinity() : limit;
}

}  // namespace tessera::render
