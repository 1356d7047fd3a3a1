#include "core/grasp/ContactFinder.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "core/geometry/ClosestPoint.h"

namespace evograsp {

namespace {

// Closest points of segments [p1, q1] and [p2, q2] and their distance.
double closestPointsSegments(const Eigen::Vector3d& p1, const Eigen::Vector3d& q1,
                             const Eigen::Vector3d& p2, const Eigen::Vector3d& q2,
                             Eigen::Vector3d& c1, Eigen::Vector3d& c2) {
  return std::sqrt(closestPointsOnSegments(p1, q1, p2, q2, c1, c2, 1e-18));
}

struct Candidate {
  Eigen::Vector3d on_link, on_object, outward;
  double distance;
};

Eigen::Vector3d faceNormal(const TriangleBins& bins, int o) {
  const Eigen::Vector3d n =
      (bins.corner(o, 1) - bins.corner(o, 0)).cross(bins.corner(o, 2) - bins.corner(o, 0));
  const double len = n.norm();
  return len > 0 ? Eigen::Vector3d(n / len) : Eigen::Vector3d::UnitZ();
}

// Andrew's monotone chain on 2-D points; leaves the indices of the hull corners in `h` (`idx`
// is working space). A point within `tolerance` of the line through the two corners before it
// does not turn the outline and is dropped.
void hull2d(const std::vector<Eigen::Vector2d>& p, double tolerance, std::vector<std::size_t>& idx,
            std::vector<std::size_t>& h) {
  idx.resize(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) idx[i] = i;
  std::sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) {
    return p[a].x() < p[b].x() || (p[a].x() == p[b].x() && p[a].y() < p[b].y());
  });
  // Counter-clockwise turn o → a → b by more than the tolerance (cross / |ob| is the distance
  // of a from the line o–b).
  const auto turns = [&](std::size_t o, std::size_t a, std::size_t b) {
    const Eigen::Vector2d oa = p[a] - p[o], ob = p[b] - p[o];
    const double cross = oa.x() * ob.y() - oa.y() * ob.x();
    return cross > std::max(1e-12, tolerance * ob.norm());
  };
  h.resize(2 * idx.size());
  std::size_t k = 0;
  for (std::size_t i : idx) {
    while (k >= 2 && !turns(h[k - 2], h[k - 1], i)) --k;
    h[k++] = i;
  }
  for (std::size_t j = idx.size() - 1, t = k + 1; j-- > 0;) {
    const std::size_t i = idx[j];
    while (k >= t && !turns(h[k - 2], h[k - 1], i)) --k;
    h[k++] = i;
  }
  h.resize(k > 1 ? k - 1 : k);
}

// True when the plane through a0 with normal n (any length) has all of b0, b1, b2 farther than
// `gap` on one side: then no point of triangle b is within `gap` of the plane, let alone of a
// triangle in it. The slack keeps rounding from rejecting a pair the exact test would keep.
bool planeSeparates(const Eigen::Vector3d& n, const Eigen::Vector3d& a0, const Eigen::Vector3d& b0,
                    const Eigen::Vector3d& b1, const Eigen::Vector3d& b2, double gap) {
  const double reach = gap * n.norm() + 1e-9 * (1.0 + n.norm());
  const double s0 = n.dot(b0 - a0), s1 = n.dot(b1 - a0), s2 = n.dot(b2 - a0);
  return (s0 > reach && s1 > reach && s2 > reach) || (s0 < -reach && s1 < -reach && s2 < -reach);
}

// Per-thread working space: findContacts runs once per final-grasp evaluation, and building
// these per call made allocation a visible part of its cost.
struct ContactBuffers {
  std::vector<Candidate> candidates, kept;
  std::vector<char> used;
  std::vector<std::size_t> group, corners, order, hull;
  std::vector<Eigen::Vector2d> flat;
  // Per object triangle, the link triangle (counted across calls) that last tested it and the
  // candidate that test gave (-1: none), so that a triangle the bins list in several cells is
  // tested once. Its repeats are still listed: they decide which of equally close candidates
  // the sort puts first (an edge shared by two faces gives two normals), as they always did.
  struct Tested {
    std::uint32_t epoch = 0;
    std::int32_t candidate = -1;
  };
  std::vector<Tested> tested;
  std::uint32_t epoch = 0;
};

ContactBuffers& contactBuffers() {
  thread_local ContactBuffers buffers;
  return buffers;
}

}  // namespace

double closestPointsTriangles(const Eigen::Vector3d& a0, const Eigen::Vector3d& a1,
                              const Eigen::Vector3d& a2, const Eigen::Vector3d& b0,
                              const Eigen::Vector3d& b1, const Eigen::Vector3d& b2,
                              Eigen::Vector3d& on_a, Eigen::Vector3d& on_b) {
  const Eigen::Vector3d A[3] = {a0, a1, a2}, B[3] = {b0, b1, b2};
  double best = std::numeric_limits<double>::infinity();
  const auto consider = [&](const Eigen::Vector3d& pa, const Eigen::Vector3d& pb) {
    const double d = (pa - pb).norm();
    if (d < best) {
      best = d;
      on_a = pa;
      on_b = pb;
    }
  };
  for (int i = 0; i < 3; ++i) {
    consider(A[i], closestPointOnTriangle(A[i], b0, b1, b2));
    consider(closestPointOnTriangle(B[i], a0, a1, a2), B[i]);
  }
  Eigen::Vector3d c1, c2;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      closestPointsSegments(A[i], A[(i + 1) % 3], B[j], B[(j + 1) % 3], c1, c2);
      consider(c1, c2);
    }
  return best;
}

std::vector<GraspContact> findContacts(const GraspProblem& problem, const Eigen::Isometry3d& X_OH,
                                       const std::vector<Eigen::Isometry3d>& X_HL,
                                       const ContactFinderOptions& options,
                                       const FrictionTable& friction) {
  const HandModel& hand = problem.hand();
  const HandCollisionModel& col = problem.collision();
  const TriangleBins& bins = col.objectBins();
  const MeshDistanceField& field = problem.distanceField();
  const double orientation = problem.objectInverted() ? -1.0 : 1.0;
  const double thr = options.threshold_mm;
  std::vector<GraspContact> contacts;
  ContactBuffers& b = contactBuffers();
  std::vector<Candidate>& candidates = b.candidates;
  std::vector<Candidate>& kept = b.kept;
  if (b.tested.size() < bins.triangleCount()) b.tested.assign(bins.triangleCount(), {});

  for (int l = 0; l < hand.linkCount(); ++l) {
    if (!col.linkCollides(l)) continue;
    const Eigen::Isometry3d X_OL = X_OH * X_HL[static_cast<std::size_t>(l)];
    // No separate distance-bound cull first: the walk below prunes a far link at its root, and
    // for a near one the bound would only repeat the walk's own descent.
    candidates.clear();
    col.linkTree(l).forEachTriangleNear(
        X_OL, field, thr,
        [&](const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& p2) {
          const Eigen::Vector3d lo = p0.cwiseMin(p1).cwiseMin(p2).array() - thr;
          const Eigen::Vector3d hi = p0.cwiseMax(p1).cwiseMax(p2).array() + thr;
          const Eigen::Vector3d link_normal = (p1 - p0).cross(p2 - p0);
          if (++b.epoch == 0) {  // wrapped: forget every stamp
            std::fill(b.tested.begin(), b.tested.end(), ContactBuffers::Tested{});
            b.epoch = 1;
          }
          bins.forEachNear(lo, hi, [&](int o) {
            ContactBuffers::Tested& stamp = b.tested[static_cast<std::size_t>(o)];
            if (stamp.epoch == b.epoch) {
              if (stamp.candidate >= 0) {
                const Candidate repeat = candidates[static_cast<std::size_t>(stamp.candidate)];
                candidates.push_back(repeat);
              }
              return true;
            }
            stamp = {b.epoch, -1};
            const Eigen::Vector3d& q0 = bins.corner(o, 0);
            const Eigen::Vector3d& q1 = bins.corner(o, 1);
            const Eigen::Vector3d& q2 = bins.corner(o, 2);
            // Cheap proofs that the pair is farther apart than the threshold: most pairs the
            // bins list are, and the exact closest points cost some twenty times more. Each
            // test only rejects what the exact one would, so the contacts are the same.
            constexpr double kSlack = 1e-9;
            if ((q0.cwiseMin(q1).cwiseMin(q2).array() > hi.array() + kSlack).any() ||
                (q0.cwiseMax(q1).cwiseMax(q2).array() < lo.array() - kSlack).any())
              return true;
            if (planeSeparates((q1 - q0).cross(q2 - q0), q0, p0, p1, p2, thr) ||
                planeSeparates(link_normal, p0, q0, q1, q2, thr))
              return true;
            Eigen::Vector3d on_link, on_object;
            const double d = closestPointsTriangles(p0, p1, p2, q0, q1, q2, on_link, on_object);
            if (d > thr) return true;
            Eigen::Vector3d outward = orientation * faceNormal(bins, o);
            // The joining line is GraspIt!'s normal; it is only meaningful when the points differ.
            if (d > 1e-6) {
              const Eigen::Vector3d line = (on_link - on_object) / d;
              outward = line.dot(outward) >= 0 ? line : Eigen::Vector3d(-line);
            }
            stamp.candidate = static_cast<std::int32_t>(candidates.size());
            candidates.push_back({on_link, on_object, outward, d});
            return true;
          });
        });
    if (candidates.empty()) continue;

    // GraspIt!'s duplicate rule read literally: of two candidates within 3 mm of each other on
    // both bodies, the farther goes, whether or not the closer one survives itself. So only
    // local minima of the gap remain, one per contact region however far the region extends.
    // Between equal gaps (a flat patch) the first kept one decides, so the patch stays sampled.
    std::sort(candidates.begin(), candidates.end(),
              [](const Candidate& a, const Candidate& c) { return a.distance < c.distance; });
    kept.clear();
    const auto near = [&](const Candidate& e, const Candidate& c) {
      return (e.on_object - c.on_object).norm() < options.duplicate_mm &&
             (e.on_link - c.on_link).norm() < options.duplicate_mm;
    };
    for (std::size_t i = 0; i < candidates.size(); ++i) {
      const Candidate& c = candidates[i];
      // The few kept ones settle most candidates; only then the closer dropped ones are scanned.
      bool duplicate =
          std::any_of(kept.begin(), kept.end(), [&](const Candidate& e) { return near(e, c); });
      for (std::size_t k = 0; k < i && !duplicate; ++k) {
        const Candidate& e = candidates[k];
        if (!(e.distance < c.distance - options.equal_gap_mm)) break;  // sorted: none further
        duplicate = near(e, c);
      }
      if (!duplicate) kept.push_back(c);
    }

    // A flat patch (shared normal) is represented by the corners of its outline.
    b.used.assign(kept.size(), false);
    const Link& link = hand.links[static_cast<std::size_t>(l)];
    const double mu = friction.staticFriction(link.material.name, problem.object().material.name);
    const bool soft =
        options.soft_fingers && (link.material.elastic() || problem.object().material.elastic());
    for (std::size_t i = 0; i < kept.size(); ++i) {
      if (b.used[i]) continue;
      b.group.clear();
      for (std::size_t j = i; j < kept.size(); ++j)
        if (!b.used[j] && kept[j].outward.dot(kept[i].outward) > options.same_normal_dot) {
          b.group.push_back(j);
          b.used[j] = true;
        }
      b.corners.assign(b.group.begin(), b.group.end());
      if (b.group.size() > 2) {
        const Eigen::Vector3d n = kept[i].outward;
        const Eigen::Vector3d u = n.unitOrthogonal(), v = n.cross(u);
        b.flat.clear();
        for (std::size_t g : b.group)
          b.flat.emplace_back(kept[g].on_object.dot(u), kept[g].on_object.dot(v));
        hull2d(b.flat, options.outline_tolerance_mm, b.order, b.hull);
        b.corners.clear();
        for (std::size_t h : b.hull) b.corners.push_back(b.group[h]);
      }
      for (std::size_t g : b.corners) {
        GraspContact c;
        c.point_O = kept[g].on_object;
        c.normal_O = -kept[g].outward;
        c.mu = mu;
        c.model = soft ? ContactModel::SoftFinger : ContactModel::PointWithFriction;
        c.link = l;
        contacts.push_back(c);
      }
    }
  }
  return contacts;
}

}  // namespace evograsp
