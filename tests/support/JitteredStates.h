#pragma once

#include <algorithm>
#include <cstdint>
#include <random>
#include <vector>

#include "core/evaluation/GraspProblem.h"
#include "core/evaluation/StateSampler.h"

namespace evograsp::test {

// How far jittered copies move, per unit normal draw: position (mm), angles (rad), amplitudes.
struct Jitter {
  double mm = 1.0;
  double rad = 0.01;
  double amplitude = 0.1;
  bool clamp_amplitudes = false;  // keep amplitudes in their range (positions and angles move)
};

// `base` near-object states (sampleNearStates with `seed`), each followed by copies - 1 jittered
// copies: states that straddle touching, the object's surface and each other, where a fast
// legality path is most likely to disagree with the exact one.
inline std::vector<double> jitteredNearStates(const GraspProblem& problem, std::size_t base,
                                              std::size_t copies, std::uint64_t seed,
                                              const Jitter& jitter) {
  const std::vector<double> near = sampleNearStates(problem, base, seed);
  const auto n = static_cast<std::size_t>(problem.space().size());
  std::mt19937_64 rng(seed + 1);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<double> out;
  out.reserve(base * copies * n);
  for (std::size_t i = 0; i < base; ++i)
    for (std::size_t k = 0; k < copies; ++k)
      for (std::size_t v = 0; v < n; ++v) {
        const auto var = static_cast<int>(v);
        const bool amplitude = var >= SearchSpace::kFirstAmplitude;
        const double scale = var < SearchSpace::kTheta ? jitter.mm
                             : amplitude               ? jitter.amplitude
                                                       : jitter.rad;
        const double x = near[i * n + v] + (k == 0 ? 0.0 : scale * g(rng));
        const VariableRange& r = problem.space().range(var);
        out.push_back(amplitude && jitter.clamp_amplitudes ? std::clamp(x, r.min, r.max) : x);
      }
  return out;
}

}  // namespace evograsp::test
