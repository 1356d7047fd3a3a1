#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/model/HandModel.h"
#include "core/model/Material.h"

namespace evograsp::io {

// What URDF and MJCF files do not say about a hand. Each field, when set, wins over the sidecar
// file NAME.evograsp.json beside NAME.urdf or NAME.xml.
struct HandFileOptions {
  // Folders that `package://NAME/...` resolves against: each holds package NAME as a
  // subfolder or is package NAME itself. ROS_PACKAGE_PATH's folders are searched after these.
  std::vector<std::filesystem::path> package_paths;
  std::string hand_root;  // the link (URDF) or body (MJCF) that is the palm; empty: the root
  std::optional<Eigen::Vector3d> approach_direction;  // in the palm frame; default +z
};

// The sidecar NAME.evograsp.json. Every key is optional:
//   "hand_root"              the palm's link or body name
//   "approach_direction"     [x, y, z] in the palm frame
//   "approach_reference_mm"  [x, y, z]
//   "closing"                {"joint": v}: the DOF's closing velocity, its sign the side of the
//                            range it closes toward (default +1); 0: autoGrasp leaves it
//   "material"               the material of every link without an entry in "link_materials"
//   "link_materials"         {"link or body": "material"}
//   "dof_order"              ["joint", ...]: the DOFs' order, by the joint that drives each
//   "eigengrasps"            a GraspIt! eigengrasp file, relative to the sidecar
//   "virtual_contacts"       a GraspIt! virtual-contact file, relative to the sidecar
//   "disabled_collisions"    [["link or body", "link or body"], ...]
struct HandSidecar {
  std::filesystem::path file;  // empty when there is none
  std::string hand_root;
  std::optional<Eigen::Vector3d> approach_direction, approach_reference;
  std::map<std::string, double> closing;
  std::string material;
  std::map<std::string, std::string> link_materials;
  std::vector<std::string> dof_order;
  std::filesystem::path eigengrasps, virtual_contacts;
  std::vector<std::pair<std::string, std::string>> disabled_collisions;
};

// The sidecar beside `description` (its extension replaced by .evograsp.json), or an empty one.
// Throws LoadError naming the sidecar and the key of the first problem.
HandSidecar readHandSidecar(const std::filesystem::path& description);

// The sidecar's text for `sidecar` (paths written relative to the sidecar's folder as given).
std::string handSidecarJson(const HandSidecar& sidecar);

// What a URDF or MJCF reader knows besides the model it builds: the name of the joint that
// drives each DOF, and the file's name of each link (its URDF link or MJCF body).
struct RobotFileNames {
  std::vector<std::string> dof_joints;
  std::vector<std::string> links;
};

// The steps URDF and MJCF hands share once their links, joints and DOFs are built: DOF ranges
// from the joint limits (checked), links without geometry dropped, materials, the approach
// frame, the DOF order, eigengrasps (the sidecar's, or identity) and virtual contacts.
void finishRobotHand(HandModel& hand, RobotFileNames& names, const HandSidecar& sidecar,
                     const HandFileOptions& options, const FrictionTable& friction);

}  // namespace evograsp::io
