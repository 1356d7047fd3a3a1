#pragma once

#include <atomic>
#include <chrono>
#include <limits>
#include <string>
#include <vector>

#include "core/grasp/FinalGrasp.h"
#include "core/search/SearchSpace.h"

namespace evograsp {

// When a planner stops; whichever limit is reached first. Zero means "no limit" for the
// counters and the time.
struct Termination {
  long max_generations = 0;   // GA generations, evo epochs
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

// One point of De Jong's measures (see PerformanceCurves).
struct CurvePoint {
  long evaluations = 0;
  double best = 0.0;
  double online = 0.0;
  double offline = 0.0;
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
  // The curve points the planner recorded since its previous snapshot, so an observer draws
  // exactly the planner's own curves.
  std::vector<CurvePoint> new_points;
  // The distinct best states so far, best first: what a final-grasp stage would take.
  std::vector<ScoredState> best;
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
  std::size_t size() const { return best.size(); }
  CurvePoint point(std::size_t i) const { return {evaluations[i], best[i], online[i], offline[i]}; }
  // Appends one point as recorded elsewhere (a snapshot's), keeping the running sums unused.
  void append(const CurvePoint& p);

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

// A final grasp made from entry `best_index` of a plan's best list; rank 1 is the best Q_final.
struct RankedFinalGrasp {
  int rank = 0;
  int best_index = 0;
  std::vector<double> state;      // the pre-grasp it closed from (the entry's, or refined)
  double pre_grasp_energy = 0.0;  // that pre-grasp's Q_pre
  FinalGrasp grasp;
};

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
  std::vector<RankedFinalGrasp> final_grasps;  // ranked by Q_final
  double final_seconds = 0.0;                  // of `seconds`, the final-grasp stage's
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
