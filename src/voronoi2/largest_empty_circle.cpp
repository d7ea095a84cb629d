// The largest empty circle centerd in the convex hull (seed 000): the best of the Voronoi
// vertices inside the hull and of the points where Voronoi edges cross the hull.
//
// A Voronoi vertex (the circumcenter of a triangle) is located by a visibility walk from its
// own triangle that compares it with each edge exactly: the walk ends in a triangle that
// contains it, or leaves the hull. Along a hull edge p -> q the nearest point changes where a
// bisector crosses the edge: from p, the next site is the neighbour of the current one whose
// bisector the edge crosses first (among the neighbours ahead of it along the edge), until q.
#include <algorithm>
#include <cmath>

#include "circumcenter.hpp"
#include "delaunay2/builder.hpp"
#include "tessera/predicates.hpp"
#include "tessera/voronoi2.hpp"

namespace tessera {
EmptyCircle largest_empty_circle(const Delaunay2& dt) {
  EmptyCircle best;
  const auto xy = dt.points();
  auto point = [&](std::uint32_t v) { return &xy[2 * std::size_t{v}]; };
  auto offer = [&](double x, double y, double r, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    if (r > best.radius) best = {{x, y}, r, {a, b, c}};
  };
  if (dt.dimension() < 1) {
    if (dt.vertex_count() == 1) best = {{point(dt.hull()[0])[0], point(dt.hull()[0])[1]}, 0.0, {dt.hull()[0], kNone, kNone}};
    return best;
  }
  if (dt.dimension() == 1) {
    const auto chain = dt.hull();
    for (std::size_t k = 0; k + 1 < chain.size(); ++k) {
      const double* a = point(chain[k]);
      const double* b = point(chain[k + 1]);
      offer(0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), 0.5 * std::hypot(b[0] - a[0], b[1] - a[1]), chain[k],
            chain[k + 1], kNone);
    }
    return best;
  }
  const Tds2& tds = dt.tds();
  const auto tri = tds.raw_triangles();
  const std::uint32_t slots = static_cast<std::uint32_t>(tds.slot_count());

  // Voronoi vertices inside the hull.
  for (std::uint32_t t = 0; t < slots; ++t) {
    if (!tds.is_finite(t)) continue;
    const double* a = point(tri[3 * std::size_t{t}]);
    const double* b = point(tri[3 * std::size_t{t} + 1]);
    const double* c = point(tri[3 * std::size_t{t} + 2]);
    std::uint32_t s = t;
    bool inside = true;
    for (bool moved = true; moved && inside;) {
      moved = false;
      for (std::uint32_t i = 0; i < 3; ++i) {
        const std::uint32_t* d = tds.vertices(s);
        if (orient2d_circumcenter(point(d[next3(i)]), point(d[prev3(i)]), a, b, c) >= 0) continue;
        s = tds.neighbor(s, i);  // the circumcenter is strictly beyond this edge
        inside = !tds.is_infinite(s);
        moved = true;
        break;
      }
    }
    if (!inside) continue;
    double center[2];
    detail::circumcenter(a, b, c, center);
    offer(center[0], center[1], std::hypot(center[0] - a[0], center[1] - a[1]), tri[3 * std::size_t{t}], tri[3 * std::size_t{t} + 1], tri[3 * std::size_t{t} + 2]);
  }

  auto for_each_neighbour = [&](std::uint32_t v, auto&& f) {
    tds.for_each_vertex_around(v, dt.cell_of(v), [&](std::uint32_t u, std::uint32_t) { f(u); });
  };

  // Crossings of Voronoi edges with the hull edges: the infinite triangle (u, v, inf) holds
  // the hull edge v -> u.
  for (std::uint32_t t = 0; t < slots; ++t) {
    if (tds.is_free(t) || !tds.is_infinite(t)) continue;
    const std::uint32_t* d = tds.vertices(t);
    const std::uint32_t j = static_cast<std::uint32_t>(tds.infinite_index(t));
    const std::uint32_t p = d[prev3(j)], q = d[next3(j)];
    const double* pp = point(p);
    const double* pq = point(q);
    std::uint32_t site = p;
    for (std::size_t guard = 0; site != q && guard < dt.vertex_count(); ++guard) {
      std::uint32_t next = kNone;
      for_each_neighbour(site, [&](std::uint32_t x) {
        if (dot_sign2d(pp, pq, point(site), point(x)) <= 0) return;  // not ahead along the edge
        if (next == kNone || compare_bisector_crossings(pp, pq, point(site), point(x), point(next)) < 0) next = x;
      });
      if (next == kNone) break;
      // The crossing p + t (q - p), t = (|next - p|^2 - |site - p|^2) / (2 (q - p) . (next - site)).
      const double* s = point(site);
      const double* n = point(next);
      // Relative to p, scaled by a power of two to about unit size (no overflow at 1e200).
      const double ex = pq[0] - pp[0], ey = pq[1] - pp[1];
      double r[6] = {ex, ey, n[0] - pp[0], n[1] - pp[1], s[0] - pp[0], s[1] - pp[1]};
      double extent = 0;
      for (const double v : r) extent = std::max(extent, std::abs(v));
      for (double& v : r) v = std::ldexp(v, -std::ilogb(extent));
      const double tt = (r[2] * r[2] + r[3] * r[3] - r[4] * r[4] - r[5] * r[5]) /
                        (2 * (r[0] * (r[2] - r[4]) + r[1] * (r[3] - r[5])));
      const double cx = pp[0] + tt * ex, cy = pp[1] + tt * ey;
      offer(cx, cy, std::hypot(cx - s[0], cy - s[1]), site, next, kNone);
      site = next;
    }
  }
  return best;
}

}  // namespace tessera
