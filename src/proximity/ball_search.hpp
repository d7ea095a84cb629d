// The search behind the relative neighbourhood graph (and the Gabriel graph in 3D): is there
// a point c with `found(c)` among the points strictly closer to a than b is?
//
// The points of the open ball around a of radius |ab| are connected to a by Delaunay edges
// inside the ball (greedy routing: every vertex other than a has a Delaunay neighbour
// strictly closer to a, in any dimension), so a search from a over the Delaunay edges that
// enters only vertices closer to a than b meets every candidate. It stops at the first.
#pragma once

#include <cstdint>
#include <vector>

#include "delaunay_graph.hpp"
#include "tessera/predicates.hpp"

namespace tessera::detail {

template <int D, class Point, class Found>
bool ball_holds(const DelaunayGraph& g, std::uint32_t a, std::uint32_t b, Point&& point, Found&& found,
                std::vector<std::uint32_t>& seen, std::uint32_t stamp, std::vector<std::uint32_t>& stack) {
  auto closer_to_a = [&](std::uint32_t u) {
    return (D == 2 ? compare_lengths2d(point(a), point(u), point(a), point(b))
                   : compare_lengths3d(point(a), point(u), point(a), point(b))) < 0;
  };
  stack.assign(1, a);
  seen[a] = stamp;
  while (!stack.empty()) {
    const std::uint32_t v = stack.back();
    stack.pop_back();
    for (const std::uint32_t u : g.neighbors_of(v)) {
      if (seen[u] == stamp || u == b) continue;
      seen[u] = stamp;
      if (!closer_to_a(u)) continue;  // outside the ball
      if (found(u)) return true;
      stack.push_back(u);
    }
  }
  return false;
}

// The relative neighbourhood graph of the Delaunay edges (g.opposite tried first when known).
template <int D, class Point>
std::vector<Edge> relative_neighborhood(const DelaunayGraph& g, std::size_t slots, Point&& point) {
  std::vector<std::uint32_t> seen(slots, 0), stack;
  std::vector<Edge> out;
  for (std::size_t k = 0; k < g.edges.size(); ++k) {
    const Edge e = g.edges[k];
    auto in_lune = [&](std::uint32_t c) {
      if constexpr (D == 2)
        return compare_lengths2d(point(e.a), point(c), point(e.a), point(e.b)) < 0 &&
               compare_lengths2d(point(e.b), point(c), point(e.a), point(e.b)) < 0;
      else
        return compare_lengths3d(point(e.a), point(c), point(e.a), point(e.b)) < 0 &&
               compare_lengths3d(point(e.b), point(c), point(e.a), point(e.b)) < 0;
    };
    bool empty = true;
    if (!g.opposite.empty())
      for (const std::uint32_t c : g.opposite[k])
        if (c != kNone && in_lune(c)) empty = false;
    if (empty) empty = !ball_holds<D>(g, e.a, e.b, point, in_lune, seen, static_cast<std::uint32_t>(k + 1), stack);
    if (empty) out.push_back(e);
  }
  return out;
}

}  // namespace tessera::detail
