#pragma once

#include <memory>

#include "core/cache/BuildCache.h"
#include "core/geometry/MeshDistanceField.h"

namespace evograsp {

class ThreadPool;

// The cache key of a distance field: the mesh's vertices and triangles and every build option.
ContentHash::Digest distanceFieldKey(const TriangleMesh& mesh,
                                     const MeshDistanceFieldOptions& options);

// MeshDistanceField(mesh, options, pool), read from `cache` when it holds it (null: no cache).
std::unique_ptr<const MeshDistanceField> cachedDistanceField(
    const TriangleMesh& mesh, const MeshDistanceFieldOptions& options, const BuildCache* cache,
    ThreadPool* pool = nullptr);

}  // namespace evograsp
