// The edges of a Delaunay2 with what the proximity graphs need beside them: the vertices
// opposite each edge and the neighbours of every vertex.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "tessera/delaunay2.hpp"
#include "tessera/proximity.hpp"

namespace tessera::detail {

struct DelaunayGraph {
  // Sorted, a < b.
  std::vector<Edge> edges;
  // Per edge, the third vertices of the triangles on either side (kNone beyond the hull,
  // and both in dimension 1).
  std::vector<std::array<std::uint32_t, 2>> opposite;
  // Vertex v's neighbours, increasing: neighbors[offsets[v] .. offsets[v+1]); v indexes
  // input points (merged duplicates and removed points have none).
  std::vector<std::uint32_t> offsets, neighbors;
  std::span<const std::uint32_t> neighbors_of(std::uint32_t v) const {
    return std::span<const std::uint32_t>(neighbors).subspan(offsets[v], offsets[v + 1] - offsets[v]);
  }
};

DelaunayGraph delaunay_graph(const Delaunay2& dt);

}  // namespace tessera::detail
