#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/geometry/TriangleMesh.h"
#include "core/model/Material.h"

namespace evograsp {

// An object to grasp: a triangle mesh in its own frame (mm) with a material. Immutable after
// loading; derived acceleration data (distance field, BVH) is built separately.
struct ObjectModel {
  std::string name;
  std::string source_file;
  TriangleMesh mesh;
  Material material;
  double mass_g = 300.0;
  Eigen::Vector3d cog = Eigen::Vector3d::Zero();  // declared, else the surface centroid
  double max_radius = 0.0;  // largest vertex distance from the cog: GraspIt!'s torque scale
  std::vector<std::string> warnings;  // problems the loader worked around
};

}  // namespace evograsp
