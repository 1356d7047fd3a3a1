#include "core/collision/SphereCover.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include "core/Errors.h"

namespace evograsp {

namespace {

// Radii are widened by this much (relative to the coordinates involved) so that a point lying
// exactly on a sphere in exact arithmetic is not reported outside after rounding.
constexpr double kRoundingSlack = 1e-12;

double widen(double radius, const Eigen::Vector3d& center) {
  return radius + kRoundingSlack * (radius + center.lpNorm<Eigen::Infinity>()) + 1e-300;
}

// Smallest sphere through or around the three corners: the circumsphere for an acute triangle,
// else the sphere on the edge opposite the obtuse (or right) corner. Collinear and repeated
// corners fall in the second case, so zero-area triangles need no special path.
Sphere triangleSphere(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                      const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, bc = c - b;
  if (ab.dot(ac) <= 0.0) return Sphere{0.5 * (b + c), 0.5 * bc.norm()};
  if ((-ab).dot(bc) <= 0.0) return Sphere{0.5 * (a + c), 0.5 * ac.norm()};
  if (ac.dot(bc) <= 0.0) return Sphere{0.5 * (a + b), 0.5 * ab.norm()};
  const Eigen::Vector3d n = ab.cross(ac);
  const Eigen::Vector3d offset =
      (ac.squaredNorm() * n.cross(ab) + ab.squaredNorm() * ac.cross(n)) / (2.0 * n.squaredNorm());
  const Eigen::Vector3d center = a + offset;
  // The circumcentre is equidistant in exact arithmetic; take the largest to stay enclosing.
  const double r = std::sqrt(std::max(
      {(a - center).squaredNorm(), (b - center).squaredNorm(), (c - center).squaredNorm()}));
  return Sphere{center, r};
}

// Calls fn(p, q, r) for the n*n similar sub-triangles of (a, b, c) on the barycentric grid of
// step 1/n. Each piece is a scaled copy of the triangle (or its point reflection), so its
// enclosing sphere is exactly the triangle's divided by n.
template <typename Fn>
void forEachPiece(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                  int n, Fn&& fn) {
  if (n == 1) {
    fn(a, b, c);
    return;
  }
  const auto grid = [&](int i, int j) -> Eigen::Vector3d {
    // Weights written out rather than a + i/n (b - a) ... so the grid hits b and c exactly.
    const double u = static_cast<double>(i) / n, v = static_cast<double>(j) / n;
    return (1.0 - u - v) * a + u * b + v * c;
  };
  for (int i = 0; i < n; ++i)
    for (int j = 0; i + j < n; ++j) {
      fn(grid(i, j), grid(i + 1, j), grid(i, j + 1));
      if (i + j + 1 < n) fn(grid(i + 1, j), grid(i + 1, j + 1), grid(i, j + 1));
    }
}

struct Piece {
  Eigen::Vector3d corner[3];
  Eigen::Vector3d center;  // of the piece's smallest enclosing sphere; decides its cell
};

// Ritter's approximate enclosing sphere: a far pair seeds it, every outlier pulls it just far
// enough to be included. Only the centre is used; callers measure the radius themselves.
Eigen::Vector3d ritterCenter(const std::vector<Eigen::Vector3d>& pts) {
  const auto farthestFrom = [&](const Eigen::Vector3d& p) -> const Eigen::Vector3d& {
    std::size_t best = 0;
    double best_d2 = -1.0;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const double d2 = (pts[i] - p).squaredNorm();
      if (d2 > best_d2) best_d2 = d2, best = i;
    }
    return pts[best];
  };
  const Eigen::Vector3d& y = farthestFrom(pts.front());
  const Eigen::Vector3d& z = farthestFrom(y);
  Eigen::Vector3d center = 0.5 * (y + z);
  double radius = 0.5 * (z - y).norm();
  for (const auto& p : pts) {
    const double d = (p - center).norm();
    if (d > radius) {
      const double grown = 0.5 * (radius + d);
      center += (grown - radius) / d * (p - center);
      radius = grown;
    }
  }
  return center;
}

double enclosingRadius(const std::vector<Eigen::Vector3d>& pts, const Eigen::Vector3d& c) {
  double r2 = 0.0;
  for (const auto& p : pts) r2 = std::max(r2, (p - c).squaredNorm());
  return std::sqrt(r2);
}

// The tighter of the Ritter and the box-centred sphere of `pts`, radius exact for its centre.
Sphere tightSphere(const std::vector<Eigen::Vector3d>& pts) {
  Aabb box;
  for (const auto& p : pts) box.extend(p);
  Sphere best{box.center(), enclosingRadius(pts, box.center())};
  const Eigen::Vector3d ritter = ritterCenter(pts);
  const double r = enclosingRadius(pts, ritter);
  if (r < best.radius) best = Sphere{ritter, r};
  return best;
}

// Top-down grouping of pieces: a group whose corners fit in one sphere becomes that sphere,
// otherwise it is cut in two at the middle of its piece centres' box, across the longest side.
// Cutting where the geometry is, rather than on a fixed grid, keeps a long thin link from being
// diced by grid lines it happens to straddle. Termination: once half the centres' box diagonal
// plus the piece radius is below the max radius, the sphere around the box centre fits.
class Grouper {
 public:
  Grouper(const std::vector<Piece>& pieces, double max_radius, double piece_radius,
          std::vector<Sphere>& out)
      : pieces_(pieces), max_radius_(max_radius), piece_radius_(piece_radius), out_(out) {}

  void group(const std::vector<std::size_t>& members) {
    Aabb centers;
    points_.clear();
    for (std::size_t i : members) {
      centers.extend(pieces_[i].center);
      for (const auto& c : pieces_[i].corner) points_.push_back(c);
    }
    // Cheapest candidate first: most groups near the leaves fit around their centres' box.
    Sphere s{centers.center(), enclosingRadius(points_, centers.center())};
    const Eigen::Vector3d extent = centers.size();
    const bool guaranteed = 0.5 * extent.norm() + piece_radius_ < 0.99 * max_radius_;
    if (widen(s.radius, s.center) > max_radius_ && !guaranteed) {
      const Sphere tight = tightSphere(points_);
      if (tight.radius < s.radius) s = tight;
    }
    s.radius = widen(s.radius, s.center);
    if (s.radius <= max_radius_ || guaranteed) {
      out_.push_back(s);
      return;
    }
    int axis = 0;
    extent.maxCoeff(&axis);
    const double cut = centers.center()[axis];
    std::vector<std::size_t> low, high;
    for (std::size_t i : members) (pieces_[i].center[axis] < cut ? low : high).push_back(i);
    // Both halves are non-empty: the extreme centres lie on either side of a midpoint cut of a
    // box with positive extent (the guarantee above caught the zero-extent case).
    group(low);
    group(high);
  }

 private:
  const std::vector<Piece>& pieces_;
  const double max_radius_, piece_radius_;
  std::vector<Sphere>& out_;
  std::vector<Eigen::Vector3d> points_;  // reused between groups
};

}  // namespace

void requireValidMesh(const TriangleMesh& mesh, const std::string& context) {
  if (mesh.triangles.empty())
    throw InvalidArgument(context + ": the mesh has no triangles (" +
                          std::to_string(mesh.vertices.size()) + " vertices)");
  const auto n = static_cast<long long>(mesh.vertices.size());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      const long long index = mesh.triangles[t][k];
      if (index < 0 || index >= n)
        throw InvalidArgument(context + ": triangle " + std::to_string(t) + " uses vertex " +
                              std::to_string(index) + ", but the mesh has " + std::to_string(n) +
                              " vertices");
    }
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v)
    if (!mesh.vertices[v].allFinite())
      throw InvalidArgument(context + ": vertex " + std::to_string(v) +
                            " has a non-finite coordinate");
}

Sphere boundingSphere(const TriangleMesh& mesh) {
  requireValidMesh(mesh, "boundingSphere");
  const Sphere s = tightSphere(mesh.vertices);
  return Sphere{s.center, widen(s.radius, s.center)};
}

std::vector<Sphere> coverWithSpheres(const TriangleMesh& mesh, double max_radius_mm) {
  requireValidMesh(mesh, "coverWithSpheres");
  if (!(max_radius_mm > 0.0) || !std::isfinite(max_radius_mm))
    throw InvalidArgument("coverWithSpheres: max_radius_mm must be positive and finite, got " +
                          std::to_string(max_radius_mm));

  // Small pieces let a group's sphere hug its surface patch instead of the pieces' overhang.
  const double piece_radius = 0.25 * max_radius_mm;

  std::vector<int> splits(mesh.triangles.size());
  double piece_count = 0.0;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const double r = triangleSphere(mesh.corner(t, 0), mesh.corner(t, 1), mesh.corner(t, 2)).radius;
    const double n = std::max(1.0, std::ceil(r / piece_radius));
    piece_count += n * n;
    // Keeps memory (~100 bytes a piece) bounded when the radius is absurdly small for the mesh.
    if (piece_count > 4e6)
      throw InvalidArgument("coverWithSpheres: max_radius_mm = " + std::to_string(max_radius_mm) +
                            " is too small for this mesh (more than 4e6 pieces)");
    splits[t] = static_cast<int>(n);
  }

  std::vector<Piece> pieces;
  pieces.reserve(static_cast<std::size_t>(piece_count));
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    forEachPiece(mesh.corner(t, 0), mesh.corner(t, 1), mesh.corner(t, 2), splits[t],
                 [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
                   pieces.push_back(Piece{{a, b, c}, triangleSphere(a, b, c).center});
                 });

  std::vector<std::size_t> all(pieces.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  std::vector<Sphere> spheres;
  Grouper(pieces, max_radius_mm, piece_radius, spheres).group(all);
  return spheres;
}

}  // namespace evograsp
