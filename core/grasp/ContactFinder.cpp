#include "core/grasp/ContactFinder.h"

#include <algorithm>
#include <cmath>

#include "core/geometry/ClosestPoint.h"

namespace evograsp {

namespace {

// Closest points of segments [p1, q1] and [p2, q2] (the clamped parametric solution).
double closestPointsSegments(const Eigen::Vector3d& p1, const Eigen::Vector3d& q1,
                             const Eigen::Vector3d& p2, const Eigen::Vector3d& q2,
                             Eigen::Vector3d& c1, Eigen::Vector3d& c2) {
  const Eigen::Vector3d d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  constexpr double kTiny = 1e-18;
  double s = 0, t = 0;
  if (a <= kTiny && e <= kTiny) {
    s = t = 0;
  } else if (a <= kTiny) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e <= kTiny) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2), denom = a * e - b * b;
      s = denom > kTiny ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0) {
        t = 0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1) {
        t = 1;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  c1 = p1 + d1 * s;
  c2 = p2 + d2 * t;
  return (c1 - c2).norm();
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

// Andrew's monotone chain on 2-D points; returns indices of the hull corners.
std::vector<std::size_t> hull2d(const std::vector<Eigen::Vector2d>& p) {
  std::vector<std::size_t> idx(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) idx[i] = i;
  std::sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) {
    return p[a].x() < p[b].x() || (p[a].x() == p[b].x() && p[a].y() < p[b].y());
  });
  const auto cross = [&](std::size_t o, std::size_t a, std::size_t b) {
    return (p[a] - p[o]).x() * (p[b] - p[o]).y() - (p[a] - p[o]).y() * (p[b] - p[o]).x();
  };
  std::vector<std::size_t> h(2 * idx.size());
  std::size_t k = 0;
  for (std::size_t i : idx) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], i) <= 1e-12) --k;
    h[k++] = i;
  }
  for (std::size_t j = idx.size() - 1, t = k + 1; j-- > 0;) {
    const std::size_t i = idx[j];
    while (k >= t && cross(h[k - 2], h[k - 1], i) <= 1e-12) --k;
    h[k++] = i;
  }
  h.resize(k > 1 ? k - 1 : k);
  return h;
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

bool objectMeshInverted(const ObjectModel& object) {
  return signedVolume(object.mesh) < 0;
}

std::vector<GraspContact> findContacts(const GraspProblem& problem, const Eigen::Isometry3d& X_OH,
                                       const std::vector<Eigen::Isometry3d>& X_HL,
                                       const ContactFinderOptions& options,
                                       const FrictionTable& friction) {
  const HandModel& hand = problem.hand();
  const HandCollisionModel& col = problem.collision();
  const TriangleBins& bins = col.objectBins();
  const MeshDistanceField& field = problem.distanceField();
  const double orientation = objectMeshInverted(problem.object()) ? -1.0 : 1.0;
  const double thr = options.threshold_mm;
  std::vector<GraspContact> contacts;
  std::vector<Candidate> candidates;

  for (int l = 0; l < hand.linkCount(); ++l) {
    if (!col.linkCollides(l)) continue;
    const Eigen::Isometry3d X_OL = X_OH * X_HL[static_cast<std::size_t>(l)];
    if (col.linkDistanceLowerBound(l, X_OL, field) > thr) continue;
    candidates.clear();
    col.linkTree(l).forEachTriangleNear(
        X_OL, field, thr,
        [&](const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& p2) {
          const Eigen::Vector3d lo = p0.cwiseMin(p1).cwiseMin(p2).array() - thr;
          const Eigen::Vector3d hi = p0.cwiseMax(p1).cwiseMax(p2).array() + thr;
          bins.forEachNear(lo, hi, [&](int o) {
            Eigen::Vector3d on_link, on_object;
            const double d =
                closestPointsTriangles(p0, p1, p2, bins.corner(o, 0), bins.corner(o, 1),
                                       bins.corner(o, 2), on_link, on_object);
            if (d > thr) return true;
            Eigen::Vector3d outward = orientation * faceNormal(bins, o);
            // The joining line is GraspIt!'s normal; it is only meaningful when the points differ.
            if (d > 1e-6) {
              const Eigen::Vector3d line = (on_link - on_object) / d;
              outward = line.dot(outward) >= 0 ? line : Eigen::Vector3d(-line);
            }
            candidates.push_back({on_link, on_object, outward, d});
            return true;
          });
        });
    if (candidates.empty()) continue;

    // One contact per 3 mm region of both bodies: the closest candidate stands for it.
    std::sort(candidates.begin(), candidates.end(),
              [](const Candidate& a, const Candidate& b) { return a.distance < b.distance; });
    std::vector<Candidate> kept;
    for (const Candidate& c : candidates) {
      const bool duplicate = std::any_of(kept.begin(), kept.end(), [&](const Candidate& k) {
        return (k.on_object - c.on_object).norm() < options.duplicate_mm &&
               (k.on_link - c.on_link).norm() < options.duplicate_mm;
      });
      if (!duplicate) kept.push_back(c);
    }

    // A flat patch (shared normal) is represented by the corners of its outline.
    std::vector<bool> used(kept.size(), false);
    const Link& link = hand.links[static_cast<std::size_t>(l)];
    const double mu = friction.staticFriction(link.material.name, problem.object().material.name);
    const bool soft =
        options.soft_fingers && (link.material.elastic() || problem.object().material.elastic());
    for (std::size_t i = 0; i < kept.size(); ++i) {
      if (used[i]) continue;
      std::vector<std::size_t> group;
      for (std::size_t j = i; j < kept.size(); ++j)
        if (!used[j] && kept[j].outward.dot(kept[i].outward) > options.same_normal_dot) {
          group.push_back(j);
          used[j] = true;
        }
      std::vector<std::size_t> corners = group;
      if (group.size() > 2) {
        const Eigen::Vector3d n = kept[i].outward;
        const Eigen::Vector3d u = n.unitOrthogonal(), v = n.cross(u);
        std::vector<Eigen::Vector2d> flat;
        for (std::size_t g : group)
          flat.emplace_back(kept[g].on_object.dot(u), kept[g].on_object.dot(v));
        corners.clear();
        for (std::size_t h : hull2d(flat)) corners.push_back(group[h]);
      }
      for (std::size_t g : corners) {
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
