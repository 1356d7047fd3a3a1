#include "core/io/BodyLoader.h"

#include <tinyxml2.h>

#include "core/Errors.h"
#include "core/io/FileNameFallback.h"
#include "core/io/MeshLoader.h"
#include "core/io/XmlDocument.h"

namespace evograsp::io {

BodyDescription loadBody(const std::filesystem::path& file, const FrictionTable& friction) {
  XmlDocument doc(file);
  const tinyxml2::XMLElement& root = doc.root("root");
  BodyDescription body;

  if (const auto* material = root.FirstChildElement("material")) {
    body.material.name = doc.text(*material);
    if (!friction.knows(body.material.name)) {
      std::string known;
      for (const auto& n : friction.names()) known += (known.empty() ? "" : ", ") + n;
      doc.fail(*material, "unknown material '" + body.material.name + "' (known: " + known + ")");
    }
  }
  if (const auto youngs = doc.optionalChildNumber(root, "youngs")) {
    if (*youngs <= 0) doc.fail(doc.child(root, "youngs"), "Young's modulus must be positive");
    body.material.youngs_pa = *youngs;
  }
  if (const auto mass = doc.optionalChildNumber(root, "mass")) {
    if (*mass <= 0) doc.fail(doc.child(root, "mass"), "mass must be positive");
    body.mass_g = *mass;
  }
  if (const auto* cog = root.FirstChildElement("cog")) body.cog = doc.position(*cog);

  const tinyxml2::XMLElement& geometry = doc.child(root, "geometryFile");
  const std::string type = geometry.Attribute("type") ? geometry.Attribute("type") : "Inventor";
  if (type != "Inventor" && type != "off" && type != "ply" && type != "mesh")
    doc.fail(geometry,
             "unknown geometry type '" + type + "' (expected Inventor, off, ply or mesh)");
  const std::string geometry_name = doc.text(geometry);
  if (geometry_name.empty()) doc.fail(geometry, "empty geometry file name");
  const std::filesystem::path geometry_file =
      existingOrCaseMatch(file.parent_path() / geometry_name, body.warnings);
  try {
    body.mesh = loadMesh(geometry_file);
  } catch (const LoadError& e) {
    // Say which body asked for the mesh, and why it failed.
    throw LoadError(file.string(), "geometryFile", e.what());
  }

  Eigen::Vector3d scale = Eigen::Vector3d::Ones();
  if (const auto s = doc.optionalChildNumber(root, "geometryScaling")) scale.setConstant(*s);
  const char* axis_names[3] = {"geometryScalingX", "geometryScalingY", "geometryScalingZ"};
  for (int k = 0; k < 3; ++k)
    if (const auto s = doc.optionalChildNumber(root, axis_names[k])) scale[k] = *s;
  if ((scale.array() <= 0).any()) doc.fail(root, "geometry scaling must be positive");
  for (auto& v : body.mesh.vertices) v = v.cwiseProduct(scale);

  if (const auto* offset = root.FirstChildElement("geometryOffset")) {
    const tinyxml2::XMLElement& transform = doc.child(*offset, "transform");
    transformMesh(body.mesh, doc.transform(transform));
  }
  checkMeshExtent(body.mesh, file.string());
  return body;
}

}  // namespace evograsp::io
