#include "core/io/HandLoader.h"

#include <tinyxml2.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <map>

#include "core/Errors.h"
#include "core/io/BodyLoader.h"
#include "core/io/DofExpression.h"
#include "core/io/EigenGraspLoader.h"
#include "core/io/FileNameFallback.h"
#include "core/io/MjcfLoader.h"
#include "core/io/UrdfLoader.h"
#include "core/io/VirtualContactLoader.h"
#include "core/io/XmlDocument.h"
#include "core/kinematics/HandState.h"

namespace evograsp::io {

namespace {
constexpr double kDegToRad = M_PI / 180.0;

class HandReader {
 public:
  HandReader(const std::filesystem::path& file, const FrictionTable& friction)
      : doc_(file), dir_(file.parent_path()), friction_(friction) {}

  HandModel read() {
    const tinyxml2::XMLElement& root = doc_.root("robot");
    hand_.source_file = doc_.file().string();
    hand_.type = root.Attribute("type") ? root.Attribute("type") : "Hand";
    hand_.name = root.Attribute("DBName") ? root.Attribute("DBName") : hand_.type;

    const tinyxml2::XMLElement& palm = doc_.child(root, "palm");
    addLink(palm, -1, 0, -1);

    for (const auto* e = root.FirstChildElement("dof"); e; e = e->NextSiblingElement("dof"))
      readDof(*e);
    if (hand_.dofs.empty()) doc_.fail(root, "a robot needs at least one <dof>");
    for (const auto* e = root.FirstChildElement("chain"); e; e = e->NextSiblingElement("chain"))
      readChain(*e);
    if (hand_.chains.empty()) doc_.fail(root, "a robot needs at least one <chain>");
    computeDofRanges(root);

    if (const auto* approach = root.FirstChildElement("approachDirection")) {
      const Eigen::Vector3d reference = doc_.position(doc_.child(*approach, "referenceLocation"));
      const Eigen::Vector3d direction = doc_.vector3(doc_.child(*approach, "direction"));
      if (direction.norm() < 1e-9) doc_.fail(*approach, "zero approach direction");
      hand_.X_HA = approachFrame(reference, direction);
    }

    if (const auto* eigen = root.FirstChildElement("eigenGrasps")) {
      const std::string name = doc_.text(*eigen);
      if (name.empty()) doc_.fail(*eigen, "empty file name");
      const std::filesystem::path file = existingOrCaseMatch(dir_ / name, hand_.warnings);
      hand_.eigengrasps = loadEigenGrasps(file, hand_.dofMin(), hand_.dofMax(), hand_.warnings);
      hand_.eigengrasp_source = file.string();
    } else {
      hand_.eigengrasps = EigenGraspBasis::identity(hand_.dofMin(), hand_.dofMax());
    }
    if (const auto* virt = root.FirstChildElement("virtualContacts")) {
      const std::string name = doc_.text(*virt);
      if (name.empty()) doc_.fail(*virt, "empty file name");
      hand_.virtual_contacts =
          loadVirtualContacts(existingOrCaseMatch(dir_ / name, hand_.warnings), hand_);
    }
    for (const auto* e = root.FirstChildElement("disableCollision"); e;
         e = e->NextSiblingElement("disableCollision")) {
      const int a = linkAt(*e, "body1_chain", "body1_link");
      const int b = linkAt(*e, "body2_chain", "body2_link");
      hand_.disabled_collisions.emplace_back(a, b);
    }
    return std::move(hand_);
  }

 private:
  // A link named by chain and link index attributes; chain -1 is the palm. Both are checked as
  // whole numbers in range before they index anything.
  int linkAt(const tinyxml2::XMLElement& e, const char* chain_attr, const char* link_attr) {
    const int chains = static_cast<int>(hand_.chains.size());
    const int chain = doc_.integerAttribute(e, chain_attr, -1, std::max(chains - 1, -1));
    const int link = doc_.integerAttribute(e, link_attr, 0, std::numeric_limits<int>::max());
    const int index = hand_.findLink(chain, chain < 0 ? 0 : link);
    if (index < 0)
      doc_.fail(e, "chain " + std::to_string(chain) + ", link " + std::to_string(link) +
                       " is not a link of the hand");
    return index;
  }

  void readDof(const tinyxml2::XMLElement& e) {
    Dof dof;
    const std::string type = e.Attribute("type") ? e.Attribute("type") : "";
    if (type == "r")
      dof.type = DofType::Rigid;
    else if (type == "b")
      dof.type = DofType::Breakaway;
    else if (type == "c")
      dof.type = DofType::Compliant;
    else
      doc_.fail(e, "unknown DOF type '" + type + "' (expected r, b or c)");
    // GraspIt! refuses a robot missing any of these five.
    dof.default_velocity = doc_.childNumber(e, "defaultVelocity");
    dof.max_effort = doc_.childNumber(e, "maxEffort");
    doc_.childNumber(e, "Kp");
    doc_.childNumber(e, "Kd");
    doc_.childNumber(e, "draggerScale");
    if (const auto v = doc_.optionalChildNumber(e, "defaultValue"))
      dof.default_value = *v * kDegToRad;
    if (dof.type == DofType::Breakaway)
      if (const auto t = doc_.optionalChildNumber(e, "breakAwayTorque"))
        dof.breakaway_torque = *t > 0 ? *t * 1000.0 : 0.0;  // N·m → N·mm
    hand_.dofs.push_back(dof);
    dof_elements_.push_back(&e);
  }

  void readChain(const tinyxml2::XMLElement& e) {
    Chain chain;
    const int chain_index = static_cast<int>(hand_.chains.size());
    if (const auto* t = e.FirstChildElement("transform")) chain.X_HB = doc_.transform(*t);
    chain.first_joint = hand_.jointCount();
    for (const auto* j = e.FirstChildElement("joint"); j; j = j->NextSiblingElement("joint"))
      hand_.joints.push_back(readJoint(*j, chain_index));
    chain.joint_count = hand_.jointCount() - chain.first_joint;
    if (chain.joint_count == 0) doc_.fail(e, "a chain needs at least one <joint>");
    hand_.chains.push_back(chain);

    int joints_used = 0;
    int link_index = 0;
    for (const auto* l = e.FirstChildElement("link"); l; l = l->NextSiblingElement("link")) {
      const std::string dyn =
          l->Attribute("dynamicJointType") ? l->Attribute("dynamicJointType") : "";
      int count = 0;
      if (dyn == "Revolute" || dyn == "Prismatic")
        count = 1;
      else if (dyn == "Universal")
        count = 2;
      else if (dyn == "Ball")
        count = 3;
      else if (dyn == "Fixed")
        count = 0;  // rigid with the link before it (the chain's base for the first link)
      else
        doc_.fail(*l, "unknown dynamicJointType '" + dyn +
                          "' (expected Revolute, Prismatic, Universal, Ball or Fixed)");
      joints_used += count;
      if (joints_used > chain.joint_count)
        doc_.fail(*l, "links need " + std::to_string(joints_used) + " joints but the chain has " +
                          std::to_string(chain.joint_count));
      const int link = addLink(*l, chain_index, link_index++, chain.first_joint + joints_used - 1);
      hand_.chains.back().links.push_back(link);
      readCollisionRule(*l, link);
    }
    if (link_index == 0) doc_.fail(e, "a chain needs at least one <link>");
  }

  void readCollisionRule(const tinyxml2::XMLElement& l, int link) {
    const char* rule = l.Attribute("collisionRule");
    if (!rule) return;
    const std::string r = rule;
    if (r == "Off") {
      hand_.links[static_cast<std::size_t>(link)].collides = false;
    } else if (r == "OverlappingPair") {
      const int target = linkAt(l, "targetChain", "targetLink");
      hand_.disabled_collisions.emplace_back(link, target);
    } else {
      doc_.fail(l, "unknown collisionRule '" + r + "' (expected Off or OverlappingPair)");
    }
  }

  Joint readJoint(const tinyxml2::XMLElement& e, int chain) {
    Joint j;
    j.chain = chain;
    const std::string type = e.Attribute("type") ? e.Attribute("type") : "";
    if (type == "Revolute")
      j.type = JointType::Revolute;
    else if (type == "Prismatic")
      j.type = JointType::Prismatic;
    else
      doc_.fail(e, "unknown joint type '" + type + "' (expected Revolute or Prismatic)");

    const bool revolute = j.type == JointType::Revolute;
    const tinyxml2::XMLElement& variable = doc_.child(e, revolute ? "theta" : "d");
    const auto parsed = parseDofExpression(doc_.text(variable));
    if (!parsed.expression) doc_.fail(variable, parsed.error);
    const DofExpression& x = *parsed.expression;
    if (x.dof < 0 || x.dof >= static_cast<int>(hand_.dofs.size()))
      doc_.fail(variable, "refers to DOF " + std::to_string(x.dof) + " but the robot declares " +
                              std::to_string(hand_.dofs.size()) + " DOFs");
    j.dof = x.dof;
    j.ratio = x.ratio;
    j.offset = revolute ? x.offset * kDegToRad : x.offset;
    if (revolute)
      j.d = doc_.childLength(e, "d");
    else
      j.theta = doc_.childNumber(e, "theta") * kDegToRad;
    j.a = doc_.childLength(e, "a");
    j.alpha = doc_.childNumber(e, "alpha") * kDegToRad;
    const double unit = revolute ? kDegToRad : 1.0;  // prismatic limits are mm, unconverted
    j.min = doc_.childNumber(e, "minValue") * unit;
    j.max = doc_.childNumber(e, "maxValue") * unit;
    if (!(j.min <= j.max)) {
      const tinyxml2::XMLElement& lo = doc_.child(e, "minValue");
      const tinyxml2::XMLElement& hi = doc_.child(e, "maxValue");
      doc_.fail(e, "minValue " + doc_.text(lo) + " (line " + std::to_string(lo.GetLineNum()) +
                       ") is greater than maxValue " + doc_.text(hi) + " (line " +
                       std::to_string(hi.GetLineNum()) + ")");
    }
    if (!revolute) {
      doc_.checkLength(variable, j.offset);
      doc_.checkLength(doc_.child(e, "minValue"), j.min);
      doc_.checkLength(doc_.child(e, "maxValue"), j.max);
    }
    hand_.dofs[static_cast<std::size_t>(j.dof)].joints.push_back(hand_.jointCount());
    return j;
  }

  void computeDofRanges(const tinyxml2::XMLElement& root) {
    for (std::size_t i = 0; i < hand_.dofs.size(); ++i)
      if (hand_.dofs[i].joints.empty())
        doc_.fail(*dof_elements_[i], "DOF " + std::to_string(i) + " drives no joint");
    intersectJointLimits(hand_);
    for (std::size_t i = 0; i < hand_.dofs.size(); ++i) {
      Dof& dof = hand_.dofs[i];
      if (!std::isfinite(dof.min) || !std::isfinite(dof.max))
        doc_.fail(*dof_elements_[i], "the range of DOF " + std::to_string(i) +
                                         " is not finite (joint limits divided by the ratio)");
      if (!(dof.min <= dof.max))
        doc_.fail(*dof_elements_[i],
                  "the joint limits of DOF " + std::to_string(i) + " leave no common range");
      const double clamped = std::min(std::max(dof.default_value, dof.min), dof.max);
      if (clamped != dof.default_value)
        hand_.warnings.push_back(doc_.file().string() + ": defaultValue of DOF " +
                                 std::to_string(i) + " clamped into its range");
      dof.default_value = clamped;
    }
    (void)root;
  }

  int addLink(const tinyxml2::XMLElement& e, int chain, int index, int last_joint) {
    const std::string name = doc_.text(e);
    if (name.empty()) doc_.fail(e, "empty body file name");
    const std::filesystem::path body_file = existingOrCaseMatch(dir_ / "iv" / name, hand_.warnings);
    auto cached = bodies_.find(body_file.string());
    if (cached == bodies_.end()) {
      cached = bodies_.emplace(body_file.string(), loadBody(body_file, friction_)).first;
      for (const std::string& w : cached->second.warnings) hand_.warnings.push_back(w);
    }
    const BodyDescription& body = cached->second;
    Link link;
    link.name =
        chain < 0 ? "palm" : "chain" + std::to_string(chain) + "_link" + std::to_string(index);
    link.body = body_file.stem().string();
    link.source_file = body_file.string();
    link.chain = chain;
    link.index = index;
    link.last_joint = last_joint;
    link.mesh = body.mesh;
    link.material = body.material;
    link.mass_g = body.mass_g;
    link.cog = body.cog ? *body.cog : surfaceCentroid(body.mesh);
    hand_.links.push_back(std::move(link));
    return hand_.linkCount() - 1;
  }

  XmlDocument doc_;
  std::filesystem::path dir_;
  const FrictionTable& friction_;
  HandModel hand_;
  std::vector<const tinyxml2::XMLElement*> dof_elements_;
  std::map<std::string, BodyDescription> bodies_;
};
}  // namespace

HandModel loadHand(const std::filesystem::path& file, const FrictionTable& friction,
                   const HandFileOptions& options) {
  std::string extension = file.extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (extension == ".urdf") return loadUrdfHand(file, options, friction);
  if (extension == ".mjcf" || (extension == ".xml" && isMjcfFile(file)))
    return loadMjcfHand(file, options, friction);
  return HandReader(file, friction).read();
}

}  // namespace evograsp::io
