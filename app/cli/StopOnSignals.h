#pragma once

#include <atomic>
#include <csignal>
#include <thread>

#include "core/planners/PlanTypes.h"

namespace evograsp::cli {

// While alive, SIGINT and SIGTERM request `stop` instead of ending the process, so a long
// comparison can be cut short and still write what it finished; a second signal ends it at
// once. The signals are blocked in the calling thread (and so in every thread it starts
// afterwards) and taken by a watcher thread with sigtimedwait: no handler, no global state.
// Construct it before starting the threads it should cover.
class StopOnSignals {
 public:
  explicit StopOnSignals(StopToken& stop);
  ~StopOnSignals();
  StopOnSignals(const StopOnSignals&) = delete;
  StopOnSignals& operator=(const StopOnSignals&) = delete;

  bool signalled() const { return signalled_.load(); }

 private:
  void watch();

  StopToken& stop_;
  sigset_t signals_{};
  sigset_t previous_{};
  std::atomic<bool> done_{false};
  std::atomic<bool> signalled_{false};
  std::thread watcher_;
};

}  // namespace evograsp::cli
