#pragma once

#include <chrono>
#include <cstddef>
#include <ostream>

namespace evograsp::cli {

// batch's progress on stderr: a bar with the jobs done of all, the grasps found and an ETA,
// one line per finished job (a log keeps every line; a terminal shows them scrolling).
class BatchProgress {
 public:
  BatchProgress(std::size_t total, std::ostream& out);
  void done(std::size_t grasps, bool failed);

  std::size_t finished() const { return finished_; }
  std::size_t failedCount() const { return failed_; }
  std::size_t grasps() const { return grasps_; }
  double seconds() const;

 private:
  std::size_t total_, finished_ = 0, failed_ = 0, grasps_ = 0;
  std::ostream& out_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace evograsp::cli
