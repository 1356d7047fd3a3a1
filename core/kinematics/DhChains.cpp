#include "core/kinematics/DhChains.h"

#include <cmath>

#include "core/kinematics/HandState.h"

namespace evograsp {

namespace {

using Vec3 = Eigen::Vector3d;

constexpr double kParallel = 1e-12;

struct DhStep {
  double theta = 0, d = 0, a = 0, alpha = 0;
  Eigen::Isometry3d next;  // the frame after the step: z on the next axis
};

double angleAbout(const Vec3& from, const Vec3& to, const Vec3& axis) {
  return std::atan2(from.cross(to).dot(axis), from.dot(to));
}

// DH parameters from frame Q (z on this joint's axis) to a frame whose z is the line (p, u).
DhStep stepTo(const Eigen::Isometry3d& Q, const Vec3& p, const Vec3& u) {
  const Vec3 o = Q.translation(), z = Q.linear().col(2), x_prev = Q.linear().col(0);
  DhStep s;
  Vec3 x, origin;
  const Vec3 n = z.cross(u);
  if (n.norm() < kParallel) {
    const Vec3 w = (p - o) - (p - o).dot(z) * z;
    s.d = (p - o).dot(z);
    s.a = w.norm();
    x = s.a > kParallel ? Vec3(w / s.a) : x_prev;
    origin = o + s.d * z + w;
  } else {
    // Closest points o + t·z and p + r·u of the two lines.
    const Vec3 r0 = o - p;
    const double b = z.dot(u), dz = z.dot(r0), du = u.dot(r0), den = 1.0 - b * b;
    const double t = (b * du - dz) / den, r = (du - b * dz) / den;
    const Vec3 c1 = o + t * z, c2 = p + r * u;
    s.d = t;
    s.a = (c2 - c1).norm();
    x = s.a > kParallel ? Vec3((c2 - c1) / s.a) : Vec3(n.normalized());
    origin = c2;
  }
  s.theta = angleAbout(x_prev, x, z);
  s.alpha = angleAbout(z, u, x);
  s.next = Eigen::Isometry3d::Identity();
  s.next.linear().col(0) = x;
  s.next.linear().col(1) = u.cross(x);
  s.next.linear().col(2) = u;
  s.next.translation() = origin;
  return s;
}

void setDh(Joint& joint, const DhStep& s) {
  const bool revolute = joint.type == JointType::Revolute;
  joint.X_pre = Eigen::Isometry3d::Identity();
  joint.offset = revolute ? s.theta : s.d;
  joint.theta = revolute ? 0.0 : s.theta;
  joint.d = revolute ? s.d : 0.0;
  joint.a = s.a;
  joint.alpha = s.alpha;
}

void moveLink(Link& link, std::vector<VirtualContact>& contacts, int index,
              const Eigen::Isometry3d& M) {
  transformMesh(link.mesh, M);
  link.cog = M * link.cog;
  for (VirtualContact& c : contacts) {
    if (c.link != index) continue;
    c.p_L = M * c.p_L;
    c.n_L = M.linear() * c.n_L;
    c.R_LC = Eigen::Quaterniond(M.linear()) * c.R_LC;
  }
}

}  // namespace

HandModel withDhJoints(const HandModel& hand) {
  HandModel out = hand;
  HandState zero(hand);
  setDofValues(hand, Eigen::VectorXd::Zero(hand.dofCount()), zero);
  for (std::size_t c = 0; c < hand.chains.size(); ++c) {
    const Chain& chain = hand.chains[c];
    // Each joint's motion frame in the zero posture, O_k the frame after joint k.
    std::vector<Eigen::Isometry3d> motion, after;
    Eigen::Isometry3d O = chain.X_HB;
    for (int k = 0; k < chain.joint_count; ++k) {
      const Joint& joint = hand.joints[static_cast<std::size_t>(chain.first_joint + k)];
      motion.push_back(O * joint.X_pre);
      O = O * jointTransform(joint, 0.0);
      after.push_back(O);
    }
    Eigen::Isometry3d Q = motion[0];
    out.chains[c].X_HB = Q;
    std::vector<Eigen::Isometry3d> frames;  // the new frame after each joint, zero posture
    for (int k = 0; k < chain.joint_count; ++k) {
      const auto j = static_cast<std::size_t>(chain.first_joint + k);
      DhStep s;
      if (k + 1 < chain.joint_count) {
        const auto& m = motion[static_cast<std::size_t>(k) + 1];
        s = stepTo(Q, m.translation(), m.linear().col(2));
      } else {
        s.next = Q;
      }
      setDh(out.joints[j], s);
      Q = s.next;
      frames.push_back(Q);
    }
    for (const int l : chain.links) {
      const auto k = static_cast<std::size_t>(hand.links[static_cast<std::size_t>(l)].last_joint -
                                              chain.first_joint);
      moveLink(out.links[static_cast<std::size_t>(l)], out.virtual_contacts, l,
               frames[k].inverse() * after[k]);
    }
  }
  return out;
}

}  // namespace evograsp
