#pragma once

#include <condition_variable>
#include <cstddef>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace evograsp {

// A fixed set of worker threads for data-parallel loops. Work is split into contiguous chunks
// and each chunk is run by exactly one thread, identified by a worker index in [0, size()), so
// callers keep one scratch object per worker and never share one. Results written per index
// are therefore the same whatever the thread count.
class ThreadPool {
 public:
  // threads <= 0 means one per hardware thread. The calling thread counts as worker 0.
  explicit ThreadPool(int threads = 0);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int size() const { return static_cast<int>(workers_.size()) + 1; }

  using RangeFunction = std::function<void(std::size_t begin, std::size_t end, int worker)>;
  // Runs fn over [0, n) in chunks and returns when all are done. Not re-entrant: one loop at a
  // time per pool. The first exception thrown by fn is rethrown here after all chunks end.
  // Chunks hold at most max_chunk items when it is positive: loops of few items whose costs
  // differ a lot (a GA child may need dozens of redraws) balance only with small chunks.
  void parallelFor(std::size_t n, const RangeFunction& fn, std::size_t max_chunk = 0);

 private:
  void workerLoop(int worker);
  void runChunks(int worker);

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::condition_variable done_;
  const RangeFunction* job_ = nullptr;
  std::size_t job_size_ = 0;
  std::size_t chunk_ = 1;
  std::size_t next_chunk_ = 0;
  std::size_t chunks_left_ = 0;
  std::size_t generation_ = 0;
  int active_ = 0;
  bool stopping_ = false;
  std::exception_ptr error_;
};

}  // namespace evograsp
