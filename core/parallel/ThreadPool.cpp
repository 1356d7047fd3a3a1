#include "core/parallel/ThreadPool.h"

#include <algorithm>

namespace evograsp {

ThreadPool::ThreadPool(int threads) {
  if (threads <= 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  for (int w = 1; w < threads; ++w) workers_.emplace_back([this, w] { workerLoop(w); });
}

ThreadPool::~ThreadPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  for (auto& t : workers_) t.join();
}

void ThreadPool::parallelFor(std::size_t n, const RangeFunction& fn, std::size_t max_chunk) {
  if (n == 0) return;
  if (workers_.empty() || n == 1) {
    fn(0, n, 0);
    return;
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    job_ = &fn;
    job_size_ = n;
    // A few chunks per thread balance uneven work (colliding states cost more) without
    // making the chunk bookkeeping noticeable.
    const std::size_t target_chunks = static_cast<std::size_t>(size()) * 4;
    chunk_ = std::max<std::size_t>(1, (n + target_chunks - 1) / target_chunks);
    if (max_chunk > 0) chunk_ = std::min(chunk_, max_chunk);
    next_chunk_ = 0;
    chunks_left_ = (n + chunk_ - 1) / chunk_;
    error_ = nullptr;
    ++generation_;
  }
  wake_.notify_all();
  runChunks(0);
  std::unique_lock<std::mutex> lock(mutex_);
  done_.wait(lock, [this] { return chunks_left_ == 0 && active_ == 0; });
  job_ = nullptr;
  if (error_) std::rethrow_exception(error_);
}

void ThreadPool::runChunks(int worker) {
  for (;;) {
    std::size_t begin;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (!job_ || next_chunk_ * chunk_ >= job_size_) return;
      begin = next_chunk_++ * chunk_;
      ++active_;
    }
    const std::size_t end = std::min(begin + chunk_, job_size_);
    try {
      (*job_)(begin, end, worker);
    } catch (...) {
      std::lock_guard<std::mutex> lock(mutex_);
      if (!error_) error_ = std::current_exception();
    }
    bool finished;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      --active_;
      finished = --chunks_left_ == 0;
    }
    if (finished) done_.notify_all();
  }
}

void ThreadPool::workerLoop(int worker) {
  std::size_t seen = 0;
  for (;;) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [&] { return stopping_ || (job_ && generation_ != seen); });
      if (stopping_) return;
      seen = generation_;
    }
    runChunks(worker);
  }
}

}  // namespace evograsp
