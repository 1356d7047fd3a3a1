#include "core/io/GraspItWriter.h"

#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

#include "core/Errors.h"
#include "core/io/EigenGraspWriter.h"
#include "core/io/MeshWriter.h"
#include "core/io/VirtualContactWriter.h"
#include "core/kinematics/DhChains.h"

namespace evograsp::io {

namespace fs = std::filesystem;

namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

std::ostringstream precise() {
  std::ostringstream out;
  out << std::setprecision(std::numeric_limits<double>::max_digits10);
  return out;
}

std::string bodyXml(const Link& link, const std::string& mesh) {
  auto out = precise();
  out << "<?xml version=\"1.0\" ?>\n<root>\n    <material>" << link.material.name
      << "</material>\n";
  if (link.material.youngs_pa) out << "    <youngs>" << *link.material.youngs_pa << "</youngs>\n";
  out << "    <mass>" << link.mass_g << "</mass>\n    <cog>" << link.cog.x() << " " << link.cog.y()
      << " " << link.cog.z() << "</cog>\n    <geometryFile type=\"off\">" << mesh
      << "</geometryFile>\n</root>\n";
  return out.str();
}

void dofElement(std::ostream& out, const Dof& dof) {
  const char* type = dof.type == DofType::Breakaway   ? "b"
                     : dof.type == DofType::Compliant ? "c"
                                                      : "r";
  out << "  <dof type=\"" << type << "\">\n    <defaultVelocity>" << dof.default_velocity
      << "</defaultVelocity>\n    <maxEffort>" << dof.max_effort
      << "</maxEffort>\n    <Kp>1</Kp>\n    <Kd>1</Kd>\n    <draggerScale>20</draggerScale>\n"
      << "    <defaultValue>" << dof.default_value * kRadToDeg << "</defaultValue>\n";
  if (dof.type == DofType::Breakaway && dof.breakaway_torque > 0)
    out << "    <breakAwayTorque>" << dof.breakaway_torque / 1000.0 << "</breakAwayTorque>\n";
  out << "  </dof>\n";
}

void jointElement(std::ostream& out, const Joint& j) {
  const bool revolute = j.type == JointType::Revolute;
  const double unit = revolute ? kRadToDeg : 1.0;
  std::ostringstream variable = precise();
  variable << "d" << j.dof << "*" << j.ratio << "+" << j.offset * unit;
  out << "    <joint type=\"" << (revolute ? "Revolute" : "Prismatic") << "\">\n";
  if (revolute)
    out << "      <theta>" << variable.str() << "</theta>\n      <d>" << j.d << "</d>\n";
  else
    out << "      <theta>" << j.theta * kRadToDeg << "</theta>\n      <d>" << variable.str()
        << "</d>\n";
  out << "      <a>" << j.a << "</a>\n      <alpha>" << j.alpha * kRadToDeg
      << "</alpha>\n      <minValue>" << j.min * unit << "</minValue>\n      <maxValue>"
      << j.max * unit << "</maxValue>\n    </joint>\n";
}

std::string linkType(const HandModel& hand, int link, int previous_last_joint) {
  const Link& l = hand.links[static_cast<std::size_t>(link)];
  const int count = l.last_joint - previous_last_joint;
  if (count == 0) return "Fixed";
  if (count == 2) return "Universal";
  if (count == 3) return "Ball";
  if (count != 1)
    throw Error(hand.source_file + ": link " + l.name + " follows " + std::to_string(count) +
                " joints, more than a GraspIt! link can");
  return hand.joints[static_cast<std::size_t>(l.last_joint)].type == JointType::Revolute
             ? "Revolute"
             : "Prismatic";
}

void chainElement(std::ostream& out, const HandModel& hand, const Chain& chain) {
  const Eigen::Quaterniond q(chain.X_HB.linear());
  const Eigen::Vector3d t = chain.X_HB.translation();
  out << "  <chain>\n    <transform><fullTransform>(" << q.w() << " " << q.x() << " " << q.y()
      << " " << q.z() << ")[" << t.x() << " " << t.y() << " " << t.z()
      << "]</fullTransform></transform>\n";
  for (int j = chain.first_joint; j < chain.first_joint + chain.joint_count; ++j)
    jointElement(out, hand.joints[static_cast<std::size_t>(j)]);
  int previous = chain.first_joint - 1;
  for (const int link : chain.links) {
    const Link& l = hand.links[static_cast<std::size_t>(link)];
    out << "    <link dynamicJointType=\"" << linkType(hand, link, previous) << "\""
        << (l.collides ? "" : " collisionRule=\"Off\"") << ">" << l.name << ".xml</link>\n";
    previous = l.last_joint;
  }
  out << "  </chain>\n";
}

bool hasDhJoints(const HandModel& hand) {
  for (const Joint& j : hand.joints)
    if (!j.X_pre.isApprox(Eigen::Isometry3d::Identity(), 0.0)) return false;
  return true;
}

}  // namespace

fs::path writeGraspItFiles(const HandModel& source, const fs::path& dir) {
  const HandModel hand = hasDhJoints(source) ? source : withDhJoints(source);
  fs::create_directories(dir / "iv");
  for (const Link& link : hand.links) {
    writeTextFile(dir / "iv" / (link.name + ".off"), offText(link.mesh));
    writeTextFile(dir / "iv" / (link.name + ".xml"), bodyXml(link, link.name + ".off"));
  }
  auto out = precise();
  const std::string name = hand.name.empty() ? "hand" : hand.name;
  out << "<?xml version=\"1.0\" ?>\n<!-- Written by evograsp-cli export-hand. -->\n"
      << "<robot type=\"" << (hand.type.empty() ? "Hand" : hand.type) << "\" DBName=\"" << name
      << "\">\n  <palm>" << hand.links[0].name << ".xml</palm>\n";
  for (const Dof& dof : hand.dofs) dofElement(out, dof);
  for (const Chain& chain : hand.chains) chainElement(out, hand, chain);
  const Eigen::Vector3d r = hand.X_HA.translation(), d = hand.approachDirection();
  out << "  <approachDirection>\n    <referenceLocation>" << r.x() << " " << r.y() << " " << r.z()
      << "</referenceLocation>\n    <direction>" << d.x() << " " << d.y() << " " << d.z()
      << "</direction>\n  </approachDirection>\n";
  if (hand.eigengrasp_source != "identity") {
    fs::create_directories(dir / "eigen");
    writeTextFile(dir / "eigen" / "eigengrasps.xml", eigenGraspsXml(hand.eigengrasps));
    out << "  <eigenGrasps>eigen/eigengrasps.xml</eigenGrasps>\n";
  }
  if (!hand.virtual_contacts.empty()) {
    fs::create_directories(dir / "virtual");
    writeTextFile(dir / "virtual" / "contacts.xml",
                  virtualContactsXml(hand, hand.virtual_contacts));
    out << "  <virtualContacts>virtual/contacts.xml</virtualContacts>\n";
  }
  for (const auto& [a, b] : hand.disabled_collisions) {
    const Link& la = hand.links[static_cast<std::size_t>(a)];
    const Link& lb = hand.links[static_cast<std::size_t>(b)];
    out << "  <disableCollision body1_chain=\"" << la.chain << "\" body1_link=\""
        << (la.chain < 0 ? 0 : la.index) << "\" body2_chain=\"" << lb.chain << "\" body2_link=\""
        << (lb.chain < 0 ? 0 : lb.index) << "\"/>\n";
  }
  out << "</robot>\n";
  const fs::path file = fileStem(name) + ".xml";
  writeTextFile(dir / file, out.str());
  return file;
}

}  // namespace evograsp::io
