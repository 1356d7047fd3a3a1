// SurfaceSphereTree's byte image for the build cache, and the checks that make a damaged image
// an error instead of a walk outside the tree.
#include <cmath>
#include <cstring>
#include <string>

#include "core/cache/ByteStream.h"
#include "core/collision/SurfaceSphereTree.h"

namespace evograsp {

namespace {

constexpr std::uint32_t kImageTag = 0x53535431u;  // "SST" and a layout revision
// A median split gives depth ~log2(triangles); the walks' stacks (128) hold two per level.
constexpr int kMaxDepth = 60;

// A node without the cache-line padding (which ByteStream cannot align, and whose bytes are
// not values).
struct NodeImage {
  float c[3];
  float radius;
  float edges[9];
  std::int32_t first, count;
};

// Takes a literal, not a std::string: it runs once per element of arrays of millions.
void check(bool ok, const char* what) {
  if (!ok) ByteReader::fail(std::string("sphere tree image: ") + what);
}

}  // namespace

void SurfaceSphereTree::writeBytes(ByteWriter& out) const {
  out.value(kImageTag);
  std::vector<NodeImage> nodes(nodes_.size());
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    const Node& n = nodes_[i];
    NodeImage& m = nodes[i];
    std::memcpy(m.c, n.c, sizeof m.c);
    m.radius = n.radius;
    std::memcpy(m.edges, n.edges, sizeof m.edges);
    m.first = n.first;
    m.count = n.count;
  }
  out.array(nodes);
  out.array(corners_);
  out.array(degenerate_);
}

SurfaceSphereTree SurfaceSphereTree::fromBytes(ByteReader& in) {
  check(in.value<std::uint32_t>() == kImageTag, "not a sphere tree of this layout");
  std::vector<NodeImage> nodes;
  in.array(nodes);
  SurfaceSphereTree tree;
  in.array(tree.corners_);
  in.array(tree.degenerate_);
  check(in.remaining() == 0, "trailing bytes");
  const std::size_t n = tree.degenerate_.size();
  check(n > 0 && tree.corners_.size() == 3 * n, "triangle count");
  check(!nodes.empty(), "empty tree");
  // Children come after their parent (as build() lays them out), which bounds the walk; their
  // depth bounds its stack.
  std::vector<int> depth(nodes.size(), 0);
  tree.nodes_.resize(nodes.size());
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const NodeImage& m = nodes[i];
    bool finite = std::isfinite(m.radius) && m.radius >= 0;
    for (const float x : m.c) finite = finite && std::isfinite(x);
    for (const float x : m.edges) finite = finite && std::isfinite(x);
    check(finite, "node bounds");
    if (m.count > 0) {
      check(m.first >= 0 &&
                static_cast<std::size_t>(m.first) + static_cast<std::size_t>(m.count) <= n,
            "leaf range");
    } else {
      const auto here = static_cast<std::int64_t>(i);
      const std::int64_t left = m.first, right = -static_cast<std::int64_t>(m.count);
      check(left > here && right > here && left < static_cast<std::int64_t>(nodes.size()) &&
                right < static_cast<std::int64_t>(nodes.size()),
            "child index");
      for (const std::int64_t child : {left, right}) {
        check(depth[i] + 1 <= kMaxDepth, "tree depth");
        int& d = depth[static_cast<std::size_t>(child)];
        d = std::max(d, depth[i] + 1);
      }
    }
    Node& node = tree.nodes_[i];
    std::memcpy(node.c, m.c, sizeof m.c);
    node.radius = m.radius;
    std::memcpy(node.edges, m.edges, sizeof m.edges);
    node.first = m.first;
    node.count = m.count;
  }
  return tree;
}

}  // namespace evograsp
