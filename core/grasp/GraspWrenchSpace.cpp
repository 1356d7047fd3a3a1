#include "core/grasp/GraspWrenchSpace.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <utility>

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

#include "core/grasp/MinNormPoint.h"

namespace evograsp {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Wrench points closer than this (normalised units, where a unit normal force has norm ≥ 1) are
// one point for the hull: duplicates only add Qhull work and coplanarity.
constexpr double kDuplicateDistance = 1e-10;
// Below this ratio of the smallest to the largest spread (singular value) the wrench set lies in a
// hyperplane: no 6-D hull exists, and Qhull would only fail or joggle it into a sliver.
constexpr double kFlatRatio = 1e-9;

void setDegenerate(GraspQuality& q, std::string why) {
  q.epsilon = -1;
  q.volume = 0;
  q.force_closure = false;
  q.facet_count = 0;
  q.note = std::move(why);
}

using WrenchColumns = Eigen::Map<const Eigen::Matrix<double, 6, Eigen::Dynamic>>;

WrenchColumns columns(const std::vector<Vector6d>& w) {
  static_assert(sizeof(Vector6d) == 6 * sizeof(double), "wrenches must be packed");
  return WrenchColumns(w.empty() ? nullptr : w.front().data(), 6,
                       static_cast<Eigen::Index>(w.size()));
}

// Qhull's roundoff model, evaluated before Qhull runs: the distance roundoff of a hyperplane
// test, ε·(d·min(√d·max|x|, Σ_k max|x_k|)·1.01 + max|x|), and the default 'QJ' joggle of
// qh_JOGGLEdefault times that. The hull path treats an origin within DISTround + 3√6·JOGGLEmax
// of a facet as on the boundary; this is the same quantity for the first joggle Qhull tries.
double qhullBoundaryTolerance(const WrenchColumns& w) {
  if (w.cols() == 0) return 0;
  const Vector6d max_abs = w.cwiseAbs().rowwise().maxCoeff();
  const double eps = std::numeric_limits<double>::epsilon();
  const double max_coord = max_abs.maxCoeff();
  const double dist_sum = std::min(std::sqrt(6.0) * max_coord, max_abs.sum());
  const double distround = eps * (6 * dist_sum * 1.01 + max_coord);
  const double joggle = std::max(distround, eps) * qh_JOGGLEdefault;
  return distround + 3.0 * std::sqrt(6.0) * joggle;
}

// Why a "true" here can never contradict the Qhull path's force closure, whatever joggle Qhull
// ends up using: a unit u with u·w_i > t > 0 for every wrench makes the support function
// h(−u) = max_i(−u·w_i) < −t. Joggling moves each point by at most √6·J, so the joggled hull has
// h'(−u) < √6·J − t, while the hull path reports force closure only if every facet offset is
// below −(DISTround + 3√6·J), i.e. h'(v) > 3√6·J for all unit v. Both cannot hold. The margin
// covers the roundoff of the certificate's own dot products (|x|·|w| terms, 6 products each).
bool outsideBy(const WrenchColumns& w, double tolerance) {
  if (w.cols() == 0 || !(tolerance >= 0)) return false;
  const double scale = w.colwise().norm().maxCoeff();
  const double margin = 16 * std::numeric_limits<double>::epsilon() * scale;
  MinNormOptions options;
  options.stop_when_separated_by = tolerance + margin;
  const MinNormResult<6> r = minNormPoint<6>(w, options);
  return r.lower_bound > tolerance + margin;
}

}  // namespace

bool originOutside(const std::vector<Vector6d>& wrenches, double tolerance) {
  return outsideBy(columns(wrenches), tolerance);
}

double forceClosureTolerance(const std::vector<Vector6d>& wrenches) {
  return qhullBoundaryTolerance(columns(wrenches));
}

std::vector<Vector6d> pointContactEdges(int k) {
  std::vector<Vector6d> edges;
  if (k <= 0) return edges;
  edges.reserve(static_cast<size_t>(k));
  for (int i = 0; i < k; ++i) {
    const double theta = 2.0 * kPi * i / k;
    Vector6d e = Vector6d::Zero();
    e[0] = std::cos(theta);
    e[1] = std::sin(theta);
    edges.push_back(e);
  }
  return edges;
}

std::vector<Vector6d> softFingerEdges(double e_tau_mm) {
  // Latitude φ (degrees) and the number of equally spaced directions on it.
  static constexpr std::pair<double, int> kRings[] = {{90, 1}, {45, 5}, {0, 8}, {-45, 5}, {-90, 1}};
  std::vector<Vector6d> edges;
  edges.reserve(20);
  for (const auto& [phi_deg, count] : kRings) {
    const double phi = phi_deg * kPi / 180.0;
    // Exact zeros at the poles keep the two torsion-only edges free of cos(90°) noise.
    const double c = std::abs(phi_deg) == 90 ? 0.0 : std::cos(phi);
    const double s = std::sin(phi);
    const double scale = 1.0 / std::sqrt(c * c + s * s / (e_tau_mm * e_tau_mm));
    for (int i = 0; i < count; ++i) {
      const double theta = 2.0 * kPi * i / count;
      Vector6d e = Vector6d::Zero();
      e[0] = std::cos(theta) * c * scale;
      e[1] = std::sin(theta) * c * scale;
      e[5] = s * scale;
      edges.push_back(e);
    }
  }
  return edges;
}

void contactWrenches(const GraspContact& contact, const std::vector<Vector6d>& edges,
                     const Eigen::Vector3d& cog_O, double max_radius, std::vector<Vector6d>& out) {
  const Eigen::Vector3d n = contact.normal_O;
  Eigen::Vector3d tx = n.cross(Eigen::Vector3d::UnitX());
  if (tx.squaredNorm() < 1e-20) tx = n.cross(Eigen::Vector3d::UnitZ());
  tx.normalize();
  const Eigen::Vector3d ty = n.cross(tx);
  const Eigen::Vector3d r = contact.point_O - cog_O;
  const double inv_rho = 1.0 / max_radius;

  // Every edge wrench is an affine combination of four fixed wrenches, so the cross products
  // are done once per contact rather than once per edge.
  Vector6d w_n, w_x, w_y, w_t;
  w_n << n, r.cross(n) * inv_rho;
  w_x << tx, r.cross(tx) * inv_rho;
  w_y << ty, r.cross(ty) * inv_rho;
  w_t << Eigen::Vector3d::Zero(), n * inv_rho;
  const double mu = contact.mu;
  for (const Vector6d& e : edges) out.push_back(w_n + mu * (e[0] * w_x + e[1] * w_y + e[5] * w_t));
}

void contactWrenches(const GraspContact& contact, const Eigen::Vector3d& cog_O, double max_radius,
                     std::vector<Vector6d>& out) {
  if (contact.model == ContactModel::SoftFinger)
    contactWrenches(contact, softFingerEdges(contact.torsion_mm), cog_O, max_radius, out);
  else
    contactWrenches(contact, pointContactEdges(8), cog_O, max_radius, out);
}

double finalGraspEnergy(const GraspQuality& quality) {
  return -(100.0 * quality.epsilon + 30.0 * quality.volume);
}

// ------------------------------------------------------------------------------------------------

struct GraspWrenchSpace::Impl {
  qhT qh_context;
  FILE* sink = nullptr;  // Qhull's error and warning stream; we report through notes instead
  std::vector<char> command;
  std::vector<Vector6d> wrenches;
  std::vector<double> coords;
  std::vector<Vector6d> point_edges = pointContactEdges(8);
  std::vector<Vector6d> soft_edges;
  double soft_edges_tau = std::numeric_limits<double>::quiet_NaN();

  explicit Impl(const std::string& options) {
    std::string cmd = "qhull " + options;
    // Volume needs Qhull's area pass; "Pp" keeps precision warnings out of the (discarded) log.
    if (cmd.find("FA") == std::string::npos) cmd += " FA";
    if (cmd.find("Pp") == std::string::npos) cmd += " Pp";
    command.assign(cmd.begin(), cmd.end());
    command.push_back('\0');
    sink = std::fopen("/dev/null", "w");
    qh_zero(&qh_context, sink);
  }
  ~Impl() {
    if (sink) std::fclose(sink);
  }
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;

  const std::vector<Vector6d>& softEdges(double tau) {
    if (!(tau == soft_edges_tau)) {
      soft_edges = softFingerEdges(tau);
      soft_edges_tau = tau;
    }
    return soft_edges;
  }

  GraspQuality hull(const std::vector<Vector6d>& input, VolumeMode mode);
};

GraspQuality GraspWrenchSpace::Impl::hull(const std::vector<Vector6d>& input, VolumeMode mode) {
  GraspQuality q;
  // Distinct points only, packed row-wise for Qhull.
  coords.clear();
  coords.reserve(input.size() * 6);
  int n = 0;
  for (const Vector6d& w : input) {
    if (!w.allFinite()) {
      setDegenerate(q, "non-finite wrench");
      return q;
    }
    bool duplicate = false;
    for (int j = 0; j < n && !duplicate; ++j)
      duplicate = (Eigen::Map<const Vector6d>(&coords[6 * j]) - w).squaredNorm() <
                  kDuplicateDistance * kDuplicateDistance;
    if (duplicate) continue;
    coords.insert(coords.end(), w.data(), w.data() + 6);
    ++n;
  }
  q.wrench_count = n;
  if (n == 0) {
    setDegenerate(q, "no wrenches");
    return q;
  }
  if (n < 7) {
    setDegenerate(q, "fewer than 7 distinct wrenches: no 6-D hull");
    return q;
  }

  const Eigen::Map<const Eigen::Matrix<double, 6, Eigen::Dynamic>> pts(coords.data(), 6, n);
  const Vector6d mean = pts.rowwise().mean();
  const Eigen::Matrix<double, 6, Eigen::Dynamic> centred = pts.colwise() - mean;
  const Eigen::Matrix<double, 6, 6> scatter = centred * centred.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> eig(scatter,
                                                                       Eigen::EigenvaluesOnly);
  const Vector6d ev = eig.eigenvalues();  // ascending
  if (!(ev[0] > kFlatRatio * kFlatRatio * ev[5])) {
    setDegenerate(q, "wrenches span fewer than 6 dimensions (all in one hyperplane)");
    return q;
  }

  // After the degeneracy checks, so both modes report flat sets the same way; on the
  // deduplicated points, so the proof is about exactly the set Qhull would see.
  if (mode == VolumeMode::ForceClosureOnly && outsideBy(pts, qhullBoundaryTolerance(pts))) {
    setDegenerate(q, "not force closure (origin outside the wrench hull); volume not computed");
    return q;
  }

  qhT* qh = &qh_context;
  qh_zero(qh, sink);
  const int exitcode = qh_new_qhull(qh, 6, n, coords.data(), False, command.data(), nullptr, sink);
  if (exitcode != 0) {
    setDegenerate(q, "qhull failed with exit code " + std::to_string(exitcode));
  } else {
    double min_distance = std::numeric_limits<double>::infinity();
    double max_offset = -std::numeric_limits<double>::infinity();
    int facets = 0;
    facetT* facet;
    FORALLfacets {
      ++facets;
      max_offset = std::max(max_offset, facet->offset);
      min_distance = std::min(min_distance, -facet->offset);
    }
    q.facet_count = facets;
    q.volume = qh->hasAreaVolume ? qh->totvol : 0.0;
    // An origin within roundoff (plus the joggle, which moves every facet by up to √6·JOGGLEmax)
    // of a facet is on the boundary, not strictly inside: such grasps are not force closure.
    double tolerance = qh->DISTround;
    if (qh->JOGGLEmax < REALmax / 2) tolerance += 3.0 * std::sqrt(6.0) * qh->JOGGLEmax;
    if (facets > 0 && max_offset < -tolerance) {
      q.force_closure = true;
      q.epsilon = min_distance;
    } else {
      q.epsilon = -1;
      if (facets == 0) q.note = "qhull returned no facets";
    }
  }
  qh_freeqhull(qh, !qh_ALL);
  int curlong = 0, totlong = 0;
  qh_memfreeshort(qh, &curlong, &totlong);
  return q;
}

const char* GraspWrenchSpace::defaultQhullOptions() {
  return "QJ";
}

GraspWrenchSpace::GraspWrenchSpace(std::string qhull_options)
    : impl_(std::make_unique<Impl>(qhull_options)) {}
GraspWrenchSpace::~GraspWrenchSpace() = default;
GraspWrenchSpace::GraspWrenchSpace(GraspWrenchSpace&&) noexcept = default;
GraspWrenchSpace& GraspWrenchSpace::operator=(GraspWrenchSpace&&) noexcept = default;

GraspQuality GraspWrenchSpace::evaluate(const std::vector<GraspContact>& contacts,
                                        const Eigen::Vector3d& cog_O, double max_radius,
                                        VolumeMode mode) {
  GraspQuality q;
  if (!impl_) {
    setDegenerate(q, "moved-from GraspWrenchSpace");
    return q;
  }
  if (contacts.empty()) {
    setDegenerate(q, "no contacts");
    return q;
  }
  if (!(max_radius > 0) || !std::isfinite(max_radius)) {
    setDegenerate(q, "max_radius must be positive");
    return q;
  }
  auto& w = impl_->wrenches;
  w.clear();
  for (const GraspContact& c : contacts) {
    const auto& edges =
        c.model == ContactModel::SoftFinger ? impl_->softEdges(c.torsion_mm) : impl_->point_edges;
    contactWrenches(c, edges, cog_O, max_radius, w);
  }
  return impl_->hull(w, mode);
}

GraspQuality GraspWrenchSpace::evaluateWrenches(const std::vector<Vector6d>& wrenches,
                                                VolumeMode mode) {
  if (!impl_) {
    GraspQuality q;
    setDegenerate(q, "moved-from GraspWrenchSpace");
    return q;
  }
  return impl_->hull(wrenches, mode);
}

}  // namespace evograsp
