// A Delaunay3's finite simplices as flat arrays, and the array queries on them
// (arrays.hpp).
#include <algorithm>

#include "arrays/common.hpp"
#include "tessera/delaunay3.hpp"
#include "tessera/predicates.hpp"
#include "tessera/arrays.hpp"
#include "tessera/spatial_sort.hpp"

namespace tessera {
namespace {

// Dimension 2: f(u, w) for each planar hull edge, counter-clockwise as the triangles are.
template <class F>
void planar_hull_edges(const Simplices& s, F&& f) {
  for (std::size_t t = 0; t < s.size(); ++t)
    for (std::size_t j = 0; j < 3; ++j)
      if (s.neighbors[3 * t + j] == kNone) f(s.vertices[3 * t + (j + 1) % 3], s.vertices[3 * t + (j + 2) % 3]);
}

}  // namespace

// Dimension 3: the tetrahedra as Delaunay3::tetrahedra() lists them; dimension 2: the planar
// triangles, each cone cell without its apex (Delaunay3::planar_corners).
Simplices finite_simplices(const Delaunay3& dt) {
  Simplices s;
  if (dt.dimension() < 2) return s;
  const Tds3& tds = dt.tds();
  const std::size_t w = dt.dimension() == 3 ? 4 : 3;
  s.width = w;
  detail::allocate(s.rank, tds.slot_count());
  const std::size_t count = tds.rank_finite(s.rank);
  detail::allocate(s.vertices, w * count);
  detail::allocate(s.neighbors, w * count);
  if (w == 4) {
    tds.write_finite(s.rank, s.vertices, s.neighbors);
    return s;
  }
  tds.for_each_finite_cell([&](std::uint32_t t) {
    const std::size_t f = s.rank[t];
    const auto corners = dt.planar_corners(t);
    for (std::size_t j = 0; j < 3; ++j) {
      s.vertices[3 * f + j] = tds.vertex(t, corners[j]);
      // The cone across facet corners[j] shares the apex and the planar edge opposite.
      s.neighbors[3 * f + j] = s.rank[tds.neighbor(t, corners[j])];
    }
  });
  return s;
}

std::vector<std::uint32_t> find_simplices(const Delaunay3& dt, const Simplices& s, std::span<const double> xyz) {
  const std::size_t m = xyz.size() / 3;
  std::vector<std::uint32_t> out(m, kNone);
  std::uint32_t slot = kNone;
  for (const std::uint32_t k : detail::query_order(xyz, 3, [](auto q) { return hilbert_order_3d(q); })) {
    const double* p = xyz.data() + 3 * std::size_t{k};
    std::uint32_t at = kNone;
    detail::for_query(k, 3, [&] { at = dt.locate_slot(p[0], p[1], p[2], slot); });
    if (at == kNone) continue;  // off the plane: the next walk starts where the last one ended
    slot = at;
    if (s.width != 0) out[k] = s.rank[at];  // kNone for an infinite slot
  }
  return out;
}

// Delaunay3's searches start where the previous one ended (no hint needed).
std::vector<std::uint32_t> nearest_vertices(const Delaunay3& dt, std::span<const double> xyz) {
  std::vector<std::uint32_t> out(xyz.size() / 3, kNone);
  for (const std::uint32_t k : hilbert_order_3d(xyz))
    detail::for_query(k, 3, [&] { out[k] = dt.nearest_vertex(xyz[3 * k], xyz[3 * k + 1], xyz[3 * k + 2]); });
  return out;
}

std::vector<std::uint32_t> nearest_vertices(const Delaunay3& dt, std::span<const double> xyz, std::size_t k) {
  std::vector<std::uint32_t> out(xyz.size() / 3 * k, kNone);
  for (const std::uint32_t j : hilbert_order_3d(xyz))
    detail::for_query(j, 3, [&] {
      const std::vector<std::uint32_t> near = dt.nearest_vertices(xyz[3 * j], xyz[3 * j + 1], xyz[3 * j + 2], k);
      std::copy(near.begin(), near.end(), out.begin() + static_cast<std::ptrdiff_t>(j * k));
    });
  return out;
}

Adjacency vertex_neighbors(const Delaunay3& dt, const Simplices& s) {
  const std::size_t n = dt.input_size();
  Adjacency a;
  a.offsets.assign(n + 1, 0);
  if (dt.dimension() < 2) {
    const auto chain = dt.chain();
    std::vector<std::uint32_t> before(n, kNone), after(n, kNone);
    for (std::size_t k = 0; k + 1 < chain.size(); ++k) {
      after[chain[k]] = chain[k + 1];
      before[chain[k + 1]] = chain[k];
    }
    for (std::size_t v = 0; v < n; ++v) {
      if (before[v] != kNone) a.indices.push_back(before[v]);
      if (after[v] != kNone) a.indices.push_back(after[v]);
      a.offsets[v + 1] = static_cast<std::uint32_t>(a.indices.size());
    }
    return a;
  }
  // Per vertex, the other vertices of its simplices, each once.
  const Adjacency star = vertex_simplices(s, n);
  const std::size_t w = s.width;
  std::vector<std::uint32_t> mark(n, kNone);
  a.indices.reserve(2 * s.vertices.size());
  for (std::size_t v = 0; v < n; ++v) {
    for (const std::uint32_t t : star.of(v)) {
      const std::uint32_t* c = &s.vertices[w * std::size_t{t}];
      for (std::size_t i = 0; i < w; ++i)
        if (c[i] != v && mark[c[i]] != v) {
          mark[c[i]] = static_cast<std::uint32_t>(v);
          a.indices.push_back(c[i]);
        }
    }
    a.offsets[v + 1] = static_cast<std::uint32_t>(a.indices.size());
  }
  return a;
}

std::vector<std::uint32_t> hull_vertices(const Delaunay3& dt, bool extreme_only) {
  std::vector<std::uint32_t> out;
  const int dim = dt.dimension();
  if (dim < 0) return out;
  if (dim < 2) {
    const auto chain = dt.chain();
    out.push_back(chain.front());
    if (chain.size() > 1) out.push_back(chain.back());
    std::sort(out.begin(), out.end());
    return out;
  }
  const std::size_t n = dt.input_size();
  if (dim == 2) {
    const Simplices s = finite_simplices(dt);
    std::vector<std::uint32_t> next(n, kNone), prev(n, kNone);
    planar_hull_edges(s, [&](std::uint32_t u, std::uint32_t w) {
      next[u] = w;
      prev[w] = u;
    });
    for (std::size_t v = 0; v < n; ++v)
      if (next[v] != kNone && (!extreme_only || orient2d_projected(dt.point(prev[v]), dt.point(static_cast<std::uint32_t>(v)),
                                                                   dt.point(next[v]), dt.plane_axis()) != 0))
        out.push_back(static_cast<std::uint32_t>(v));
    return out;
  }
  const std::vector<std::uint32_t> tri = dt.hull();
  // The hull triangles of each vertex.
  std::vector<std::uint32_t> offsets(n + 1, 0);
  for (const std::uint32_t v : tri) ++offsets[v + 1];
  for (std::size_t v = 0; v < n; ++v) offsets[v + 1] += offsets[v];
  std::vector<std::uint32_t> of(tri.size()), fill(offsets.begin(), offsets.end() - 1);
  for (std::size_t k = 0; k < tri.size(); ++k) of[fill[tri[k]]++] = static_cast<std::uint32_t>(k / 3);
  auto coplanar = [&](std::uint32_t s, std::uint32_t t) {
    const double* a = dt.point(tri[3 * std::size_t{s}]);
    const double* b = dt.point(tri[3 * std::size_t{s} + 1]);
    const double* c = dt.point(tri[3 * std::size_t{s} + 2]);
    for (std::size_t i = 0; i < 3; ++i)
      if (orient3d(a, b, c, dt.point(tri[3 * std::size_t{t} + i])) != 0) return false;
    return true;
  };
  for (std::size_t v = 0; v < n; ++v) {
    if (offsets[v] == offsets[v + 1]) continue;
    bool extreme = !extreme_only;
    // A corner of the polytope iff its hull triangles lie in three or more planes (a point
    // inside a facet has one, inside an edge two; three facets through a point of a convex
    // polytope never share a line).
    const std::uint32_t first = of[offsets[v]];
    std::uint32_t second = kNone;
    for (std::uint32_t k = offsets[v] + 1; k < offsets[v + 1] && !extreme; ++k) {
      const std::uint32_t t = of[k];
      if (coplanar(first, t)) continue;
      if (second == kNone) second = t;
      else if (!coplanar(second, t)) extreme = true;
    }
    if (extreme) out.push_back(static_cast<std::uint32_t>(v));
  }
  return out;
}

std::vector<std::uint32_t> hull_facets(const Delaunay3& dt, const Simplices& s, std::size_t& width) {
  width = 3;
  if (dt.dimension() == 3) return dt.hull();
  std::vector<std::uint32_t> out;
  if (dt.dimension() != 2) return out;
  width = 2;
  planar_hull_edges(s, [&](std::uint32_t u, std::uint32_t w) {
    out.push_back(u);
    out.push_back(w);
  });
  return out;
}

}  // namespace tessera
