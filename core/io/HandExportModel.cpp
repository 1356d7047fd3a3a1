#include "core/io/HandExportModel.h"

#include <cmath>
#include <cstdio>

namespace evograsp::io {

namespace {

Eigen::Isometry3d rz(double angle) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return X;
}

// What follows a joint's motion: A = X_pre · motion(z, value) · tail.
Eigen::Isometry3d tailOf(const Joint& joint) {
  const bool revolute = joint.type == JointType::Revolute;
  Eigen::Isometry3d tail = rz(revolute ? joint.offset : joint.theta);
  tail.translate(Eigen::Vector3d(0, 0, revolute ? joint.d : joint.offset));
  tail.translate(Eigen::Vector3d(joint.a, 0, 0));
  tail.rotate(Eigen::AngleAxisd(joint.alpha, Eigen::Vector3d::UnitX()));
  return tail;
}

// Each DOF's driving joint: its first joint moving by ±1 × the DOF, so that the exported DOF is
// the same number; else its first joint, and the DOF is exported scaled by that joint's ratio.
std::vector<int> drivers(const HandModel& hand, std::vector<std::string>& warnings) {
  std::vector<int> driver(hand.dofs.size(), -1);
  for (std::size_t d = 0; d < hand.dofs.size(); ++d) {
    for (const int j : hand.dofs[d].joints)
      if (std::abs(std::abs(hand.joints[static_cast<std::size_t>(j)].ratio) - 1.0) < 1e-12) {
        driver[d] = j;
        break;
      }
    if (driver[d] < 0 && !hand.dofs[d].joints.empty()) {
      driver[d] = hand.dofs[d].joints.front();
      warnings.push_back("DOF " + std::to_string(d) +
                         " has no joint moving one to one with it: it is exported as its joint " +
                         std::to_string(driver[d]) + "'s value, and eigengrasps are left out");
    }
  }
  return driver;
}

std::string jointName(int chain, int k) {
  char name[32];
  std::snprintf(name, sizeof name, "c%02d_j%02d", chain, k);  // sorts in chain order
  return name;
}

}  // namespace

Eigen::Matrix3d axisTurn(double axis_sign) {
  return Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(),
                                            Eigen::Vector3d(0, 0, axis_sign))
      .toRotationMatrix();
}

ExportModel exportModel(const HandModel& hand) {
  ExportModel out;
  out.name = hand.name.empty() ? "hand" : hand.name;
  const std::vector<int> driver = drivers(hand, out.warnings);
  std::vector<int> link_at_joint(hand.joints.size(), -1);
  for (int l = 1; l < hand.linkCount(); ++l)
    link_at_joint[static_cast<std::size_t>(hand.links[static_cast<std::size_t>(l)].last_joint)] = l;
  out.frames.push_back({hand.links[0].name, 0, hand.links[0].mass_g});
  out.meshes.push_back(hand.links[0].mesh);
  std::vector<Eigen::Isometry3d> G(hand.links.size(), Eigen::Isometry3d::Identity());
  std::vector<int> export_joint(hand.joints.size(), -1);

  for (std::size_t c = 0; c < hand.chains.size(); ++c) {
    const Chain& chain = hand.chains[c];
    Eigen::Isometry3d previous_tail = chain.X_HB;
    int parent = 0;
    for (int k = 0; k < chain.joint_count; ++k) {
      const int j = chain.first_joint + k;
      const Joint& joint = hand.joints[static_cast<std::size_t>(j)];
      const int link = link_at_joint[static_cast<std::size_t>(j)];
      ExportFrame frame;
      frame.link = link;
      frame.name = link >= 0 ? hand.links[static_cast<std::size_t>(link)].name
                             : jointName(static_cast<int>(c), k) + "_frame";
      if (link >= 0) frame.mass_g = hand.links[static_cast<std::size_t>(link)].mass_g;
      out.frames.push_back(frame);

      ExportJoint e;
      e.name = jointName(static_cast<int>(c), k);
      e.parent = parent;
      e.child = static_cast<int>(out.frames.size()) - 1;
      e.origin = previous_tail * joint.X_pre;
      e.prismatic = joint.type == JointType::Prismatic;
      const int d = driver[static_cast<std::size_t>(joint.dof)];
      const double r_driver = hand.joints[static_cast<std::size_t>(d)].ratio;
      const double scale = std::abs(std::abs(r_driver) - 1.0) < 1e-12 ? 1.0 : r_driver;
      if (j == d) {
        e.axis_sign = scale == 1.0 ? r_driver : 1.0;  // q = value · axis_sign = DOF (or value)
        e.lower = std::min(joint.min * e.axis_sign, joint.max * e.axis_sign);
        e.upper = std::max(joint.min * e.axis_sign, joint.max * e.axis_sign);
        e.effort = hand.dofs[static_cast<std::size_t>(joint.dof)].max_effort;
        e.dof = joint.dof;
        e.dof_scale = scale == 1.0 ? 1.0 : r_driver;
      } else {
        e.multiplier = joint.ratio / (scale == 1.0 ? 1.0 : scale);
        e.driver = d;  // a HandModel joint index for now
        e.lower = joint.min;
        e.upper = joint.max;
      }
      export_joint[static_cast<std::size_t>(j)] = static_cast<int>(out.joints.size());
      out.joints.push_back(e);

      const Eigen::Isometry3d tail = tailOf(joint);
      TriangleMesh mesh;
      if (link >= 0) {
        mesh = hand.links[static_cast<std::size_t>(link)].mesh;
        transformMesh(mesh, tail);
        G[static_cast<std::size_t>(link)].linear() = axisTurn(e.axis_sign).transpose();
        G[static_cast<std::size_t>(link)] = G[static_cast<std::size_t>(link)] * tail;
      }
      out.meshes.push_back(std::move(mesh));
      previous_tail = tail;
      parent = e.child;
    }
  }
  for (ExportJoint& e : out.joints)
    if (e.driver >= 0) e.driver = export_joint[static_cast<std::size_t>(e.driver)];

  // The sidecar carries what the formats do not.
  HandSidecar& s = out.sidecar;
  s.approach_direction = hand.approachDirection();
  s.approach_reference = hand.X_HA.translation();
  for (std::size_t d = 0; d < hand.dofs.size(); ++d) {
    const int j = driver[d];
    const double r = hand.joints[static_cast<std::size_t>(j)].ratio;
    const double scale = std::abs(std::abs(r) - 1.0) < 1e-12 ? 1.0 : r;
    const std::string name =
        out.joints[static_cast<std::size_t>(export_joint[static_cast<std::size_t>(j)])].name;
    s.dof_order.push_back(name);
    s.closing[name] = hand.dofs[d].default_velocity * scale;
  }
  for (const Link& link : hand.links) s.link_materials[link.name] = link.material.name;
  for (const auto& [a, b] : hand.disabled_collisions)
    s.disabled_collisions.emplace_back(hand.links[static_cast<std::size_t>(a)].name,
                                       hand.links[static_cast<std::size_t>(b)].name);
  for (VirtualContact contact : hand.virtual_contacts) {
    const Eigen::Isometry3d& g = G[static_cast<std::size_t>(contact.link)];
    contact.p_L = g * contact.p_L;
    contact.n_L = g.linear() * contact.n_L;
    contact.R_LC = Eigen::Quaterniond(g.linear()) * contact.R_LC;
    out.virtual_contacts.push_back(contact);
  }
  if (!out.virtual_contacts.empty()) s.virtual_contacts = "virtual_contacts.xml";
  bool scaled = false;
  for (const std::string& w : out.warnings)
    scaled = scaled || w.find("eigengrasps") != std::string::npos;
  if (hand.eigengrasp_source != "identity" && !scaled) s.eigengrasps = "eigengrasps.xml";
  for (const Link& link : hand.links)
    if (link.material.elastic())
      out.warnings.push_back("link " + link.name +
                             ": its Young's modulus is left out (the sidecar has no key for it)");
  return out;
}

}  // namespace evograsp::io
