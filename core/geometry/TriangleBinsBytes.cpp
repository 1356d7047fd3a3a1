// TriangleBins' byte image for the build cache: every member in order, then, on reading, the
// checks that make a damaged image an error instead of an out-of-bounds read.
#include <cmath>
#include <string>

#include "core/cache/ByteStream.h"
#include "core/geometry/TriangleBins.h"

namespace evograsp {

namespace {

constexpr std::uint32_t kImageTag = 0x54424e31u;  // "TBN" and a layout revision
// The constructor keeps grids within a few million cells; this is far above that and far below
// an overflowing count.
constexpr std::size_t kMaxCells = std::size_t{1} << 28;

// Takes a literal, not a std::string: it runs once per element of arrays of millions.
void check(bool ok, const char* what) {
  if (!ok) ByteReader::fail(std::string("triangle bins image: ") + what);
}

}  // namespace

void TriangleBins::writeBytes(ByteWriter& out) const {
  out.value(kImageTag);
  out.value(origin_);
  out.value(cell_);
  out.value(inv_cell_);
  out.value(dims_);
  out.array(cells_);
  out.array(groups_);
  out.array(triangles_);
  out.array(corners_);
  out.array(degenerate_);
}

TriangleBins TriangleBins::fromBytes(ByteReader& in) {
  check(in.value<std::uint32_t>() == kImageTag, "not triangle bins of this layout");
  TriangleBins b;
  b.origin_ = in.value<Eigen::Vector3d>();
  b.cell_ = in.value<double>();
  b.inv_cell_ = in.value<double>();
  b.dims_ = in.value<Eigen::Vector3i>();
  in.array(b.cells_);
  in.array(b.groups_);
  in.array(b.triangles_);
  in.array(b.corners_);
  in.array(b.degenerate_);
  check(in.remaining() == 0, "trailing bytes");

  check(b.origin_.allFinite() && std::isfinite(b.cell_) && b.cell_ > 0 &&
            std::isfinite(b.inv_cell_) && b.inv_cell_ > 0,
        "grid geometry");
  check((b.dims_.array() > 0).all(), "grid dimensions");
  const std::size_t cells = static_cast<std::size_t>(b.dims_.x()) *
                            static_cast<std::size_t>(b.dims_.y()) *
                            static_cast<std::size_t>(b.dims_.z());
  check(cells <= kMaxCells && b.cells_.size() == cells, "cell count");
  const std::size_t n = b.degenerate_.size();
  check(n > 0 && b.corners_.size() == 3 * n, "triangle count");
  for (const std::uint32_t t : b.triangles_) check(t < n, "triangle index");
  for (const Group& g : b.groups_)
    check(std::size_t{g.first} + g.count <= b.triangles_.size(), "group range");
  for (const Cell& c : b.cells_) {
    if (c.count == 0) continue;
    // forEachNear reads the cell's triangles from its first group on.
    check(c.groups > 0 && std::size_t{c.first_group} + c.groups <= b.groups_.size(),
          "cell groups");
    check(std::size_t{b.groups_[c.first_group].first} + c.count <= b.triangles_.size(),
          "cell range");
  }
  return b;
}

}  // namespace evograsp
