// Euclidean minimum spanning tree: Kruskal on the Delaunay edges (the tree is a subgraph
// of the triangulation, seed 001).
//
// The edges are ordered by their squared length in double precision (a radix sort of the
// bits), computed from differences scaled by a power of two so that nothing overflows.
// Lengths that rounding could have put in the wrong order form runs, each re-sorted by the
// exact comparison, ties by the smaller then the larger id.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>

#include "kruskal.hpp"
#include "tessera/predicates.hpp"

namespace tessera {

std::vector<Edge> euclidean_mst(const Delaunay2& dt) {
  const auto xy = dt.points();
  auto point = [&](std::uint32_t v) { return &xy[2 * std::size_t{v}]; };
  double largest = 0.0;
  for (const double x : xy) largest = std::max(largest, std::abs(x));
  const int shift = largest == 0.0 ? 0 : -std::ilogb(largest);

  std::vector<Edge> edges;
  std::vector<double> length2;
  edges.reserve(3 * dt.vertex_count());
  length2.reserve(3 * dt.vertex_count());
  detail::for_each_delaunay_edge(dt, [&](std::uint32_t a, std::uint32_t b, std::uint32_t, std::uint32_t) {
    // The difference is exact or rounded once; scaling it by a power of two is exact.
    const double dx = std::ldexp(point(a)[0] - point(b)[0], shift);
    const double dy = std::ldexp(point(a)[1] - point(b)[1], shift);
    edges.push_back({std::min(a, b), std::max(a, b)});
    length2.push_back(dx * dx + dy * dy);
  });
  return detail::minimum_spanning_tree<2>(edges, length2, point, dt.input_size(), dt.vertex_count());
}

}  // namespace tessera
