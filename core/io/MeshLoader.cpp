#include "core/io/MeshLoader.h"

#include <Inventor/SbMatrix.h>
#include <Inventor/SoDB.h>
#include <Inventor/SoInput.h>
#include <Inventor/SoPrimitiveVertex.h>
#include <Inventor/actions/SoCallbackAction.h>
#include <Inventor/nodes/SoSeparator.h>
#include <Inventor/nodes/SoShape.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <assimp/Importer.hpp>
#include <cctype>
#include <map>
#include <mutex>
#include <tuple>

#include "core/Errors.h"

namespace evograsp::io {

namespace {

// Collects triangles and merges bit-identical vertices (Coin hands out a triangle soup).
class MeshBuilder {
 public:
  void addTriangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
    const Eigen::Vector3i t(index(a), index(b), index(c));
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) return;  // collapsed: no surface
    mesh_.triangles.push_back(t);
  }
  TriangleMesh take() { return std::move(mesh_); }

 private:
  int index(const Eigen::Vector3d& p) {
    const auto key = std::make_tuple(p.x(), p.y(), p.z());
    const auto [it, inserted] = ids_.emplace(key, static_cast<int>(mesh_.vertices.size()));
    if (inserted) mesh_.vertices.push_back(p);
    return it->second;
  }
  TriangleMesh mesh_;
  std::map<std::tuple<double, double, double>, int> ids_;
};

struct CoinTriangleSink {
  MeshBuilder builder;
};

void coinTriangle(void* data, SoCallbackAction* action, const SoPrimitiveVertex* v1,
                  const SoPrimitiveVertex* v2, const SoPrimitiveVertex* v3) {
  auto* sink = static_cast<CoinTriangleSink*>(data);
  const SbMatrix& M = action->getModelMatrix();
  Eigen::Vector3d p[3];
  const SoPrimitiveVertex* vs[3] = {v1, v2, v3};
  for (int k = 0; k < 3; ++k) {
    SbVec3f world;
    M.multVecMatrix(vs[k]->getPoint(), world);
    p[k] = Eigen::Vector3d(world[0], world[1], world[2]);
  }
  sink->builder.addTriangle(p[0], p[1], p[2]);
}

// Coin is not thread-safe and must be initialised once; loading is rare, so serialise it.
std::mutex& coinMutex() {
  static std::mutex mutex;
  return mutex;
}

TriangleMesh loadWithCoin(const std::filesystem::path& file) {
  std::lock_guard<std::mutex> lock(coinMutex());
  if (!SoDB::isInitialized()) SoDB::init();
  SoInput input;
  if (!input.openFile(file.c_str(), TRUE))
    throw LoadError(file.string(), "", "cannot open Inventor/VRML file");
  SoSeparator* root = SoDB::readAll(&input);
  input.closeFile();
  if (!root) throw LoadError(file.string(), "", "not a valid Inventor or VRML file");
  root->ref();
  CoinTriangleSink sink;
  SoCallbackAction action;
  action.addTriangleCallback(SoShape::getClassTypeId(), coinTriangle, &sink);
  action.apply(root);
  root->unref();
  return sink.builder.take();
}

TriangleMesh loadWithAssimp(const std::filesystem::path& file) {
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(
      file.string(), aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                         aiProcess_PreTransformVertices | aiProcess_SortByPType);
  if (!scene || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE))
    throw LoadError(file.string(), "", std::string("cannot read mesh: ") + importer.GetErrorString());
  TriangleMesh mesh;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* am = scene->mMeshes[m];
    const int base = static_cast<int>(mesh.vertices.size());
    for (unsigned v = 0; v < am->mNumVertices; ++v)
      mesh.vertices.emplace_back(am->mVertices[v].x, am->mVertices[v].y, am->mVertices[v].z);
    for (unsigned f = 0; f < am->mNumFaces; ++f) {
      const aiFace& face = am->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines carry no surface
      const Eigen::Vector3i t(base + static_cast<int>(face.mIndices[0]),
                              base + static_cast<int>(face.mIndices[1]),
                              base + static_cast<int>(face.mIndices[2]));
      if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) continue;
      mesh.triangles.push_back(t);
    }
  }
  return mesh;
}

std::string lowerExtension(const std::filesystem::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

}  // namespace

bool isInventorFile(const std::filesystem::path& file) {
  const std::string ext = lowerExtension(file);
  return ext == ".iv" || ext == ".wrl" || ext == ".vrml";
}

TriangleMesh loadMesh(const std::filesystem::path& file) {
  if (!std::filesystem::exists(file)) throw LoadError(file.string(), "", "mesh file not found");
  if (std::filesystem::is_directory(file))
    throw LoadError(file.string(), "", "is a directory, not a mesh file");
  TriangleMesh mesh = isInventorFile(file) ? loadWithCoin(file) : loadWithAssimp(file);
  if (mesh.empty()) throw LoadError(file.string(), "", "mesh has no triangles");
  for (const auto& v : mesh.vertices)
    if (!v.allFinite()) throw LoadError(file.string(), "", "mesh has non-finite vertex coordinates");
  return mesh;
}

}  // namespace evograsp::io
