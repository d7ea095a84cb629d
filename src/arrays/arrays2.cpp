// A Delaunay2's finite triangles as flat arrays, and the array queries on them
// (arrays.hpp).
#include <algorithm>
#include <numeric>
#include <utility>

#include "arrays/common.hpp"
#include "tessera/delaunay2.hpp"
#include "tessera/predicates.hpp"
#include "tessera/arrays.hpp"
#include "tessera/spatial_sort.hpp"

namespace tessera {

Simplices finite_simplices(const Delaunay2& dt) {
  Simplices s;
  if (dt.dimension() < 2) return s;
  const Tds2& tds = dt.tds();
  s.width = 3;
  detail::allocate(s.rank, tds.slot_count());
  const std::size_t count = tds.rank_finite(s.rank);
  detail::allocate(s.vertices, 3 * count);
  detail::allocate(s.neighbors, 3 * count);
  tds.write_finite(s.rank, s.vertices, s.neighbors);
  return s;
}

std::vector<std::uint32_t> find_simplices(const Delaunay2& dt, const Simplices& s, std::span<const double> xy) {
  const std::size_t m = xy.size() / 2;
  std::vector<std::uint32_t> out(m, kNone);
  std::uint32_t slot = kNone;
  for (const std::uint32_t k : detail::query_order(xy, 2, [](auto q) { return hilbert_order_2d(q); })) {
    const double* p = xy.data() + 2 * std::size_t{k};
    detail::for_query(k, 2, [&] { slot = dt.locate_slot(p[0], p[1], slot); });
    if (slot != kNone && s.width != 0) out[k] = s.rank[slot];  // kNone for an infinite slot
  }
  return out;
}

std::vector<std::uint32_t> nearest_vertices(const Delaunay2& dt, std::span<const double> xy) {
  std::vector<std::uint32_t> out(xy.size() / 2, kNone);
  std::uint32_t hint = kNone;
  for (const std::uint32_t k : hilbert_order_2d(xy))
    detail::for_query(k, 2, [&] { hint = out[k] = dt.nearest_vertex(xy[2 * k], xy[2 * k + 1], hint); });
  return out;
}

std::vector<std::uint32_t> nearest_vertices(const Delaunay2& dt, std::span<const double> xy, std::size_t k) {
  std::vector<std::uint32_t> out(xy.size() / 2 * k, kNone);
  std::uint32_t hint = kNone;
  for (const std::uint32_t j : hilbert_order_2d(xy))
    detail::for_query(j, 2, [&] {
      const std::vector<std::uint32_t> near = dt.nearest_vertices(xy[2 * j], xy[2 * j + 1], k, hint);
      if (!near.empty()) hint = near.front();
      std::copy(near.begin(), near.end(), out.begin() + static_cast<std::ptrdiff_t>(j * k));
    });
  return out;
}

Adjacency vertex_neighbors(const Delaunay2& dt, const Simplices& s) {
  const std::size_t n = dt.input_size();
  std::vector<std::pair<std::uint32_t, std::uint32_t>> chain_edges;
  if (dt.dimension() == 1) {
    const std::vector<std::uint32_t> chain = dt.hull();
    for (std::size_t k = 0; k + 1 < chain.size(); ++k) chain_edges.emplace_back(chain[k], chain[k + 1]);
  }
  // Each edge once: from the triangle of lower index, or the only one on the hull.
  auto for_each_edge = [&](auto&& f) {
    for (const auto& [u, w] : chain_edges) f(u, w);
    for (std::size_t t = 0; t < s.size(); ++t)
      for (std::size_t i = 0; i < 3; ++i)
        if (s.neighbors[3 * t + i] == kNone || t < s.neighbors[3 * t + i])
          f(s.vertices[3 * t + (i + 1) % 3], s.vertices[3 * t + (i + 2) % 3]);
  };
  Adjacency a;
  a.offsets.assign(n + 1, 0);
  for_each_edge([&](std::uint32_t u, std::uint32_t w) {
    ++a.offsets[u + 1];
    ++a.offsets[w + 1];
  });
  std::partial_sum(a.offsets.begin(), a.offsets.end(), a.offsets.begin());
  a.indices.resize(a.offsets[n]);
  std::vector<std::uint32_t> fill(a.offsets.begin(), a.offsets.end() - 1);
  for_each_edge([&](std::uint32_t u, std::uint32_t w) {
    a.indices[fill[u]++] = w;
    a.indices[fill[w]++] = u;
  });
  return a;
}

Adjacency voronoi_regions(const Delaunay2& dt, const Simplices& s) {
  const std::size_t n = dt.input_size();
  const auto voi = dt.vertex_of_input();
  Adjacency a;
  a.offsets.assign(n + 1, 0);
  if (dt.dimension() < 2) {
    for (std::size_t v = 0; v < n; ++v) a.offsets[v + 1] = a.offsets[v] + (voi[v] == v);
    a.indices.assign(a.offsets[n], kNone);
    return a;
  }
  const auto& tri = s.vertices;
  const auto& nbr = s.neighbors;
  // Sizes: a vertex's triangles, and one kNone on the hull.
  std::vector<std::uint8_t> on_hull(n, 0);
  for (std::size_t t = 0; t < s.size(); ++t)
    for (std::size_t i = 0; i < 3; ++i) {
      ++a.offsets[tri[3 * t + i] + 1];
      if (nbr[3 * t + i] == kNone) on_hull[tri[3 * t + (i + 1) % 3]] = 1;
    }
  for (std::size_t v = 0; v < n; ++v) a.offsets[v + 1] += a.offsets[v] + on_hull[v];
  a.indices.resize(a.offsets[n]);
  // Each vertex from its first triangle in storage order (good locality: the triangles were
  // made in spatial order), turning clockwise to the hull, then counter-clockwise.
  std::vector<std::uint8_t> done(n, 0);
  auto position = [&](std::uint32_t t, std::uint32_t v) -> std::size_t {
    const std::uint32_t* c = &tri[3 * std::size_t{t}];
    return c[0] == v ? 0 : c[1] == v ? 1 : 2;
  };
  for (std::size_t first_t = 0; first_t < s.size(); ++first_t)
    for (std::size_t i = 0; i < 3; ++i) {
      const std::uint32_t v = tri[3 * first_t + i];
      if (done[v]) continue;
      done[v] = 1;
      auto t = static_cast<std::uint32_t>(first_t), first = t;
      if (on_hull[v])
        while (t != kNone) {
          first = t;
          t = nbr[3 * std::size_t{t} + (position(t, v) + 2) % 3];
        }
      std::uint32_t* out = &a.indices[a.offsets[v]];
      t = first;
      do {
        *out++ = t;
        t = nbr[3 * std::size_t{t} + (position(t, v) + 1) % 3];
      } while (t != kNone && t != first);
      if (on_hull[v]) *out = kNone;
    }
  return a;
}

std::vector<std::uint32_t> hull_vertices(const Delaunay2& dt, bool extreme_only) {
  std::vector<std::uint32_t> cycle = dt.hull();
  if (!extreme_only || cycle.size() < 2) return cycle;
  if (dt.dimension() < 2) return {cycle.front(), cycle.back()};
  const double* p = dt.points().data();
  std::vector<std::uint32_t> out;
  const std::size_t m = cycle.size();
  for (std::size_t k = 0; k < m; ++k) {
    const std::uint32_t a = cycle[(k + m - 1) % m], b = cycle[k], c = cycle[(k + 1) % m];
    if (orient2d(p + 2 * std::size_t{a}, p + 2 * std::size_t{b}, p + 2 * std::size_t{c}) != 0) out.push_back(b);
  }
  return out;
}

std::vector<std::uint32_t> hull_facets(const Delaunay2& dt) {
  std::vector<std::uint32_t> out;
  if (dt.dimension() < 2) return out;
  const std::vector<std::uint32_t> cycle = dt.hull();
  for (std::size_t k = 0; k < cycle.size(); ++k) {
    out.push_back(cycle[k]);
    out.push_back(cycle[(k + 1) % cycle.size()]);
  }
  return out;
}

}  // namespace tessera
