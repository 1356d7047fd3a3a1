#include "core/grasp/GraspExecution.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace evograsp {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// Hand links against the object only (the hand is rigid while it approaches).
bool objectClear(const GraspProblem& p, const Eigen::Isometry3d& X_OH,
                 const std::vector<Eigen::Isometry3d>& X_HL, EvaluationScratch& s) {
  const HandCollisionModel& col = p.collision();
  for (int l = 0; l < p.hand().linkCount(); ++l)
    if (col.linkHitsObject(l, X_OH * X_HL[static_cast<std::size_t>(l)], &p.distanceField(),
                           s.collision))
      return false;
  return true;
}

double handDistanceLowerBound(const GraspProblem& p, const Eigen::Isometry3d& X_OH,
                              const std::vector<Eigen::Isometry3d>& X_HL) {
  double d = kInfinity;
  for (int l = 0; l < p.hand().linkCount(); ++l)
    if (p.collision().linkCollides(l))
      d = std::min(d, p.collision().linkDistanceLowerBound(
                          l, X_OH * X_HL[static_cast<std::size_t>(l)], p.distanceField()));
  return d;
}

// The thesis's approach: straight along the approach direction until first contact, bisected
// to within `gap_mm`; back to the start when nothing is met within the distance.
void approach(const GraspProblem& p, const GraspExecutionOptions& o, ExecutedGrasp& g,
              EvaluationScratch& s) {
  const Eigen::Vector3d dir = g.X_OH.linear() * p.hand().approachDirection();
  const Eigen::Isometry3d start = g.X_OH;
  const auto placed = [&](double t) {
    Eigen::Isometry3d X = start;
    X.translation() += dir * t;
    return X;
  };
  const auto& X_HL = s.hand.X_HL;
  double t = 0.0;
  while (t < o.approach_distance_mm) {
    const double bound = handDistanceLowerBound(p, placed(t), X_HL);
    if (bound > o.exact_step_mm) {
      // Translating by less than the distance bound cannot reach the surface.
      t = std::min(o.approach_distance_mm, t + bound - 0.5 * o.gap_mm);
      continue;
    }
    const double next = std::min(o.approach_distance_mm, t + o.exact_step_mm);
    if (objectClear(p, placed(next), X_HL, s)) {
      t = next;
      continue;
    }
    double lo = t, hi = next;
    while (hi - lo > o.gap_mm) {
      const double mid = 0.5 * (lo + hi);
      (objectClear(p, placed(mid), X_HL, s) ? lo : hi) = mid;
    }
    g.approach_made_contact = true;
    g.approach_mm = lo;
    g.X_OH = placed(lo);
    return;
  }
  g.approach_mm = 0.0;  // no contact within reach: the thesis moves the hand back
  g.X_OH = start;
}

// Frames before each joint (their z axes are the joint axes), in the hand frame.
void jointFrames(const HandModel& hand, const Eigen::VectorXd& q,
                 std::vector<Eigen::Isometry3d>& before) {
  before.resize(static_cast<std::size_t>(hand.jointCount()));
  for (const Chain& chain : hand.chains) {
    Eigen::Isometry3d X = chain.X_HB;
    for (int j = chain.first_joint; j < chain.first_joint + chain.joint_count; ++j) {
      before[static_cast<std::size_t>(j)] = X;
      X = X * jointTransform(hand.joints[static_cast<std::size_t>(j)], q[j]);
    }
  }
}

class Closer {
 public:
  Closer(const GraspProblem& p, const GraspExecutionOptions& o, ExecutedGrasp& g,
         EvaluationScratch& s)
      : p_(p), hand_(p.hand()), o_(o), g_(g), s_(s) {
    const int dofs = hand_.dofCount();
    velocity_.resize(static_cast<std::size_t>(dofs));
    target_.resize(static_cast<std::size_t>(dofs));
    for (int d = 0; d < dofs; ++d) {
      const Dof& dof = hand_.dofs[static_cast<std::size_t>(d)];
      velocity_[static_cast<std::size_t>(d)] = dof.default_velocity * o.speed_factor * 0.01;
      target_[static_cast<std::size_t>(d)] =
          velocity_[static_cast<std::size_t>(d)] >= 0 ? dof.max : dof.min;
    }
    stopped_.assign(static_cast<std::size_t>(hand_.jointCount()), false);
    link_stopped_.assign(static_cast<std::size_t>(hand_.linkCount()), false);
  }

  void run() {
    Eigen::VectorXd& q = s_.hand.joint_values;
    Eigen::VectorXd& x = s_.hand.dof_values;
    double time = 0.0;
    while (time < o_.max_iterations) {
      rates();
      if (!anyMoving()) break;
      const double to_target = timeToTarget(x);
      const double speed = maxPointSpeed(q);
      double safe = kInfinity;
      for (int l = 0; l < hand_.linkCount(); ++l) {
        if (link_speed_[static_cast<std::size_t>(l)] <= 0 || !p_.collision().linkCollides(l))
          continue;
        const double bound = p_.collision().linkDistanceLowerBound(
            l, g_.X_OH * s_.hand.X_HL[static_cast<std::size_t>(l)], p_.distanceField());
        safe = std::min(safe, (bound - 0.5 * o_.gap_mm) / link_speed_[static_cast<std::size_t>(l)]);
      }
      const bool certified = safe * speed > o_.exact_step_mm;  // object cannot be reached
      double step = certified ? safe : o_.exact_step_mm / std::max(speed, 1e-12);
      step = std::min({step, o_.max_step_iterations, to_target, o_.max_iterations - time});
      if (step <= 0) break;
      const Eigen::VectorXd q0 = q, x0 = x;
      advance(q0, x0, step);
      if (clear(!certified)) {
        time += step;
        continue;
      }
      // Something is hit within this step: bisect to the last clear configuration, then stop
      // the links that touch at the first blocked one.
      double lo = 0.0, hi = step;
      while ((hi - lo) * speed > o_.gap_mm) {
        const double mid = 0.5 * (lo + hi);
        advance(q0, x0, mid);
        (clear(true) ? lo : hi) = mid;
      }
      advance(q0, x0, hi);
      markTouching();
      advance(q0, x0, lo);
      time += lo;
    }
    g_.close_iterations = time;
    g_.dofs = x;
    g_.joint_values = q;
  }

 private:
  void rates() {
    joint_rate_.assign(static_cast<std::size_t>(hand_.jointCount()), 0.0);
    for (int d = 0; d < hand_.dofCount(); ++d) {
      const Dof& dof = hand_.dofs[static_cast<std::size_t>(d)];
      const double v = velocity_[static_cast<std::size_t>(d)];
      if (v == 0.0 || !dofActive(d)) continue;
      for (int j : dof.joints)
        if (!stopped_[static_cast<std::size_t>(j)])
          joint_rate_[static_cast<std::size_t>(j)] =
              hand_.joints[static_cast<std::size_t>(j)].ratio * v;
    }
  }

  bool dofActive(int d) const {
    const Dof& dof = hand_.dofs[static_cast<std::size_t>(d)];
    const double x = s_.hand.dof_values[d];
    const double v = velocity_[static_cast<std::size_t>(d)];
    if ((v > 0 && x >= target_[static_cast<std::size_t>(d)]) ||
        (v < 0 && x <= target_[static_cast<std::size_t>(d)]))
      return false;
    bool any_free = false, any_stopped = false;
    for (int j : dof.joints)
      (stopped_[static_cast<std::size_t>(j)] ? any_stopped : any_free) = true;
    // A rigid coupling stops as a whole; a breakaway one goes on while a joint is free.
    return dof.type == DofType::Breakaway ? any_free : !any_stopped;
  }

  bool anyMoving() const {
    return std::any_of(joint_rate_.begin(), joint_rate_.end(), [](double r) { return r != 0.0; });
  }

  double timeToTarget(const Eigen::VectorXd& x) const {
    double t = kInfinity;
    for (int d = 0; d < hand_.dofCount(); ++d) {
      const double v = velocity_[static_cast<std::size_t>(d)];
      if (v == 0.0 || !dofActive(d)) continue;
      t = std::min(t, (target_[static_cast<std::size_t>(d)] - x[d]) / v);
    }
    return std::max(0.0, t);
  }

  // Bound on how fast any point of each moving link travels (mm per step), from the joint
  // rates and each link's reach from the joint axes.
  double maxPointSpeed(const Eigen::VectorXd& q) {
    jointFrames(hand_, q, frames_);
    link_speed_.assign(static_cast<std::size_t>(hand_.linkCount()), 0.0);
    double fastest = 0.0;
    for (int l = 1; l < hand_.linkCount(); ++l) {
      const Link& link = hand_.links[static_cast<std::size_t>(l)];
      const Chain& chain = hand_.chains[static_cast<std::size_t>(link.chain)];
      const Sphere& bound = p_.collision().linkBound(l);
      const Eigen::Vector3d c = s_.hand.X_HL[static_cast<std::size_t>(l)] * bound.center;
      double v = 0.0;
      for (int j = chain.first_joint; j <= link.last_joint; ++j) {
        const double rate = std::abs(joint_rate_[static_cast<std::size_t>(j)]);
        if (rate == 0.0) continue;
        if (hand_.joints[static_cast<std::size_t>(j)].type == JointType::Prismatic) {
          v += rate;
          continue;
        }
        // |r| (not just its part off the axis) bounds the lever arm also while the later
        // joints of the chain move during the step; the 10% covers their drift.
        const Eigen::Vector3d r = c - frames_[static_cast<std::size_t>(j)].translation();
        v += 1.1 * rate * (r.norm() + bound.radius);
      }
      link_speed_[static_cast<std::size_t>(l)] = v;
      fastest = std::max(fastest, v);
    }
    return fastest;
  }

  void advance(const Eigen::VectorXd& q0, const Eigen::VectorXd& x0, double t) {
    Eigen::VectorXd& q = s_.hand.joint_values;
    Eigen::VectorXd& x = s_.hand.dof_values;
    for (int j = 0; j < hand_.jointCount(); ++j)
      q[j] = q0[j] + joint_rate_[static_cast<std::size_t>(j)] * t;
    for (int d = 0; d < hand_.dofCount(); ++d) {
      const double v = velocity_[static_cast<std::size_t>(d)];
      // A DOF autoGrasp never drives (v = 0, the Barrett spread) keeps its value.
      if (v == 0.0 || !dofMoving(d)) {
        x[d] = x0[d];
        continue;
      }
      x[d] = x0[d] + v * t;
      x[d] = v > 0 ? std::min(x[d], target_[static_cast<std::size_t>(d)])
                   : std::max(x[d], target_[static_cast<std::size_t>(d)]);
    }
    forwardKinematics(hand_, s_.hand);
  }

  // Whether the DOF moves in the current step (its rates were fixed when the step began).
  bool dofMoving(int d) const {
    for (int j : hand_.dofs[static_cast<std::size_t>(d)].joints)
      if (joint_rate_[static_cast<std::size_t>(j)] != 0.0) return true;
    return false;
  }

  // Moving links against the object (unless the step was certified clear of it) and every
  // self-collision pair with a moving link.
  bool clear(bool check_object) {
    const HandCollisionModel& col = p_.collision();
    for (int l = 0; l < hand_.linkCount(); ++l) {
      if (link_speed_[static_cast<std::size_t>(l)] <= 0) continue;
      if (check_object && col.linkHitsObject(l, g_.X_OH * s_.hand.X_HL[static_cast<std::size_t>(l)],
                                             &p_.distanceField(), s_.collision))
        return false;
    }
    for (const auto& [a, b] : col.selfPairs()) {
      if (link_speed_[static_cast<std::size_t>(a)] <= 0 &&
          link_speed_[static_cast<std::size_t>(b)] <= 0)
        continue;
      if (col.linksCollide(a, b, s_.hand.X_HL, s_.collision)) return false;
    }
    return true;
  }

  void stopLink(int l) {
    if (l <= 0 || link_stopped_[static_cast<std::size_t>(l)]) return;
    link_stopped_[static_cast<std::size_t>(l)] = true;
    g_.stopped_links.push_back(l);
    const Link& link = hand_.links[static_cast<std::size_t>(l)];
    const Chain& chain = hand_.chains[static_cast<std::size_t>(link.chain)];
    for (int j = chain.first_joint; j <= link.last_joint; ++j)
      stopped_[static_cast<std::size_t>(j)] = true;
  }

  // At the first blocked configuration: which moving links are in the way.
  void markTouching() {
    const HandCollisionModel& col = p_.collision();
    bool any = false;
    for (int l = 0; l < hand_.linkCount(); ++l) {
      if (link_speed_[static_cast<std::size_t>(l)] <= 0) continue;
      if (col.linkHitsObject(l, g_.X_OH * s_.hand.X_HL[static_cast<std::size_t>(l)],
                             &p_.distanceField(), s_.collision)) {
        stopLink(l);
        any = true;
      }
    }
    for (const auto& [a, b] : col.selfPairs()) {
      if (link_speed_[static_cast<std::size_t>(a)] <= 0 &&
          link_speed_[static_cast<std::size_t>(b)] <= 0)
        continue;
      if (col.linksCollide(a, b, s_.hand.X_HL, s_.collision)) {
        if (link_speed_[static_cast<std::size_t>(a)] > 0) stopLink(a);
        if (link_speed_[static_cast<std::size_t>(b)] > 0) stopLink(b);
        any = true;
      }
    }
    // Bisection always ends with a blocked configuration; if rounding hides the culprit, stop
    // every moving link rather than spin.
    if (!any)
      for (int l = 0; l < hand_.linkCount(); ++l)
        if (link_speed_[static_cast<std::size_t>(l)] > 0) stopLink(l);
  }

  const GraspProblem& p_;
  const HandModel& hand_;
  const GraspExecutionOptions& o_;
  ExecutedGrasp& g_;
  EvaluationScratch& s_;
  std::vector<double> velocity_, target_, joint_rate_, link_speed_;
  std::vector<bool> stopped_, link_stopped_;
  std::vector<Eigen::Isometry3d> frames_;
};

}  // namespace

ExecutedGrasp executeGrasp(const GraspProblem& problem, const Eigen::Isometry3d& X_OH,
                           const Eigen::Ref<const Eigen::VectorXd>& dofs,
                           const GraspExecutionOptions& options, EvaluationScratch& scratch) {
  ExecutedGrasp g;
  g.X_OH = X_OH;
  scratch.hand.dof_values = dofs;
  computeJointValues(problem.hand(), scratch.hand.dof_values, scratch.hand.joint_values);
  forwardKinematics(problem.hand(), scratch.hand);
  const bool legal = problem.collision().legal(X_OH, scratch.hand.X_HL, problem.distanceField(),
                                               scratch.collision);
  if (!legal) {
    g.pre_grasp_collides = true;
    g.note = "the pre-grasp already collides; nothing was moved";
  } else {
    if (options.approach) approach(problem, options, g, scratch);
    if (options.close) Closer(problem, options, g, scratch).run();
  }
  g.dofs = scratch.hand.dof_values;
  g.joint_values = scratch.hand.joint_values;
  g.X_HL = scratch.hand.X_HL;
  return g;
}

}  // namespace evograsp
