#include "core/grasp/GraspExecution.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/collision/LinkGapBound.h"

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
      const Joint& joint = hand.joints[static_cast<std::size_t>(j)];
      before[static_cast<std::size_t>(j)] = X * joint.X_pre;
      X = X * jointTransform(joint, q[j]);
    }
  }
}

// Rounding in the link poses must not let a sphere certificate skip a pair that exactly touches.
constexpr double kSphereSlackMm = 1e-6;

// Per-thread buffers of the closing motion: it runs once per final-grasp evaluation, and
// building them per call made allocation a visible part of its cost.
struct CloserBuffers {
  std::vector<double> velocity, target, joint_rate, link_speed, bound;
  std::vector<char> joint_stopped, link_stopped, fresh, check_link, check_pair;
  std::vector<Eigen::Vector3d> centre;
  std::vector<Eigen::Isometry3d> frames;
  Eigen::VectorXd q0, x0;
};

CloserBuffers& closerBuffers() {
  thread_local CloserBuffers buffers;
  return buffers;
}

class Closer {
 public:
  Closer(const GraspProblem& p, const GraspExecutionOptions& o, ExecutedGrasp& g,
         EvaluationScratch& s)
      : p_(p), hand_(p.hand()), o_(o), g_(g), s_(s), b_(closerBuffers()) {
    const auto dofs = static_cast<std::size_t>(hand_.dofCount());
    const auto joints = static_cast<std::size_t>(hand_.jointCount());
    const auto links = static_cast<std::size_t>(hand_.linkCount());
    b_.velocity.resize(dofs);
    b_.target.resize(dofs);
    for (std::size_t d = 0; d < dofs; ++d) {
      const Dof& dof = hand_.dofs[d];
      b_.velocity[d] = dof.default_velocity * o.speed_factor * 0.01;
      b_.target[d] = b_.velocity[d] >= 0 ? dof.max : dof.min;
    }
    b_.joint_rate.assign(joints, 0.0);
    b_.joint_stopped.assign(joints, false);
    b_.link_stopped.assign(links, false);
    b_.link_speed.assign(links, 0.0);
    // 0 is a valid gap bound for every link; a real one is computed when a link limits a step.
    b_.bound.assign(links, 0.0);
    b_.fresh.assign(links, false);
    b_.check_link.assign(links, false);
    b_.centre.resize(links);
    b_.check_pair.assign(p.collision().selfPairs().size(), false);
  }

  void run() {
    Eigen::VectorXd& q = s_.hand.joint_values;
    Eigen::VectorXd& x = s_.hand.dof_values;
    double time = 0.0;
    while (time < o_.max_iterations) {
      rates();
      if (!anyMoving()) break;
      const double to_target = timeToTarget(x);
      maxPointSpeed(q);
      double step = objectStep();
      step = std::min({step, o_.max_step_iterations, to_target, o_.max_iterations - time});
      if (step <= 0) break;
      markChecks(step);
      // The fastest point of the whole hand sets the resolution, as before the checks were
      // culled: the touching link then ends as close as GraspIt!'s contact search expects.
      const double check_speed = *std::max_element(b_.link_speed.begin(), b_.link_speed.end());
      b_.q0 = q;
      b_.x0 = x;
      advance(step);
      ++g_.close_steps;
      if (clear()) {
        consumeBounds(step);
        time += step;
        continue;
      }
      // Something is hit within this step: bisect to the last clear configuration, then stop
      // the links that touch at the first blocked one.
      double lo = 0.0, hi = step;
      while ((hi - lo) * check_speed > o_.gap_mm) {
        const double mid = 0.5 * (lo + hi);
        advance(mid);
        (clear() ? lo : hi) = mid;
      }
      advance(hi);
      markTouching();
      advance(lo);
      consumeBounds(lo);
      time += lo;
    }
    g_.close_iterations = time;
    g_.dofs = x;
    g_.joint_values = q;
  }

 private:
  std::size_t links() const { return static_cast<std::size_t>(hand_.linkCount()); }

  void rates() {
    std::fill(b_.joint_rate.begin(), b_.joint_rate.end(), 0.0);
    for (int d = 0; d < hand_.dofCount(); ++d) {
      const Dof& dof = hand_.dofs[static_cast<std::size_t>(d)];
      const double v = b_.velocity[static_cast<std::size_t>(d)];
      if (v == 0.0 || !dofActive(d)) continue;
      for (int j : dof.joints)
        if (!b_.joint_stopped[static_cast<std::size_t>(j)])
          b_.joint_rate[static_cast<std::size_t>(j)] =
              hand_.joints[static_cast<std::size_t>(j)].ratio * v;
    }
  }

  bool dofActive(int d) const {
    const Dof& dof = hand_.dofs[static_cast<std::size_t>(d)];
    const double x = s_.hand.dof_values[d];
    const double v = b_.velocity[static_cast<std::size_t>(d)];
    if ((v > 0 && x >= b_.target[static_cast<std::size_t>(d)]) ||
        (v < 0 && x <= b_.target[static_cast<std::size_t>(d)]))
      return false;
    bool any_free = false, any_stopped = false;
    for (int j : dof.joints)
      (b_.joint_stopped[static_cast<std::size_t>(j)] ? any_stopped : any_free) = true;
    // A rigid coupling stops as a whole; a breakaway one goes on while a joint is free.
    return dof.type == DofType::Breakaway ? any_free : !any_stopped;
  }

  bool anyMoving() const {
    return std::any_of(b_.joint_rate.begin(), b_.joint_rate.end(),
                       [](double r) { return r != 0.0; });
  }

  double timeToTarget(const Eigen::VectorXd& x) const {
    double t = kInfinity;
    for (int d = 0; d < hand_.dofCount(); ++d) {
      const double v = b_.velocity[static_cast<std::size_t>(d)];
      if (v == 0.0 || !dofActive(d)) continue;
      t = std::min(t, (b_.target[static_cast<std::size_t>(d)] - x[d]) / v);
    }
    return std::max(0.0, t);
  }

  // Bound on how fast any point of each moving link travels (mm per step), from the joint
  // rates and each link's reach from the joint axes.
  void maxPointSpeed(const Eigen::VectorXd& q) {
    jointFrames(hand_, q, b_.frames);
    std::fill(b_.link_speed.begin(), b_.link_speed.end(), 0.0);
    b_.centre[0] = s_.hand.X_HL[0] * p_.collision().linkBound(0).center;
    for (int l = 1; l < hand_.linkCount(); ++l) {
      const Link& link = hand_.links[static_cast<std::size_t>(l)];
      const Chain& chain = hand_.chains[static_cast<std::size_t>(link.chain)];
      const Sphere& bound = p_.collision().linkBound(l);
      const Eigen::Vector3d c = s_.hand.X_HL[static_cast<std::size_t>(l)] * bound.center;
      b_.centre[static_cast<std::size_t>(l)] = c;
      double v = 0.0;
      for (int j = chain.first_joint; j <= link.last_joint; ++j) {
        const double rate = std::abs(b_.joint_rate[static_cast<std::size_t>(j)]);
        if (rate == 0.0) continue;
        if (hand_.joints[static_cast<std::size_t>(j)].type == JointType::Prismatic) {
          v += rate;
          continue;
        }
        // |r| (not just its part off the axis) bounds the lever arm also while the later
        // joints of the chain move during the step; the 10% covers their drift.
        const Eigen::Vector3d r = c - b_.frames[static_cast<std::size_t>(j)].translation();
        v += 1.1 * rate * (r.norm() + bound.radius);
      }
      b_.link_speed[static_cast<std::size_t>(l)] = v;
    }
  }

  // The step the object allows. Each moving link either is certified clear of the object for
  // the whole step by its gap bound, or moves at most one exact step (exact_step_mm) and is
  // checked at the step's end, which is what rules out tunnelling; the step is the longest that
  // holds for every link. A link's bound carried over from earlier steps (less the distance it
  // may have moved since) serves while it does not limit the step; only a link that would
  // otherwise limit it to an exact step gets a fresh, usually larger, bound, since computing one
  // dominates the cost of a step near the surface.
  double objectStep() {
    const HandCollisionModel& col = p_.collision();
    std::fill(b_.fresh.begin(), b_.fresh.end(), false);
    for (;;) {
      double step = kInfinity;
      std::size_t limiting = links();
      bool exact_limited = false;
      for (std::size_t l = 0; l < links(); ++l) {
        const double v = b_.link_speed[l];
        if (v <= 0 || !col.linkCollides(static_cast<int>(l))) continue;
        const double certified = (b_.bound[l] - 0.5 * o_.gap_mm) / v;
        const double exact = o_.exact_step_mm / v;
        const double t = std::max(certified, exact);
        if (t < step) {
          step = t;
          limiting = l;
          exact_limited = certified < exact;
        }
      }
      if (limiting == links() || !exact_limited || b_.fresh[limiting]) return step;
      // Gaps beyond what a longest step can use need not be proven.
      const double enough = b_.link_speed[limiting] * o_.max_step_iterations + o_.gap_mm;
      b_.bound[limiting] =
          std::max(b_.bound[limiting],
                   p_.linkGapBound(static_cast<int>(limiting))
                       .lowerBound(g_.X_OH * s_.hand.X_HL[limiting], p_.distanceField(), enough));
      b_.fresh[limiting] = true;
    }
  }

  // Which links and self pairs the step's end must be checked for. A link whose gap bound
  // covers its motion cannot reach the object within the step; a pair whose bounding spheres
  // stay apart by more than both links move cannot collide.
  void markChecks(double step) {
    const HandCollisionModel& col = p_.collision();
    for (std::size_t l = 0; l < links(); ++l) {
      const double v = b_.link_speed[l];
      b_.check_link[l] = v > 0 && col.linkCollides(static_cast<int>(l)) &&
                         b_.bound[l] - 0.5 * o_.gap_mm < v * step;
    }
    const auto& pairs = col.selfPairs();
    for (std::size_t k = 0; k < pairs.size(); ++k) {
      const auto a = static_cast<std::size_t>(pairs[k].first);
      const auto b = static_cast<std::size_t>(pairs[k].second);
      const double va = b_.link_speed[a], vb = b_.link_speed[b];
      b_.check_pair[k] = false;
      if (va <= 0 && vb <= 0) continue;
      const double apart = (b_.centre[a] - b_.centre[b]).norm() -
                           col.linkBound(static_cast<int>(a)).radius -
                           col.linkBound(static_cast<int>(b)).radius;
      b_.check_pair[k] = apart - (va + vb) * step <= kSphereSlackMm;
    }
  }

  // Gap bounds stay valid after a move of `t` once lowered by how far each link may have gone.
  void consumeBounds(double t) {
    for (std::size_t l = 0; l < links(); ++l)
      if (b_.link_speed[l] > 0) b_.bound[l] = std::max(0.0, b_.bound[l] - b_.link_speed[l] * t);
  }

  void advance(double t) {
    Eigen::VectorXd& q = s_.hand.joint_values;
    Eigen::VectorXd& x = s_.hand.dof_values;
    for (int j = 0; j < hand_.jointCount(); ++j)
      q[j] = b_.q0[j] + b_.joint_rate[static_cast<std::size_t>(j)] * t;
    for (int d = 0; d < hand_.dofCount(); ++d) {
      const double v = b_.velocity[static_cast<std::size_t>(d)];
      // A DOF autoGrasp never drives (v = 0, the Barrett spread) keeps its value.
      if (v == 0.0 || !dofMoving(d)) {
        x[d] = b_.x0[d];
        continue;
      }
      x[d] = b_.x0[d] + v * t;
      x[d] = v > 0 ? std::min(x[d], b_.target[static_cast<std::size_t>(d)])
                   : std::max(x[d], b_.target[static_cast<std::size_t>(d)]);
    }
    forwardKinematics(hand_, s_.hand);
  }

  // Whether the DOF moves in the current step (its rates were fixed when the step began).
  bool dofMoving(int d) const {
    for (int j : hand_.dofs[static_cast<std::size_t>(d)].joints)
      if (b_.joint_rate[static_cast<std::size_t>(j)] != 0.0) return true;
    return false;
  }

  bool linkHits(std::size_t l) const {
    return p_.collision().linkHitsObject(static_cast<int>(l), g_.X_OH * s_.hand.X_HL[l],
                                         &p_.distanceField(), s_.collision);
  }

  // The links and pairs markChecks chose; the others are certified clear for the whole step.
  bool clear() const {
    ++g_.close_checks;
    for (std::size_t l = 0; l < links(); ++l)
      if (b_.check_link[l] && linkHits(l)) return false;
    for (std::size_t k = 0; k < b_.check_pair.size(); ++k)
      if (b_.check_pair[k] && p_.collision().selfPairTouches(k, s_.hand.X_HL, s_.collision))
        return false;
    return true;
  }

  void stopLink(int l) {
    if (l <= 0 || b_.link_stopped[static_cast<std::size_t>(l)]) return;
    b_.link_stopped[static_cast<std::size_t>(l)] = true;
    g_.stopped_links.push_back(l);
    const Link& link = hand_.links[static_cast<std::size_t>(l)];
    const Chain& chain = hand_.chains[static_cast<std::size_t>(link.chain)];
    for (int j = chain.first_joint; j <= link.last_joint; ++j)
      b_.joint_stopped[static_cast<std::size_t>(j)] = true;
  }

  // At the first blocked configuration: which moving links are in the way.
  void markTouching() {
    const HandCollisionModel& col = p_.collision();
    bool any = false;
    for (std::size_t l = 0; l < links(); ++l)
      if (b_.check_link[l] && linkHits(l)) {
        stopLink(static_cast<int>(l));
        any = true;
      }
    const auto& pairs = col.selfPairs();
    for (std::size_t k = 0; k < pairs.size(); ++k) {
      if (!b_.check_pair[k] || !col.selfPairTouches(k, s_.hand.X_HL, s_.collision)) continue;
      const auto [a, b] = pairs[k];
      if (b_.link_speed[static_cast<std::size_t>(a)] > 0) stopLink(a);
      if (b_.link_speed[static_cast<std::size_t>(b)] > 0) stopLink(b);
      any = true;
    }
    // Bisection always ends with a blocked configuration; if rounding hides the culprit, stop
    // every moving link rather than spin.
    if (!any)
      for (std::size_t l = 0; l < links(); ++l)
        if (b_.link_speed[l] > 0) stopLink(static_cast<int>(l));
  }

  const GraspProblem& p_;
  const HandModel& hand_;
  const GraspExecutionOptions& o_;
  ExecutedGrasp& g_;
  EvaluationScratch& s_;
  CloserBuffers& b_;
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
