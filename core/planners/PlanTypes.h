#pragma once

#include <atomic>
#include <chrono>
#include <limits>
#include <string>
#include <vector>

#include "core/search/SearchSpace.h"

namespace evograsp {

// When a planner stops; whichever limit is reached first. Zero means "no limit" for the
// counters and the time.
struct Termination {
  long max_generations = 0;   // GA generations
  long max_steps = 0;         // SA: GraspIt!'s step counter end (it starts at K0)
  long max_evaluations = 0;   // energy evaluations of legal states
  double time_limit_s = 0.0;  // wall time
  double target_energy = -std::numeric_limits<double>::infinity();  // stop at or below
};

// Set from any thread to make a running planner return soon with what it has found.
class StopToken {
 public:
  void requestStop() { stop_.store(true, std::memory_order_relaxed); }
  bool stopRequested() const { return stop_.load(std::memory_order_relaxed); }
  void reset() { stop_.store(false, std::memory_order_relaxed); }

 private:
  std::atomic<bool> stop_{false};
};

struct ScoredState {
  double energy = std::numeric_limits<double>::infinity();
  std::vector<double> state;
};

// What an observer sees once per generation (GA) or per block of steps (SA, random).
struct PlanSnapshot {
  long generation = 0;
  long evaluations = 0;
  long illegal_repeats = 0;
  double elapsed_s = 0.0;
  double best_energy = std::numeric_limits<double>::infinity();
  int dimension = 0;
  std::vector<double> population;  // individuals × dimension, row after row
  std::vector<double> energies;    // one per individual
  std::vector<int> elitists;       // indices into the population (GA: the last two)
};

class PlanObserver {
 public:
  virtual ~PlanObserver() = default;
  virtual void onSnapshot(const PlanSnapshot& snapshot) = 0;
};

// De Jong's measures (thesis section 4.3), one point per generation: the best energy so far,
// on-line performance (mean of each generation's best up to now) and off-line performance
// (mean of the best-so-far values up to now).
struct PerformanceCurves {
  std::vector<long> evaluations;
  std::vector<double> best;
  std::vector<double> online;
  std::vector<double> offline;

  void record(long evaluations_so_far, double generation_best, double best_so_far);

 private:
  double sum_generation_best_ = 0.0;
  double sum_best_so_far_ = 0.0;
};

// The best distinct states found ("BestChromList"): sorted by energy, at most `capacity`, and
// no two closer than `min_distance` in GraspIt!'s state distance (position and orientation
// only); of two close states the better one stays.
class BestList {
 public:
  BestList(const SearchSpace& space, double object_max_radius, std::size_t capacity = 20,
           double min_distance = 0.2);

  // Returns true when the state entered the list.
  bool offer(double energy, const double* state);
  const std::vector<ScoredState>& entries() const { return entries_; }
  double bestEnergy() const {
    return entries_.empty() ? std::numeric_limits<double>::infinity() : entries_.front().energy;
  }

 private:
  double distance(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) const;

  const SearchSpace& space_;
  double max_radius_;
  std::size_t capacity_;
  double min_distance_;
  std::vector<ScoredState> entries_;
  std::vector<Eigen::Isometry3d> poses_;  // approach-frame pose of each entry, for distances
};

enum class StopReason { Generations, Steps, Evaluations, TimeLimit, TargetEnergy, StopRequested };
const char* toString(StopReason reason);

struct PlanResult {
  std::string planner;
  std::uint64_t seed = 0;
  long generations = 0;  // GA generations, SA steps, random batches
  long evaluations = 0;
  long illegal_repeats = 0;  // illegal candidates that were dropped and redrawn
  long capped_repeats = 0;   // children given up on after too many illegal redraws
  // GA children identical to their parent, which take its energy instead of evaluating again;
  // they count among `evaluations`, as the thesis counts every child as evaluated.
  long parent_copies = 0;
  double seconds = 0.0;
  StopReason stop_reason = StopReason::Generations;
  std::vector<ScoredState> best;
  PerformanceCurves curves;
};

// Wall-clock and budget bookkeeping shared by the planners.
class RunClock {
 public:
  RunClock() : start_(std::chrono::steady_clock::now()) {}
  double elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  std::chrono::steady_clock::time_point start_;
};

}  // namespace evograsp
