#pragma once

#include <memory>

#include "core/cache/BuildCache.h"
#include "core/geometry/MeshDistanceField.h"

namespace evograsp {

class ThreadPool;

// The cache key of a distance field: the mesh's vertices and triangles and every build option.
ContentHash::Digest distanceFieldKey(const TriangleMesh& mesh,
                                     const MeshDistanceFieldOptions& options);

// MeshDistanceField(mesh, options, pool, fill), read from `cache` when it holds it (null: no
// cache). A field built with FieldFill::Now is stored; one filled on demand is not, since
// storing it would mean filling it.
std::unique_ptr<const MeshDistanceField> cachedDistanceField(
    const TriangleMesh& mesh, const MeshDistanceFieldOptions& options, const BuildCache* cache,
    ThreadPool* pool = nullptr, FieldFill fill = FieldFill::Now);

}  // namespace evograsp
