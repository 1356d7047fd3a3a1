#include "core/cache/CachedCollisionData.h"

#include <string>

#include "core/cache/ByteStream.h"

namespace evograsp {

namespace {

ContentHash::Digest meshKey(const char* kind, const TriangleMesh& mesh, double parameter) {
  ContentHash h;
  h.text(kind);
  h.array(mesh.vertices);
  h.array(mesh.triangles);
  h.value(parameter);
  return h.digest();
}

// T has writeBytes(ByteWriter&) and static T fromBytes(ByteReader&).
template <class T, class Build>
T cachedImage(const BuildCache* cache, const std::string& kind, const ContentHash::Digest& key,
              Build build) {
  return cachedBuild<T>(
      cache, kind, key, build,
      [](const T& built) {
        ByteWriter out;
        built.writeBytes(out);
        return std::move(out.bytes());
      },
      [](const std::uint8_t* data, std::size_t size) {
        ByteReader in(data, size);
        return T::fromBytes(in);
      });
}

}  // namespace

ContentHash::Digest triangleBinsKey(const TriangleMesh& mesh, double cell_mm) {
  return meshKey("triangle-bins", mesh, cell_mm);
}

ContentHash::Digest sphereTreeKey(const TriangleMesh& mesh, double max_edge_mm) {
  return meshKey("sphere-tree", mesh, max_edge_mm);
}

TriangleBins cachedTriangleBins(const TriangleMesh& mesh, double cell_mm,
                                const BuildCache* cache) {
  return cachedImage<TriangleBins>(cache, "triangle-bins", triangleBinsKey(mesh, cell_mm),
                                   [&] { return TriangleBins(mesh, cell_mm); });
}

SurfaceSphereTree cachedSphereTree(const TriangleMesh& mesh, double max_edge_mm,
                                   const BuildCache* cache) {
  return cachedImage<SurfaceSphereTree>(cache, "sphere-tree", sphereTreeKey(mesh, max_edge_mm),
                                        [&] { return SurfaceSphereTree(mesh, max_edge_mm); });
}

}  // namespace evograsp
