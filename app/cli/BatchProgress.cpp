#include "app/cli/BatchProgress.h"

#include <cmath>
#include <string>

namespace evograsp::cli {

namespace {

std::string duration(double seconds) {
  const long s = std::lround(seconds);
  return s >= 60 ? std::to_string(s / 60) + " min " + std::to_string(s % 60) + " s"
                 : std::to_string(s) + " s";
}

}  // namespace

BatchProgress::BatchProgress(std::size_t total, std::ostream& out) : total_(total), out_(out) {}

double BatchProgress::seconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void BatchProgress::done(std::size_t grasps, bool failed) {
  ++finished_;
  failed_ += failed ? 1 : 0;
  grasps_ += grasps;
  constexpr std::size_t kWidth = 30;
  const std::size_t filled = total_ ? kWidth * finished_ / total_ : kWidth;
  const double elapsed = seconds();
  const double left = elapsed / static_cast<double>(finished_) *
                      static_cast<double>(total_ - std::min(total_, finished_));
  out_ << "[" << std::string(filled, '#') << std::string(kWidth - filled, '.') << "] " << finished_
       << "/" << total_ << " jobs, " << grasps_ << " grasps";
  if (failed_) out_ << ", " << failed_ << " failed";
  out_ << ", ETA " << duration(left) << std::endl;
}

}  // namespace evograsp::cli
