// SPDX-License-Identifier: MIT
// Block lists: along any ray, the list key strictly grows at every brick change, so no ray meets two
// bricks of one list and front-to-back order holds - checked by walking many rays through the grid
// with the kernel's own position arithmetic.
#include <gtest/gtest.h>

#include <random>

#include "core/render/BlockOrder.h"

namespace tessera::render {
namespace {

glm::ivec3 brickAt(const glm::vec3& p, const glm::ivec3& dims, int B) {
  const glm::vec3 q = glm::clamp(p, glm::vec3(0.0f), glm::vec3(dims - 1));
  return glm::min(glm::ivec3(q), glm::max(dims - 2, glm::ivec3(0))) / B;
}

void walk(const BlockOrder& order, const glm::ivec3& dims, int B, const glm::vec3& o, const glm::vec3& step) {
  const glm::ivec3 nb = (dims + B - 1) / B;
  int lastKey = -1;
  glm::ivec3 last(-1);
  for (int n = 0; n < 4000; ++n) {
    const glm::vec3 p(o.x + float(n) * step.x, o.y + float(n) * step.y, o.z + float(n) * step.z);
    if (glm::any(glm::lessThan(p, glm::vec3(0.0f))) || glm::any(glm::greaterThan(p, glm::vec3(dims - 1)))) {
      if (lastKey >= 0) break;
      continue;
    }
    const glm::ivec3 b = brickAt(p, dims, B);
    if (b == last) continue;
    const int key = order.key(std::size_t(b.x) + std::size_t(nb.x) * (b.y + std::size_t(nb.y) * b.z));
    ASSERT_GT(key, lastKey) << "brick " << b.x << "," << b.y << "," << b.z << " at sample " << n;
    lastKey = key;
    last = b;
  }
}

TEST(BlockOrder, ParallelKeysGrowAlongEveryRay) {
  const glm::ivec3 dims(70, 45, 33);
  const int B = 8;
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  for (int t = 0; t < 200; ++t) {
    glm::vec3 d(u(rng), u(rng), u(rng));
    if (t % 10 == 0) d = glm::vec3(t % 20 == 0 ? 1.0f : -1.0f, 0.0f, 0.0f);  // axis-aligned
    const BlockOrder order = BlockOrder::forParallel((dims + B - 1) / B, d);
    const glm::vec3 step = 0.37f * glm::normalize(d);
    for (int r = 0; r < 20; ++r) {
      const glm::vec3 o = glm::vec3(dims) * 0.5f - step * 300.0f + glm::vec3(u(rng), u(rng), u(rng)) * 20.0f;
      walk(order, dims, B, o, step);
    }
  }
}

TEST(BlockOrder, PerspectiveKeysGrowAlongEveryRayFromTheEye) {
  const glm::ivec3 dims(64, 50, 40);
  const int B = 16;
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  for (int t = 0; t < 100; ++t) {
    // Eyes inside and outside the volume.
    const glm::vec3 eye = glm::vec3(dims) * 0.5f + glm::vec3(u(rng), u(rng), u(rng)) * (t % 2 ? 30.0f : 120.0f);
    const glm::ivec3 eb = brickAt(eye, dims, B);
    const BlockOrder order = BlockOrder::forPerspective((dims + B - 1) / B, eb);
    for (int r = 0; r < 40; ++r) walk(order, dims, B, eye, 0.5f * glm::normalize(glm::vec3(u(rng), u(rng), u(rng))));
  }
}

TEST(BlockOrder, ListsPartitionTheBricks) {
  const glm::ivec3 nb(5, 3, 4);
  const BlockOrder order = BlockOrder::forPerspective(nb, {2, 1, 3});
  std::vector<int> seen(60, 0);
  for (int l = 0; l < order.listCount(); ++l)
    for (std::size_t i = order.listStart(l); i < order.listStart(l + 1); ++i) {
      ++seen[order.bricks()[i]];
      EXPECT_EQ(order.key(order.bricks()[i]), l);
    }
  for (int s : seen) EXPECT_EQ(s, 1);
}

}  // namespace
}  // namespace tessera::render
