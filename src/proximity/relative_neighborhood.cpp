// Relative neighbourhood graph: a Delaunay edge ab stays unless a point c lies in its open
// lune, |ac| < |ab| and |bc| < |ab|.
//
// The search for c: the points of the open disk around a of radius |ab| are connected to a
// by Delaunay edges inside the disk (greedy routing: every vertex other than a has a
// Delaunay neighbour strictly closer to a), so a search from a over Delaunay edges,
// entering only vertices closer to a than b is, meets every candidate. It stops at the
// first point of the lune; the vertices opposite ab are tried first, as they decide most
// edges (ab is the longest edge of a triangle abc with c in the lune: Urquhart's test).
#include "delaunay_graph.hpp"
#include "tessera/predicates.hpp"

namespace tessera {

std::vector<Edge> relative_neighborhood_graph(const Delaunay2& dt) {
  const detail::DelaunayGraph g = detail::delaunay_graph(dt);
  const auto xy = dt.points();
  auto point = [&](std::uint32_t v) { return &xy[2 * std::size_t{v}]; };
  // Visit stamps: the search of edge k marks a vertex k + 1, so no clearing between edges.
  std::vector<std::uint32_t> seen(dt.input_size(), 0);
  std::vector<std::uint32_t> stack;
  std::vector<Edge> out;
  for (std::size_t k = 0; k < g.edges.size(); ++k) {
    const Edge e = g.edges[k];
    const double* a = point(e.a);
    const double* b = point(e.b);
    auto in_lune = [&](std::uint32_t c) {
      return compare_lengths2d(a, point(c), a, b) < 0 && compare_lengths2d(b, point(c), a, b) < 0;
    };
    bool empty = true;
    for (const std::uint32_t c : g.opposite[k])
      if (c != kNone && in_lune(c)) empty = false;
    if (empty) {
      const auto stamp = static_cast<std::uint32_t>(k + 1);
      stack.assign(1, e.a);
      seen[e.a] = stamp;
      while (empty && !stack.empty()) {
        const std::uint32_t v = stack.back();
        stack.pop_back();
        for (const std::uint32_t u : g.neighbors_of(v)) {
          if (seen[u] == stamp || u == e.b) continue;
          seen[u] = stamp;
          if (compare_lengths2d(a, point(u), a, b) >= 0) continue;  // outside the disk
          if (compare_lengths2d(b, point(u), a, b) < 0) {
            empty = false;
            break;
          }
          stack.push_back(u);
        }
      }
    }
    if (empty) out.push_back(e);
  }
  return out;
}

}  // namespace tessera
