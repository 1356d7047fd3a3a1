#pragma once

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

namespace evograsp::test {

// A pose as graspit-results stores it: {"t_mm": [x, y, z], "q_wxyz": [w, x, y, z]}.
inline Eigen::Isometry3d poseFromJson(const nlohmann::json& pose) {
  const auto& t = pose["t_mm"];
  const auto& q = pose["q_wxyz"];
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
  X.translation() = Eigen::Vector3d(t[0], t[1], t[2]);
  return X;
}

}  // namespace evograsp::test
