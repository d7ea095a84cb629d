// SurfaceMesh's topology from its triangles alone (surface_mesh.hpp).
#include "tessera/surface_mesh.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <string>

#include "util/union_find.hpp"

namespace tessera {
namespace {
constexpr std::uint32_t kNoCorner = 0xffffffffu;
}  // namespace

SurfaceMesh::SurfaceMesh(std::vector<double> xyz, std::vector<std::uint32_t> triangles)
    : xyz_(std::move(xyz)), triangles_(std::move(triangles)) {
  if (xyz_.size() % 3 || triangles_.size() % 3)
    throw std::invalid_argument("SurfaceMesh: coordinates and corners must come in threes");
  for (const std::uint32_t v : triangles_)
    if (v >= vertex_count())
      throw std::invalid_argument("SurfaceMesh: corner " + std::to_string(v) + " is not one of the " +
                                  std::to_string(vertex_count()) + " vertices");
}

SurfaceTopology SurfaceMesh::topology() const {
  SurfaceTopology out;
  const std::size_t nf = triangle_count();
  std::vector<char> live(nf, 1);
  for (std::size_t f = 0; f < nf; ++f) {
    const std::uint32_t* t = &triangles_[3 * f];
    if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0]) live[f] = 0, ++out.degenerate_triangles;
  }
  // Half-edges (a -> b of triangle f) sorted by their undirected edge.
  struct Half {
    std::uint32_t lo, hi, face, corner;  // corner k: the edge from corner k to corner k + 1
    bool forward;                        // a == lo
  };
  std::vector<Half> halves;
  for (std::uint32_t f = 0; f < nf; ++f) {
    if (!live[f]) continue;
    ++out.triangles;
    for (std::uint32_t k = 0; k < 3; ++k) {
      const std::uint32_t a = triangles_[3 * f + k], b = triangles_[3 * f + (k + 1) % 3];
      halves.push_back({std::min(a, b), std::max(a, b), f, k, a < b});
    }
  }
  std::sort(halves.begin(), halves.end(), [](const Half& x, const Half& y) {
    return x.lo < y.lo || (x.lo == y.lo && (x.hi < y.hi || (x.hi == y.hi && x.face < y.face)));
  });
  // Corner c = 3 f + k. Fans: corners at one vertex joined across the manifold edges there.
  detail::UnionFind fans(3 * nf), parts(nf);
  std::vector<char> boundary(3 * nf, 0);  // the edge of corner c has one triangle
  std::vector<std::uint32_t> boundary_next(3 * nf, kNoCorner);
  for (std::size_t i = 0; i < halves.size();) {
    std::size_t j = i;
    while (j < halves.size() && halves[j].lo == halves[i].lo && halves[j].hi == halves[i].hi) ++j;
    ++out.edges;
    const std::size_t m = j - i;
    if (m == 1) {
      ++out.boundary_edges;
      boundary[3 * halves[i].face + halves[i].corner] = 1;
    } else if (m > 2) {
      ++out.non_manifold_edges;
    } else {
      const Half &x = halves[i], &y = halves[i + 1];
      if (x.forward == y.forward) ++out.misoriented_edges;
      // x's edge runs from corner x.corner to x.corner + 1; glue the corners at equal vertices.
      const auto at = [&](const Half& h, std::uint32_t v) {
        const std::uint32_t* t = &triangles_[3 * std::size_t{h.face}];
        for (std::uint32_t k = 0; k < 3; ++k)
          if (t[k] == v) return 3 * h.face + k;
        return 3 * h.face;
      };
      for (const std::uint32_t v : {x.lo, x.hi}) fans.unite(at(x, v), at(y, v));
    }
    for (std::size_t k = i + 1; k < j; ++k) parts.unite(halves[i].face, halves[k].face);
    i = j;
  }
  // Vertices and their fans.
  std::vector<std::uint32_t> corners;
  for (std::uint32_t c = 0; c < 3 * nf; ++c)
    if (live[c / 3]) corners.push_back(c);
  std::sort(corners.begin(), corners.end(), [&](std::uint32_t a, std::uint32_t b) {
    return triangles_[a] < triangles_[b] || (triangles_[a] == triangles_[b] && a < b);
  });
  std::vector<std::uint32_t> roots;
  for (std::size_t i = 0; i < corners.size();) {
    std::size_t j = i;
    roots.clear();
    while (j < corners.size() && triangles_[corners[j]] == triangles_[corners[i]]) roots.push_back(fans.find(corners[j++]));
    std::sort(roots.begin(), roots.end());
    ++out.vertices;
    out.non_manifold_vertices += std::unique(roots.begin(), roots.end()) - roots.begin() > 1;
    i = j;
  }
  // Components, and the Euler characteristic of each.
  std::vector<std::uint32_t> component(nf, kNoCorner);
  std::vector<long> chi;
  for (std::uint32_t f = 0; f < nf; ++f) {
    if (!live[f]) continue;
    const std::uint32_t r = parts.find(f);
    if (component[r] == kNoCorner) component[r] = static_cast<std::uint32_t>(chi.size()), chi.push_back(0);
    ++chi[component[r]];
  }
  out.components = chi.size();
  for (std::size_t i = 0; i < halves.size();) {
    std::size_t j = i;
    while (j < halves.size() && halves[j].lo == halves[i].lo && halves[j].hi == halves[i].hi) ++j;
    --chi[component[parts.find(halves[i].face)]];
    i = j;
  }
  for (std::size_t i = 0; i < corners.size();) {
    std::size_t j = i;
    while (j < corners.size() && triangles_[corners[j]] == triangles_[corners[i]]) ++j;
    ++chi[component[parts.find(corners[i] / 3)]];  // a vertex in two components counts in the first
    i = j;
  }
  out.euler_characteristic = std::accumulate(chi.begin(), chi.end(), 0L);
  // Boundary loops on a manifold: each boundary edge's head starts exactly one other.
  if (out.manifold() && out.boundary_edges > 0) {
    std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;  // (tail, head)
    for (std::uint32_t c = 0; c < 3 * nf; ++c)
      if (boundary[c]) edges.emplace_back(triangles_[c], triangles_[3 * (c / 3) + (c % 3 + 1) % 3]);
    std::sort(edges.begin(), edges.end());
    detail::UnionFind loops(edges.size());
    for (std::size_t e = 0; e < edges.size(); ++e) {
      const auto it = std::lower_bound(edges.begin(), edges.end(), std::pair{edges[e].second, std::uint32_t{0}});
      if (it != edges.end() && it->first == edges[e].second) loops.unite(static_cast<std::uint32_t>(e), static_cast<std::uint32_t>(it - edges.begin()));
    }
    for (std::uint32_t e = 0; e < edges.size(); ++e) out.boundary_loops += loops.find(e) == e;
  }
  if (out.watertight())
    for (const long c : chi) out.genus.push_back(static_cast<int>((2 - c) / 2));
  std::sort(out.genus.begin(), out.genus.end());
  return out;
}

double SurfaceMesh::signed_volume() const {
  double volume = 0.0;
  for (std::size_t f = 0; f < triangles_.size(); f += 3) {
    const double* a = &xyz_[3 * std::size_t{triangles_[f]}];
    const double* b = &xyz_[3 * std::size_t{triangles_[f + 1]}];
    const double* c = &xyz_[3 * std::size_t{triangles_[f + 2]}];
    volume += a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0]);
  }
  return volume / 6.0;
}

}  // namespace tessera
