// MeshDistanceField's byte image for the build cache: every member in order, then, on reading,
// the checks that make a damaged image an error instead of an out-of-bounds read.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/cache/ByteStream.h"
#include "core/geometry/MeshDistanceField.h"

namespace evograsp {

namespace {

constexpr std::uint32_t kImageTag = 0x4d44462u;  // "MDF" and a layout revision
// Far above any grid the budgets allow, far below an overflowing cell count.
constexpr int kMaxDim = 1 << 16;
constexpr std::size_t kMaxCells = std::size_t{1} << 32;
// Tree depth is ~log2(triangles / leaf); the query stacks hold 128 entries, two per level.
constexpr int kMaxBvhDepth = 60;

// Takes a literal, not a std::string: it runs once per element of arrays of millions.
void check(bool ok, const char* what) {
  if (!ok) ByteReader::fail(std::string("distance field image: ") + what);
}

}  // namespace

void MeshDistanceField::writeGrid(const Grid& g, ByteWriter& out) {
  out.value(g.origin);
  out.value(g.cell);
  out.value(g.half_diagonal);
  out.value(g.dims);
  out.value(g.bricks);
  out.value(g.inv_cell);
  out.value(g.plane_scale);
  // The bricks filled at this moment; the per-cell arrays of the others, which a concurrent fill
  // may be writing, are written as zeros.
  const std::size_t n = g.brickCount();
  std::vector<std::uint8_t> filled(n, 0);
  std::vector<std::uint32_t> offsets(65 * n, 0);
  std::vector<Candidate> candidates;
  std::vector<std::uint16_t> centre(64 * n, 0);
  std::vector<CellPlane> planes(g.planes.size(), CellPlane{});
  for (std::size_t b = 0; b < n; ++b) {
    const Candidate* list = g.lists[b].load(std::memory_order_acquire);
    if (!list) continue;
    filled[b] = 1;
    std::copy_n(g.offsets.begin() + static_cast<std::ptrdiff_t>(65 * b), 65,
                offsets.begin() + static_cast<std::ptrdiff_t>(65 * b));
    candidates.insert(candidates.end(), list, list + g.brickSize(b));
    std::copy_n(g.centre_distance.begin() + static_cast<std::ptrdiff_t>(64 * b), 64,
                centre.begin() + static_cast<std::ptrdiff_t>(64 * b));
    if (!planes.empty())
      std::copy_n(g.planes.begin() + static_cast<std::ptrdiff_t>(64 * b), 64,
                  planes.begin() + static_cast<std::ptrdiff_t>(64 * b));
  }
  out.array(filled);
  out.array(offsets);
  out.array(candidates);
  out.array(centre);
  out.array(planes);
}

MeshDistanceField::Grid MeshDistanceField::readGrid(ByteReader& in, std::size_t triangle_count,
                                                    bool with_planes) {
  Grid g;
  g.origin = in.value<Eigen::Vector3d>();
  g.cell = in.value<double>();
  g.half_diagonal = in.value<double>();
  g.dims = in.value<Eigen::Vector3i>();
  g.bricks = in.value<Eigen::Vector3i>();
  g.inv_cell = in.value<double>();
  g.plane_scale = in.value<double>();
  std::vector<std::uint8_t> filled;
  std::vector<Candidate> candidates;
  in.array(filled);
  in.array(g.offsets);
  in.array(candidates);
  in.array(g.centre_distance);
  in.array(g.planes);

  check((g.dims.array() >= 0).all() && (g.dims.array() <= kMaxDim).all(), "grid dimensions");
  if (g.dims.x() == 0) {
    // An absent grid (Grid{}): nothing may read it, so nothing may be in it.
    check(g.bricks.isZero() && filled.empty() && g.offsets.empty() && candidates.empty() &&
              g.centre_distance.empty() && g.planes.empty(),
          "an absent grid with contents");
    allocate(g);
    return g;
  }
  check((g.dims.array() > 0).all(), "grid dimensions");
  check(g.origin.allFinite() && std::isfinite(g.cell) && g.cell > 0.0 &&
            std::isfinite(g.inv_cell) && g.inv_cell > 0.0 && std::isfinite(g.half_diagonal) &&
            std::isfinite(g.plane_scale),
        "grid geometry");
  check(g.cellCount() < kMaxCells, "cell count");
  check(g.bricks == ((g.dims.array() + 3) / 4).matrix(), "brick layout");
  const std::size_t n = g.brickCount();
  check(filled.size() == n && g.offsets.size() == 65 * n, "brick list offsets");
  std::size_t total = 0;
  for (std::size_t b = 0; b < n; ++b) {
    const std::uint32_t* o = g.offsets.data() + 65 * b;
    check(filled[b] <= 1 && o[0] == 0, "brick lists");
    for (int k = 0; k < 64; ++k) check(o[k] <= o[k + 1], "cell lists");
    check(filled[b] || o[64] == 0, "an unfilled brick with lists");
    total += o[64];
  }
  check(total == candidates.size(), "candidate count");
  for (const Candidate& c : candidates)
    check(c.triangle >= 0 && static_cast<std::size_t>(c.triangle) < triangle_count &&
              c.feature >= -1 && c.feature <= 5,
          "candidate triangle or feature");
  check(g.centre_distance.size() == 64 * n, "centre distances");
  check(g.planes.size() == (with_planes ? 64 * n : 0), "cell planes");
  g.with_planes = with_planes;

  // allocate() would clear the arrays just read.
  g.lists = std::make_unique<std::atomic<const Candidate*>[]>(n);
  g.claims = std::make_unique<std::atomic<std::uint8_t>[]>(n);
  g.filled_here.resize(n);
  g.from_image = std::move(candidates);
  std::size_t next = 0;
  for (std::size_t b = 0; b < n; ++b) {
    const std::uint32_t size = g.brickSize(b);
    const Candidate* list = !filled[b]  ? nullptr
                            : size == 0 ? &kNoCandidates
                                        : g.from_image.data() + next;
    next += size;
    g.lists[b].store(list, std::memory_order_relaxed);
    g.claims[b].store(filled[b], std::memory_order_relaxed);
  }
  return g;
}

void MeshDistanceField::writeBytes(ByteWriter& out) const {
  out.value(kImageTag);
  out.array(triangles_);
  out.array(triangle_boxes_);
  out.array(bvh_order_);
  out.array(bvh_);
  out.value(mesh_bounds_);
  writeGrid(fine_, out);
  writeGrid(mid_, out);
  writeGrid(coarse_, out);
}

std::unique_ptr<MeshDistanceField> MeshDistanceField::fromBytes(ByteReader& in) {
  check(in.value<std::uint32_t>() == kImageTag, "not a distance field of this layout");
  std::unique_ptr<MeshDistanceField> f(new MeshDistanceField());
  in.array(f->triangles_);
  in.array(f->triangle_boxes_);
  in.array(f->bvh_order_);
  in.array(f->bvh_);
  f->mesh_bounds_ = in.value<Aabb>();
  const std::size_t n = f->triangles_.size();
  check(n > 0 && f->triangle_boxes_.size() == n && f->bvh_order_.size() == n, "triangle counts");
  for (const int t : f->bvh_order_)
    check(t >= 0 && static_cast<std::size_t>(t) < n, "tree triangle index");
  // Children come after their parent (as buildBvh lays them out), which bounds the walk; their
  // depth bounds the query stacks.
  check(!f->bvh_.empty(), "empty tree");
  std::vector<int> depth(f->bvh_.size(), 0);
  for (std::size_t i = 0; i < f->bvh_.size(); ++i) {
    const BvhNode& node = f->bvh_[i];
    if (node.count > 0) {
      check(node.first >= 0 &&
                static_cast<std::size_t>(node.first) + static_cast<std::size_t>(node.count) <= n,
            "tree leaf range");
      continue;
    }
    check(node.count == 0 && node.first > static_cast<int>(i) &&
              static_cast<std::size_t>(node.first) + 1 < f->bvh_.size(),
          "tree child index");
    for (const int child : {node.first, node.first + 1}) {
      depth[static_cast<std::size_t>(child)] = depth[i] + 1;
      check(depth[i] + 1 <= kMaxBvhDepth, "tree depth");
    }
  }
  f->fine_ = readGrid(in, n, true);
  f->mid_ = readGrid(in, n, true);
  f->coarse_ = readGrid(in, n, false);
  check(f->fine_.dims.x() > 0, "no fine grid");
  // How the outer grids fill the bricks not in the image follows from the fine grid, as in the
  // constructor.
  for (Grid* outer : {&f->mid_, &f->coarse_}) {
    outer->has_inner = true;
    outer->inner_box = f->fine_.bounds();
  }
  f->coarse_.refine = true;
  check(in.remaining() == 0, "trailing bytes");
  return f;
}

}  // namespace evograsp
