#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry/TriangleMesh.h"
#include "core/model/Material.h"

namespace evograsp::io {

// What a GraspIt! body file (<root> with material, mass, cog, geometryFile, ...) describes.
struct BodyDescription {
  TriangleMesh mesh;  // scaled and offset as the file says, mm
  Material material;
  double mass_g = 300.0;
  std::optional<Eigen::Vector3d> cog;
  std::vector<std::string> warnings;  // problems worked around (a geometry file's letter case)
};

// Reads a body XML and its geometry. Materials must be known to `friction` (GraspIt! rejects
// unknown names too). Throws LoadError naming the file and element.
BodyDescription loadBody(const std::filesystem::path& file, const FrictionTable& friction = {});

}  // namespace evograsp::io
