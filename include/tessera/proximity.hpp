// Proximity graphs of points in the plane, read off their Delaunay triangulation (seeds 000
// and 001): each is a subgraph of the one after it,
//
//     nearest-neighbour graph  ⊆  Euclidean minimum spanning tree  ⊆  relative
//     neighbourhood graph  ⊆  Gabriel graph  ⊆  Delaunay triangulation,
//
// which is why the triangulation is the place to compute them. Every decision is exact
// (compare_lengths2d, dot_sign2d), and ties are broken the same way everywhere so that the
// chain of inclusions holds for degenerate input too: equal lengths are ordered by the
// smaller vertex id, then the larger.
//
// Definitions (for distinct points a, b and every other point c):
//   Gabriel   ab is an edge if c is outside the closed disk with diameter ab.
//   RNG       ab is an edge unless some c has max(|ac|, |bc|) < |ab| (the open lune).
//   EMST      the minimum spanning tree, for the order (length, smaller id, larger id).
//   NNG       v -- nearest(v), the nearest other vertex; equidistant ones: the smallest id.
// Vertices are the triangulation's: input indices, merged duplicates and removed points
// take no part. All points collinear is fine (the triangulation is then a chain).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

namespace tessera {

class Delaunay2;
class Delaunay3;

// An undirected edge between vertices a < b.
struct Edge {
  std::uint32_t a, b;
  friend bool operator==(const Edge&, const Edge&) = default;
  friend auto operator<=>(const Edge&, const Edge&) = default;
};

// The edges of the triangulation, sorted.
std::vector<Edge> delaunay_edges(const Delaunay2& dt);
// Sorted.
std::vector<Edge> gabriel_graph(const Delaunay2& dt);
// Sorted.
std::vector<Edge> relative_neighborhood_graph(const Delaunay2& dt);
// In increasing order of length (ties as above): vertex_count() - 1 edges.
std::vector<Edge> euclidean_mst(const Delaunay2& dt);
// Per input point, the nearest other vertex of the triangulation; kNone for merged
// duplicates, removed points and a triangulation of one vertex.
std::vector<std::uint32_t> nearest_neighbors(const Delaunay2& dt);
// The undirected nearest-neighbour graph: every v -- nearest(v), once, sorted.
std::vector<Edge> nearest_neighbor_graph(const Delaunay2& dt);
// Per input point, its k nearest other vertices, nearest first (ties: smaller id first),
// k entries each (kNone-padded when there are fewer vertices, and for points that are not
// vertices).
std::vector<std::uint32_t> k_nearest_neighbors(const Delaunay2& dt, std::size_t k);
// The undirected k-nearest-neighbour graph: v -- u for every u among v's k nearest, sorted.
std::vector<Edge> k_nearest_neighbor_graph(const Delaunay2& dt, std::size_t k);

// The same in space, from a Delaunay3 (closed diametral balls, open lunes of balls).
std::vector<Edge> delaunay_edges(const Delaunay3& dt);
std::vector<Edge> gabriel_graph(const Delaunay3& dt);
std::vector<Edge> relative_neighborhood_graph(const Delaunay3& dt);
std::vector<Edge> euclidean_mst(const Delaunay3& dt);
std::vector<std::uint32_t> nearest_neighbors(const Delaunay3& dt);
std::vector<Edge> nearest_neighbor_graph(const Delaunay3& dt);
std::vector<std::uint32_t> k_nearest_neighbors(const Delaunay3& dt, std::size_t k);
std::vector<Edge> k_nearest_neighbor_graph(const Delaunay3& dt, std::size_t k);

// The graphs by name ("emst", "rng", "gabriel", "nng", "knn", "delaunay"), and one call for
// any of them: `k` is knn's neighbour count (ignored by the others).
enum class GraphKind { emst, rng, gabriel, nng, knn, delaunay };
std::optional<GraphKind> parse_graph_kind(std::string_view name);
std::string_view graph_kind_name(GraphKind kind);
std::vector<std::string_view> graph_kind_names();
std::vector<Edge> proximity_graph(const Delaunay2& dt, GraphKind kind, std::size_t k = 6);
std::vector<Edge> proximity_graph(const Delaunay3& dt, GraphKind kind, std::size_t k = 6);

}  // namespace tessera
