// The largest empty circle centred in the convex hull (seed 000): the best of the Voronoi
// vertices inside the hull and of the points where Voronoi edges cross the hull.
//
// A Voronoi vertex (the circumcentre of a triangle) is located by a visibility walk from its
// own triangle that compares it with each edge exactly: the walk ends in a triangle that
// contains it, or leaves the hull. Along a hull edge p -> q the nearest point changes where a
// bisector crosses the edge: from p, the next site is the neighbour of the current one whose
// bisector the edge crosses first (among the neighbours ahead of it along the edge), until q.
#include <algorithm>
#include <cmath>

#include "circumcentre.hpp"
#include "delaunay2/builder.hpp"
#include "tessera/predicates.hpp"
#include "tessera/voronoi2.hpp"

namespace tessera {
namespace {


}  // namespace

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
  const auto tri = dt.tds().raw_triangles();
  const auto adj = dt.tds().raw_adjacency();
  const std::size_t slots = tri.size() / 3;
  auto infinite = [&](std::size_t t) { return tri[3 * t] == kInfinite || tri[3 * t + 1] == kInfinite || tri[3 * t + 2] == kInfinite; };

  // Voronoi vertices inside the hull.
  for (std::size_t t = 0; t < slots; ++t) {
    if (tri[3 * t] == kFree || infinite(t)) continue;
    const double* a = point(tri[3 * t]);
    const double* b = point(tri[3 * t + 1]);
    const double* c = point(tri[3 * t + 2]);
    std::size_t s = t;
    bool inside = true;
    for (bool moved = true; moved && inside;) {
      moved = false;
      for (std::uint32_t i = 0; i < 3; ++i) {
        const std::uint32_t* d = &tri[3 * s];
        if (orient2d_circumcentre(point(d[next3(i)]), point(d[prev3(i)]), a, b, c) >= 0) continue;
        s = adj[3 * s + i] >> 2;  // the circumcentre is strictly beyond this edge
        inside = !infinite(s);
        moved = true;
        break;
      }
    }
    if (!inside) continue;
    double centre[2];
    detail::circumcentre(a, b, c, centre);
    offer(centre[0], centre[1], std::hypot(centre[0] - a[0], centre[1] - a[1]), tri[3 * t], tri[3 * t + 1], tri[3 * t + 2]);
  }

  // A triangle slot per vertex, for turning around it.
  std::vector<std::uint32_t> slot_of(dt.input_size(), kNone);
  for (std::uint32_t t = 0; t < slots; ++t)
    if (tri[3 * std::size_t{t}] != kFree)
      for (int i = 0; i < 3; ++i)
        if (tri[3 * std::size_t{t} + i] < kFree) slot_of[tri[3 * std::size_t{t} + i]] = t;
  auto for_each_neighbour = [&](std::uint32_t v, auto&& f) {
    const std::uint32_t start = slot_of[v];
    std::uint32_t t = start;
    do {
      const std::uint32_t* d = &tri[3 * std::size_t{t}];
      const std::uint32_t i = d[0] == v ? 0 : d[1] == v ? 1 : 2;
      if (d[next3(i)] != kInfinite) f(d[next3(i)]);
      t = adj[3 * std::size_t{t} + next3(i)] >> 2;
    } while (t != start);
  };

  // Crossings of Voronoi edges with the hull edges: the infinite triangle (u, v, inf) holds
  // the hull edge v -> u.
  for (std::size_t t = 0; t < slots; ++t) {
    if (tri[3 * t] == kFree || !infinite(t)) continue;
    const std::uint32_t* d = &tri[3 * t];
    const std::uint32_t j = d[0] == kInfinite ? 0 : d[1] == kInfinite ? 1 : 2;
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
