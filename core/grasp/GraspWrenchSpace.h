#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "core/grasp/GraspContact.h"
#include "core/model/Wrench.h"

namespace evograsp {

// Ferrari–Canny quality of the L1 grasp wrench space (GraspIt!'s QualEpsilon / QualVolume).
struct GraspQuality {
  double epsilon = -1;  // distance from the origin to the nearest hull facet; −1 unless FC
  double volume = 0;    // hull volume in normalised wrench units, also when not FC
  bool force_closure = false;
  int wrench_count = 0;  // distinct wrench points that went into the hull
  int facet_count = 0;
  std::string note;  // why the result is degenerate or failed; empty on a normal hull
};

// Friction edges (e0, e1, 0, 0, 0, e5) of a point contact: k directions at equal angles,
// GraspIt!'s inscribed 8-gon for k = 8.
std::vector<Vector6d> pointContactEdges(int k = 8);

// The 20 soft-finger edges linearising the friction ellipsoid with eccentricities (1, 1, e_τ):
// latitudes 90°, 45°, 0°, −45°, −90° with 1, 5, 8, 5, 1 directions.
std::vector<Vector6d> softFingerEdges(double e_tau_mm);

// Appends the contact's wrenches (one per friction edge of its model) to out. The normal force
// is 1, torques are about cog_O and divided by max_radius, so forces and torques are comparable.
void contactWrenches(const GraspContact& contact, const Eigen::Vector3d& cog_O, double max_radius,
                     std::vector<Vector6d>& out);

// Same with explicit edges, for contacts that carry their own (GraspIt!'s virtual contacts).
void contactWrenches(const GraspContact& contact, const std::vector<Vector6d>& edges,
                     const Eigen::Vector3d& cog_O, double max_radius, std::vector<Vector6d>& out);

// Thesis eq. 4.1: the GA minimises −(100 ε + 30 ν) on final grasps.
double finalGraspEnergy(const GraspQuality& quality);

// What evaluate spends on grasps that are not force closure.
enum class VolumeMode {
  Always,            // run Qhull on every grasp: ε and ν exactly as GraspIt! computes them
  ForceClosureOnly,  // ν = 0 (no hull) when originOutside proves the grasp is not force closure
};

// True when every point of conv(wrenches) is farther than tolerance from the origin. Only a
// separating hyperplane found by Wolfe's minimum-norm-point method answers true, so true is a
// proof (up to the dot products' roundoff, which is added to tolerance); false means the origin
// is inside, within tolerance of the hull, or the input is empty or non-finite.
bool originOutside(const std::vector<Vector6d>& wrenches, double tolerance);

// The boundary tolerance evaluate uses for these wrenches: Qhull's distance roundoff plus the
// facet shift of its default joggle, as in the Qhull force-closure test.
double forceClosureTolerance(const std::vector<Vector6d>& wrenches);

// Builds the L1 GWS (convex hull of the union of all contact wrenches, origin not added) and
// measures it. Owns a Qhull context, so use one instance per thread; instances are move-only.
// Never prints and never lets a Qhull error escape: degenerate or failed hulls give ε = −1,
// ν = 0 and a note.
class GraspWrenchSpace {
 public:
  // Qhull options used by default (measured in bench_wrench_space).
  static const char* defaultQhullOptions();

  // qhull_options: Qhull flags without the leading "qhull ", e.g. "QJ" or "Qt"; "FA" is added
  // when missing since the volume is always needed.
  explicit GraspWrenchSpace(std::string qhull_options = defaultQhullOptions());
  ~GraspWrenchSpace();
  GraspWrenchSpace(GraspWrenchSpace&&) noexcept;
  GraspWrenchSpace& operator=(GraspWrenchSpace&&) noexcept;
  GraspWrenchSpace(const GraspWrenchSpace&) = delete;
  GraspWrenchSpace& operator=(const GraspWrenchSpace&) = delete;

  // With VolumeMode::ForceClosureOnly a grasp whose wrench hull provably misses the origin by
  // more than forceClosureTolerance gets ε = −1, ν = 0, facet_count = 0 and a note, without
  // Qhull; every other grasp gets exactly the Always result.
  GraspQuality evaluate(const std::vector<GraspContact>& contacts, const Eigen::Vector3d& cog_O,
                        double max_radius, VolumeMode mode = VolumeMode::Always);
  // The hull of an explicit wrench set (already normalised).
  GraspQuality evaluateWrenches(const std::vector<Vector6d>& wrenches,
                                VolumeMode mode = VolumeMode::Always);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace evograsp
