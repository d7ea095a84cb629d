// Voronoi2: the Voronoi vertices and edges of a Delaunay2, read off its triangles.
#include "tessera/voronoi2.hpp"

#include "circumcenter.hpp"
#include "kernel/huge_pages.hpp"

namespace tessera {

Voronoi2::Voronoi2(const Delaunay2& dt) {
  const auto points = dt.points();
  auto point = [&](std::uint32_t v) { return points.data() + 2 * std::size_t{v}; };
  if (dt.dimension() == 1) {
    // The cells are slabs: between consecutive points of the line, their bisector.
    const std::vector<std::uint32_t> chain = dt.hull();
    for (std::size_t k = 0; k + 1 < chain.size(); ++k) {
      VoronoiEdge2 e{{chain[k], chain[k + 1]}, {kNone, kNone}, {0.0, 0.0}};
      detail::right_normal(point(chain[k]), point(chain[k + 1]), e.direction);
      edges_.push_back(e);
    }
    return;
  }
  if (dt.dimension() < 2) return;

  const Tds2& tds = dt.tds();
  const std::size_t slots = tds.slot_count();
  const std::unique_ptr<double[]> centers = detail::slot_circumcenters(dt);
  // Raw slots -> indices of dt.triangles(), which lists the finite slots in order.
  std::vector<std::uint32_t> finite_index;
  finite_index.reserve(slots);
  detail::advise_huge_pages(finite_index);
  finite_index.resize(slots);
  const std::uint32_t count = tds.rank_finite(finite_index);
  vertices_.reserve(2 * std::size_t{count});
  detail::advise_huge_pages(vertices_);
  vertices_.resize(2 * std::size_t{count});
  // Euler: e = 3n - 3 - k edges for f = 2n - 2 - k triangles, about 3f/2.
  edges_.reserve(3 * std::size_t{count} / 2 + 8);
  detail::advise_huge_pages(edges_);
  for (std::uint32_t t = 0; t < slots; ++t) {
    const std::uint32_t ft = finite_index[t];
    if (ft == kNone) continue;
    vertices_[2 * std::size_t{ft}] = centers[2 * std::size_t{t}];
    vertices_[2 * std::size_t{ft} + 1] = centers[2 * std::size_t{t} + 1];
    for (std::uint32_t i = 0; i < 3; ++i) {
      const std::uint32_t u = finite_index[tds.neighbor(t, i)];
      if (u != kNone && u < ft) continue;
      // Half-edge (t, i) runs from its origin to its destination with t on its left.
      const HalfEdge h(t, i);
      VoronoiEdge2 e{{tds.origin(h), tds.destination(h)}, {ft, u}, {0.0, 0.0}};
      // A hull edge: the bisector leaves the circumcenter of t away from t's third vertex.
      if (u == kNone) detail::right_normal(point(e.site[0]), point(e.site[1]), e.direction);
      edges_.push_back(e);
    }
  }
}

}  // namespace tessera
