// The proximity graphs of points in space, from their Delaunay3: the same definitions and
// tie rules as in the plane (proximity.hpp). Gabriel edges are decided by a search of the
// ball around one end (ball_search.hpp): unlike in the plane, the points inside an edge's
// diametral ball need not be vertices of the tetrahedra around the edge.
#include <algorithm>
#include <cmath>

#include "ball_search.hpp"
#include "k_nearest.hpp"
#include "kruskal.hpp"
#include "tessera/predicates.hpp"

namespace tessera {
namespace {

auto point_of(const Delaunay3& dt) {
  return [xyz = dt.points()](std::uint32_t v) { return &xyz[3 * std::size_t{v}]; };
}

}  // namespace

std::vector<Edge> delaunay_edges(const Delaunay3& dt) { return detail::delaunay_graph(dt).edges; }

std::vector<Edge> gabriel_graph(const Delaunay3& dt) {
  const detail::DelaunayGraph g = detail::delaunay_graph(dt);
  const auto point = point_of(dt);
  std::vector<std::uint32_t> seen(dt.input_size(), 0), stack;
  std::vector<Edge> out;
  for (std::size_t k = 0; k < g.edges.size(); ++k) {
    const Edge e = g.edges[k];
    // c in the closed diametral ball has |ac| < |ab| (c is not b): it is in the ball searched.
    auto in_ball = [&](std::uint32_t c) { return dot_sign3d(point(e.a), point(e.b), point(c)) <= 0; };
    if (!detail::ball_holds<3>(g, e.a, e.b, point, in_ball, seen, static_cast<std::uint32_t>(k + 1), stack))
      out.push_back(e);
  }
  return out;
}

std::vector<Edge> relative_neighborhood_graph(const Delaunay3& dt) {
  return detail::relative_neighborhood<3>(detail::delaunay_graph(dt), dt.input_size(), point_of(dt));
}

std::vector<Edge> euclidean_mst(const Delaunay3& dt) {
  const detail::DelaunayGraph g = detail::delaunay_graph(dt);
  const auto point = point_of(dt);
  double largest = 0.0;
  for (const double x : dt.points()) largest = std::max(largest, std::abs(x));
  const int shift = largest == 0.0 ? 0 : -std::ilogb(largest);
  std::vector<double> length2(g.edges.size());
  for (std::size_t k = 0; k < g.edges.size(); ++k) {
    double sum = 0.0;
    for (int i = 0; i < 3; ++i) {
      const double d = std::ldexp(point(g.edges[k].a)[i] - point(g.edges[k].b)[i], shift);
      sum += d * d;
    }
    length2[k] = sum;
  }
  return detail::minimum_spanning_tree<3>(g.edges, length2, point, dt.input_size(), dt.vertex_count());
}

std::vector<std::uint32_t> nearest_neighbors(const Delaunay3& dt) {
  const detail::DelaunayGraph g = detail::delaunay_graph(dt);
  const auto point = point_of(dt);
  std::vector<std::uint32_t> nearest(dt.input_size(), kNone);
  for (std::uint32_t v = 0; v < nearest.size(); ++v)
    for (const std::uint32_t u : g.neighbors_of(v))  // increasing ids: ties keep the first
      if (nearest[v] == kNone || compare_distance3d(point(v), point(u), point(nearest[v])) < 0) nearest[v] = u;
  return nearest;
}

std::vector<Edge> nearest_neighbor_graph(const Delaunay3& dt) {
  return detail::undirected_edges(nearest_neighbors(dt), 1);
}

std::vector<std::uint32_t> k_nearest_neighbors(const Delaunay3& dt, std::size_t k) {
  return detail::k_nearest_over_graph<3>(detail::delaunay_graph(dt), dt.vertex_of_input(), point_of(dt), k);
}

std::vector<Edge> k_nearest_neighbor_graph(const Delaunay3& dt, std::size_t k) {
  return k == 0 ? std::vector<Edge>{} : detail::undirected_edges(k_nearest_neighbors(dt, k), k);
}

}  // namespace tessera
