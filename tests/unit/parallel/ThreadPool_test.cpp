#include "core/parallel/ThreadPool.h"

#include <gtest/gtest.h>

#include <atomic>
#include <numeric>
#include <stdexcept>

namespace evograsp {
namespace {

TEST(ThreadPool, EveryIndexRunsExactlyOnceWithAValidWorker) {
  for (int threads : {1, 2, 3, 8}) {
    ThreadPool pool(threads);
    EXPECT_EQ(pool.size(), threads);
    for (std::size_t n : {0u, 1u, 7u, 1000u, 12345u}) {
      std::vector<std::atomic<int>> hits(n);
      std::atomic<bool> bad_worker{false};
      pool.parallelFor(n, [&](std::size_t b, std::size_t e, int w) {
        if (w < 0 || w >= pool.size()) bad_worker = true;
        for (std::size_t i = b; i < e; ++i) ++hits[i];
      });
      for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(hits[i], 1) << "n=" << n << " i=" << i;
      EXPECT_FALSE(bad_worker);
    }
  }
}

TEST(ThreadPool, ExceptionsReachTheCallerAndThePoolStaysUsable) {
  ThreadPool pool(3);
  EXPECT_THROW(pool.parallelFor(100,
                                [](std::size_t b, std::size_t, int) {
                                  if (b == 0) throw std::runtime_error("boom");
                                }),
               std::runtime_error);
  std::atomic<std::size_t> sum{0};
  pool.parallelFor(100, [&](std::size_t b, std::size_t e, int) {
    for (std::size_t i = b; i < e; ++i) sum += i;
  });
  EXPECT_EQ(sum, 4950u);
}

TEST(ThreadPool, WorkersDoNotShareAChunk) {
  // Per-worker accumulators need no synchronisation: each chunk belongs to one worker.
  ThreadPool pool(4);
  std::vector<long> per_worker(static_cast<std::size_t>(pool.size()), 0);
  for (int round = 0; round < 50; ++round)
    pool.parallelFor(10000, [&](std::size_t b, std::size_t e, int w) {
      for (std::size_t i = b; i < e; ++i) per_worker[static_cast<std::size_t>(w)] += 1;
    });
  EXPECT_EQ(std::accumulate(per_worker.begin(), per_worker.end(), 0L), 500000L);
}

TEST(ThreadPool, ChunksHoldAtMostMaxChunkItems) {
  for (int threads : {1, 2, 3}) {
    ThreadPool pool(threads);
    for (std::size_t max_chunk : {1u, 3u}) {
      std::vector<std::atomic<int>> hits(101);
      std::atomic<std::size_t> largest{0};
      pool.parallelFor(
          hits.size(),
          [&](std::size_t b, std::size_t e, int) {
            std::size_t seen = largest;
            while (e - b > seen && !largest.compare_exchange_weak(seen, e - b)) {
            }
            for (std::size_t i = b; i < e; ++i) ++hits[i];
          },
          max_chunk);
      for (std::size_t i = 0; i < hits.size(); ++i) ASSERT_EQ(hits[i], 1) << i;
      // One thread runs the whole range in one call; a pool splits it.
      if (threads == 1)
        EXPECT_EQ(largest, hits.size());
      else
        EXPECT_LE(largest, max_chunk);
    }
  }
}

}  // namespace
}  // namespace evograsp
