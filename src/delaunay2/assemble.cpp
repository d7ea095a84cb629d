// Storage from a list of finite triangles: neighbours by matching half-edges, and one
// infinite triangle beyond every hull edge. Used by the alternative algorithms.
#include <algorithm>
#include <stdexcept>

#include "tessera/delaunay2.hpp"

namespace tessera {

void Delaunay2::assemble(std::span<const std::uint32_t> finite_triangles) {
  const std::size_t f = finite_triangles.size() / 3;
  tds_.tri.assign(finite_triangles.begin(), finite_triangles.end());
  // Half-edges (from, to, slot) sorted by (from, to): the twin of (u, v) is (v, u).
  struct DirectedEdge {
    std::uint32_t from, to, half;
  };
  std::vector<DirectedEdge> edges;
  edges.reserve(3 * f);
  for (std::uint32_t t = 0; t < f; ++t)
    for (std::uint32_t i = 0; i < 3; ++i)
      edges.push_back({tds_.tri[3 * t + (i + 1) % 3], tds_.tri[3 * t + (i + 2) % 3], HalfEdge(t, i).code()});
  auto less = [](const DirectedEdge& a, const DirectedEdge& b) {
    return a.from != b.from ? a.from < b.from : a.to < b.to;
  };
  std::sort(edges.begin(), edges.end(), less);
  tds_.adj.assign(3 * f, kNone);
  // Hull edges (no twin) get an infinite triangle (to, from, infinite) each.
  std::vector<DirectedEdge> hull;
  for (const DirectedEdge& e : edges) {
    const DirectedEdge key{e.to, e.from, 0};
    const auto it = std::lower_bound(edges.begin(), edges.end(), key, less);
    if (it != edges.end() && it->from == e.to && it->to == e.from) tds_.adj[HalfEdge::from_code(e.half).slot()] = it->half;
    else hull.push_back(e);
  }
  // Infinite triangle for hull edge u -> v: (v, u, infinite); its edge 2 faces the finite one.
  std::vector<std::uint32_t> infinite_of_from(points_.size() / 2, kNone);
  std::vector<std::uint32_t> infinite_of_to(points_.size() / 2, kNone);
  for (const DirectedEdge& e : hull) {
    const std::uint32_t t = static_cast<std::uint32_t>(tds_.tri.size() / 3);
    tds_.tri.insert(tds_.tri.end(), {e.to, e.from, kInfinite});
    tds_.adj.insert(tds_.adj.end(), {kNone, kNone, e.half});
    tds_.adj[HalfEdge::from_code(e.half).slot()] = HalfEdge(t, 2).code();
    infinite_of_from[e.from] = t;
    infinite_of_to[e.to] = t;
  }
  // Around the infinite vertex: (v, u, inf) has edge 0 = u -> inf, which is edge 1
  // (inf -> u) of the infinite triangle (u, w, inf) of the hull edge w -> u.
  for (const DirectedEdge& e : hull) {
    const std::uint32_t t = infinite_of_from[e.from];
    const std::uint32_t s = infinite_of_to[e.from];
    if (s == kNone) throw std::logic_error("assemble: hull is not a closed cycle");
    tds_.link(HalfEdge(t, 0), HalfEdge(s, 1));
  }
  finite_triangles_ = f;
}

}  // namespace tessera
