#pragma once

#include <cstdint>

#include "core/planners/Objective.h"
#include "core/planners/PlanTypes.h"
#include "core/planners/Planner.h"
#include "core/random/Random.h"

namespace evograsp {

// GraspIt!'s ANNEAL_DEFAULT schedule (graspit-notes §7.1).
struct AnnealingParameters {
  double yc = 7.0;  // neighbour temperature T_y = T0 exp(−YC k^(1/YDIMS))
  double hc = 7.0;  // acceptance temperature T_h = T0 exp(−HC k^(1/HDIMS))
  int ydims = 8;
  int hdims = 8;
  double neighbour_adjust = 1.0;  // NBR_ADJ
  double error_adjust = 1e-6;     // ERR_ADJ
  double t0 = 1e6;
  long k0 = 30000;           // the step counter starts here
  long max_steps = 70000;    // and the run ends here: 40,000 counted iterations
  int neighbour_tries = 11;  // illegal neighbours drawn per iteration before it fails
  long max_consecutive_failures = 100000;
  std::size_t best_list_size = 20;
  double best_list_distance = 0.2;
  long snapshot_every = 100;  // steps per observer snapshot and curve point
  RandomKind random = RandomKind::LEcuyer;
};

void validate(const AnnealingParameters& parameters, const SearchSpace& space);

// The Ingber schedule T0 exp(−c k^(1/dims)) and neighbour step sign(u−½) T ((1+1/T)^|2u−1| − 1).
double annealingTemperature(double t0, double c, int dims, double k);
double ingberStep(double temperature, Rng& rng);

// GraspIt!'s neighbour of `current` at neighbour temperature T_y: every variable moves by
// y·J with Ingber's y; a circular variable out of range wraps once, any other is redrawn until
// it fits (values within 1e-7 of a bound snap to it).
void annealingNeighbour(const SearchSpace& space, const double* J, double T_y,
                        const double* current, double* candidate, Rng& rng);
// One annealing iteration at schedule step k: up to P.neighbour_tries neighbours of `state`
// until one is legal, then Metropolis acceptance, which moves it into `state` and `energy`.
// `candidate` is scratch of the state's size; no allocation.
struct AnnealingStep {
  Evaluation neighbour;  // the legal neighbour evaluated (legal == false: every try collided)
  int illegal = 0;       // neighbours that collided
  bool accepted = false;
};
AnnealingStep annealingStep(const SearchSpace& space, Objective& objective, int worker,
                            const AnnealingParameters& P, const double* J, double k,
                            std::vector<double>& state, double& energy,
                            std::vector<double>& candidate, Rng& rng);

// Metropolis on the acceptance temperature T_h: better always, worse with
// exp(−ΔE·ERR_ADJ / T_h) (a uniform is drawn only then).
bool annealingAccepts(double current_energy, double candidate_energy, double error_adjust,
                      double T_h, Rng& rng);

// GraspIt!'s simulated annealing (SimAnn + SimAnnPlanner) in our search space: every variable
// moves by y·J with Ingber's heavy-tailed y, circular variables wrap once, others are redrawn
// until feasible; up to 11 neighbours are tried until a legal one; Metropolis acceptance on the
// acceptance temperature; the best list sees every accepted state. Starts from GraspIt!'s
// dialog defaults (amplitudes at their minimum, the hand 350 mm above the object) with energy
// 1e8, so the first legal neighbour is always taken. Single-threaded, as in GraspIt!.
class AnnealingPlanner final : public Planner {
 public:
  AnnealingPlanner(const SearchSpace& space, Objective& objective, AnnealingParameters parameters,
                   Termination termination, double object_max_radius);

  PlanResult run(std::uint64_t seed, PlanObserver* observer = nullptr,
                 const StopToken* stop = nullptr) override;

  // GraspIt!'s neighbour scale J of each variable (graspit-notes §6.1–6.2).
  static std::vector<double> jumps(const SearchSpace& space);
  static std::vector<double> initialState(const SearchSpace& space);

 private:
  const SearchSpace& space_;
  Objective& objective_;
  AnnealingParameters parameters_;
  Termination termination_;
  double object_max_radius_;
};

}  // namespace evograsp
