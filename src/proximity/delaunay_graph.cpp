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
  index_neighbors(g, dt.input_size());
  return g;
}

void index_neighbors(DelaunayGraph& g, std::size_t slots) {
  // A counting sort by vertex of both directions of the sorted edges keeps each list
  // increasing: v's lower neighbours come from edges (u, v), its higher ones from (v, w).
  g.offsets.assign(slots + 1, 0);
  for (const Edge& e : g.edges) {
    ++g.offsets[e.a + 1];
    ++g.offsets[e.b + 1];
  }
  for (std::size_t v = 0; v < slots; ++v) g.offsets[v + 1] += g.offsets[v];
  g.neighbors.resize(g.offsets[slots]);
  std::vector<std::uint32_t> fill(g.offsets.begin(), g.offsets.end() - 1);
  for (const Edge& e : g.edges) g.neighbors[fill[e.b]++] = e.a;
  for (const Edge& e : g.edges) g.neighbors[fill[e.a]++] = e.b;
}

DelaunayGraph delaunay_graph(const Delaunay3& dt) {
  std::vector<std::uint64_t> keys;
  auto add = [&](std::uint32_t a, std::uint32_t b) { keys.push_back(edge_key(a, b)); };
  if (dt.dimension() == 3) {
    const auto tets = dt.tetrahedra();
    keys.reserve(tets.size() / 4 * 6);
    for (std::size_t t = 0; t < tets.size(); t += 4)
      for (int i = 0; i < 4; ++i)
        for (int j = i + 1; j < 4; ++j) add(tets[t + i], tets[t + j]);
  } else if (dt.dimension() == 2) {
    const auto tri = dt.triangles();
    for (std::size_t t = 0; t < tri.size(); t += 3)
      for (int i = 0; i < 3; ++i) add(tri[t + i], tri[t + (i + 1) % 3]);
  } else {
    const auto chain = dt.chain();
    for (std::size_t k = 0; k + 1 < chain.size(); ++k) add(chain[k], chain[k + 1]);
  }
  radix_sort(keys, nullptr, 64);
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  DelaunayGraph g;
  g.edges.resize(keys.size());
  for (std::size_t k = 0; k < keys.size(); ++k)
    g.edges[k] = {static_cast<std::uint32_t>(keys[k] >> 32), static_cast<std::uint32_t>(keys[k])};
  index_neighbors(g, dt.input_size());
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
