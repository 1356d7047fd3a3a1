#pragma once

#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "app/cli/ComparePairs.h"

namespace evograsp::cli {

// The problems of a comparison's pairs, each loaded once by the first run that needs it and
// shared read-only by all its runs (plan() makes its own objective, so concurrent plans on one
// GraspProblem are safe), then dropped after its last run: only the pairs in progress hold
// their distance fields in memory.
class SharedProblems {
 public:
  struct Loaded {
    std::unique_ptr<const GraspProblem> problem;  // null when loading failed
    std::optional<SearchSpace> space;             // the problem's, with --range applied
    std::string error;                            // why loading failed
  };

  // `runs_per_pair[i]`: how many runs will release pair i.
  // `cache` (may be null) serves every load and must outlive this.
  SharedProblems(std::vector<ModelPair> pairs, io::ObjectLoadOptions options,
                 std::optional<std::string> ranges, const std::vector<int>& runs_per_pair,
                 const BuildCache* cache = nullptr, std::optional<ContactMode> contacts = {});

  const std::vector<ModelPair>& pairs() const { return pairs_; }
  // The pair's problem, loading it on first use; a failed load is kept and returned to every run.
  std::shared_ptr<const Loaded> acquire(std::size_t pair);
  // One run of the pair is over; after the last one the problem is freed.
  void release(std::size_t pair);

 private:
  struct Slot {
    std::mutex mutex;
    bool loaded = false;
    int remaining = 0;
    std::shared_ptr<const Loaded> value;
  };
  std::shared_ptr<const Loaded> load(const ModelPair& pair) const;

  std::vector<ModelPair> pairs_;
  io::ObjectLoadOptions options_;
  std::optional<std::string> ranges_;
  const BuildCache* cache_;
  std::optional<ContactMode> contacts_;
  std::vector<std::unique_ptr<Slot>> slots_;
};

}  // namespace evograsp::cli
