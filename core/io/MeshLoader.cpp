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
#include <fstream>
#include <iterator>
#include <map>
#include <mutex>
#include <tuple>

#include "core/Errors.h"
#include "core/io/FileCheck.h"
#include "core/io/IsolatedMeshRead.h"
#include "core/io/OffReader.h"
#include "core/io/PlyReader.h"

namespace evograsp::io {

namespace {

// Long enough for any mesh a grasp planner is given; a reader still busy after it is stuck.
constexpr std::chrono::milliseconds kReaderTimeLimit{120'000};

// Collects Coin's triangle soup and merges bit-identical vertices.
class TriangleSoupBuilder {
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

void coinTriangle(void* data, SoCallbackAction* action, const SoPrimitiveVertex* v1,
                  const SoPrimitiveVertex* v2, const SoPrimitiveVertex* v3) {
  auto* builder = static_cast<TriangleSoupBuilder*>(data);
  const SbMatrix& M = action->getModelMatrix();
  Eigen::Vector3d p[3];
  const SoPrimitiveVertex* vs[3] = {v1, v2, v3};
  for (int k = 0; k < 3; ++k) {
    SbVec3f world;
    M.multVecMatrix(vs[k]->getPoint(), world);
    p[k] = Eigen::Vector3d(world[0], world[1], world[2]);
  }
  builder->addTriangle(p[0], p[1], p[2]);
}

// Coin is not thread-safe and must be initialised once; loading is rare, so serialise it.
std::mutex& coinMutex() {
  static std::mutex mutex;
  return mutex;
}

// Runs in the reader process (see readInChildProcess).
TriangleMesh readWithCoin(const std::filesystem::path& file) {
  SoInput input;
  if (!input.openFile(file.c_str(), TRUE))
    throw LoadError(file.string(), "", "cannot open Inventor/VRML file");
  SoSeparator* root = SoDB::readAll(&input);
  input.closeFile();
  if (!root) throw LoadError(file.string(), "", "not a valid Inventor or VRML file");
  root->ref();
  TriangleSoupBuilder builder;
  SoCallbackAction action;
  action.addTriangleCallback(SoShape::getClassTypeId(), coinTriangle, &builder);
  action.apply(root);
  root->unref();
  return builder.take();
}

// Runs in the reader process (see readInChildProcess). assimp's own validation runs first, then
// every face index is checked here before it is used.
TriangleMesh readWithAssimp(const std::filesystem::path& file) {
  Assimp::Importer importer;
  const aiScene* scene =
      importer.ReadFile(file.string(), aiProcess_ValidateDataStructure | aiProcess_Triangulate |
                                           aiProcess_JoinIdenticalVertices |
                                           aiProcess_PreTransformVertices | aiProcess_SortByPType);
  if (!scene || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE))
    throw LoadError(file.string(), "",
                    std::string("cannot read mesh: ") + importer.GetErrorString());
  TriangleMesh mesh;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* am = scene->mMeshes[m];
    if (mesh.vertices.size() + am->mNumVertices > static_cast<std::size_t>(INT32_MAX))
      throw LoadError(file.string(), "", "more vertices than a mesh can index");
    const int base = static_cast<int>(mesh.vertices.size());
    for (unsigned v = 0; v < am->mNumVertices; ++v)
      mesh.vertices.emplace_back(am->mVertices[v].x, am->mVertices[v].y, am->mVertices[v].z);
    for (unsigned f = 0; f < am->mNumFaces; ++f) {
      const aiFace& face = am->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines carry no surface
      for (unsigned k = 0; k < 3; ++k)
        if (face.mIndices[k] >= am->mNumVertices)
          throw LoadError(file.string(), "",
                          "face " + std::to_string(f) + " of mesh " + std::to_string(m) +
                              " refers to vertex " + std::to_string(face.mIndices[k]) + " of " +
                              std::to_string(am->mNumVertices));
      const Eigen::Vector3i t(base + static_cast<int>(face.mIndices[0]),
                              base + static_cast<int>(face.mIndices[1]),
                              base + static_cast<int>(face.mIndices[2]));
      if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) continue;
      mesh.triangles.push_back(t);
    }
  }
  return mesh;
}

std::string readBytes(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw LoadError(file.string(), "", "cannot open mesh file");
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw LoadError(file.string(), "", "cannot read mesh file");
  return bytes;
}

std::string lowerExtension(const std::filesystem::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

// Whatever a reader returned, what the rest of the engine relies on: indices that name a
// vertex, and finite coordinates.
void checkMesh(const TriangleMesh& mesh, const std::string& file) {
  if (mesh.empty()) throw LoadError(file, "", "mesh has no triangles");
  for (const auto& v : mesh.vertices)
    if (!v.allFinite()) throw LoadError(file, "", "mesh has non-finite vertex coordinates");
  const auto n = static_cast<int>(mesh.vertices.size());
  for (const auto& t : mesh.triangles)
    if ((t.array() < 0).any() || (t.array() >= n).any())
      throw LoadError(file, "", "a triangle refers to a vertex the mesh does not have");
}

}  // namespace

void checkMeshExtent(const TriangleMesh& mesh, const std::string& file) {
  for (const auto& v : mesh.vertices)
    if (!(v.cwiseAbs().maxCoeff() <= kMaxCoordinateMm))
      throw LoadError(file, "",
                      "a vertex lies " + std::to_string(v.cwiseAbs().maxCoeff()) +
                          " mm from the origin, beyond the " + std::to_string(kMaxCoordinateMm) +
                          " mm a body may reach (wrong units or scaling?)");
}

bool isInventorFile(const std::filesystem::path& file) {
  const std::string ext = lowerExtension(file);
  return ext == ".iv" || ext == ".wrl" || ext == ".vrml";
}

TriangleMesh loadMesh(const std::filesystem::path& file) {
  requireFile(file, "mesh file not found", "mesh file");
  const std::string ext = lowerExtension(file);
  TriangleMesh mesh;
  if (ext == ".off") {
    mesh = readOff(readBytes(file), file.string());
  } else if (ext == ".ply") {
    mesh = readPly(readBytes(file), file.string());
  } else if (isInventorFile(file)) {
    std::lock_guard<std::mutex> lock(coinMutex());
    if (!SoDB::isInitialized()) SoDB::init();  // here, so that every reader process inherits it
    mesh = readInChildProcess(
        file.string(), "Coin", [&] { return readWithCoin(file); }, kReaderTimeLimit);
  } else {
    mesh = readInChildProcess(
        file.string(), "assimp", [&] { return readWithAssimp(file); }, kReaderTimeLimit);
  }
  checkMesh(mesh, file.string());
  return mesh;
}

}  // namespace evograsp::io
