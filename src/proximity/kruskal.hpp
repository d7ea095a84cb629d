// What the minimum spanning trees of the 2D and 3D triangulations share: Kruskal on their
// edges in exact length order (see euclidean_mst.cpp).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>
#include <vector>

#include "edges.hpp"
#include "tessera/predicates.hpp"

namespace tessera::detail {

// edges: the Delaunay edges; length2: their squared lengths in double, from differences
// scaled by one power of two (so that nothing overflows); point(v): coordinates.
template <int D, class Point>
std::vector<Edge> minimum_spanning_tree(const std::vector<Edge>& edges, const std::vector<double>& length2,
                                        Point&& point, std::size_t slots, std::size_t vertex_count) {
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
  radix_sort(keys, &order, 48);

  // Exact order inside runs of lengths the sort cannot tell apart: relatively closer than
  // 2^-34 (which covers both the truncated keys and the rounding of the lengths), or too
  // small to be accurate.
  auto exact_less = [&](std::uint32_t i, std::uint32_t j) {
    const Edge& e = edges[i];
    const Edge& f = edges[j];
    const int s = (D == 2 ? compare_lengths2d(point(e.a), point(e.b), point(f.a), point(f.b))
                           : compare_lengths3d(point(e.a), point(e.b), point(f.a), point(f.b)));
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
  std::vector<std::uint32_t> parent(slots);
  std::iota(parent.begin(), parent.end(), 0u);
  std::vector<std::uint32_t> size(slots, 1);
  auto find = [&](std::uint32_t v) {
    while (parent[v] != v) {
      parent[v] = parent[parent[v]];
      v = parent[v];
    }
    return v;
  };
  std::vector<Edge> tree;
  tree.reserve(vertex_count > 0 ? vertex_count - 1 : 0);
  for (const std::uint32_t k : order) {
    if (tree.size() + 1 >= vertex_count) break;
    std::uint32_t ra = find(edges[k].a), rb = find(edges[k].b);
    if (ra == rb) continue;
    if (size[ra] < size[rb]) std::swap(ra, rb);
    parent[rb] = ra;
    size[ra] += size[rb];
    tree.push_back(edges[k]);
  }
  return tree;
}

}  // namespace tessera::detail
