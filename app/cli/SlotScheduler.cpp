#include "app/cli/SlotScheduler.h"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>

namespace evograsp::cli {

namespace {

class SlotQueue {
 public:
  SlotQueue(const std::vector<SlotJob>& jobs, int capacity, const StopToken& stop)
      : jobs_(jobs),
        started_(jobs.size(), false),
        free_(capacity),
        capacity_(capacity),
        stop_(stop) {}

  // One worker: take the first job that fits, run it, give its slots back; until none is left.
  void work() {
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;) {
      if (stop_.stopRequested() || next_ == jobs_.size()) return;
      const std::size_t job = fitting();
      if (job == jobs_.size()) {
        // The stop request comes from a signal thread that cannot notify; hence the timeout.
        changed_.wait_for(lock, std::chrono::milliseconds(100));
        continue;
      }
      const int slots = width(job);
      started_[job] = true;
      free_ -= slots;
      while (next_ < jobs_.size() && started_[next_]) ++next_;
      lock.unlock();
      jobs_[job].run();
      lock.lock();
      free_ += slots;
      changed_.notify_all();
    }
  }

 private:
  int width(std::size_t job) const { return std::clamp(jobs_[job].slots, 1, capacity_); }

  std::size_t fitting() const {
    for (std::size_t j = next_; j < jobs_.size(); ++j)
      if (!started_[j] && width(j) <= free_) return j;
    return jobs_.size();
  }

  const std::vector<SlotJob>& jobs_;
  std::vector<bool> started_;
  std::size_t next_ = 0;  // every job before it has started
  int free_;
  const int capacity_;
  const StopToken& stop_;
  std::mutex mutex_;
  std::condition_variable changed_;
};

}  // namespace

void runSlotJobs(const std::vector<SlotJob>& jobs, int max_running, int capacity,
                 const StopToken& stop) {
  SlotQueue queue(jobs, std::max(1, capacity), stop);
  const std::size_t workers =
      std::min(jobs.size(), static_cast<std::size_t>(std::max(1, max_running)));
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < workers; ++i) threads.emplace_back([&queue] { queue.work(); });
  for (std::thread& t : threads) t.join();
}

}  // namespace evograsp::cli
