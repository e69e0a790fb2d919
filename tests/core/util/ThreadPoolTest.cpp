// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>

#include "core/util/ThreadPool.h"

namespace tessera::util {
namespace {

TEST(ThreadPool, RunsEveryItemOnceOnPersistentWorkers) {
  ThreadPool pool(3);
  EXPECT_EQ(pool.size(), 3);
  for (int round = 0; round < 50; ++round) {
    std::vector<std::atomic<int>> hits(1000);
    std::atomic<int> badWorker{0};
    pool.parallelFor(hits.size(), [&](int w, std::size_t i) {
      if (w < 0 || w >= 3) ++badWorker;
      ++hits[i];
    });
    for (auto& h : hits) ASSERT_EQ(h.load(), 1);
    EXPECT_EQ(badWorker.load(), 0);
  }
}

TEST(ThreadPool, RethrowsTheFirstException) {
  ThreadPool pool(2);
  EXPECT_THROW(pool.parallelFor(100, [](int, std::size_t i) {
    if (i == 17) throw std::runtime_error("boom");
  }),
               std::runtime_error);
  std::atomic<int> n{0};
  pool.parallelFor(10, [&](int, std::size_t) { ++n; });  // still usable
  EXPECT_EQ(n.load(), 10);
}

}  // namespace
}  // namespace tessera::util
