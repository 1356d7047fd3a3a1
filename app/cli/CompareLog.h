#pragma once

#include <chrono>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <string>
#include <vector>

#include "app/cli/ComparePairs.h"
#include "app/cli/CompareRun.h"

namespace evograsp::cli {

// Takes the finished runs from the worker threads: appends each to runs.jsonl at once (flushed,
// so a comparison that is killed keeps them) and prints its progress line on stderr with an
// estimate of the time left.
class CompareLog {
 public:
  // Starts runs.jsonl afresh; throws Error when it cannot be written.
  CompareLog(const std::filesystem::path& jsonl, std::size_t total,
             const std::vector<ModelPair>& pairs);

  void add(RunRow row);
  // Every row so far, in matrix order.
  std::vector<RunRow> rows() const;

 private:
  std::string progressLine(const RunRow& row) const;

  std::filesystem::path file_;
  std::ofstream out_;
  std::size_t total_;
  const std::vector<ModelPair>& pairs_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  mutable std::mutex mutex_;
  std::vector<RunRow> rows_;
};

// "45 s", "3 min 20 s", "2 h 5 min".
std::string durationText(double seconds);

}  // namespace evograsp::cli
