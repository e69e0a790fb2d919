// SPDX-License-Identifier: MIT
#include "core/render/BlockOrder.h"

#include <cstdlib>

namespace tessera::render {

template <typename KeyFn>
BlockOrder BlockOrder::build(const glm::ivec3& n, KeyFn key) {
  BlockOrder o;
  const std::size_t count = std::size_t(n.x) * n.y * n.z;
  o.keys_.resize(count);
  int maxKey = 0;
  for (int z = 0, b = 0; z < n.z; ++z)
    for (int y = 0; y < n.y; ++y)
      for (int x = 0; x < n.x; ++x, ++b) {
        o.keys_[b] = key(glm::ivec3(x, y, z));
        maxKey = std::max(maxKey, o.keys_[b]);
      }
  // Counting sort by key: lists in key order, bricks in index order inside a list.
  o.listStart_.assign(maxKey + 2, 0);
  for (int k : o.keys_) ++o.listStart_[k + 1];
  for (int l = 0; l <= maxKey; ++l) o.listStart_[l + 1] += o.listStart_[l];
  std::vector<std::size_t> fill(o.listStart_.begin(), o.listStart_.end() - 1);
  o.bricks_.resize(count);
  for (std::size_t b = 0; b < count; ++b) o.bricks_[fill[o.keys_[b]]++] = std::uint32_t(b);
  o.grid_ = n;
  return o;
}

BlockOrder BlockOrder::forParallel(const glm::ivec3& n, const glm::vec3& d) {
  const glm::ivec3 sign(d.x >= 0.0f ? 1 : -1, d.y >= 0.0f ? 1 : -1, d.z >= 0.0f ? 1 : -1);
  BlockOrder o = build(n, [&](const glm::ivec3& b) {
    int k = 0;
    for (int a = 0; a < 3; ++a) k += sign[a] > 0 ? b[a] : n[a] - 1 - b[a];
    return k;
  });
  o.kind_ = 0;
  o.config_ = sign;
  return o;
}

BlockOrder BlockOrder::forPerspective(const glm::ivec3& n, const glm::ivec3& eye) {
  BlockOrder o = build(n, [&](const glm::ivec3& b) {
    return std::abs(b.x - eye.x) + std::abs(b.y - eye.y) + std::abs(b.z - eye.z);
  });
  o.kind_ = 1;
  o.config_ = eye;
  return o;
}

}  // namespace tessera::render
