// SPDX-License-Identifier: MIT
#include "core/volume/Volume.h"

#include <cstring>

#include <cmath>
#include <limits>
#include <string>

#include "core/util/Error.h"

namespace tessera::volume {

Volume::Volume(VoxelType type, const Geometry& geometry) : Volume(type, geometry, Uninitialized{}) {
  std::memset(bytes_.data(), 0, bytes_.size());
}

Volume::Volume(VoxelType type, const Geometry& geometry, Uninitialized) : type_(type), geometry_(geometry) {
  const auto& d = geometry.dims;
  if (d.x <= 0 || d.y <= 0 || d.z <= 0)
    throw util::Error("<volume>", "dimensions",
                      "must be positive, got " + std::to_string(d.x) + "x" + std::to_string(d.y) + "x" +
                          std::to_string(d.z));
  for (int a = 0; a < 3; ++a)
    if (!(geometry.spacing[a] > 0.0) || !std::isfinite(geometry.spacing[a]))
      throw util::Error("<volume>", "spacing", "must be positive and finite on every axis");
  size_ = geometry.voxelCount() * voxelSize(type);
  bytes_ = util::LargeBuffer(size_);
}

Volume Volume::wrap(VoxelType type, const Geometry& geometry, std::shared_ptr<void> owner, std::byte* data) {
  Volume v(type, geometry, Uninitialized{});  // validates; its buffer is released below
  v.bytes_ = util::LargeBuffer();
  v.owner_ = std::move(owner);
  v.external_ = data;
  return v;
}

Volume Volume::placedAs(const std::shared_ptr<const Volume>& source, const Geometry& geometry) {
  if (geometry.dims != source->dims()) throw util::Error("<volume>", "dims", "a placement must keep the dims");
  Volume v = wrap(source->type(), geometry, std::const_pointer_cast<Volume>(source),
                  const_cast<std::byte*>(source->bytes()));
  v.min_ = source->min_;
  v.max_ = source->max_;
  v.nonFinite_ = source->nonFinite_;
  return v;
}

Volume::Volume(const Volume& other)
    : type_(other.type_), geometry_(other.geometry_), bytes_(other.size_), size_(other.size_), min_(other.min_),
      max_(other.max_), nonFinite_(other.nonFinite_) {
  if (size_) std::memcpy(bytes_.data(), other.bytes(), size_);
}

Volume& Volume::operator=(const Volume& other) {
  if (this != &other) *this = Volume(other);
  return *this;
}

double Volume::value(int i, int j, int k) const {
  const std::size_t n = linearIndex(i, j, k);
  return dispatchVoxelType(type_, [&](auto t) { return double(data<decltype(t)>()[n]); });
}

void Volume::setValue(int i, int j, int k, double v) {
  const std::size_t n = linearIndex(i, j, k);
  dispatchVoxelType(type_, [&](auto t) { data<decltype(t)>()[n] = static_cast<decltype(t)>(v); });
}

void Volume::updateRange() {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  bool nonFinite = false;
  dispatchVoxelType(type_, [&](auto t) {
    using T = decltype(t);
    const T* p = data<T>();
    const std::size_t n = voxelCount();
    T tlo = std::numeric_limits<T>::max(), thi = std::numeric_limits<T>::lowest();
    bool any = false;
    for (std::size_t i = 0; i < n; ++i) {
      const T v = p[i];
      if constexpr (std::is_floating_point_v<T>) {
        if (!std::isfinite(v)) {
          nonFinite = true;
          continue;
        }
      }
      any = true;
      tlo = v < tlo ? v : tlo;
      thi = v > thi ? v : thi;
    }
    if (any) {
      lo = double(tlo);
      hi = double(thi);
    }
  });
  if (lo > hi) lo = hi = 0.0;  // no finite voxel at all
  min_ = lo;
  max_ = hi;
  nonFinite_ = nonFinite;
}

}  // namespace tessera::volume
