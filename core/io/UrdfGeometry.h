#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <urdf_model/link.h>

#include "core/geometry/TriangleMesh.h"

namespace evograsp::io {

// URDF lengths are metres; EvoGrasp's are millimetres.
inline constexpr double kUrdfMetreToMm = 1000.0;

// `package://NAME/REST` against the folders given (each holding package NAME, or being it),
// `file://PATH`, or a path relative to the URDF's folder. Throws LoadError naming the URDF, the
// link and the folders searched when nothing exists there.
std::filesystem::path resolveUrdfMesh(const std::string& uri, const std::filesystem::path& urdf,
                                      const std::string& link,
                                      const std::vector<std::filesystem::path>& package_paths);

// A link's collision geometry (its visual geometry, with a warning, when it has none) in the
// link frame, millimetres: meshes through loadMesh with their scale, boxes, cylinders and
// spheres meshed here. Empty when the link has neither.
TriangleMesh urdfLinkGeometry(const urdf::Link& link, const std::filesystem::path& urdf,
                              const std::vector<std::filesystem::path>& package_paths,
                              std::vector<std::string>& warnings);

// A URDF pose (metres) as an isometry in millimetres.
Eigen::Isometry3d urdfPoseMm(const urdf::Pose& pose);

}  // namespace evograsp::io
