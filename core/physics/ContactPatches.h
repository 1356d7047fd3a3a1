#pragma once

#include <limits>
#include <vector>

#include "core/geometry/TriangleMesh.h"

namespace evograsp {

// MuJoCo 2.2 finds one contact between two meshes, each taken as its convex hull: a finger
// pressed flat on an object then touches it at one point, about which the object turns. Cut
// into small patches, each its own convex piece, a link touches at one point per patch, a
// contact area as real fingers have. Each patch is its triangles' corners together with the
// same corners moved `thickness_mm` inward (against their face normals), so that its hull has
// volume and stays inside the link's surface; where the material behind a face is thinner than
// twice that (a thin wall), they move half its width, so the hull does not reach through. Patches
// are found by halving the triangle set across its longest side until each fits in a sphere of
// `radius_mm`. Deterministic.
// Where the surface is concave, a patch whose corners stand more than `max_bulge_mm` in front of
// one of its faces is halved further (down to single pieces): its hull would bridge the hollow
// and touch what lies in it (a finger through a mug's handle) though the surface does not.
std::vector<std::vector<Eigen::Vector3d>> contactPatches(
    const TriangleMesh& mesh, double radius_mm, double thickness_mm,
    double max_bulge_mm = std::numeric_limits<double>::infinity());

}  // namespace evograsp
