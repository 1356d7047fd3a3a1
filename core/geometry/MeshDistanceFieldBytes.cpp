// MeshDistanceField's byte image for the build cache: every member in order, then, on reading,
// the checks that make a damaged image an error instead of an out-of-bounds read.
#include <cmath>
#include <string>

#include "core/cache/ByteStream.h"
#include "core/geometry/MeshDistanceField.h"

namespace evograsp {

namespace {

constexpr std::uint32_t kImageTag = 0x4d44461u;  // "MDF" and a layout revision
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
  out.array(g.offsets);
  out.array(g.candidates);
  out.array(g.centre_distance);
  out.array(g.planes);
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
  in.array(g.offsets);
  in.array(g.candidates);
  in.array(g.centre_distance);
  in.array(g.planes);

  check((g.dims.array() >= 0).all() && (g.dims.array() <= kMaxDim).all(), "grid dimensions");
  if (g.dims.x() == 0) {
    // An absent grid (Grid{}): nothing may read it, so nothing may be in it.
    check(
        g.offsets.empty() && g.candidates.empty() && g.centre_distance.empty() && g.planes.empty(),
        "an absent grid with contents");
    return g;
  }
  check((g.dims.array() > 0).all(), "grid dimensions");
  check(g.origin.allFinite() && std::isfinite(g.cell) && g.cell > 0.0 &&
            std::isfinite(g.inv_cell) && g.inv_cell > 0.0 && std::isfinite(g.half_diagonal) &&
            std::isfinite(g.plane_scale),
        "grid geometry");
  const std::size_t cells = g.cellCount();
  check(cells < kMaxCells, "cell count");
  check(g.bricks == ((g.dims.array() + 3) / 4).matrix(), "brick layout");
  check(g.offsets.size() == cells + 1 && g.offsets.front() == 0 &&
            g.offsets.back() == g.candidates.size(),
        "cell list offsets");
  for (std::size_t i = 0; i < cells; ++i) check(g.offsets[i] <= g.offsets[i + 1], "cell lists");
  for (const Candidate& c : g.candidates)
    check(c.triangle >= 0 && static_cast<std::size_t>(c.triangle) < triangle_count &&
              c.feature >= -1 && c.feature <= 5,
          "candidate triangle or feature");
  const std::size_t brick_cells = 64 * static_cast<std::size_t>(g.bricks.prod());
  check(g.centre_distance.size() == brick_cells, "centre distances");
  check(g.planes.size() == (with_planes ? brick_cells : 0), "cell planes");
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
  check(in.remaining() == 0, "trailing bytes");
  return f;
}

}  // namespace evograsp
