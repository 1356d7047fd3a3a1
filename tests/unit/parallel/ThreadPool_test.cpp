#include "core/parallel/ThreadPool.h"

#include <gtest/gtest.h>

#include <atomic>
#include <mutex>
#include <numeric>
#include <stdexcept>
#include <thread>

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
  // Per-worker scratch needs no synchronisation only if each index runs in exactly one chunk,
  // each worker index is in range and belongs to one thread, and no two chunks of one worker
  // overlap in time. Recorded per index and per chunk so that any breach shows.
  ThreadPool pool(4);
  const std::size_t n = 10000;
  const auto workers = static_cast<std::size_t>(pool.size());
  std::vector<std::thread::id> thread_of(workers);
  std::mutex record;
  for (int round = 0; round < 50; ++round) {
    std::vector<std::atomic<int>> owner(n);
    for (auto& o : owner) o = -1;
    std::vector<std::atomic<bool>> in_use(workers);
    std::atomic<int> overlaps{0}, out_of_range{0}, bad_thread{0}, chunks{0};
    pool.parallelFor(
        n,
        [&](std::size_t b, std::size_t e, int w) {
          ++chunks;
          if (w < 0 || static_cast<std::size_t>(w) >= workers) {
            ++out_of_range;
            return;
          }
          const auto wi = static_cast<std::size_t>(w);
          if (in_use[wi].exchange(true)) ++overlaps;
          {
            std::lock_guard<std::mutex> lock(record);
            if (thread_of[wi] == std::thread::id()) thread_of[wi] = std::this_thread::get_id();
            if (thread_of[wi] != std::this_thread::get_id()) ++bad_thread;
          }
          for (std::size_t i = b; i < e; ++i) {
            int unowned = -1;
            // A second chunk claiming the index leaves the first owner in place and shows.
            if (!owner[i].compare_exchange_strong(unowned, w)) owner[i] = -2;
          }
          std::this_thread::yield();  // widen the window in which sharing would show
          in_use[wi] = false;
        },
        64);
    ASSERT_EQ(out_of_range, 0) << "round " << round;
    ASSERT_EQ(overlaps, 0) << "round " << round;
    ASSERT_EQ(bad_thread, 0) << "round " << round;
    ASSERT_EQ(chunks, static_cast<int>((n + 63) / 64)) << "round " << round;
    for (std::size_t i = 0; i < n; ++i) ASSERT_GE(owner[i], 0) << "index " << i;
  }
  // The calling thread is worker 0.
  EXPECT_EQ(thread_of[0], std::this_thread::get_id());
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
