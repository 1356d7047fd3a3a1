#pragma once

#include <Eigen/Core>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "core/geometry/ClosestPoint.h"
#include "core/geometry/TriangleMesh.h"

namespace evograsp {

class ByteReader;
class ByteWriter;
class ThreadPool;

// Outside the class so its default member initialisers can serve as a default argument.
struct MeshDistanceFieldOptions {
  double cell_mm = 2;             // fine grid cell edge
  double margin_mm = 20;          // fine grid reach beyond the mesh bounds
  double coarse_cell_mm = 8;      // outer grid cell edge (enlarged to fit its cell budget)
  double coarse_margin_mm = 700;  // outer grid reach beyond the mesh bounds
  // Last, so that positional initialisers of the four fields above keep their meaning.
  // Middle grid between the fine and outer ones, built only when there is an outer grid and
  // mid_margin_mm lies between the other two margins: the contact energy's queries a few cm
  // from the object and the collision test's large tree nodes otherwise reach the outer grid,
  // whose big cells hold long lists and give loose bounds.
  double mid_cell_mm = 6;
  double mid_margin_mm = 80;
};

// When a field fills its grids: all at once in the constructor (for planners, which query
// everywhere), or brick by brick on first query (for a one-off evaluation, which reads a few
// hundred cells of millions). Both give the same answers bit for bit.
enum class FieldFill { Now, OnDemand };

// Exact closest point on a triangle mesh, precomputed for repeated queries (the contact energy
// asks for it hundreds of thousands of times per second). Unlike a sampled distance grid, every
// answer equals closestPointBruteForce up to floating-point ties: each grid cell keeps the
// triangles that can be closest to some point of the cell, sorted by distance from the cell
// centre, and a query tests them until the next lower bound exceeds its best. Queries beyond both
// grids use an AABB tree. Logically immutable, so concurrent queries are safe. Cells are built
// per brick of 4x4x4, each from the mesh alone, so a brick filled on demand equals the same brick
// of a field filled at once; a query that meets an unfilled brick fills it (allocating, once),
// and any other thread wanting that brick waits for it.
class MeshDistanceField {
 public:
  using Options = MeshDistanceFieldOptions;

  // Throws InvalidArgument on an empty mesh, bad vertex indices, non-finite vertices,
  // non-positive cell sizes or negative margins.
  // With FieldFill::Now the grids are filled on `pool` when given, else on a pool of its own;
  // the result does not depend on the thread count.
  explicit MeshDistanceField(const TriangleMesh& mesh, Options options = {},
                             ThreadPool* pool = nullptr, FieldFill fill = FieldFill::Now);
  ~MeshDistanceField();
  MeshDistanceField(const MeshDistanceField&) = delete;
  MeshDistanceField& operator=(const MeshDistanceField&) = delete;

  // Fills every brick not yet filled (on `pool`, or a pool of its own); safe beside queries.
  void fillAll(ThreadPool* pool = nullptr) const;
  bool complete() const;
  std::size_t filledBrickCount() const;

  // The field's byte image for the build cache, and back. fromBytes checks every size and index
  // against the image itself and throws CacheFormatError on a mismatch, so a damaged image
  // never yields a field that reads out of bounds. writeBytes(fromBytes(image)) == image. The
  // image holds the bricks filled so far; the others are filled on demand after reading.
  void writeBytes(ByteWriter& out) const;
  static std::unique_ptr<MeshDistanceField> fromBytes(ByteReader& in);

  ClosestPointResult closest(const Eigen::Vector3d& p_O) const;
  double distance(const Eigen::Vector3d& p_O) const { return closest(p_O).distance; }

  std::size_t memoryBytes() const;

  // Starts loading what closest(p_O) reads first (stage 0: the cell's list offsets, stage 1:
  // the list head and its first triangle, which needs stage 0 in cache to be cheap). Issuing
  // them for a batch of points before querying overlaps the cache misses that otherwise
  // dominate a query near the surface. No effect on any result.
  void prefetch(const Eigen::Vector3d& p_O, int stage) const;

  // A lower bound of distance(p_O) in O(1) inside the grids (the cell centre's exact distance
  // minus the offset to it), and the distance to the mesh bounds outside them. For culling, so
  // it is inline and reads one 16-bit value per query: the collision test calls it for every
  // node it visits.
  double distanceLowerBound(const Eigen::Vector3d& p_O) const {
    double bound;
    if (centreBound(fine_, p_O, bound) || centreBound(coarse_, p_O, bound)) return bound;
    const Eigen::Vector3d d =
        (mesh_bounds_.min - p_O).cwiseMax(p_O - mesh_bounds_.max).cwiseMax(0.0);
    return d.norm();
  }

  // A lower bound of distance(p_O) that is nearly exact within a few cells of a smooth surface,
  // for culling many nearby points (the collision test's tree walk). Inside the fine grid it is
  // the cell's plane bound a + n.(p - c) (see CellPlane) or the centre bound, whichever is
  // larger; elsewhere it equals distanceLowerBound. Costs a 16-byte read more than that one.
  double tightLowerBound(const Eigen::Vector3d& p_O) const {
    double bound;
    if (planeBound(fine_, p_O, bound) || planeBound(mid_, p_O, bound) ||
        centreBound(coarse_, p_O, bound))
      return bound;
    const Eigen::Vector3d d =
        (mesh_bounds_.min - p_O).cwiseMax(p_O - mesh_bounds_.max).cwiseMax(0.0);
    return d.norm();
  }

  // Fills `out` with every triangle within distance `radius` of p_O (exact point-triangle
  // distance). `out` is cleared first; no allocation once its capacity suffices.
  void trianglesNear(const Eigen::Vector3d& p_O, double radius, std::vector<int>& out) const;

  const Eigen::Vector3d& corner(int triangle, int k) const {
    const Triangle& t = triangles_[static_cast<std::size_t>(triangle)];
    return k == 0 ? t.a : k == 1 ? t.b : t.c;
  }

  // The cell sizes actually used (larger than requested when a grid would not fit its budget).
  // The outer grid is absent (cell 0, invalid bounds) when coarse_margin_mm <= margin_mm or when
  // its lists would pass their memory budget; far queries then use the tree.
  double fineCellMm() const { return fine_.cell; }
  double coarseCellMm() const { return coarse_.cell; }
  Aabb fineBounds() const { return fine_.bounds(); }
  Aabb coarseBounds() const { return coarse_.bounds(); }
  double midCellMm() const { return mid_.cell; }
  Aabb midBounds() const { return mid_.bounds(); }
  // Of the bricks filled so far.
  std::size_t fineCandidateCount() const { return candidateCount(fine_); }
  std::size_t coarseCandidateCount() const { return candidateCount(coarse_); }

 private:
  struct Triangle {
    Eigen::Vector3d a, b, c;
  };
  struct BvhNode {
    Eigen::Vector3d lo = Eigen::Vector3d::Zero(), hi = Eigen::Vector3d::Zero();
    int first = 0;  // leaf: first index into bvh_order_; inner: left child (right is next)
    int count = 0;  // triangles in a leaf, 0 for an inner node
  };
  // 16 bytes: the triangle, its distance d from the cell centre (rounded down) and the unit
  // vector n from its closest point to the centre, so that d + n.(p - c) bounds dist(p, t) from
  // below and most candidates are dismissed without the full point-triangle test.
  struct Candidate {
    std::int32_t triangle;
    float lower_bound;
    std::int16_t normal[3];  // n * kNormalScale
    // The triangle's part closest to every point of the cell (see cubeFeature): corner k
    // (0-2), edge k to k + 1 (3-5), or -1 when it varies and the full test is needed.
    std::int16_t feature;
  };
  // A plane bound of one cell: every triangle t that can be closest in the cell satisfies
  // dist(p, t) >= d_t + n_t.(p - c) (the distance to a convex set lies above its tangent
  // planes) and n_t.(p - c) >= n.(p - c) - |n_t - n|_1 h for p in the cell (half side h), so
  // dist(p) >= a + n.(p - c) with a = min_t (d_t - |n_t - n|_1 h). Near a smooth surface the
  // n_t nearly agree and the bound is within a small fraction of a cell of the true distance,
  // where the centre bound loses up to the half diagonal. n is stored scaled by the cell edge
  // and applied to the offset in cell units, (p - origin) / cell - (index + 0.5). The cell's
  // centre distance is repeated here: the bound reads both, and one cache line per query
  // instead of two is what a tree walk near the surface waits for.
  struct CellPlane {
    std::int16_t n[3];     // n * kNormalScale
    std::uint16_t centre;  // as centre_distance
    float a;
    std::uint32_t unused;
  };
  // One grid of cells, stored per brick of 4x4x4 cells (at = 64 * brick + cell in brick, see
  // brickIndex): the collision test asks for runs of nearby points, which then mostly hit the
  // same cache lines, and a brick is the unit filled on demand. Its geometry is fixed at layout;
  // the members marked mutable are written once per brick, by the thread that fills it, before
  // `lists` publishes the brick.
  struct Grid {
    Eigen::Vector3d origin = Eigen::Vector3d::Zero();
    double cell = 0;
    double half_diagonal = 0;
    Eigen::Vector3i dims = Eigen::Vector3i::Zero();
    Eigen::Vector3i bricks = Eigen::Vector3i::Zero();
    double inv_cell = 0;
    double plane_scale = 0;  // cell / kNormalScale: CellPlane::n back to a normal times the cell
    // How lists are built: cells inside `inner_box` (the fine grid's bounds) stay empty, as the
    // finer grid answers there; `refine` and `with_planes` as in fillBrick.
    Aabb inner_box;
    bool has_inner = false;
    bool refine = false;
    bool with_planes = false;

    // Per brick, 65 offsets into its list storage: cell k's candidates are
    // [offsets[65 b + k], offsets[65 b + k + 1]).
    mutable std::vector<std::uint32_t> offsets;
    // Per cell, the centre's distance to the mesh rounded down to a multiple of
    // 1 / kDistanceScale mm (0 for cells the inner grid answers), the lower bound's only read.
    mutable std::vector<std::uint16_t> centre_distance;
    mutable std::vector<CellPlane> planes;  // fine and middle grids only
    // Per brick, its candidates once filled (kNoCandidates for a filled brick with none), null
    // before: the one word a query checks. `claims` decides which thread fills a brick.
    std::unique_ptr<std::atomic<const Candidate*>[]> lists;
    std::unique_ptr<std::atomic<std::uint8_t>[]> claims;
    mutable std::vector<std::unique_ptr<Candidate[]>> filled_here;  // per brick
    std::vector<Candidate> from_image;  // the bricks read from an image, back to back

    static constexpr double kDistanceScale = 64.0;
    static std::size_t brickIndex(int ix, int iy, int iz, const Eigen::Vector3i& bricks) {
      const std::size_t brick =
          static_cast<std::size_t>(ix >> 2) +
          static_cast<std::size_t>(bricks.x()) *
              (static_cast<std::size_t>(iy >> 2) +
               static_cast<std::size_t>(bricks.y()) * static_cast<std::size_t>(iz >> 2));
      return 64 * brick + static_cast<std::size_t>((ix & 3) | ((iy & 3) << 2) | ((iz & 3) << 4));
    }

    // The cell holding p: f is p in cell units, i the cell's integer corner; false outside.
    bool cellOf(const Eigen::Vector3d& p, Eigen::Vector3d& f, Eigen::Vector3i& i) const {
      f = (p - origin) * inv_cell;
      // Compared as doubles first: casting an out-of-range or NaN double to int is undefined.
      if (!(f.x() >= 0.0 && f.y() >= 0.0 && f.z() >= 0.0 && f.x() < dims.x() && f.y() < dims.y() &&
            f.z() < dims.z()))
        return false;
      i = Eigen::Vector3i(static_cast<int>(f.x()), static_cast<int>(f.y()),
                          static_cast<int>(f.z()));
      return true;
    }
    Eigen::Vector3d centreOf(const Eigen::Vector3i& i) const {
      return origin + (i.cast<double>().array() + 0.5).matrix() * cell;
    }
    std::size_t brickCount() const { return static_cast<std::size_t>(bricks.prod()); }
    std::size_t cellCount() const {
      return static_cast<std::size_t>(dims.x()) * static_cast<std::size_t>(dims.y()) *
             static_cast<std::size_t>(dims.z());
    }
    // The cell holding p, as closest() assigns cells; false outside.
    bool locate(const Eigen::Vector3d& p, Eigen::Vector3i& i, std::size_t& at) const;
    // Whether the inner grid answers every point of the box [lo, hi], so its cells stay empty.
    bool insideInner(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) const {
      return has_inner && (lo.array() >= inner_box.min.array()).all() &&
             (hi.array() <= inner_box.max.array()).all();
    }
    // Candidates of a filled brick (0 for one not filled).
    std::uint32_t brickSize(std::size_t brick) const { return offsets[65 * brick + 64]; }
    std::uint32_t listBegin(std::size_t at) const { return offsets[at + (at >> 6)]; }
    std::uint32_t listEnd(std::size_t at) const { return offsets[at + (at >> 6) + 1]; }
    Aabb bounds() const;
  };

  // The list of a filled brick without candidates (all its cells answered by the inner grid).
  static const Candidate kNoCandidates;

  MeshDistanceField() = default;  // for fromBytes
  static void writeGrid(const Grid& grid, ByteWriter& out);
  // `with_planes`: the grid must carry planes when it has cells (fine and middle grids).
  static Grid readGrid(ByteReader& in, std::size_t triangle_count, bool with_planes);

  void buildBvh();
  void layout(Grid& grid, double margin, double cell, std::size_t max_cells) const;
  // A middle or outer grid around the fine one, or none (Grid{}) past its memory budget.
  void layoutOuter(Grid& grid, double margin, double cell, std::size_t max_cells,
                   std::size_t max_bytes, bool refine, bool planes);
  // Sizes the per-brick arrays of a laid-out grid; no brick is filled.
  static void allocate(Grid& grid);
  // Whether a middle or outer grid would pass its memory budget, estimated (deterministically)
  // from a lattice of its bricks, which are filled on the way.
  bool overBudget(const Grid& grid, std::size_t max_bytes) const;

  // The brick's candidates, filling it first when no thread has.
  const Candidate* ensure(const Grid& grid, std::size_t brick) const {
    const Candidate* list = grid.lists[brick].load(std::memory_order_acquire);
    return list ? list : fillBrick(grid, brick);
  }
  const Candidate* fillBrick(const Grid& grid, std::size_t brick) const;
  // Builds the brick's lists, centre distances and planes; returns its candidates.
  const Candidate* buildBrick(const Grid& grid, std::size_t brick) const;
  std::size_t candidateCount(const Grid& grid) const;

  // Any cell gives a valid bound (the distance is 1-Lipschitz), so rounding in the cell choice
  // is harmless; only the range check matters.
  bool centreBound(const Grid& grid, const Eigen::Vector3d& p, double& bound) const {
    Eigen::Vector3d f;
    Eigen::Vector3i i;
    if (!grid.cellOf(p, f, i)) return false;
    const std::size_t at = Grid::brickIndex(i.x(), i.y(), i.z(), grid.bricks);
    ensure(grid, at >> 6);
    const double d = static_cast<double>(grid.centre_distance[at]) * (1.0 / Grid::kDistanceScale) -
                     (p - grid.centreOf(i)).norm();
    bound = d > 0.0 ? d : 0.0;
    return true;
  }
  // Only for a grid with planes (fine and middle; false when absent, as dims are then 0): the
  // larger of the plane and centre bounds.
  bool planeBound(const Grid& grid, const Eigen::Vector3d& p, double& bound) const {
    Eigen::Vector3d f;
    Eigen::Vector3i i;
    if (!grid.cellOf(p, f, i)) return false;
    const Eigen::Vector3d u = f - (i.cast<double>().array() + 0.5).matrix();
    const std::size_t at = Grid::brickIndex(i.x(), i.y(), i.z(), grid.bricks);
    ensure(grid, at >> 6);
    const CellPlane& plane = grid.planes[at];
    const double d =
        static_cast<double>(plane.a) + grid.plane_scale * (static_cast<double>(plane.n[0]) * u.x() +
                                                           static_cast<double>(plane.n[1]) * u.y() +
                                                           static_cast<double>(plane.n[2]) * u.z());
    const double centre =
        static_cast<double>(plane.centre) * (1.0 / Grid::kDistanceScale) - u.norm() * grid.cell;
    const double best = d > centre ? d : centre;
    bound = best > 0.0 ? best : 0.0;
    return true;
  }

  struct Near {
    int triangle;
    double distance;
    Eigen::Vector3d point;  // closest point of the triangle
    int feature = -1;       // as Candidate::feature, once known
  };
  // The triangles that can be closest to some point of the cube of half side `half_side` around
  // c, searched in `source` (a superset for that cube) or, when null, in the whole mesh.
  // `refine` repeats the final test on the 8 half-size sub-cubes.
  void gather(const Eigen::Vector3d& c, double half_side, const std::vector<Near>* source,
              bool refine, int& seed, std::vector<Near>& near) const;
  // `near` (sorted by distance) without the triangles whose distance over the whole cell equals
  // another one's (they share the vertex or edge closest to every point of the cell), each with
  // its feature.
  void dropSharedFeatures(const Eigen::Vector3d& c, double half_side, const std::vector<Near>& near,
                          std::vector<Near>& kept) const;
  // The plane bound of the cell centred at c, from its complete candidate list `near`.
  static CellPlane cellPlane(const std::vector<Near>& near, const Eigen::Vector3d& c,
                             double half_side, double eps);
  double triangleDistance2(int t, const Eigen::Vector3d& p, Eigen::Vector3d& q) const;
  // triangleDistance2 for a candidate, using its known closest part when it has one.
  double candidateDistance2(const Candidate& candidate, const Eigen::Vector3d& p,
                            Eigen::Vector3d& q) const;
  // Exact nearest triangle through the tree; best2/best_triangle carry an initial bound.
  void bvhNearest(const Eigen::Vector3d& p, double& best2, int& best_triangle) const;
  // Every triangle within distance `radius` of p, with its distance.
  void bvhWithin(const Eigen::Vector3d& p, double radius, std::vector<Near>& out) const;
  ClosestPointResult queryGrid(const Grid& grid, const Candidate* list, std::size_t at,
                               const Eigen::Vector3i& i, const Eigen::Vector3d& p) const;
  // The grid whose list closest(p) searches, with the brick's list, the cell's index `at` and its
  // integer corner i; null when the tree answers.
  // `fill` false: null also when the answering brick is not filled yet.
  const Grid* answeringGrid(const Eigen::Vector3d& p, bool fill, const Candidate*& list,
                            std::size_t& at, Eigen::Vector3i& i) const;

  std::vector<Triangle> triangles_;
  std::vector<Aabb> triangle_boxes_;
  std::vector<int> bvh_order_;
  std::vector<BvhNode> bvh_;
  Aabb mesh_bounds_;
  Grid fine_;
  Grid mid_;     // absent (no cells) unless built; its planes cover only the cells it lists
  Grid coarse_;  // its cells inside the fine grid are empty, whether or not mid_ exists
};

}  // namespace evograsp
