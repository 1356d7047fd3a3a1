// Closest-point queries on a ~3000-triangle shape: the exact MeshDistanceField against brute
// force, near the surface and far from it, plus the field's build time.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include "core/geometry/ClosestPoint.h"
#include "core/geometry/MeshDistanceField.h"

namespace {

using Eigen::Vector3d;
using evograsp::MeshDistanceField;
using evograsp::TriangleMesh;

// A 120 mm torus (a non-convex, mug-sized shape): 60 × 25 × 2 = 3000 triangles.
TriangleMesh makeTorus() {
  constexpr int kSegments = 60, kRings = 25;
  constexpr double kMajor = 40, kMinor = 20;
  TriangleMesh mesh;
  for (int i = 0; i < kSegments; ++i)
    for (int j = 0; j < kRings; ++j) {
      const double u = 2 * M_PI * i / kSegments, v = 2 * M_PI * j / kRings;
      mesh.vertices.emplace_back((kMajor + kMinor * std::cos(v)) * std::cos(u),
                                 (kMajor + kMinor * std::cos(v)) * std::sin(u),
                                 kMinor * std::sin(v));
    }
  for (int i = 0; i < kSegments; ++i)
    for (int j = 0; j < kRings; ++j) {
      const int a = i * kRings + j, b = ((i + 1) % kSegments) * kRings + j;
      const int c = ((i + 1) % kSegments) * kRings + (j + 1) % kRings;
      const int d = i * kRings + (j + 1) % kRings;
      mesh.triangles.emplace_back(a, b, c);
      mesh.triangles.emplace_back(a, c, d);
    }
  return mesh;
}

const TriangleMesh& torus() {
  static const TriangleMesh mesh = makeTorus();
  return mesh;
}

const MeshDistanceField& field() {
  static const MeshDistanceField f(torus());
  return f;
}

// Points within 20 mm of the surface: surface samples pushed along a random direction.
std::vector<Vector3d> nearPoints() {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(0, 1), dist(0, 20);
  std::normal_distribution<double> g;
  const TriangleMesh& mesh = torus();
  std::vector<Vector3d> points;
  while (points.size() < 4096) {
    const auto t = static_cast<std::size_t>(u(rng) * static_cast<double>(mesh.triangleCount()));
    double s = u(rng), r = u(rng);
    if (s + r > 1) s = 1 - s, r = 1 - r;
    const Vector3d on = mesh.corner(t, 0) + s * (mesh.corner(t, 1) - mesh.corner(t, 0)) +
                        r * (mesh.corner(t, 2) - mesh.corner(t, 0));
    const Vector3d p = on + dist(rng) * Vector3d(g(rng), g(rng), g(rng)).normalized();
    if (evograsp::closestPointBruteForce(mesh, p).distance <= 20) points.push_back(p);
  }
  return points;
}

// Uniform in a 500 mm box around the object.
std::vector<Vector3d> farPoints() {
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-250, 250);
  std::vector<Vector3d> points(4096);
  for (auto& p : points) p = Vector3d(u(rng), u(rng), u(rng));
  return points;
}

template <typename Query>
void runQueries(benchmark::State& state, const std::vector<Vector3d>& points, Query query) {
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(query(points[i]));
    i = (i + 1) & (points.size() - 1);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}

void BM_FieldNear(benchmark::State& state) {
  static const auto points = nearPoints();
  const MeshDistanceField& f = field();
  runQueries(state, points, [&](const Vector3d& p) { return f.closest(p).distance; });
  state.counters["MB"] = static_cast<double>(f.memoryBytes()) / (1 << 20);
}
BENCHMARK(BM_FieldNear);

void BM_FieldFar(benchmark::State& state) {
  static const auto points = farPoints();
  const MeshDistanceField& f = field();
  runQueries(state, points, [&](const Vector3d& p) { return f.closest(p).distance; });
}
BENCHMARK(BM_FieldFar);

// The same far points answered by the tree alone (no outer grid) for comparison.
void BM_FieldFarNoCoarseGrid(benchmark::State& state) {
  static const auto points = farPoints();
  static const MeshDistanceField f(torus(), {2, 20, 8, 0});
  runQueries(state, points, [&](const Vector3d& p) { return f.closest(p).distance; });
}
BENCHMARK(BM_FieldFarNoCoarseGrid);

void BM_BruteForceNear(benchmark::State& state) {
  static const auto points = nearPoints();
  runQueries(state, points, [](const Vector3d& p) {
    return evograsp::closestPointBruteForce(torus(), p).distance;
  });
}
BENCHMARK(BM_BruteForceNear);

void BM_Build(benchmark::State& state) {
  const MeshDistanceField::Options options{static_cast<double>(state.range(0)) / 2, 20, 8, 700};
  std::size_t bytes = 0;
  for (auto _ : state) {
    const MeshDistanceField f(torus(), options);
    bytes = f.memoryBytes();
    benchmark::DoNotOptimize(bytes);
  }
  state.counters["MB"] = static_cast<double>(bytes) / (1 << 20);
}
// Fine cells of 2 mm (the default) and 1 mm.
BENCHMARK(BM_Build)->Arg(4)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(2);

}  // namespace

BENCHMARK_MAIN();
