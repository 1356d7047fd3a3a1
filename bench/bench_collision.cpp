// Exact mesh collision and distance for the planner's typical pair: a finger link against a
// drinking glass. The finger is a capsule of ~1000 triangles (radius 9 mm, 50 mm long), the glass
// a closed cylinder of ~3000 triangles (radius 35 mm, 120 mm tall), both at GraspIt!'s scale.
// The finger stands parallel to the glass axis beside its wall, so the bounding spheres always
// overlap and every case reaches the tree walk.

#include <benchmark/benchmark.h>

#include <Eigen/Geometry>
#include <cmath>

#include "core/collision/MeshCollision.h"
#include "core/collision/SphereCover.h"

namespace {

using evograsp::CollisionMesh;
using evograsp::TriangleMesh;

constexpr double kPi = 3.14159265358979323846;
constexpr double kCapsuleRadius = 9.0;
constexpr double kCapsuleLength = 50.0;  // of the cylindrical part, along z
constexpr double kGlassRadius = 35.0;
constexpr double kGlassHeight = 120.0;

// Rings of a surface of revolution around z, closed by a pole vertex at each end.
TriangleMesh revolve(const std::vector<Eigen::Vector2d>& profile /* (r, z), poles excluded */,
                     double z_bottom, double z_top, int segments) {
  TriangleMesh m;
  m.vertices.emplace_back(0.0, 0.0, z_bottom);
  for (const auto& rz : profile)
    for (int s = 0; s < segments; ++s) {
      const double a = 2.0 * kPi * s / segments;
      m.vertices.emplace_back(rz.x() * std::cos(a), rz.x() * std::sin(a), rz.y());
    }
  m.vertices.emplace_back(0.0, 0.0, z_top);
  const int rings = static_cast<int>(profile.size());
  const int top = static_cast<int>(m.vertices.size()) - 1;
  const auto at = [&](int ring, int s) { return 1 + ring * segments + (s % segments); };
  for (int s = 0; s < segments; ++s) m.triangles.emplace_back(0, at(0, s + 1), at(0, s));
  for (int r = 0; r + 1 < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      m.triangles.emplace_back(at(r, s), at(r, s + 1), at(r + 1, s + 1));
      m.triangles.emplace_back(at(r, s), at(r + 1, s + 1), at(r + 1, s));
    }
  for (int s = 0; s < segments; ++s)
    m.triangles.emplace_back(top, at(rings - 1, s), at(rings - 1, s + 1));
  return m;
}

TriangleMesh capsule() {
  std::vector<Eigen::Vector2d> profile;
  const int cap_rings = 7;
  for (int i = 1; i <= cap_rings; ++i) {
    const double a = 0.5 * kPi * i / cap_rings;
    profile.emplace_back(kCapsuleRadius * std::sin(a), -kCapsuleRadius * std::cos(a));
  }
  for (int i = 1; i <= 4; ++i) profile.emplace_back(kCapsuleRadius, kCapsuleLength * i / 4.0);
  for (int i = cap_rings - 1; i >= 1; --i) {
    const double a = 0.5 * kPi * i / cap_rings;
    profile.emplace_back(kCapsuleRadius * std::sin(a),
                         kCapsuleLength + kCapsuleRadius * std::cos(a));
  }
  return revolve(profile, -kCapsuleRadius, kCapsuleLength + kCapsuleRadius, 28);
}

TriangleMesh glass() {
  std::vector<Eigen::Vector2d> profile;
  const int wall_rings = 22;
  profile.emplace_back(0.5 * kGlassRadius, 0.0);  // bottom disc, one inner ring
  for (int i = 0; i <= wall_rings; ++i)
    profile.emplace_back(kGlassRadius, kGlassHeight * i / wall_rings);
  profile.emplace_back(0.5 * kGlassRadius, kGlassHeight);
  return revolve(profile, 0.0, kGlassHeight, 60);
}

struct Scene {
  CollisionMesh finger{capsule()};
  CollisionMesh cup{glass()};
  // Finger axis at height 35..85 mm, surface `gap` mm from the wall (negative: penetrating).
  // A vertex column of each mesh faces the other along x, so the mesh gap equals `gap`; the
  // exact value is printed as a counter.
  static Eigen::Isometry3d fingerPose(double gap) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.translation() = Eigen::Vector3d(kGlassRadius + kCapsuleRadius + gap, 0.0, 35.0);
    return X;
  }
};

void runCollide(benchmark::State& state, double gap) {
  const Scene s;
  const Eigen::Isometry3d X_finger = Scene::fingerPose(gap);
  evograsp::CollisionScratch scratch;
  bool hit = false;
  for (auto _ : state) {
    hit =
        evograsp::meshesCollide(s.finger, X_finger, s.cup, Eigen::Isometry3d::Identity(), scratch);
    benchmark::DoNotOptimize(hit);
  }
  state.counters["collides"] = hit ? 1.0 : 0.0;
  state.counters["mesh_gap_mm"] =
      evograsp::meshDistance(s.finger, X_finger, s.cup, Eigen::Isometry3d::Identity());
  state.counters["tris_finger"] = static_cast<double>(s.finger.triangleCount());
  state.counters["tris_glass"] = static_cast<double>(s.cup.triangleCount());
}

void BM_Collide_Separated5mm(benchmark::State& state) {
  runCollide(state, 5.0);
}
void BM_Collide_NearMiss0p1mm(benchmark::State& state) {
  runCollide(state, 0.1);
}
void BM_Collide_Graze0p2mm(benchmark::State& state) {
  runCollide(state, -0.2);
}
void BM_Collide_DeepHalfInside(benchmark::State& state) {
  runCollide(state, -kCapsuleRadius);
}
void BM_Collide_FarBoundingSpheres(benchmark::State& state) {
  runCollide(state, 200.0);
}

void BM_Distance_Separated5mm(benchmark::State& state) {
  const Scene s;
  const Eigen::Isometry3d X_finger = Scene::fingerPose(5.0);
  double d = 0.0;
  for (auto _ : state) {
    d = evograsp::meshDistance(s.finger, X_finger, s.cup, Eigen::Isometry3d::Identity());
    benchmark::DoNotOptimize(d);
  }
  state.counters["distance_mm"] = d;
}

void BM_Distance_Separated5mmWithPoints(benchmark::State& state) {
  const Scene s;
  const Eigen::Isometry3d X_finger = Scene::fingerPose(5.0);
  Eigen::Vector3d pa, pb;
  for (auto _ : state) {
    const double d =
        evograsp::meshDistance(s.finger, X_finger, s.cup, Eigen::Isometry3d::Identity(), &pa, &pb);
    benchmark::DoNotOptimize(d);
    benchmark::DoNotOptimize(pa);
  }
}

void BM_BuildCollisionMesh_Glass(benchmark::State& state) {
  const TriangleMesh m = glass();
  for (auto _ : state) {
    CollisionMesh c(m);
    benchmark::DoNotOptimize(c.boundRadius());
  }
}

void BM_CoverWithSpheres_Finger(benchmark::State& state) {
  const TriangleMesh m = capsule();
  std::size_t count = 0;
  for (auto _ : state) {
    const auto spheres = evograsp::coverWithSpheres(m, static_cast<double>(state.range(0)));
    count = spheres.size();
    benchmark::DoNotOptimize(count);
  }
  state.counters["spheres"] = static_cast<double>(count);
}

BENCHMARK(BM_Collide_Separated5mm);
BENCHMARK(BM_Collide_NearMiss0p1mm);
BENCHMARK(BM_Collide_Graze0p2mm);
BENCHMARK(BM_Collide_DeepHalfInside);
BENCHMARK(BM_Collide_FarBoundingSpheres);
BENCHMARK(BM_Distance_Separated5mm);
BENCHMARK(BM_Distance_Separated5mmWithPoints);
BENCHMARK(BM_BuildCollisionMesh_Glass)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CoverWithSpheres_Finger)->Arg(5)->Arg(10)->Arg(20)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
