// k nearest neighbours of every vertex by a best-first search over the Delaunay graph (the k
// nearest of a point span a connected subgraph with it: greedy routing), with the buffers
// reused from vertex to vertex. Distances in double decide when clearly apart, the exact
// comparison otherwise, so the order is the exact one, ties by the smaller id.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "delaunay_graph.hpp"
#include "tessera/predicates.hpp"

namespace tessera::detail {

template <int D, class Point>
std::vector<std::uint32_t> k_nearest_over_graph(const DelaunayGraph& g, std::span<const std::uint32_t> vertex_of_input,
                                                Point&& point, std::size_t k) {
  const std::size_t slots = vertex_of_input.size();
  std::vector<std::uint32_t> out(slots * k, kNone);
  if (k == 0) return out;
  struct Entry {
    double distance2;
    std::uint32_t vertex;
  };
  std::vector<std::uint32_t> seen(slots, kNone);
  std::vector<Entry> heap, taken;
  for (std::uint32_t v = 0; v < slots; ++v) {
    if (vertex_of_input[v] != v) continue;
    const double* pv = point(v);
    auto entry = [&](std::uint32_t u) {
      double d2 = 0.0;
      for (int i = 0; i < D; ++i) d2 += (point(u)[i] - pv[i]) * (point(u)[i] - pv[i]);
      return Entry{d2, u};
    };
    auto compare = [&](const Entry& a, const Entry& b) {  // the sign of |a - v| - |b - v|
      const double lo = std::min(a.distance2, b.distance2), hi = std::max(a.distance2, b.distance2);
      if (lo > 0x1p-900 && hi < 0x1p900 && hi - lo > 0x1p-40 * hi) return a.distance2 < b.distance2 ? -1 : 1;
      return D == 2 ? compare_distance2d(pv, point(a.vertex), point(b.vertex))
                    : compare_distance3d(pv, point(a.vertex), point(b.vertex));
    };
    auto farther = [&](const Entry& a, const Entry& b) {
      const int s = compare(a, b);
      return s != 0 ? s > 0 : a.vertex > b.vertex;
    };
    heap.clear();
    taken.clear();
    seen[v] = v;
    auto push_neighbours = [&](std::uint32_t w) {
      for (const std::uint32_t u : g.neighbors_of(w)) {
        if (seen[u] == v) continue;
        seen[u] = v;
        heap.push_back(entry(u));
        std::push_heap(heap.begin(), heap.end(), farther);
      }
    };
    push_neighbours(v);
    // Take by increasing distance; past k, only those tied with the k-th (found in any order).
    while (!heap.empty() && (taken.size() < k || compare(heap.front(), taken.back()) == 0)) {
      std::pop_heap(heap.begin(), heap.end(), farther);
      const Entry e = heap.back();
      heap.pop_back();
      taken.push_back(e);
      push_neighbours(e.vertex);
    }
    std::sort(taken.begin(), taken.end(), [&](const Entry& a, const Entry& b) { return farther(b, a); });
    for (std::size_t j = 0; j < std::min(k, taken.size()); ++j) out[v * k + j] = taken[j].vertex;
  }
  return out;
}

}  // namespace tessera::detail
