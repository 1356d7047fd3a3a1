#include "core/io/HandSidecar.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/Errors.h"
#include "core/io/EigenGraspLoader.h"
#include "core/io/FileCheck.h"
#include "core/io/MeshLoader.h"
#include "core/io/VirtualContactLoader.h"

namespace evograsp::io {

namespace {

Eigen::Vector3d vector3(const nlohmann::json& j, const std::string& file, const std::string& key) {
  if (!j.is_array() || j.size() != 3)
    throw LoadError(file, key, "expected an array of three numbers");
  Eigen::Vector3d v;
  for (int k = 0; k < 3; ++k) {
    if (!j[static_cast<std::size_t>(k)].is_number())
      throw LoadError(file, key, "expected an array of three numbers");
    v[k] = j[static_cast<std::size_t>(k)].get<double>();
  }
  if (!v.allFinite()) throw LoadError(file, key, "must be finite");
  return v;
}

std::string text(const nlohmann::json& j, const std::string& file, const std::string& key) {
  if (!j.is_string() || j.get<std::string>().empty())
    throw LoadError(file, key, "expected a non-empty string");
  return j.get<std::string>();
}

void readEntry(HandSidecar& s, const std::string& key, const nlohmann::json& value) {
  const std::string name = s.file.string();
  const std::filesystem::path dir = s.file.parent_path();
  if (key == "hand_root") {
    s.hand_root = text(value, name, key);
  } else if (key == "approach_direction") {
    s.approach_direction = vector3(value, name, key);
  } else if (key == "approach_reference_mm") {
    s.approach_reference = vector3(value, name, key);
  } else if (key == "material") {
    s.material = text(value, name, key);
  } else if (key == "link_materials" && value.is_object()) {
    for (const auto& [link, material] : value.items())
      s.link_materials[link] = text(material, name, key + "." + link);
  } else if (key == "closing" && value.is_object()) {
    for (const auto& [joint, sign] : value.items()) {
      if (!sign.is_number() || !std::isfinite(sign.get<double>()))
        throw LoadError(name, "closing." + joint, "expected a number (+1 or -1: its side)");
      s.closing[joint] = sign.get<double>();
    }
  } else if (key == "dof_order" && value.is_array()) {
    for (const auto& joint : value) s.dof_order.push_back(text(joint, name, key));
  } else if (key == "eigengrasps") {
    s.eigengrasps = dir / text(value, name, key);
  } else if (key == "virtual_contacts") {
    s.virtual_contacts = dir / text(value, name, key);
  } else if (key == "disabled_collisions" && value.is_array()) {
    for (const auto& pair : value) {
      if (!pair.is_array() || pair.size() != 2)
        throw LoadError(name, key, "expected pairs of link names");
      s.disabled_collisions.emplace_back(text(pair[0], name, key), text(pair[1], name, key));
    }
  } else {
    throw LoadError(name, key,
                    "unknown or mistyped key (expected hand_root, approach_direction, "
                    "approach_reference_mm, closing, material, link_materials, dof_order, "
                    "eigengrasps, virtual_contacts or disabled_collisions)");
  }
}

// A finger link with nothing to collide or touch (a frame between two joints) only carries
// the chain's kinematics, which its joints keep; the later links keep their last joints.
void dropLinksWithoutGeometry(HandModel& hand, std::vector<std::string>& link_names) {
  std::vector<int> new_index(hand.links.size(), -1);
  std::vector<Link> kept;
  std::vector<std::string> kept_names;
  for (std::size_t l = 0; l < hand.links.size(); ++l) {
    if (l > 0 && hand.links[l].mesh.empty()) continue;
    new_index[l] = static_cast<int>(kept.size());
    kept.push_back(std::move(hand.links[l]));
    kept_names.push_back(link_names[l]);
  }
  hand.links = std::move(kept);
  link_names = std::move(kept_names);
  for (Chain& chain : hand.chains) {
    std::vector<int> links;
    for (const int l : chain.links)
      if (new_index[static_cast<std::size_t>(l)] >= 0) {
        const int index = new_index[static_cast<std::size_t>(l)];
        Link& link = hand.links[static_cast<std::size_t>(index)];
        link.index = static_cast<int>(links.size());
        link.name = "chain" + std::to_string(link.chain) + "_link" + std::to_string(link.index);
        links.push_back(index);
      }
    chain.links = std::move(links);
  }
}

int linkNamed(const std::vector<std::string>& names, const std::string& name,
              const HandSidecar& sidecar) {
  const auto found = std::find(names.begin(), names.end(), name);
  if (found == names.end())
    throw LoadError(sidecar.file.string(), "disabled_collisions",
                    "no link with geometry is named '" + name + "'");
  return static_cast<int>(found - names.begin());
}

// Puts the DOFs in the order the sidecar names their driving joints.
void orderDofs(HandModel& hand, RobotFileNames& names, const HandSidecar& sidecar) {
  if (sidecar.dof_order.empty()) return;
  const std::string file = sidecar.file.string();
  if (sidecar.dof_order.size() != hand.dofs.size())
    throw LoadError(file, "dof_order",
                    "names " + std::to_string(sidecar.dof_order.size()) +
                        " joints, but the hand has " + std::to_string(hand.dofs.size()) + " DOFs");
  std::vector<int> old_of_new;
  for (const std::string& joint : sidecar.dof_order) {
    const auto found = std::find(names.dof_joints.begin(), names.dof_joints.end(), joint);
    if (found == names.dof_joints.end())
      throw LoadError(file, "dof_order", "'" + joint + "' is not a joint that drives a DOF");
    old_of_new.push_back(static_cast<int>(found - names.dof_joints.begin()));
  }
  std::vector<int> new_of_old(hand.dofs.size(), -1);
  for (std::size_t n = 0; n < old_of_new.size(); ++n) {
    if (new_of_old[static_cast<std::size_t>(old_of_new[n])] >= 0)
      throw LoadError(file, "dof_order", "'" + sidecar.dof_order[n] + "' is named twice");
    new_of_old[static_cast<std::size_t>(old_of_new[n])] = static_cast<int>(n);
  }
  std::vector<Dof> dofs;
  std::vector<std::string> dof_joints;
  for (const int old : old_of_new) {
    dofs.push_back(hand.dofs[static_cast<std::size_t>(old)]);
    dof_joints.push_back(names.dof_joints[static_cast<std::size_t>(old)]);
  }
  hand.dofs = std::move(dofs);
  names.dof_joints = std::move(dof_joints);
  for (Joint& joint : hand.joints) joint.dof = new_of_old[static_cast<std::size_t>(joint.dof)];
}

void setMaterials(HandModel& hand, const RobotFileNames& names, const HandSidecar& sidecar,
                  const FrictionTable& friction) {
  const std::string file = sidecar.file.string();
  Material fallback;
  if (!sidecar.material.empty()) fallback.name = sidecar.material;
  if (!friction.knows(fallback.name))
    throw LoadError(file, "material", "unknown material '" + fallback.name + "'");
  for (std::size_t l = 0; l < hand.links.size(); ++l) hand.links[l].material = fallback;
  for (const auto& [link, material] : sidecar.link_materials) {
    if (!friction.knows(material))
      throw LoadError(file, "link_materials." + link, "unknown material '" + material + "'");
    const auto found = std::find(names.links.begin(), names.links.end(), link);
    if (found == names.links.end())
      throw LoadError(file, "link_materials." + link, "no link with geometry has this name");
    hand.links[static_cast<std::size_t>(found - names.links.begin())].material.name = material;
  }
}

}  // namespace

HandSidecar readHandSidecar(const std::filesystem::path& description) {
  HandSidecar s;
  std::filesystem::path file = description;
  file.replace_extension(".evograsp.json");
  if (!fileExists(file)) return s;
  s.file = file;
  nlohmann::json j;
  try {
    std::ifstream in(file);
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw LoadError(file.string(), "", std::string("not valid JSON: ") + e.what());
  }
  if (!j.is_object()) throw LoadError(file.string(), "", "expected a JSON object");
  for (const auto& [key, value] : j.items()) readEntry(s, key, value);
  return s;
}

std::string handSidecarJson(const HandSidecar& s) {
  nlohmann::json j = nlohmann::json::object();
  const auto vec = [](const Eigen::Vector3d& v) { return nlohmann::json{v.x(), v.y(), v.z()}; };
  if (!s.hand_root.empty()) j["hand_root"] = s.hand_root;
  if (s.approach_direction) j["approach_direction"] = vec(*s.approach_direction);
  if (s.approach_reference) j["approach_reference_mm"] = vec(*s.approach_reference);
  if (!s.closing.empty()) j["closing"] = s.closing;
  if (!s.material.empty()) j["material"] = s.material;
  if (!s.link_materials.empty()) j["link_materials"] = s.link_materials;
  if (!s.dof_order.empty()) j["dof_order"] = s.dof_order;
  if (!s.eigengrasps.empty()) j["eigengrasps"] = s.eigengrasps.generic_string();
  if (!s.virtual_contacts.empty()) j["virtual_contacts"] = s.virtual_contacts.generic_string();
  for (const auto& [a, b] : s.disabled_collisions) j["disabled_collisions"].push_back({a, b});
  return j.dump(2) + "\n";
}

void finishRobotHand(HandModel& hand, RobotFileNames& names, const HandSidecar& sidecar,
                     const HandFileOptions& options, const FrictionTable& friction) {
  const std::string file = hand.source_file;
  intersectJointLimits(hand);
  for (std::size_t i = 0; i < hand.dofs.size(); ++i) {
    Dof& dof = hand.dofs[i];
    if (!(dof.min <= dof.max))
      throw LoadError(file, "joint '" + names.dof_joints[i] + "'",
                      "the joints coupled to it leave no common range");
    dof.default_value = std::min(std::max(0.0, dof.min), dof.max);
  }
  if (hand.dofs.empty()) throw LoadError(file, "", "no movable joint leaves the hand's root");
  dropLinksWithoutGeometry(hand, names.links);
  for (Link& link : hand.links) {
    checkMeshExtent(link.mesh, file);
    link.cog = surfaceCentroid(link.mesh);
  }
  setMaterials(hand, names, sidecar, friction);
  orderDofs(hand, names, sidecar);
  const Eigen::Vector3d direction = options.approach_direction   ? *options.approach_direction
                                    : sidecar.approach_direction ? *sidecar.approach_direction
                                                                 : Eigen::Vector3d::UnitZ();
  if (direction.norm() < 1e-9)
    throw LoadError(file, "approach_direction", "must be a non-zero vector");
  hand.X_HA = approachFrame(sidecar.approach_reference.value_or(Eigen::Vector3d::Zero()),
                            direction.normalized());
  if (!sidecar.eigengrasps.empty()) {
    hand.eigengrasps =
        loadEigenGrasps(sidecar.eigengrasps, hand.dofMin(), hand.dofMax(), hand.warnings);
    hand.eigengrasp_source = sidecar.eigengrasps.string();
  } else {
    hand.eigengrasps = EigenGraspBasis::identity(hand.dofMin(), hand.dofMax());
  }
  if (!sidecar.virtual_contacts.empty())
    hand.virtual_contacts = loadVirtualContacts(sidecar.virtual_contacts, hand);
  for (const auto& [a, b] : sidecar.disabled_collisions)
    hand.disabled_collisions.emplace_back(linkNamed(names.links, a, sidecar),
                                          linkNamed(names.links, b, sidecar));
}

}  // namespace evograsp::io
