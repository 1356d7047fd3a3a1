#pragma once

#include "core/cache/BuildCache.h"
#include "core/collision/SurfaceSphereTree.h"
#include "core/geometry/TriangleBins.h"

namespace evograsp {

// Cache keys: the mesh's vertices and triangles and the build parameter.
ContentHash::Digest triangleBinsKey(const TriangleMesh& mesh, double cell_mm);
ContentHash::Digest sphereTreeKey(const TriangleMesh& mesh, double max_edge_mm);

// TriangleBins(mesh, cell_mm) and SurfaceSphereTree(mesh, max_edge_mm), read from `cache` when
// it holds them (null: no cache). A hand's links and an object are the same meshes run after
// run, and building their trees and slabs costs more than reading the object's distance field.
TriangleBins cachedTriangleBins(const TriangleMesh& mesh, double cell_mm, const BuildCache* cache);
SurfaceSphereTree cachedSphereTree(const TriangleMesh& mesh, double max_edge_mm,
                                   const BuildCache* cache);

}  // namespace evograsp
