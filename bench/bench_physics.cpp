// Grasps simulated per second per core by the physics check (PhysicsScene::simulate, one thread):
// the built-in Barrett holding the built-in glass in one of its planned force-closure grasps
// (planner seed 1; the pose and postures below are that plan's first final grasp), and the test
// gripper squeezing a box. The scene is compiled once, outside the timing.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <fstream>

#include "core/io/HandLoader.h"
#include "core/io/ObjectLoader.h"
#include "core/physics/PhysicsCheck.h"
#include "support/TestMeshes.h"
#include "support/TestUrdf.h"

namespace evograsp {
namespace {

namespace fs = std::filesystem;

Eigen::Isometry3d pose(const Eigen::Vector3d& t_mm, const Eigen::Quaterniond& q) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = q.normalized().toRotationMatrix();
  X.translation() = t_mm;
  return X;
}

// Arguments: 1 runs every push in full (settle_seconds = 0), 0 lets a push end once the object
// is at rest; then the contact patch radius (mm). Each variant runs beside the default in one
// call, a paired comparison.
PhysicsParameters parametersFor(const benchmark::State& state) {
  PhysicsParameters p;
  if (state.range(0) == 1) p.settle_seconds = 0;
  p.contact_patch_mm = static_cast<double>(state.range(1));
  return p;
}

void BarrettGlass(benchmark::State& state) {
  const fs::path resources = EVOGRASP_BENCH_RESOURCE_DIR;
  const PhysicsScene scene(io::loadHand(resources / "hands/barrett/barrett.xml"),
                           io::loadObject(resources / "objects/glass.xml"), parametersFor(state));
  const Eigen::Isometry3d X_OH =
      pose({30.574823915410523, -6.555298553644163, -37.573894578082474},
           {0.42811078578843115, 0.5030003106727988, -0.48258281267183945, -0.5751744704595436});
  Eigen::VectorXd dofs(4), joints(8);
  dofs << 3.141592653589793, 1.848293993996436, 1.7306801978309507, 1.6920050108634608;
  joints << 3.141592653589793, 1.8144715590092748, 0.6160979973827142, 3.141592653589793,
      1.7249994322537265, 0.5768933987000903, 1.6920050108634608, 0.5640016697238187;
  int held = 0;
  for (auto _ : state) held += scene.simulate(X_OH, dofs, dofs, &joints).held;
  state.counters["grasps_per_second"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["held_fraction"] =
      static_cast<double>(held) / static_cast<double>(state.iterations());
}

void GripperBox(benchmark::State& state) {
  const fs::path dir = fs::temp_directory_path() / "evograsp-bench-physics";
  fs::create_directories(dir);
  std::ofstream(dir / "gripper.urdf") << test::kParallelGripperUrdf;
  std::ofstream(dir / "box.off") << test::boxOff(Eigen::Vector3d(40, 30, 30));
  const PhysicsScene scene(io::loadHand(dir / "gripper.urdf"), io::loadObject(dir / "box.off"),
                           parametersFor(state));
  fs::remove_all(dir);
  const Eigen::Isometry3d X_OH = pose({0, 0, -50}, Eigen::Quaterniond::Identity());
  const Eigen::VectorXd open = Eigen::VectorXd::Constant(1, 30.0);
  const Eigen::VectorXd touching = Eigen::VectorXd::Constant(1, 40.0);
  for (auto _ : state) benchmark::DoNotOptimize(scene.simulate(X_OH, open, touching).held);
  state.counters["grasps_per_second"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

BENCHMARK(BarrettGlass)
    ->Args({0, 24})
    ->Args({0, 16})
    ->Args({1, 24})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(5.0);
BENCHMARK(GripperBox)
    ->Args({0, 24})
    ->Args({0, 16})
    ->Args({1, 24})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(3.0);

}  // namespace
}  // namespace evograsp

BENCHMARK_MAIN();
