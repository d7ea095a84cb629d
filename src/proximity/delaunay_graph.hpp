// The edges of a Delaunay2 or Delaunay3 with what the proximity graphs need beside them:
// the neighbours of every vertex, and in 2D the vertices opposite each edge.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "tessera/delaunay2.hpp"
#include "tessera/delaunay3.hpp"
#include "tessera/proximity.hpp"

namespace tessera::detail {

struct DelaunayGraph {
  // Sorted, a < b.
  std::vector<Edge> edges;
  // 2D: per edge, the third vertices of the triangles on either side (kNone beyond the
  // hull, and both in dimension 1). 3D: empty.
  std::vector<std::array<std::uint32_t, 2>> opposite;
  // Vertex v's neighbours, increasing: neighbors[offsets[v] .. offsets[v+1]); v indexes
  // input points (merged duplicates and removed points have none).
  std::vector<std::uint32_t> offsets, neighbors;
  std::span<const std::uint32_t> neighbors_of(std::uint32_t v) const {
    return std::span<const std::uint32_t>(neighbors).subspan(offsets[v], offsets[v + 1] - offsets[v]);
  }
};

DelaunayGraph delaunay_graph(const Delaunay2& dt);
DelaunayGraph delaunay_graph(const Delaunay3& dt);
// The adjacency lists of g.edges (sorted), for `slots` vertex numbers.
void index_neighbors(DelaunayGraph& g, std::size_t slots);

}  // namespace tessera::detail
