#pragma once

#include <filesystem>

#include "core/model/Material.h"
#include "core/model/ObjectModel.h"

namespace evograsp::io {

struct ObjectLoadOptions {
  // Bare meshes carry no unit; they are read as millimetres times this factor (1000 for a mesh
  // in metres, as GraspIt!'s default.xml assumes). GraspIt! body files set their own scaling.
  double bare_mesh_scale = 1.0;
  std::string bare_mesh_material = "wood";
};

// Reads an object: a GraspIt! body XML (material, cog, geometry ...) or any mesh file assimp or
// Coin reads. The cog defaults to the surface centroid; max_radius is always computed, as in
// GraspIt!. Throws LoadError naming the file.
ObjectModel loadObject(const std::filesystem::path& file, const ObjectLoadOptions& options = {},
                       const FrictionTable& friction = {});

}  // namespace evograsp::io
