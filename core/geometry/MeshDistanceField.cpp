#include "core/geometry/MeshDistanceField.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>
#include <thread>
#include <utility>

#include "core/Errors.h"
#include "core/parallel/ThreadPool.h"

namespace evograsp {

namespace {

// Cell budgets. A fine cell costs 4 bytes of offset plus ~5-20 candidates of 16 bytes, so 1.5 M
// cells keep the fine grid near 200 MB at worst; past that the cells are enlarged (uniformly, so
// they stay cubes) instead of failing. The outer grid's default reach (700 mm at 8 mm) would need
// ~7 M cells for a 120 mm object, far too slow to build and too big, so its cells grow to fit a
// much smaller budget (about 29 mm cells for a 120 mm object): far from the mesh a cell's
// candidate list grows only slowly with its size.
constexpr std::size_t kMaxFineCells = 1'500'000;
constexpr std::size_t kMaxCoarseCells = 150'000;
constexpr std::size_t kMaxMidCells = 150'000;
constexpr std::size_t kMaxMidBytes = 64u << 20;
// Dense meshes give long outer lists (the curvature of the mesh seen across a big cell); past
// this the outer grid is dropped and far queries go to the tree, slower but exact.
constexpr std::size_t kMaxCoarseBytes = 160u << 20;

constexpr int kBvhLeafSize = 4;
constexpr double kNormalScale = 32767.0;
// Stored normals are off by at most 2.6e-5 per unit length of p - c once quantised; the bound
// uses four times that.
constexpr double kNormalSlack = 1e-4;
// The median-split tree has depth ~log2(n / leaf); 64 levels cover any mesh that fits in memory.
constexpr int kBvhStackSize = 128;
// Covers the rounding in a plane bound: float normals scaled by the cell (relative 6e-8 of an
// offset of at most ~2 cells) and double arithmetic; cells are at most a few hundred mm.
constexpr double kPlaneSlackMm = 1e-5;

double boxDistance2(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                    const Eigen::Vector3d& p) {
  const Eigen::Vector3d d = (lo - p).cwiseMax(p - hi).cwiseMax(0.0);
  return d.squaredNorm();
}

// Sine of the half-angle of the cone holding every direction from a ball (centre cs, radius rs)
// to another ball (c, h); 1 when the balls overlap, i.e. no useful cone.
double coneSine(const Eigen::Vector3d& cs, double rs, const Eigen::Vector3d& c, double h) {
  const double d = (cs - c).norm();
  const double r = rs + h;
  return d > r ? r / d : 1.0;
}

// Which part of triangle (a, b, c) is closest to every point of the cube of half side h around
// p: 0-2 the corners a, b, c, 3-5 the edges ab, bc, ca, or -1 (the face, or a part that varies
// over the cube; a face is never shared, and its direct distance saved nothing measurable). Each
// part's region is an intersection of half-spaces, so it holds the cube when it holds the cube's
// extreme point for each; `margin` keeps points near a region's border out, where
// closestPointOnTriangle's rounding may pick the neighbour.
int cubeFeature(const Eigen::Vector3d& p, double h, const Eigen::Vector3d& a,
                const Eigen::Vector3d& b, const Eigen::Vector3d& c, double margin) {
  const Eigen::Vector3d v[3] = {a, b, c};
  const Eigen::Vector3d n = (b - a).cross(c - a);
  if (!(n.squaredNorm() > 1e-8 * (b - a).squaredNorm() * (c - a).squaredNorm())) return -1;
  // g.(q - o) >= margin for every q of the cube.
  const auto above = [&](const Eigen::Vector3d& g, const Eigen::Vector3d& o) {
    return g.dot(p - o) - h * g.cwiseAbs().sum() >= margin * g.norm();
  };
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d& o = v[k];
    const Eigen::Vector3d& next = v[(k + 1) % 3];
    const Eigen::Vector3d& prev = v[(k + 2) % 3];
    if (above(o - next, o) && above(o - prev, o)) return k;
  }
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d& o = v[k];
    const Eigen::Vector3d& e = v[(k + 1) % 3];
    const Eigen::Vector3d& opposite = v[(k + 2) % 3];
    const Eigen::Vector3d edge = e - o;
    // In the triangle's plane, perpendicular to the edge, pointing away from the third corner.
    Eigen::Vector3d out = edge.cross(n);
    if (out.dot(opposite - o) > 0.0) out = -out;
    if (above(edge, o) && above(-edge, e) && above(out, o)) return 3 + k;
  }
  return -1;
}

}  // namespace

const MeshDistanceField::Candidate MeshDistanceField::kNoCandidates{};

bool MeshDistanceField::Grid::locate(const Eigen::Vector3d& p, Eigen::Vector3i& i,
                                     std::size_t& at) const {
  if (dims.x() == 0) return false;
  const Eigen::Vector3d f = (p - origin) / cell;
  // Compared as doubles first: casting an out-of-range or NaN double to int is undefined.
  if (!(f.x() >= 0.0 && f.y() >= 0.0 && f.z() >= 0.0 && f.x() < dims.x() && f.y() < dims.y() &&
        f.z() < dims.z()))
    return false;
  i = Eigen::Vector3i(static_cast<int>(f.x()), static_cast<int>(f.y()), static_cast<int>(f.z()));
  at = brickIndex(i.x(), i.y(), i.z(), bricks);
  return true;
}

Aabb MeshDistanceField::Grid::bounds() const {
  Aabb box;
  if (dims.x() == 0) return box;
  box.min = origin;
  box.max = origin + dims.cast<double>() * cell;
  return box;
}

MeshDistanceField::MeshDistanceField(const TriangleMesh& mesh, Options options, ThreadPool* pool,
                                     FieldFill fill) {
  if (mesh.empty()) throw InvalidArgument("MeshDistanceField: the mesh has no triangles");
  if (!(options.cell_mm > 0.0) || !(options.coarse_cell_mm > 0.0) || !(options.mid_cell_mm > 0.0) ||
      !std::isfinite(options.mid_cell_mm) || !std::isfinite(options.cell_mm) ||
      !std::isfinite(options.coarse_cell_mm))
    throw InvalidArgument("MeshDistanceField: cell sizes must be positive and finite");
  if (!(options.margin_mm >= 0.0) || !(options.coarse_margin_mm >= 0.0) ||
      !(options.mid_margin_mm >= 0.0) || !std::isfinite(options.mid_margin_mm) ||
      !std::isfinite(options.margin_mm) || !std::isfinite(options.coarse_margin_mm))
    throw InvalidArgument("MeshDistanceField: margins must be non-negative and finite");
  if (mesh.triangles.size() > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
    throw InvalidArgument("MeshDistanceField: too many triangles");

  const auto vertex_count = static_cast<long>(mesh.vertices.size());
  triangles_.reserve(mesh.triangles.size());
  triangle_boxes_.reserve(mesh.triangles.size());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const Eigen::Vector3i& tri = mesh.triangles[t];
    for (int k = 0; k < 3; ++k)
      if (tri[k] < 0 || tri[k] >= vertex_count)
        throw InvalidArgument("MeshDistanceField: triangle " + std::to_string(t) +
                              " uses a vertex index out of range");
    Triangle copy{mesh.corner(t, 0), mesh.corner(t, 1), mesh.corner(t, 2)};
    if (!copy.a.allFinite() || !copy.b.allFinite() || !copy.c.allFinite())
      throw InvalidArgument("MeshDistanceField: triangle " + std::to_string(t) +
                            " has a non-finite vertex");
    Aabb box;
    box.extend(copy.a);
    box.extend(copy.b);
    box.extend(copy.c);
    mesh_bounds_.extend(box.min);
    mesh_bounds_.extend(box.max);
    triangles_.push_back(copy);
    triangle_boxes_.push_back(box);
  }
  buildBvh();

  layout(fine_, options.margin_mm, options.cell_mm, kMaxFineCells);
  fine_.with_planes = true;
  allocate(fine_);
  if (options.coarse_margin_mm > options.margin_mm) {
    if (options.mid_margin_mm > options.margin_mm &&
        options.mid_margin_mm < options.coarse_margin_mm)
      layoutOuter(mid_, options.mid_margin_mm, options.mid_cell_mm, kMaxMidCells, kMaxMidBytes,
                  false, true);
    // Empty inside the fine grid alone, as before the middle grid existed: its centre bounds
    // feed distanceLowerBound, which must not change with the middle grid.
    layoutOuter(coarse_, options.coarse_margin_mm, options.coarse_cell_mm, kMaxCoarseCells,
                kMaxCoarseBytes, true, false);
  }
  if (fill == FieldFill::Now) fillAll(pool);
}

MeshDistanceField::~MeshDistanceField() = default;

void MeshDistanceField::layout(Grid& grid, double margin, double cell,
                               std::size_t max_cells) const {
  const Eigen::Vector3d extent = mesh_bounds_.size() + Eigen::Vector3d::Constant(2.0 * margin);
  const auto dimsFor = [&extent](double size) {
    return Eigen::Vector3i(std::max(1, static_cast<int>(std::ceil(extent.x() / size))),
                           std::max(1, static_cast<int>(std::ceil(extent.y() / size))),
                           std::max(1, static_cast<int>(std::ceil(extent.z() / size))));
  };
  const auto count = [](const Eigen::Vector3i& d) {
    return static_cast<double>(d.x()) * static_cast<double>(d.y()) * static_cast<double>(d.z());
  };
  Eigen::Vector3i dims = dimsFor(cell);
  while (count(dims) > static_cast<double>(max_cells)) {
    cell *= 1.001 * std::cbrt(count(dims) / static_cast<double>(max_cells));
    dims = dimsFor(cell);
  }
  grid.cell = cell;
  grid.dims = dims;
  grid.half_diagonal = 0.5 * std::sqrt(3.0) * cell;
  grid.inv_cell = 1.0 / cell;
  grid.plane_scale = cell / kNormalScale;
  // Centred on the mesh so the rounding up of the cell count is shared by both sides.
  grid.origin = mesh_bounds_.center() - 0.5 * dims.cast<double>() * cell;
  grid.bricks = (dims.array() + 3) / 4;
}

void MeshDistanceField::layoutOuter(Grid& grid, double margin, double cell, std::size_t max_cells,
                                    std::size_t max_bytes, bool refine, bool planes) {
  layout(grid, margin, cell, max_cells);
  grid.has_inner = true;
  grid.inner_box = fine_.bounds();
  grid.refine = refine;
  grid.with_planes = planes;
  allocate(grid);
  if (overBudget(grid, max_bytes)) grid = Grid{};
}

void MeshDistanceField::allocate(Grid& grid) {
  const std::size_t n = grid.brickCount();
  grid.offsets.assign(65 * n, 0);
  grid.centre_distance.assign(64 * n, 0);
  grid.planes.assign(grid.with_planes ? 64 * n : 0, CellPlane{});
  grid.lists = std::make_unique<std::atomic<const Candidate*>[]>(n);
  grid.claims = std::make_unique<std::atomic<std::uint8_t>[]>(n);
  for (std::size_t b = 0; b < n; ++b) {
    grid.lists[b].store(nullptr, std::memory_order_relaxed);
    grid.claims[b].store(0, std::memory_order_relaxed);
  }
  grid.filled_here.resize(n);
}

bool MeshDistanceField::overBudget(const Grid& grid, std::size_t max_bytes) const {
  // Bricks at 1/6, 1/2 and 5/6 of each axis; the estimate scales their mean to every brick the
  // inner grid does not cover.
  const auto insideInner = [&grid](const Eigen::Vector3i& b) {
    return grid.insideInner(
        grid.origin + (4 * b).cast<double>() * grid.cell,
        grid.origin +
            (4 * b.array() + 4).min(grid.dims.array()).matrix().cast<double>() * grid.cell);
  };
  std::size_t outside = 0;
  for (int z = 0; z < grid.bricks.z(); ++z)
    for (int y = 0; y < grid.bricks.y(); ++y)
      for (int x = 0; x < grid.bricks.x(); ++x) outside += !insideInner({x, y, z});
  std::size_t sampled = 0, candidates = 0;
  std::vector<std::size_t> seen;
  for (int k = 0; k < 27; ++k) {
    const Eigen::Vector3i b((grid.bricks.x() * (2 * (k % 3) + 1)) / 6,
                            (grid.bricks.y() * (2 * (k / 3 % 3) + 1)) / 6,
                            (grid.bricks.z() * (2 * (k / 9) + 1)) / 6);
    const std::size_t brick =
        static_cast<std::size_t>(b.x() + grid.bricks.x() * (b.y() + grid.bricks.y() * b.z()));
    if (insideInner(b) || std::find(seen.begin(), seen.end(), brick) != seen.end()) continue;
    seen.push_back(brick);
    ensure(grid, brick);
    candidates += grid.brickSize(brick);
    ++sampled;
  }
  if (sampled == 0) return false;
  const double estimate = static_cast<double>(candidates) / static_cast<double>(sampled) *
                          static_cast<double>(outside) * sizeof(Candidate);
  return estimate > static_cast<double>(max_bytes);
}

void MeshDistanceField::fillAll(ThreadPool* pool) const {
  if (complete()) return;
  std::unique_ptr<ThreadPool> own_pool;
  if (!pool) {
    own_pool = std::make_unique<ThreadPool>(
        static_cast<int>(std::max(1u, std::min(8u, std::thread::hardware_concurrency()))));
    pool = own_pool.get();
  }
  for (const Grid* grid : {&fine_, &mid_, &coarse_}) {
    pool->parallelFor(
        grid->brickCount(),
        [this, grid](std::size_t first, std::size_t end, int) {
          for (std::size_t b = first; b < end; ++b) ensure(*grid, b);
        },
        4);
  }
}

std::size_t MeshDistanceField::filledBrickCount() const {
  std::size_t filled = 0;
  for (const Grid* grid : {&fine_, &mid_, &coarse_})
    for (std::size_t b = 0; b < grid->brickCount(); ++b)
      filled += grid->lists[b].load(std::memory_order_acquire) != nullptr;
  return filled;
}

bool MeshDistanceField::complete() const {
  return filledBrickCount() == fine_.brickCount() + mid_.brickCount() + coarse_.brickCount();
}

std::size_t MeshDistanceField::candidateCount(const Grid& grid) const {
  std::size_t total = 0;
  for (std::size_t b = 0; b < grid.brickCount(); ++b)
    if (grid.lists[b].load(std::memory_order_acquire)) total += grid.brickSize(b);
  return total;
}

const MeshDistanceField::Candidate* MeshDistanceField::fillBrick(const Grid& grid,
                                                                 std::size_t brick) const {
  for (;;) {
    if (const Candidate* list = grid.lists[brick].load(std::memory_order_acquire)) return list;
    std::uint8_t unclaimed = 0;
    if (grid.claims[brick].compare_exchange_strong(unclaimed, 1, std::memory_order_acquire)) {
      try {
        const Candidate* list = buildBrick(grid, brick);
        grid.lists[brick].store(list, std::memory_order_release);
        return list;
      } catch (...) {
        // Another thread may take the brick up again.
        grid.claims[brick].store(0, std::memory_order_release);
        throw;
      }
    }
    std::this_thread::yield();
  }
}

void MeshDistanceField::buildBvh() {
  const int n = static_cast<int>(triangles_.size());
  bvh_order_.resize(static_cast<std::size_t>(n));
  std::iota(bvh_order_.begin(), bvh_order_.end(), 0);
  std::vector<Eigen::Vector3d> centroids(static_cast<std::size_t>(n));
  for (std::size_t t = 0; t < centroids.size(); ++t) centroids[t] = triangle_boxes_[t].center();
  bvh_.reserve(static_cast<std::size_t>(2 * n / kBvhLeafSize + 2));

  // Explicit stack of (node, first, count) so deep trees cannot overflow the call stack.
  struct Task {
    int node, first, count;
  };
  std::vector<Task> tasks;
  bvh_.push_back(BvhNode{});
  tasks.push_back({0, 0, n});
  while (!tasks.empty()) {
    const Task task = tasks.back();
    tasks.pop_back();
    Aabb box, centre_box;
    for (int i = task.first; i < task.first + task.count; ++i) {
      const auto t = static_cast<std::size_t>(bvh_order_[static_cast<std::size_t>(i)]);
      box.extend(triangle_boxes_[t].min);
      box.extend(triangle_boxes_[t].max);
      centre_box.extend(centroids[t]);
    }
    BvhNode& node = bvh_[static_cast<std::size_t>(task.node)];
    node.lo = box.min;
    node.hi = box.max;
    if (task.count <= kBvhLeafSize) {
      node.first = task.first;
      node.count = task.count;
      continue;
    }
    int axis = 0;
    centre_box.size().maxCoeff(&axis);
    const int half = task.count / 2;
    auto begin = bvh_order_.begin() + task.first;
    std::nth_element(begin, begin + half, begin + task.count, [&](int l, int r) {
      return centroids[static_cast<std::size_t>(l)][axis] <
             centroids[static_cast<std::size_t>(r)][axis];
    });
    // Siblings are stored side by side, so an inner node only records its left child.
    const int left = static_cast<int>(bvh_.size());
    bvh_.push_back(BvhNode{});
    bvh_.push_back(BvhNode{});
    const int right = left + 1;
    bvh_[static_cast<std::size_t>(task.node)].first = left;
    bvh_[static_cast<std::size_t>(task.node)].count = 0;
    tasks.push_back({right, task.first + half, task.count - half});
    tasks.push_back({left, task.first, half});
  }
}

double MeshDistanceField::triangleDistance2(int t, const Eigen::Vector3d& p,
                                            Eigen::Vector3d& q) const {
  const Triangle& tri = triangles_[static_cast<std::size_t>(t)];
  q = closestPointOnTriangle(p, tri.a, tri.b, tri.c);
  return (p - q).squaredNorm();
}

double MeshDistanceField::candidateDistance2(const Candidate& candidate, const Eigen::Vector3d& p,
                                             Eigen::Vector3d& q) const {
  const int feature = candidate.feature;
  if (feature < 0) return triangleDistance2(candidate.triangle, p, q);
  const Triangle& tri = triangles_[static_cast<std::size_t>(candidate.triangle)];
  const Eigen::Vector3d* v[3] = {&tri.a, &tri.b, &tri.c};
  const Eigen::Vector3d& o = *v[feature % 3];
  if (feature < 3) {
    q = o;
  } else {
    // The segment's interior point, as closestPointOnTriangle computes it for that edge.
    const Eigen::Vector3d& e = *v[(feature + 1) % 3];
    const Eigen::Vector3d edge = e - o;
    const double from_o = edge.dot(p - o), from_e = edge.dot(p - e);
    const double den = from_o - from_e;
    q = den > 0.0 ? Eigen::Vector3d(o + (from_o / den) * edge) : o;
  }
  return (p - q).squaredNorm();
}

void MeshDistanceField::bvhNearest(const Eigen::Vector3d& p, double& best2,
                                   int& best_triangle) const {
  int stack[kBvhStackSize];
  int top = 0;
  stack[top++] = 0;
  Eigen::Vector3d q;
  while (top > 0) {
    const BvhNode& node = bvh_[static_cast<std::size_t>(stack[--top])];
    if (boxDistance2(node.lo, node.hi, p) >= best2 && best_triangle >= 0) continue;
    if (node.count > 0) {
      for (int i = node.first; i < node.first + node.count; ++i) {
        const int t = bvh_order_[static_cast<std::size_t>(i)];
        const double d2 = triangleDistance2(t, p, q);
        if (d2 < best2 || (d2 == best2 && t < best_triangle) || best_triangle < 0) {
          best2 = d2;
          best_triangle = t;
        }
      }
      continue;
    }
    const int left = node.first;
    const int right = left + 1;
    const double dl = boxDistance2(bvh_[static_cast<std::size_t>(left)].lo,
                                   bvh_[static_cast<std::size_t>(left)].hi, p);
    const double dr = boxDistance2(bvh_[static_cast<std::size_t>(right)].lo,
                                   bvh_[static_cast<std::size_t>(right)].hi, p);
    // Nearer child on top of the stack: it tightens best2 before the other is examined.
    if (dl <= dr) {
      stack[top++] = right;
      stack[top++] = left;
    } else {
      stack[top++] = left;
      stack[top++] = right;
    }
  }
}

void MeshDistanceField::bvhWithin(const Eigen::Vector3d& p, double radius,
                                  std::vector<Near>& out) const {
  out.clear();
  const double r2 = radius * radius;
  int stack[kBvhStackSize];
  int top = 0;
  stack[top++] = 0;
  Eigen::Vector3d q;
  while (top > 0) {
    const int index = stack[--top];
    const BvhNode& node = bvh_[static_cast<std::size_t>(index)];
    if (boxDistance2(node.lo, node.hi, p) > r2) continue;
    if (node.count > 0) {
      for (int i = node.first; i < node.first + node.count; ++i) {
        const int t = bvh_order_[static_cast<std::size_t>(i)];
        const double d2 = triangleDistance2(t, p, q);
        if (d2 <= r2) out.push_back(Near{t, std::sqrt(d2), q});
      }
      continue;
    }
    stack[top++] = node.first;
    stack[top++] = node.first + 1;
  }
}

void MeshDistanceField::gather(const Eigen::Vector3d& c, double half_side,
                               const std::vector<Near>* source, bool refine, int& seed,
                               std::vector<Near>& near) const {
  // Slack for rounding: a query on a cell face may be assigned to either neighbour.
  const double reach = half_side * (1.0 + 1e-9) + 1e-9;
  const double h = std::sqrt(3.0) * reach;

  double best2 = std::numeric_limits<double>::infinity();
  int best = -1;
  Eigen::Vector3d x;
  if (source) {
    near.clear();
    for (const Near& e : *source) {
      const double d2 = triangleDistance2(e.triangle, c, x);
      near.push_back(Near{e.triangle, std::sqrt(d2), x});
      if (d2 < best2) {
        best2 = d2;
        best = e.triangle;
      }
    }
  } else {
    if (seed >= 0) {
      // The neighbour's nearest triangle is a tight starting bound: far from the mesh most of
      // the tree's boxes then fall away at once.
      best2 = triangleDistance2(seed, c, x);
      best = seed;
    }
    bvhNearest(c, best2, best);
    seed = best;
  }
  const double dstar = std::sqrt(best2);
  const double eps = 1e-7 + 1e-9 * dstar;

  // First cut, a ball around c: if triangle t is closest for some q in the cell and t_c is
  // closest for c, then dist(c,t) - dist(c,t_c) <= the integral from q to c of the difference
  // of the two distance gradients, <= |g_t - g_c| * h. Each gradient is a unit vector from the
  // candidates towards the cell, so |g_t - g_c| <= 2 sin(alpha) for the cone of half-angle alpha
  // holding those directions (2 when there is no cone: the classic "dist <= d* + 2h"). Far from
  // the mesh the cone is narrow and the ball small.
  double sine = coneSine(mesh_bounds_.center(), 0.5 * mesh_bounds_.size().norm(), c, h);
  double limit = dstar + 2.0 * h * sine + eps;
  if (source) {
    near.erase(std::remove_if(near.begin(), near.end(),
                              [limit](const Near& e) { return e.distance > limit; }),
               near.end());
  } else {
    bvhWithin(c, limit, near);
  }
  for (int pass = 0; pass < 4 && near.size() > 1; ++pass) {
    Aabb box;
    for (const Near& e : near) {
      box.extend(triangle_boxes_[static_cast<std::size_t>(e.triangle)].min);
      box.extend(triangle_boxes_[static_cast<std::size_t>(e.triangle)].max);
    }
    const double narrower = coneSine(box.center(), 0.5 * box.size().norm(), c, h);
    if (!(narrower < sine * 0.98)) break;
    sine = narrower;
    limit = dstar + 2.0 * h * sine + eps;
    near.erase(std::remove_if(near.begin(), near.end(),
                              [limit](const Near& e) { return e.distance > limit; }),
               near.end());
  }

  // Second cut, per triangle. t lies behind its supporting plane at x_t (its closest point to
  // c), so dist(q,t) >= d_t + n_t.(q - c) with n_t the unit vector from x_t to c. If t is
  // closest at q, that lower bound is <= dist(q, t_c), i.e. dist(q,t_c) - n_t.(q - c) - d_t >= 0.
  // The left side is convex in q, so its maximum over the cell is at a corner: when it is
  // negative at all 8 corners, t is never closest anywhere in the cell.
  Eigen::Vector3d corner_offset[8];
  double corner_distance[8];
  const Triangle& tc = triangles_[static_cast<std::size_t>(best)];
  for (int k = 0; k < 8; ++k) {
    corner_offset[k] =
        Eigen::Vector3d(k & 1 ? reach : -reach, k & 2 ? reach : -reach, k & 4 ? reach : -reach);
    const Eigen::Vector3d corner = c + corner_offset[k];
    corner_distance[k] = (corner - closestPointOnTriangle(corner, tc.a, tc.b, tc.c)).norm();
  }
  const auto useless = [&](const Near& e) {
    if (e.triangle == best || e.distance <= eps) return false;
    const Eigen::Vector3d n = (c - e.point) / e.distance;
    for (int k = 0; k < 8; ++k)
      if (corner_distance[k] - n.dot(corner_offset[k]) - e.distance >= -eps) return false;
    return true;
  };
  near.erase(std::remove_if(near.begin(), near.end(), useless), near.end());
  if (!refine || near.size() < 2) return;

  // Across a big outer cell the plane bound above misses the curvature of dist(q, t), so the
  // same test on the 8 half-size sub-cubes (each with its own nearest triangle and planes) drops
  // about half of what is left; a triangle stays if any sub-cube needs it.
  const double sub = 0.5 * reach;
  std::vector<unsigned char> needed(near.size(), 0);
  std::vector<Near> at(near.size());
  for (int s = 0; s < 8; ++s) {
    const Eigen::Vector3d cs =
        c + Eigen::Vector3d(s & 1 ? sub : -sub, s & 2 ? sub : -sub, s & 4 ? sub : -sub);
    std::size_t nearest = 0;
    for (std::size_t i = 0; i < near.size(); ++i) {
      const double d2 = triangleDistance2(near[i].triangle, cs, x);
      at[i] = Near{near[i].triangle, std::sqrt(d2), x};
      if (at[i].distance < at[nearest].distance) nearest = i;
    }
    const Triangle& ts = triangles_[static_cast<std::size_t>(at[nearest].triangle)];
    for (int k = 0; k < 8; ++k) {
      corner_offset[k] =
          Eigen::Vector3d(k & 1 ? sub : -sub, k & 2 ? sub : -sub, k & 4 ? sub : -sub);
      const Eigen::Vector3d corner = cs + corner_offset[k];
      corner_distance[k] = (corner - closestPointOnTriangle(corner, ts.a, ts.b, ts.c)).norm();
    }
    needed[nearest] = 1;
    for (std::size_t i = 0; i < near.size(); ++i) {
      if (needed[i]) continue;
      if (at[i].distance <= eps) {
        needed[i] = 1;
        continue;
      }
      const Eigen::Vector3d n = (cs - at[i].point) / at[i].distance;
      for (int k = 0; k < 8 && !needed[i]; ++k)
        if (corner_distance[k] - n.dot(corner_offset[k]) - at[i].distance >= -eps) needed[i] = 1;
    }
  }
  std::size_t kept = 0;
  for (std::size_t i = 0; i < near.size(); ++i)
    if (needed[i]) near[kept++] = near[i];
  near.resize(kept);
}

MeshDistanceField::CellPlane MeshDistanceField::cellPlane(const std::vector<Near>& near,
                                                          const Eigen::Vector3d& c,
                                                          double half_side, double eps) {
  // n_t for each candidate; none on the triangle itself (the centre lies on it, so d_t = 0 and
  // dist(p, t) >= 0 >= 0 + n_t.(p - c) - |n_t - n|_1 h holds with n_t = 0 for any n).
  // As in gather: a query on a cell face may be assigned to either neighbour.
  const double reach = half_side * (1.0 + 1e-9) + 1e-9;
  const auto normalOf = [&](const Near& e) -> Eigen::Vector3d {
    return e.distance > eps ? Eigen::Vector3d((c - e.point) / e.distance) : Eigen::Vector3d::Zero();
  };
  // The normal as the query reads it back from 16 bits.
  const auto quantized = [](const Eigen::Vector3d& n) -> Eigen::Vector3d {
    return (n * kNormalScale).array().round() / kNormalScale;
  };
  const auto offsetFor = [&](const Eigen::Vector3d& n) {
    double a = std::numeric_limits<double>::infinity();
    for (const Near& e : near) {
      const double d = e.distance > eps ? e.distance : 0.0;
      a = std::min(a, d - (normalOf(e) - n).lpNorm<1>() * reach);
    }
    return a;
  };
  // The plane is chosen among the normals of the nearest few candidates: the one whose worst
  // candidate costs the least. Normals are rounded to float first, so a is exact for them.
  constexpr std::size_t kTried = 4;
  Eigen::Vector3d best_n = Eigen::Vector3d::Zero();
  double best_a = offsetFor(best_n);
  for (std::size_t i = 0; i < near.size() && i < kTried; ++i) {
    const Eigen::Vector3d n = quantized(normalOf(near[i]));
    const double a = offsetFor(n);
    if (a > best_a) {
      best_a = a;
      best_n = n;
    }
  }
  // Slack for the rounding of the query's offset and of the distances computed here.
  best_a -= kPlaneSlackMm + 1e-9 * std::abs(best_a);
  float a = static_cast<float>(best_a);
  if (static_cast<double>(a) > best_a)
    a = std::nextafter(a, -std::numeric_limits<float>::infinity());
  // The query scales n by the cell edge and applies it to the offset in cell units; a is exact
  // for the quantized normal, and the slack covers the rounding of that product.
  CellPlane plane{};
  for (int k = 0; k < 3; ++k)
    plane.n[k] = static_cast<std::int16_t>(std::lround(best_n[k] * kNormalScale));
  plane.a = a;
  return plane;
}

void MeshDistanceField::dropSharedFeatures(const Eigen::Vector3d& c, double half_side,
                                           const std::vector<Near>& near,
                                           std::vector<Near>& kept) const {
  // Triangles around a vertex (or on both sides of an edge) whose closest part over the whole
  // cell is that vertex (edge) have the same distance everywhere in it: far from the mesh most
  // lists hold several such copies, and a query would test each. One is kept, the lowest index.
  struct Shared {
    Eigen::Vector3d p, q;  // the vertex twice, or the edge's ends in lexicographic order
    std::size_t at;        // into kept
  };
  const auto less = [](const Eigen::Vector3d& x, const Eigen::Vector3d& y) {
    return std::lexicographical_compare(x.data(), x.data() + 3, y.data(), y.data() + 3);
  };
  std::vector<Shared> shared;
  kept.clear();
  for (const Near& e : near) {
    const Triangle& t = triangles_[static_cast<std::size_t>(e.triangle)];
    const Eigen::Vector3d v[3] = {t.a, t.b, t.c};
    const int feature = cubeFeature(c, half_side, t.a, t.b, t.c, 1e-9 * (1.0 + e.distance));
    if (feature < 0) {
      kept.push_back(e);
      kept.back().feature = feature;
      continue;
    }
    Eigen::Vector3d p = v[feature % 3], q = feature < 3 ? p : v[(feature + 1) % 3];
    if (less(q, p)) std::swap(p, q);
    const auto same = std::find_if(shared.begin(), shared.end(),
                                   [&](const Shared& s) { return s.p == p && s.q == q; });
    if (same == shared.end()) {
      shared.push_back({p, q, kept.size()});
      kept.push_back(e);
      kept.back().feature = feature;
    } else if (e.triangle < kept[same->at].triangle) {
      // The same part, at its own index in this triangle.
      kept[same->at].triangle = e.triangle;
      kept[same->at].feature = feature;
    }
  }
}

const MeshDistanceField::Candidate* MeshDistanceField::buildBrick(const Grid& grid,
                                                                  std::size_t brick) const {
  const auto bx = static_cast<std::size_t>(grid.bricks.x());
  const auto by = static_cast<std::size_t>(grid.bricks.y());
  const Eigen::Vector3i first =
      4 * Eigen::Vector3i(static_cast<int>(brick % bx), static_cast<int>((brick / bx) % by),
                          static_cast<int>(brick / (bx * by)));
  const Eigen::Vector3i last = (first.array() + 4).min(grid.dims.array());
  const double half_side = 0.5 * grid.cell;

  // Cells are filled by blocks of 2x2x2: the block's own candidate list (computed like a cell's)
  // holds every triangle that can be closest anywhere in it, so its cells need not search the
  // tree again and test only that short list. The nearest-triangle seed, which can decide between
  // triangles at equal distance, starts afresh in every brick, so a brick does not depend on
  // which bricks were filled before it or on which thread fills it.
  std::vector<Near> block_near, near, kept;
  std::vector<Candidate> found;  // in the order the cells are visited
  std::uint32_t count[64] = {}, start[64] = {};
  int seed = -1;
  for (int block = 0; block < 8; ++block) {
    const Eigen::Vector3i block_first =
        first + 2 * Eigen::Vector3i(block & 1, (block >> 1) & 1, (block >> 2) & 1);
    if ((block_first.array() >= last.array()).any()) continue;
    const Eigen::Vector3i block_last = (block_first.array() + 2).min(last.array());
    const Eigen::Vector3d lo = grid.origin + block_first.cast<double>() * grid.cell;
    const Eigen::Vector3d hi = grid.origin + block_last.cast<double>() * grid.cell;
    if (grid.insideInner(lo, hi)) continue;
    // The block is taken as a cube around its centre, which also covers a clipped block.
    gather(0.5 * (lo + hi), 2 * half_side, nullptr, false, seed, block_near);
    for (int z = block_first.z(); z < block_last.z(); ++z)
      for (int y = block_first.y(); y < block_last.y(); ++y)
        for (int x = block_first.x(); x < block_last.x(); ++x) {
          const Eigen::Vector3d c = grid.centreOf({x, y, z});
          // Cells the inner grid answers entirely stay empty.
          if (grid.insideInner(c.array() - half_side, c.array() + half_side)) continue;
          gather(c, half_side, &block_near, grid.refine, seed, near);
          std::sort(near.begin(), near.end(), [](const Near& l, const Near& r) {
            return l.distance < r.distance || (l.distance == r.distance && l.triangle < r.triangle);
          });
          const double eps = 1e-7 + 1e-9 * near.front().distance;
          dropSharedFeatures(c, half_side, near, kept);
          const std::size_t at = Grid::brickIndex(x, y, z, grid.bricks);
          const std::size_t k = at & 63;
          start[k] = static_cast<std::uint32_t>(found.size());
          count[k] = static_cast<std::uint32_t>(kept.size());
          for (const Near& e : kept) {
            // Rounded down so it stays a lower bound after the narrowing to float.
            const float lb =
                std::nextafter(static_cast<float>(std::max(0.0, e.distance - eps)), 0.0f);
            Candidate candidate{
                e.triangle, std::max(0.0f, lb), {0, 0, 0}, static_cast<std::int16_t>(e.feature)};
            // On the triangle there is no supporting direction: a zero normal and a zero bound
            // make the query test it.
            if (e.distance > eps) {
              const Eigen::Vector3d n = (c - e.point) / e.distance;
              for (int j = 0; j < 3; ++j)
                candidate.normal[j] = static_cast<std::int16_t>(std::lround(n[j] * kNormalScale));
            } else {
              candidate.lower_bound = 0.0f;
            }
            found.push_back(candidate);
          }
          // Lists are sorted by the (rounded-down) distance from the cell centre, so the first
          // entry is the centre's distance to the mesh.
          grid.centre_distance[at] = static_cast<std::uint16_t>(std::min(
              65535.0,
              std::floor(static_cast<double>(found[start[k]].lower_bound) * Grid::kDistanceScale)));
          if (grid.with_planes) {
            grid.planes[at] = cellPlane(near, c, half_side, eps);
            grid.planes[at].centre = grid.centre_distance[at];
          }
        }
  }
  if (found.empty()) return &kNoCandidates;
  std::unique_ptr<Candidate[]> list(new Candidate[found.size()]);
  std::uint32_t* offsets = grid.offsets.data() + 65 * brick;
  offsets[0] = 0;
  for (std::size_t k = 0; k < 64; ++k) {
    std::copy(found.begin() + start[k], found.begin() + start[k] + count[k],
              list.get() + offsets[k]);
    offsets[k + 1] = offsets[k] + count[k];
  }
  grid.filled_here[brick] = std::move(list);
  return grid.filled_here[brick].get();
}

ClosestPointResult MeshDistanceField::queryGrid(const Grid& grid, const Candidate* list,
                                                std::size_t at, const Eigen::Vector3i& i,
                                                const Eigen::Vector3d& p) const {
  const Candidate* it = list + grid.listBegin(at);
  const Candidate* const end = list + grid.listEnd(at);
  const Eigen::Vector3d delta = p - grid.centreOf(i);
  const double r = delta.norm();
  const Eigen::Vector3d scaled = delta / kNormalScale;
  const double slack = kNormalSlack * r;
  double best2 = std::numeric_limits<double>::infinity();
  int best = -1;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d q;
  for (; it != end; ++it) {
    // dist(p, t) >= dist(c, t) - |p - c|, and the list is sorted by dist(c, t).
    const double d = static_cast<double>(it->lower_bound);
    if (d > r && (d - r) * (d - r) > best2) break;
    // The tighter, per-triangle bound from the supporting plane.
    const double lb = d + it->normal[0] * scaled.x() + it->normal[1] * scaled.y() +
                      it->normal[2] * scaled.z() - slack;
    if (lb > 0.0 && lb * lb > best2) continue;
    const double d2 = candidateDistance2(*it, p, q);
    if (d2 < best2 || (d2 == best2 && it->triangle < best)) {
      best2 = d2;
      best = it->triangle;
      point = q;
    }
  }
  return {point, std::sqrt(best2), best};
}

void MeshDistanceField::trianglesNear(const Eigen::Vector3d& p_O, double radius,
                                      std::vector<int>& out) const {
  out.clear();
  const double r2 = radius * radius;
  int stack[kBvhStackSize];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const BvhNode& node = bvh_[static_cast<std::size_t>(stack[--top])];
    if (boxDistance2(node.lo, node.hi, p_O) > r2) continue;
    if (node.count > 0) {
      for (int i = node.first; i < node.first + node.count; ++i) {
        const int t = bvh_order_[static_cast<std::size_t>(i)];
        const Aabb& box = triangle_boxes_[static_cast<std::size_t>(t)];
        if (boxDistance2(box.min, box.max, p_O) > r2) continue;
        Eigen::Vector3d q;
        if (triangleDistance2(t, p_O, q) <= r2) out.push_back(t);
      }
      continue;
    }
    stack[top++] = node.first;
    stack[top++] = node.first + 1;
  }
}

const MeshDistanceField::Grid* MeshDistanceField::answeringGrid(const Eigen::Vector3d& p, bool fill,
                                                                const Candidate*& list,
                                                                std::size_t& at,
                                                                Eigen::Vector3i& i) const {
  // Cells of the middle grid inside the fine one are empty; only points on the fine grid's
  // upper faces can land in them, and those go on to the outer grid.
  for (const Grid* grid : {&fine_, &mid_, &coarse_}) {
    if (!grid->locate(p, i, at)) continue;
    const std::size_t brick = at >> 6;
    list = fill ? ensure(*grid, brick) : grid->lists[brick].load(std::memory_order_acquire);
    if (!list) return nullptr;
    if (grid == &fine_ || grid->listEnd(at) > grid->listBegin(at)) return grid;
  }
  return nullptr;
}

void MeshDistanceField::prefetch(const Eigen::Vector3d& p_O, int stage) const {
  // Far points (a hand well away from the object) are answered by the middle or outer grid,
  // whose lists miss the cache just as the fine grid's do.
  Eigen::Vector3i i;
  std::size_t at = 0;
  if (stage == 0) {
    // Which grid answers depends on the offsets this stage is to fetch, so take the first grid
    // holding the point.
    for (const Grid* grid : {&fine_, &mid_, &coarse_})
      if (grid->locate(p_O, i, at)) {
        __builtin_prefetch(grid->offsets.data() + at + (at >> 6));
        return;
      }
    return;
  }
  // Only hints: a brick not filled yet is left to the query.
  const Candidate* list = nullptr;
  const Grid* grid = answeringGrid(p_O, false, list, at, i);
  if (!grid || grid->listEnd(at) == grid->listBegin(at)) return;
  const Candidate* first = list + grid->listBegin(at);
  __builtin_prefetch(first);
  __builtin_prefetch(first + 4);
  __builtin_prefetch(&triangles_[static_cast<std::size_t>(first->triangle)]);
}

ClosestPointResult MeshDistanceField::closest(const Eigen::Vector3d& p_O) const {
  const Candidate* list = nullptr;
  std::size_t at = 0;
  Eigen::Vector3i i;
  if (const Grid* grid = answeringGrid(p_O, true, list, at, i))
    return queryGrid(*grid, list, at, i, p_O);
  if (!p_O.allFinite()) throw InvalidArgument("MeshDistanceField: non-finite query point");
  double best2 = std::numeric_limits<double>::infinity();
  int best = -1;
  bvhNearest(p_O, best2, best);
  Eigen::Vector3d q;
  triangleDistance2(best, p_O, q);
  return {q, std::sqrt(best2), best};
}

std::size_t MeshDistanceField::memoryBytes() const {
  const auto grid = [this](const Grid& g) {
    const std::size_t n = g.brickCount();
    const std::size_t candidates = candidateCount(g);
    return g.offsets.capacity() * sizeof(std::uint32_t) +
           g.centre_distance.capacity() * sizeof(std::uint16_t) +
           g.planes.capacity() * sizeof(CellPlane) + candidates * sizeof(Candidate) +
           n * (sizeof(std::atomic<const Candidate*>) + sizeof(std::atomic<std::uint8_t>) +
                sizeof(std::unique_ptr<Candidate[]>));
  };
  return sizeof(*this) + triangles_.capacity() * sizeof(Triangle) +
         triangle_boxes_.capacity() * sizeof(Aabb) + bvh_order_.capacity() * sizeof(int) +
         bvh_.capacity() * sizeof(BvhNode) + grid(fine_) + grid(mid_) + grid(coarse_);
}

}  // namespace evograsp
