#include "core/io/ObjectLoader.h"

#include "core/Errors.h"
#include "core/io/BodyLoader.h"
#include "core/io/MeshLoader.h"

namespace evograsp::io {

ObjectModel loadObject(const std::filesystem::path& file, const ObjectLoadOptions& options,
                       const FrictionTable& friction) {
  ObjectModel object;
  object.name = file.stem().string();
  object.source_file = file.string();
  std::optional<Eigen::Vector3d> cog;
  if (file.extension() == ".xml") {
    BodyDescription body = loadBody(file, friction);
    object.mesh = std::move(body.mesh);
    object.material = body.material;
    object.mass_g = body.mass_g;
    cog = body.cog;
    object.warnings = std::move(body.warnings);
  } else {
    if (!(options.bare_mesh_scale > 0))
      throw LoadError(file.string(), "", "mesh scale must be positive");
    if (!friction.knows(options.bare_mesh_material))
      throw LoadError(file.string(), "", "unknown material '" + options.bare_mesh_material + "'");
    object.mesh = loadMesh(file);
    for (auto& v : object.mesh.vertices) v *= options.bare_mesh_scale;
    checkMeshExtent(object.mesh, file.string());
    object.material.name = options.bare_mesh_material;
  }
  object.cog = cog ? *cog : surfaceCentroid(object.mesh);
  object.max_radius = maxRadius(object.mesh, object.cog);
  if (!(object.max_radius > 0))
    throw LoadError(file.string(), "", "the mesh has no extent (all vertices coincide)");
  return object;
}

}  // namespace evograsp::io
