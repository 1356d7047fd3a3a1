// Cost of one final-grasp quality evaluation (L1 GWS hull, ε and ν) for realistic grasps.
#include <benchmark/benchmark.h>

#include <Eigen/Geometry>
#include <random>
#include <string>
#include <vector>

#include "core/grasp/GraspWrenchSpace.h"

namespace {

using evograsp::ContactModel;
using evograsp::GraspContact;

// Contacts on a 50 mm sphere: an opposing "thumb" and the rest spread over the far side, which
// gives a mix of force-closure and non-closure grasps like a hand closing on an object.
std::vector<std::vector<GraspContact>> makeGrasps(int contacts, double mu, ContactModel model,
                                                  unsigned batch = 0) {
  std::mt19937 rng(1234 + contacts + 7919 * batch);
  std::normal_distribution<double> g;
  std::vector<std::vector<GraspContact>> grasps(16);
  for (auto& cs : grasps) {
    const Eigen::Vector3d a = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
    for (int i = 0; i < contacts; ++i) {
      const Eigen::Vector3d centre = i == 0 ? -a : a;
      const double spread = i == 0 ? 0.3 : 0.9;
      const Eigen::Vector3d d =
          (centre + spread * Eigen::Vector3d(g(rng), g(rng), g(rng))).normalized();
      GraspContact c;
      c.point_O = 50 * d;
      c.normal_O = -d;
      c.mu = mu;
      c.model = model;
      cs.push_back(c);
    }
  }
  return grasps;
}

// Args: contacts, μ×10, soft (0/1), option set index.
const char* const kOptions[] = {"QJ", "Qt", "Qx", "Qx QJ C-0.0001"};

void BM_Evaluate(benchmark::State& state) {
  const int contacts = static_cast<int>(state.range(0));
  const double mu = state.range(1) / 10.0;
  const ContactModel model =
      state.range(2) ? ContactModel::SoftFinger : ContactModel::PointWithFriction;
  const char* options = kOptions[state.range(3)];
  const auto grasps = makeGrasps(contacts, mu, model);
  evograsp::GraspWrenchSpace gws(options);
  size_t i = 0;
  double facets = 0, fc = 0, n = 0;
  for (auto _ : state) {
    const auto q = gws.evaluate(grasps[i++ % grasps.size()], Eigen::Vector3d::Zero(), 50);
    benchmark::DoNotOptimize(q.volume);
    facets += q.facet_count;
    fc += q.force_closure;
    ++n;
  }
  state.counters["facets"] = facets / n;
  state.counters["fc_frac"] = fc / n;
  state.SetLabel(std::string(options) + (state.range(2) ? " soft" : " point"));
}

void args(benchmark::internal::Benchmark* b) {
  for (int soft : {0, 1})
    for (int mu10 : {3, 10})
      for (int contacts : {3, 5, 8, 12}) b->Args({contacts, mu10, soft, 0});
  // The alternatives on the typical case (5 contacts, μ = 0.3, both models).
  for (int soft : {0, 1})
    for (int opt : {1, 2, 3}) b->Args({5, 3, soft, opt});
}

BENCHMARK(BM_Evaluate)->Apply(args)->Unit(benchmark::kMillisecond)->MinTime(0.3);

// The same grasps split by force closure (decided by the Always path), so the skip's gain on
// non-FC grasps and the pre-check's overhead on FC grasps are measured separately.
// Args: contacts, μ×10, soft (0/1), FC class (0 = non-FC, 1 = FC), mode (0 Always, 1 FCOnly).
std::vector<std::vector<GraspContact>> graspsOfClass(int contacts, double mu, ContactModel model,
                                                     bool fc) {
  evograsp::GraspWrenchSpace gws;
  std::vector<std::vector<GraspContact>> picked;
  for (int round = 0; round < 40 && picked.size() < 16; ++round)
    for (const auto& cs : makeGrasps(contacts, mu, model, static_cast<unsigned>(round))) {
      if (gws.evaluate(cs, Eigen::Vector3d::Zero(), 50).force_closure == fc && picked.size() < 16)
        picked.push_back(cs);
    }
  return picked;
}

void BM_EvaluateByClass(benchmark::State& state) {
  const int contacts = static_cast<int>(state.range(0));
  const double mu = state.range(1) / 10.0;
  const ContactModel model =
      state.range(2) ? ContactModel::SoftFinger : ContactModel::PointWithFriction;
  const bool fc = state.range(3) != 0;
  const auto mode =
      state.range(4) ? evograsp::VolumeMode::ForceClosureOnly : evograsp::VolumeMode::Always;
  const auto grasps = graspsOfClass(contacts, mu, model, fc);
  if (grasps.empty()) {
    state.SkipWithError("no grasps of this class");
    return;
  }
  evograsp::GraspWrenchSpace gws;
  size_t i = 0;
  double skipped = 0, n = 0;
  for (auto _ : state) {
    const auto q = gws.evaluate(grasps[i++ % grasps.size()], Eigen::Vector3d::Zero(), 50, mode);
    benchmark::DoNotOptimize(q.volume);
    skipped += q.facet_count == 0;
    ++n;
  }
  state.counters["no_hull_frac"] = skipped / n;
  state.SetLabel(std::string(fc ? "FC" : "non-FC") + (state.range(2) ? " soft" : " point") +
                 (state.range(4) ? " ForceClosureOnly" : " Always"));
}

void classArgs(benchmark::internal::Benchmark* b) {
  for (int soft : {0, 1})
    for (int contacts : {3, 5, 8})
      for (int fc : {0, 1})
        for (int mode : {0, 1}) b->Args({contacts, 3, soft, fc, mode});
}

BENCHMARK(BM_EvaluateByClass)->Apply(classArgs)->Unit(benchmark::kMicrosecond)->MinTime(0.3);

// The pre-check alone on the wrench sets of both classes.
void BM_OriginOutside(benchmark::State& state) {
  const int contacts = static_cast<int>(state.range(0));
  const ContactModel model =
      state.range(1) ? ContactModel::SoftFinger : ContactModel::PointWithFriction;
  std::vector<std::vector<evograsp::Vector6d>> sets;
  for (const auto& cs : graspsOfClass(contacts, 0.3, model, state.range(2) != 0)) {
    sets.emplace_back();
    for (const auto& c : cs) evograsp::contactWrenches(c, Eigen::Vector3d::Zero(), 50, sets.back());
  }
  if (sets.empty()) {
    state.SkipWithError("no grasps of this class");
    return;
  }
  size_t i = 0;
  for (auto _ : state) {
    const auto& w = sets[i++ % sets.size()];
    benchmark::DoNotOptimize(evograsp::originOutside(w, evograsp::forceClosureTolerance(w)));
  }
  state.SetLabel(std::string(state.range(2) ? "FC" : "non-FC") +
                 (state.range(1) ? " soft" : " point"));
}

BENCHMARK(BM_OriginOutside)
    ->ArgsProduct({{3, 5, 8}, {0, 1}, {0, 1}})
    ->Unit(benchmark::kMicrosecond)
    ->MinTime(0.2);

}  // namespace

BENCHMARK_MAIN();
