// Grasps simulated per second per core by the physics check (PhysicsScene::simulate, one thread):
// the built-in Barrett and the built-in human hand holding the built-in glass in one of their
// planned force-closure grasps (planner seed 1; the pose and postures below are that plan's first
// final grasp), and the test gripper squeezing a box. The scene is compiled once, outside the
// timing.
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

// The built-in 20-DOF human hand around the built-in glass, its first final grasp of seed 1.
void HumanGlass(benchmark::State& state) {
  const fs::path resources = EVOGRASP_BENCH_RESOURCE_DIR;
  const PhysicsScene scene(io::loadHand(resources / "hands/human/human.xml"),
                           io::loadObject(resources / "objects/glass.xml"), parametersFor(state));
  const Eigen::Isometry3d X_OH =
      pose({43.75829929543929, 97.0858522934468, 35.98503453635894},
           {0.4443488631049273, 0.5382215231587512, -0.35733652367825847, -0.6206305573459703});
  Eigen::VectorXd dofs(20);
  dofs << -0.3490658503988659, -0.1391992696909193, 0.6243686944312774, 0.8799509086501986, 0.0,
      -0.05511135548542341, 1.1965640721507727, 1.0191617784152618, 0.3490658503988659,
      0.12618119823170523, 1.0311365622310051, 0.9223906568194365, 0.5235987755982988,
      0.011304598257467524, 0.824718980726111, 0.7503004868653739, 0.4836846083924415,
      1.0471975511965976, 0.3333078066649612, 1.079266159867545;
  int held = 0;
  for (auto _ : state) held += scene.simulate(X_OH, dofs, dofs).held;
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

// The default (16 mm patches, settled pushes) beside larger patches and full pushes.
void pairedVariants(benchmark::internal::Benchmark* b) {
  b->Args({0, 16})->Args({0, 24})->Args({1, 16})->Unit(benchmark::kMillisecond)->UseRealTime();
}

BENCHMARK(BarrettGlass)->Apply(pairedVariants)->MinTime(5.0);
BENCHMARK(HumanGlass)->Apply(pairedVariants)->MinTime(5.0);
BENCHMARK(GripperBox)->Apply(pairedVariants)->MinTime(3.0);

}  // namespace
}  // namespace evograsp

BENCHMARK_MAIN();
