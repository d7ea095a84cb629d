#include "delaunay_graph.hpp"

#include <algorithm>

#include "edges.hpp"

namespace tessera::detail {

DelaunayGraph delaunay_graph(const Delaunay2& dt) {
  DelaunayGraph g;
  std::vector<std::uint64_t> keys;
  std::vector<std::uint32_t> opposite;  // left, right per edge, in discovery order
  keys.reserve(3 * dt.vertex_count());
  opposite.reserve(6 * dt.vertex_count());
  std::vector<std::uint32_t> index;
  for_each_delaunay_edge(dt, [&](std::uint32_t a, std::uint32_t b, std::uint32_t left, std::uint32_t right) {
    index.push_back(static_cast<std::uint32_t>(keys.size()));
    keys.push_back(edge_key(a, b));
    opposite.push_back(left);
    opposite.push_back(right);
  });
  radix_sort(keys, &index, 64);
  g.edges.resize(keys.size());
  g.opposite.resize(keys.size());
  for (std::size_t k = 0; k < keys.size(); ++k) {
    g.edges[k] = {static_cast<std::uint32_t>(keys[k] >> 32), static_cast<std::uint32_t>(keys[k])};
    g.opposite[k] = {opposite[2 * std::size_t{index[k]}], opposite[2 * std::size_t{index[k]} + 1]};
  }
  // Adjacency lists: a counting sort by vertex of both directions of the sorted edges keeps
  // each list increasing.
  const std::size_t slots = dt.input_size();
  g.offsets.assign(slots + 1, 0);
  for (const Edge& e : g.edges) {
    ++g.offsets[e.a + 1];
    ++g.offsets[e.b + 1];
  }
  for (std::size_t v = 0; v < slots; ++v) g.offsets[v + 1] += g.offsets[v];
  g.neighbors.resize(g.offsets[slots]);
  std::vector<std::uint32_t> fill(g.offsets.begin(), g.offsets.end() - 1);
  // Edges (u, v) with u < v, sorted: v's entry u arrives in increasing u; u's entries v too.
  // Lower neighbours of v come from edges (u, v), u < v, higher ones from (v, w): writing
  // all (u, v) before all (v, w) per vertex needs two passes.
  for (const Edge& e : g.edges) g.neighbors[fill[e.b]++] = e.a;
  for (const Edge& e : g.edges) g.neighbors[fill[e.a]++] = e.b;
  return g;
}

}  // namespace tessera::detail

namespace tessera {

std::vector<Edge> delaunay_edges(const Delaunay2& dt) {
  std::vector<std::uint64_t> keys;
  keys.reserve(3 * dt.vertex_count());
  detail::for_each_delaunay_edge(dt, [&](std::uint32_t a, std::uint32_t b, std::uint32_t, std::uint32_t) {
    keys.push_back(detail::edge_key(a, b));
  });
  return detail::sorted_edges(std::move(keys));
}

}  // namespace tessera
