#include "core/io/UrdfGeometry.h"

#include <cmath>

#include "core/Errors.h"
#include "core/geometry/PrimitiveMeshes.h"
#include "core/io/FileCheck.h"
#include "core/io/MeshLoader.h"

namespace evograsp::io {

namespace {

[[noreturn]] void fail(const std::filesystem::path& urdf, const std::string& link,
                       const std::string& message) {
  throw LoadError(urdf.string(), "link '" + link + "'", message);
}

double positive(double metres, const std::filesystem::path& urdf, const std::string& link,
                const char* what) {
  if (!(metres > 0) || !std::isfinite(metres))
    fail(urdf, link,
         std::string(what) + " must be positive and finite, got " + std::to_string(metres));
  return metres * kUrdfMetreToMm;
}

TriangleMesh geometryMesh(const urdf::Geometry& geometry, const std::filesystem::path& urdf,
                          const std::string& link,
                          const std::vector<std::filesystem::path>& package_paths) {
  switch (geometry.type) {
    case urdf::Geometry::BOX: {
      const auto& box = static_cast<const urdf::Box&>(geometry);
      return boxPrimitive({positive(box.dim.x, urdf, link, "box size"),
                           positive(box.dim.y, urdf, link, "box size"),
                           positive(box.dim.z, urdf, link, "box size")});
    }
    case urdf::Geometry::CYLINDER: {
      const auto& c = static_cast<const urdf::Cylinder&>(geometry);
      return cylinderPrimitive(positive(c.radius, urdf, link, "cylinder radius"),
                               positive(c.length, urdf, link, "cylinder length"));
    }
    case urdf::Geometry::SPHERE: {
      const auto& s = static_cast<const urdf::Sphere&>(geometry);
      return spherePrimitive(positive(s.radius, urdf, link, "sphere radius"));
    }
    case urdf::Geometry::MESH: {
      const auto& m = static_cast<const urdf::Mesh&>(geometry);
      const std::filesystem::path file = resolveUrdfMesh(m.filename, urdf, link, package_paths);
      TriangleMesh mesh;
      try {
        mesh = loadMesh(file);
      } catch (const LoadError& e) {
        fail(urdf, link, std::string("mesh: ") + e.what());
      }
      const Eigen::Vector3d scale =
          Eigen::Vector3d(m.scale.x, m.scale.y, m.scale.z) * kUrdfMetreToMm;
      if (!scale.allFinite() || (scale.array() == 0).any())
        fail(urdf, link, "mesh scale must be finite and non-zero");
      for (auto& v : mesh.vertices) v = v.cwiseProduct(scale);
      // A mirroring scale turns the faces inside out; turn them back.
      if (scale.prod() < 0)
        for (auto& t : mesh.triangles) std::swap(t[1], t[2]);
      return mesh;
    }
  }
  fail(urdf, link, "unknown geometry type");
}

}  // namespace

Eigen::Isometry3d urdfPoseMm(const urdf::Pose& pose) {
  double x, y, z, w;
  pose.rotation.getQuaternion(x, y, z, w);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Quaterniond(w, x, y, z).normalized().toRotationMatrix();
  X.translation() =
      kUrdfMetreToMm * Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return X;
}

std::filesystem::path resolveUrdfMesh(const std::string& uri, const std::filesystem::path& urdf,
                                      const std::string& link,
                                      const std::vector<std::filesystem::path>& package_paths) {
  const std::string package_scheme = "package://", file_scheme = "file://";
  if (uri.rfind(file_scheme, 0) == 0) return uri.substr(file_scheme.size());
  if (uri.rfind(package_scheme, 0) != 0) {
    const std::filesystem::path relative(uri);
    return relative.is_absolute() ? relative : urdf.parent_path() / relative;
  }
  const std::string rest = uri.substr(package_scheme.size());
  const auto slash = rest.find('/');
  const std::string package = rest.substr(0, slash);
  const std::string inside = slash == std::string::npos ? "" : rest.substr(slash + 1);
  std::string searched;
  for (const auto& folder : package_paths) {
    for (const auto& root : {folder / package, folder}) {
      if (root == folder && folder.filename() != package) continue;
      const std::filesystem::path candidate = root / inside;
      if (fileExists(candidate)) return candidate;
    }
    searched += (searched.empty() ? "" : ", ") + folder.string();
  }
  fail(urdf, link,
       "cannot resolve '" + uri + "': package '" + package + "' not found in " +
           (searched.empty() ? std::string("any folder (give --package-path or ROS_PACKAGE_PATH)")
                             : searched));
}

TriangleMesh urdfLinkGeometry(const urdf::Link& link, const std::filesystem::path& urdf,
                              const std::vector<std::filesystem::path>& package_paths,
                              std::vector<std::string>& warnings) {
  // Collision and visual elements both carry a geometry and its origin.
  const auto merged = [&](const auto& elements) {
    TriangleMesh out;
    for (const auto& element : elements) {
      if (!element || !element->geometry) continue;
      TriangleMesh part = geometryMesh(*element->geometry, urdf, link.name, package_paths);
      transformMesh(part, urdfPoseMm(element->origin));
      appendMesh(out, part);
    }
    return out;
  };
  TriangleMesh out = merged(link.collision_array);
  if (!out.empty() || link.visual_array.empty()) return out;
  out = merged(link.visual_array);
  if (!out.empty())
    warnings.push_back(urdf.string() + ": link '" + link.name +
                       "' has no collision geometry; its visual geometry is used instead");
  return out;
}

}  // namespace evograsp::io
