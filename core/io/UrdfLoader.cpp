#include "core/io/UrdfLoader.h"

#include <console_bridge/console.h>
#include <tinyxml2.h>
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>

#include "core/Errors.h"
#include "core/io/MeshLoader.h"
#include "core/io/UrdfGeometry.h"

namespace evograsp::io {

namespace {

// urdfdom reports through console_bridge's process-wide handler, not its return value: the
// messages of one parse are collected here (parses are serialised, as the handler is global).
class CollectingHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN)
      messages += (messages.empty() ? "" : "; ") + text;
  }
  std::string messages;
};

// The tree's shape, checked before urdfdom sees it: urdfdom links parents and children through
// shared pointers before it checks the tree, so a link with two parents or a loop of joints
// leaks the whole model (found by fuzz_urdf), and its message names neither joint.
void checkJointTree(const std::string& text, const std::filesystem::path& file) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS)
    throw LoadError(file.string(), "",
                    "not well-formed XML (line " + std::to_string(doc.ErrorLineNum()) + ")");
  const tinyxml2::XMLElement* robot = doc.FirstChildElement("robot");
  if (!robot) throw LoadError(file.string(), "", "no <robot> element");
  std::map<std::string, std::pair<std::string, std::string>> parent_of;  // child: joint, parent
  for (const auto* j = robot->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
    const auto* parent = j->FirstChildElement("parent");
    const auto* child = j->FirstChildElement("child");
    if (!parent || !child || !parent->Attribute("link") || !child->Attribute("link")) continue;
    const std::string name = j->Attribute("name") ? j->Attribute("name") : "";
    const std::string element =
        "joint '" + name + "' (line " + std::to_string(j->GetLineNum()) + ")";
    const std::string child_link = child->Attribute("link");
    const auto [known, fresh] =
        parent_of.emplace(child_link, std::pair(name, parent->Attribute("link")));
    if (!fresh)
      throw LoadError(file.string(), element,
                      "link '" + child_link + "' already has a parent, through joint '" +
                          known->second.first + "': a URDF is a tree");
  }
  for (const auto& entry : parent_of) {
    std::string link = entry.first;
    for (std::size_t steps = 0; parent_of.count(link); ++steps) {
      if (steps > parent_of.size())
        throw LoadError(file.string(), "joint '" + entry.second.first + "'",
                        "the joints form a loop through link '" + entry.first + "'");
      link = parent_of.at(link).second;
    }
  }
}

urdf::ModelInterfaceSharedPtr parseUrdf(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw LoadError(file.string(), "", "cannot open the file");
  std::stringstream text;
  text << in.rdbuf();
  checkJointTree(text.str(), file);
  static std::mutex parse_mutex;
  const std::lock_guard<std::mutex> lock(parse_mutex);
  CollectingHandler handler;
  console_bridge::useOutputHandler(&handler);
  urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(text.str());
  console_bridge::restorePreviousOutputHandler();
  if (!model)
    throw LoadError(file.string(), "robot",
                    "not a valid URDF" + (handler.messages.empty() ? "" : ": " + handler.messages));
  return model;
}

// A rotation taking z to the unit vector `axis`.
Eigen::Matrix3d zTo(const Eigen::Vector3d& axis) {
  return Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis).toRotationMatrix();
}

class UrdfReader {
 public:
  UrdfReader(const std::filesystem::path& file, const HandFileOptions& options,
             const FrictionTable& friction)
      : file_(file), options_(options), friction_(friction), sidecar_(readHandSidecar(file)) {
    package_paths_ = options.package_paths;
    if (const char* ros = std::getenv("ROS_PACKAGE_PATH")) {
      std::stringstream list(ros);
      for (std::string folder; std::getline(list, folder, ':');)
        if (!folder.empty()) package_paths_.emplace_back(folder);
    }
  }

  HandModel read() {
    const urdf::ModelInterfaceSharedPtr model = parseUrdf(file_);
    hand_.name = model->getName();
    hand_.type = "urdf";
    hand_.source_file = file_.string();
    hand_.source_format = "urdf";
    const std::string root_name = !options_.hand_root.empty()   ? options_.hand_root
                                  : !sidecar_.hand_root.empty() ? sidecar_.hand_root
                                                                : model->getRoot()->name;
    const urdf::LinkConstSharedPtr root = model->getLink(root_name);
    if (!root)
      throw LoadError(file_.string(), "link '" + root_name + "'",
                      "no such link for the hand's root (--hand-root)");
    for (const auto& [name, joint] : model->joints_) joints_by_name_[name] = joint.get();

    hand_.links.emplace_back();
    Link& palm = hand_.links.back();
    palm.name = "palm";
    palm.body = root->name;
    names_.links.push_back(root->name);
    addRigid(*root, Eigen::Isometry3d::Identity(), 0);
    if (hand_.links[0].mesh.empty())
      throw LoadError(file_.string(), "link '" + root->name + "'",
                      "the hand's root link and the links fixed to it have no geometry");
    finishRobotHand(hand_, names_, sidecar_, options_, friction_);
    return std::move(hand_);
  }

 private:
  // Merges `link` (at X in the frame of model link `target`) and the links fixed to it into
  // `target`; each movable joint leaving them starts a chain (target = palm) or continues the
  // target's chain.
  void addRigid(const urdf::Link& link, const Eigen::Isometry3d& X, int target) {
    TriangleMesh part = urdfLinkGeometry(link, file_, package_paths_, hand_.warnings);
    transformMesh(part, X);
    appendMesh(hand_.links[static_cast<std::size_t>(target)].mesh, part);
    for (const auto& joint : link.child_joints) {
      const urdf::LinkConstSharedPtr child = findChild(link, joint->child_link_name);
      const Eigen::Isometry3d origin = urdfPoseMm(joint->parent_to_joint_origin_transform);
      if (joint->type == urdf::Joint::FIXED) {
        addRigid(*child, X * origin, target);
        continue;
      }
      addMovable(*joint, *child, X * origin, target);
    }
  }

  void addMovable(const urdf::Joint& urdf_joint, const urdf::Link& child,
                  const Eigen::Isometry3d& X_target_joint, int target) {
    const std::string element = "joint '" + urdf_joint.name + "'";
    const bool revolute =
        urdf_joint.type == urdf::Joint::REVOLUTE || urdf_joint.type == urdf::Joint::CONTINUOUS;
    if (!revolute && urdf_joint.type != urdf::Joint::PRISMATIC)
      throw LoadError(file_.string(), element,
                      "unsupported joint type (expected revolute, continuous, prismatic or fixed)");
    int chain = hand_.links[static_cast<std::size_t>(target)].chain;
    if (chain < 0) {
      chain = static_cast<int>(hand_.chains.size());
      hand_.chains.emplace_back();
      hand_.chains.back().first_joint = hand_.jointCount();
    } else if (hand_.jointCount() != chain_end_joint_[static_cast<std::size_t>(chain)]) {
      throw LoadError(file_.string(), element,
                      "a second moving joint leaves a finger link: EvoGrasp hands are a palm "
                      "with serial fingers (choose another --hand-root?)");
    }
    const Eigen::Vector3d axis(urdf_joint.axis.x, urdf_joint.axis.y, urdf_joint.axis.z);
    if (!axis.allFinite() || axis.norm() < 1e-9)
      throw LoadError(file_.string(), element, "the joint axis must be a non-zero vector");
    const Eigen::Matrix3d R_axis = zTo(axis.normalized());

    Joint joint = jointFor(urdf_joint, element, revolute);
    joint.chain = chain;
    joint.X_pre = X_target_joint;
    joint.X_pre.linear() = X_target_joint.linear() * R_axis;
    hand_.joints.push_back(joint);
    Chain& c = hand_.chains[static_cast<std::size_t>(chain)];
    c.joint_count = hand_.jointCount() - c.first_joint;
    if (chain_end_joint_.size() <= static_cast<std::size_t>(chain))
      chain_end_joint_.resize(static_cast<std::size_t>(chain) + 1);
    chain_end_joint_[static_cast<std::size_t>(chain)] = hand_.jointCount();

    Link link;
    link.name = "chain" + std::to_string(chain) + "_link" + std::to_string(c.links.size());
    link.body = child.name;
    link.source_file = file_.string();
    link.chain = chain;
    link.index = static_cast<int>(c.links.size());
    link.last_joint = hand_.jointCount() - 1;
    if (child.inertial && child.inertial->mass > 0) link.mass_g = child.inertial->mass * 1000.0;
    hand_.links.push_back(link);
    names_.links.push_back(child.name);
    const int index = hand_.linkCount() - 1;
    c.links.push_back(index);
    // The link's frame is the URDF child frame turned by R_axis, so its geometry turns back.
    Eigen::Isometry3d X_link_child = Eigen::Isometry3d::Identity();
    X_link_child.linear() = R_axis.transpose();
    addRigid(child, X_link_child, index);
  }

  Joint jointFor(const urdf::Joint& j, const std::string& element, bool revolute) {
    Joint joint;
    joint.type = revolute ? JointType::Revolute : JointType::Prismatic;
    const double unit = revolute ? 1.0 : kUrdfMetreToMm;
    double lower = -M_PI, upper = M_PI;
    if (j.type != urdf::Joint::CONTINUOUS) {
      if (!j.limits) throw LoadError(file_.string(), element, "a <limit> is required");
      lower = j.limits->lower * unit;
      upper = j.limits->upper * unit;
    }
    if (!std::isfinite(lower) || !std::isfinite(upper))
      throw LoadError(file_.string(), element, "joint limits must be finite");
    if (!(lower <= upper))
      throw LoadError(file_.string(), element,
                      "lower limit " + std::to_string(lower) + " is above upper limit " +
                          std::to_string(upper));
    // A mimic joint follows the joint it mimics (through any chain of mimics): value =
    // multiplier × DOF, plus the offset in the DH variable.
    double ratio = 1.0, offset = 0.0;
    const urdf::Joint* source = &j;
    for (int depth = 0; source->mimic; ++depth) {
      const auto found = joints_by_name_.find(source->mimic->joint_name);
      if (found == joints_by_name_.end() || depth > 64)
        throw LoadError(file_.string(), element,
                        "mimics joint '" + source->mimic->joint_name +
                            "', which does not exist (or the mimics form a loop)");
      if (!std::isfinite(source->mimic->multiplier) || !std::isfinite(source->mimic->offset) ||
          source->mimic->multiplier == 0)
        throw LoadError(file_.string(), element, "mimic multiplier and offset must be finite");
      offset += ratio * source->mimic->offset * unit;
      ratio *= source->mimic->multiplier;
      source = found->second;
    }
    joint.dof = dofFor(*source, element);
    joint.ratio = ratio;
    joint.offset = offset;
    joint.min = lower - offset;
    joint.max = upper - offset;
    hand_.dofs[static_cast<std::size_t>(joint.dof)].joints.push_back(hand_.jointCount());
    return joint;
  }

  int dofFor(const urdf::Joint& source, const std::string& element) {
    const auto known = dof_of_joint_.find(source.name);
    if (known != dof_of_joint_.end()) return known->second;
    if (source.type == urdf::Joint::FIXED || source.type == urdf::Joint::FLOATING ||
        source.type == urdf::Joint::PLANAR)
      throw LoadError(file_.string(), element,
                      "mimics joint '" + source.name + "', which does not move along one axis");
    Dof dof;
    const auto closing = sidecar_.closing.find(source.name);
    dof.default_velocity = closing == sidecar_.closing.end() ? 1.0 : closing->second;
    // Informational only (nothing plans with it): URDF's N·m or N as given.
    dof.max_effort = source.limits ? source.limits->effort : 0.0;
    hand_.dofs.push_back(dof);
    names_.dof_joints.push_back(source.name);
    const int index = hand_.dofCount() - 1;
    dof_of_joint_[source.name] = index;
    return index;
  }

  urdf::LinkConstSharedPtr findChild(const urdf::Link& link, const std::string& name) const {
    for (const auto& child : link.child_links)
      if (child->name == name) return child;
    throw LoadError(file_.string(), "link '" + link.name + "'",
                    "child link '" + name + "' is missing");
  }

  std::filesystem::path file_;
  const HandFileOptions& options_;
  const FrictionTable& friction_;
  HandSidecar sidecar_;
  std::vector<std::filesystem::path> package_paths_;
  HandModel hand_;
  RobotFileNames names_;
  std::map<std::string, const urdf::Joint*> joints_by_name_;
  std::map<std::string, int> dof_of_joint_;
  std::vector<int> chain_end_joint_;
};

}  // namespace

HandModel loadUrdfHand(const std::filesystem::path& file, const HandFileOptions& options,
                       const FrictionTable& friction) {
  return UrdfReader(file, options, friction).read();
}

}  // namespace evograsp::io
