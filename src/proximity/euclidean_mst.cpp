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

#include "edges.hpp"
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
  // The top 48 bits of each length (non-negative doubles sort as their bits do): the order
  // is then right to 2^-36 relative, and closer lengths go to the exact re-sort below.
  const std::size_t m = edges.size();
  std::vector<std::uint64_t> keys(m);
  std::vector<std::uint32_t> order(m);
  for (std::size_t k = 0; k < m; ++k) {
    std::memcpy(&keys[k], &length2[k], sizeof keys[k]);
    keys[k] >>= 16;
    order[k] = static_cast<std::uint32_t>(k);
  }
  detail::radix_sort(keys, &order, 48);

  // Exact order inside runs of lengths the sort cannot tell apart: relatively closer than
  // 2^-34 (which covers both the truncated keys and the rounding of the lengths), or too
  // small to be accurate.
  auto exact_less = [&](std::uint32_t i, std::uint32_t j) {
    const Edge& e = edges[i];
    const Edge& f = edges[j];
    const int s = compare_lengths2d(point(e.a), point(e.b), point(f.a), point(f.b));
    return s != 0 ? s < 0 : e < f;
  };
  constexpr double kClose = 0x1p-34, kTiny = 0x1p-900;
  auto uncertain = [&](std::uint32_t i, std::uint32_t j) {  // length2[i] <= length2[j], about
    return length2[i] < kTiny || length2[j] - length2[i] <= kClose * length2[j];
  };
  for (std::size_t first = 0; first < m;) {
    std::size_t last = first + 1;
    while (last < m && uncertain(order[last - 1], order[last])) ++last;
    if (last - first > 1)
      std::sort(order.begin() + static_cast<std::ptrdiff_t>(first),
                order.begin() + static_cast<std::ptrdiff_t>(last), exact_less);
    first = last;
  }

  // Kruskal: union-find with path halving and union by size.
  std::vector<std::uint32_t> parent(dt.input_size());
  std::iota(parent.begin(), parent.end(), 0u);
  std::vector<std::uint32_t> size(dt.input_size(), 1);
  auto find = [&](std::uint32_t v) {
    while (parent[v] != v) {
      parent[v] = parent[parent[v]];
      v = parent[v];
    }
    return v;
  };
  std::vector<Edge> tree;
  tree.reserve(dt.vertex_count() > 0 ? dt.vertex_count() - 1 : 0);
  for (const std::uint32_t k : order) {
    if (tree.size() + 1 >= dt.vertex_count()) break;
    std::uint32_t ra = find(edges[k].a), rb = find(edges[k].b);
    if (ra == rb) continue;
    if (size[ra] < size[rb]) std::swap(ra, rb);
    parent[rb] = ra;
    size[ra] += size[rb];
    tree.push_back(edges[k]);
  }
  return tree;
}

}  // namespace tessera
