#include "app/cli/CompareLog.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "core/Errors.h"

namespace evograsp::cli {

std::string durationText(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  if (s < 60) return std::to_string(s) + " s";
  if (s < 3600) return std::to_string(s / 60) + " min " + std::to_string(s % 60) + " s";
  return std::to_string(s / 3600) + " h " + std::to_string(s % 3600 / 60) + " min";
}

CompareLog::CompareLog(const std::filesystem::path& jsonl, std::size_t total,
                       const std::vector<ModelPair>& pairs)
    : file_(jsonl), out_(jsonl, std::ios::trunc), total_(total), pairs_(pairs) {
  if (!out_) throw Error(jsonl.string() + ": cannot write the run log");
}

void CompareLog::add(RunRow row) {
  const std::lock_guard<std::mutex> lock(mutex_);
  out_ << runRowJson(row, pairs_[row.spec.pair]).dump() << "\n" << std::flush;
  if (!out_) std::cerr << "warning: " << file_.string() << ": write failed\n";
  rows_.push_back(std::move(row));
  std::cerr << progressLine(rows_.back()) << std::flush;
}

std::string CompareLog::progressLine(const RunRow& row) const {
  std::ostringstream line;
  line << "[" << rows_.size() << "/" << total_ << "] " << pairs_[row.spec.pair].label() << " "
       << row.spec.planner << " seed " << row.spec.seed << ": ";
  if (!row.ok())
    line << "error: " << row.error;
  else if (row.best_energy)
    line << "best " << std::fixed << std::setprecision(2) << *row.best_energy;
  else
    line << "no legal state";
  if (row.measured) line << ", " << std::fixed << std::setprecision(1) << row.seconds << " s";
  // From the rate so far: the runs left are taken to last as long as the finished ones did.
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const std::size_t done = rows_.size();
  if (done < total_)
    line << "; ETA "
         << durationText(elapsed * static_cast<double>(total_ - done) / static_cast<double>(done));
  return line.str() + "\n";
}

std::vector<RunRow> CompareLog::rows() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  std::vector<RunRow> rows = rows_;
  std::sort(rows.begin(), rows.end(),
            [](const RunRow& a, const RunRow& b) { return a.spec.index < b.spec.index; });
  return rows;
}

}  // namespace evograsp::cli
