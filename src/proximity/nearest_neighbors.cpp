// Nearest and k-nearest neighbours of the vertices. The nearest other vertex of v is a
// Delaunay neighbour of v (seed 001); the k nearest come from a search of the Delaunay graph
// (k_nearest.hpp).
#include <algorithm>

#include "edges.hpp"
#include "k_nearest.hpp"
#include "tessera/predicates.hpp"

namespace tessera {

std::vector<std::uint32_t> nearest_neighbors(const Delaunay2& dt) {
  const auto xy = dt.points();
  auto point = [&](std::uint32_t v) { return &xy[2 * std::size_t{v}]; };
  std::vector<std::uint32_t> nearest(dt.input_size(), kNone);
  // Offer u to v: nearer, or as near with a smaller id. The exact comparison decides; the
  // squared distances in double (to the current nearest) spare it most of the time.
  std::vector<double> distance2(dt.input_size(), 0.0);
  auto offer = [&](std::uint32_t v, std::uint32_t u, double d2) {
    const std::uint32_t w = nearest[v];
    if (w != kNone) {
      // The doubles are within 2^-50 relative of the truth between 2^-900 and 2^900.
      const double current = distance2[v];
      const bool accurate = d2 > 0x1p-900 && d2 < 0x1p900 && current > 0x1p-900 && current < 0x1p900;
      if (accurate && d2 > current * (1 + 0x1p-40)) return;
      if (!accurate || d2 >= current * (1 - 0x1p-40)) {
        const int s = compare_distance2d(point(v), point(u), point(w));
        if (s > 0 || (s == 0 && u > w)) return;
      }
    }
    nearest[v] = u;
    distance2[v] = d2;
  };
  detail::for_each_delaunay_edge(dt, [&](std::uint32_t a, std::uint32_t b, std::uint32_t, std::uint32_t) {
    const double dx = point(a)[0] - point(b)[0], dy = point(a)[1] - point(b)[1];
    const double d2 = dx * dx + dy * dy;
    offer(a, b, d2);
    offer(b, a, d2);
  });
  return nearest;
}

std::vector<Edge> nearest_neighbor_graph(const Delaunay2& dt) { return detail::undirected_edges(nearest_neighbors(dt), 1); }

std::vector<std::uint32_t> k_nearest_neighbors(const Delaunay2& dt, std::size_t k) {
  const auto xy = dt.points();
  return detail::k_nearest_over_graph<2>(detail::delaunay_graph(dt), dt.vertex_of_input(),
                                         [&](std::uint32_t v) { return &xy[2 * std::size_t{v}]; }, k);
}

std::vector<Edge> k_nearest_neighbor_graph(const Delaunay2& dt, std::size_t k) {
  return k == 0 ? std::vector<Edge>{} : detail::undirected_edges(k_nearest_neighbors(dt, k), k);
}

}  // namespace tessera
