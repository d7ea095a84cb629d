// Natural-neighbour (Sibson) coordinates by Watson's construction: the Bowyer-Watson cavity of
// the query point q (triangles whose circumcircle strictly contains q, decided by incircle)
// gives q's natural neighbours, its boundary vertices. The part of q's new Voronoi cell
// taken from neighbour v is the convex polygon
//
//     g(u, v), g(v, w), c(T_1), ..., c(T_m)
//
// where u -> v -> w are consecutive on the cavity boundary (counter-clockwise), g(a, b) is
// the circumcenter of the new triangle (a, b, q), and T_1 ... T_m are the cavity triangles
// around v from the one on edge v -> w to the one on edge u -> v (their circumcenters are the
// old Voronoi vertices of v inside the new cell). Everything is computed relative to q.
#include "natural_neighbor.hpp"

#include <algorithm>
#include <cmath>

#include "delaunay2/builder.hpp"
#include "tessera/predicates.hpp"

namespace tessera::detail {
namespace {

// Circumcenter of the triangle (0, a, b), counter-clockwise.
void center_from_origin(const double* a, const double* b, double* out) {
  const double d = 2.0 * (a[0] * b[1] - a[1] * b[0]);
  const double a2 = a[0] * a[0] + a[1] * a[1], b2 = b[0] * b[0] + b[1] * b[1];
  out[0] = (b[1] * a2 - a[1] * b2) / d;
  out[1] = (a[0] * b2 - b[0] * a2) / d;
}

}  // namespace

NaturalNeighborQuery::Where NaturalNeighborQuery::evaluate(double x, double y, bool with_gradients) {
  neighbors_.clear();
  gradients_.clear();
  const double q[2] = {x, y};
  slot_ = dt_.locate_slot(x, y, slot_);
  if (slot_ == kNone) return Where::outside;  // dimension < 2: no area anywhere
  const Tds2& tds = dt_.tds();
  const auto xy = dt_.points();
  auto point = [&](std::uint32_t v) { return &xy[2 * std::size_t{v}]; };
  const std::uint32_t* c = tds.vertices(slot_);
  if (tds.is_infinite(slot_)) return Where::outside;

  // On a vertex, or on a hull edge (the limit of the weights there is linear along it).
  for (std::uint32_t i = 0; i < 3; ++i)
    if (point(c[i])[0] == x && point(c[i])[1] == y) {
      neighbors_.push_back({c[i], 1.0});
      return Where::on_vertex;
    }
  for (std::uint32_t i = 0; i < 3; ++i) {
    const std::uint32_t a = c[next3(i)], b = c[prev3(i)];
    if (orient2d(point(a), point(b), q) != 0) continue;
    if (!tds.is_infinite(tds.neighbor(slot_, i))) continue;  // an interior edge
    const int axis = std::abs(point(b)[0] - point(a)[0]) >= std::abs(point(b)[1] - point(a)[1]) ? 0 : 1;
    const double t = (q[axis] - point(a)[axis]) / (point(b)[axis] - point(a)[axis]);
    neighbors_.push_back({a, 1.0 - t});
    neighbors_.push_back({b, t});
    return Where::on_hull_edge;
  }

  // The cavity, by a depth-first tour that emits its boundary counter-clockwise (as the
  // Bowyer-Watson insertion does, builder.hpp). q is strictly inside the hull, so no
  // infinite triangle is in conflict.
  auto in_conflict = [&](std::uint32_t t) {
    if (tds.is_infinite(t)) return false;
    const std::uint32_t* d = tds.vertices(t);
    return incircle(point(d[0]), point(d[1]), point(d[2]), q) > 0;
  };
  auto in_cavity = [&](std::uint32_t t) { return std::find(cavity_.begin(), cavity_.end(), t) != cavity_.end(); };
  cavity_.assign(1, slot_);
  boundary_.clear();
  stack_.assign(1, {slot_, 0, 3});
  while (!stack_.empty()) {
    Frame& f = stack_.back();
    if (f.remaining == 0) {
      stack_.pop_back();
      continue;
    }
    const std::uint32_t t = f.triangle, i = f.next_edge;
    f.next_edge = next3(i);
    --f.remaining;
    const HalfEdge h = tds.twin({t, i});
    const std::uint32_t n = h.cell();
    if (in_cavity(n)) continue;
    if (in_conflict(n)) {
      cavity_.push_back(n);
      stack_.push_back({n, next3(h.index()), 2});
    } else {
      boundary_.push_back({tds.origin({t, i}), tds.destination({t, i}), t});
    }
  }

  // Everything below is relative to q and scaled by a power of two that brings the cavity
  // near unit size (exact, and no overflow or underflow for data at 1e+-200); the weights
  // are ratios of areas, unchanged, and the gradients scale back at the end.
  double extent = 0.0;
  for (const BoundaryEdge& e : boundary_)
    extent = std::max({extent, std::abs(point(e.from)[0] - x), std::abs(point(e.from)[1] - y)});
  const int shift = extent > 0.0 ? -std::ilogb(extent) : 0;
  auto rel = [&](std::uint32_t v, double* out) {
    out[0] = std::ldexp(point(v)[0] - x, shift);
    out[1] = std::ldexp(point(v)[1] - y, shift);
  };
  // Old circumcenters (of the cavity triangles) and new ones (of (from, to, q)).
  centers_.resize(2 * cavity_.size());
  for (std::size_t k = 0; k < cavity_.size(); ++k) {
    const std::uint32_t* d = tds.vertices(cavity_[k]);
    double a[2], b[2], e[2];
    rel(d[0], a);
    rel(d[1], b);
    rel(d[2], e);
    // Circumcenter of (a, b, e) = a + circumcenter of (0, b - a, e - a).
    const double ba[2] = {b[0] - a[0], b[1] - a[1]}, ea[2] = {e[0] - a[0], e[1] - a[1]};
    center_from_origin(ba, ea, &centers_[2 * k]);
    centers_[2 * k] += a[0];
    centers_[2 * k + 1] += a[1];
  }
  auto old_center = [&](std::uint32_t t) {
    const auto k = static_cast<std::size_t>(std::find(cavity_.begin(), cavity_.end(), t) - cavity_.begin());
    return &centers_[2 * k];
  };
  const std::size_t m = boundary_.size();
  std::vector<double>& g = polygon_;  // new circumcenters first, 2 per boundary edge
  g.resize(2 * m);
  for (std::size_t k = 0; k < m; ++k) {
    double a[2], b[2];
    rel(boundary_[k].from, a);
    rel(boundary_[k].to, b);
    center_from_origin(a, b, &g[2 * k]);
  }

  // Per neighbour v = to of edge k = from of edge k + 1: the area taken (shoelace over the
  // polygon g_k, g_k+1, old centers around v), and its derivative in q.
  double total = 0.0, total_dx = 0.0, total_dy = 0.0;
  for (std::size_t k = 0; k < m; ++k) {
    const std::size_t next = (k + 1) % m;
    const std::uint32_t v = boundary_[k].to;
    const double* g0 = &g[2 * k];
    const double* g1 = &g[2 * next];
    double twice_area = 0.0;
    double px = g0[0], py = g0[1];
    auto add = [&](const double* p) {
      twice_area += px * p[1] - py * p[0];
      px = p[0];
      py = p[1];
    };
    add(g1);
    // Around v from the cavity triangle of edge next (v -> w) to that of edge k (u -> v).
    std::uint32_t t = boundary_[next].inside;
    for (std::size_t guard = 0; guard <= cavity_.size(); ++guard) {
      add(old_center(t));
      if (t == boundary_[k].inside) break;
      t = tds.rotate_ccw(tds.edge_from(t, v)).cell();
    }
    const double first[2] = {g0[0], g0[1]};
    add(first);
    const double area = 0.5 * std::abs(twice_area);
    neighbors_.push_back({v, area});
    total += area;
    if (with_gradients) {
      // d(area)/dq = l/d (m - q): the new Voronoi edge g0 g1 between q and v.
      const double l = std::hypot(g1[0] - g0[0], g1[1] - g0[1]);
      double pv[2];
      rel(v, pv);
      const double dist = std::hypot(pv[0], pv[1]);
      const double dx = l / dist * 0.5 * (g0[0] + g1[0]), dy = l / dist * 0.5 * (g0[1] + g1[1]);
      gradients_.push_back(dx);
      gradients_.push_back(dy);
      total_dx += dx;
      total_dy += dy;
    }
  }
  for (std::size_t k = 0; k < m; ++k) {
    const double weight = neighbors_[k].weight / total;
    if (with_gradients) {
      // d/dq in the scaled coordinates is 2^shift times d/dq in the data's.
      gradients_[2 * k] = std::ldexp((gradients_[2 * k] - weight * total_dx) / total, shift);
      gradients_[2 * k + 1] = std::ldexp((gradients_[2 * k + 1] - weight * total_dy) / total, shift);
    }
    neighbors_[k].weight = weight;
  }
  return Where::inside;
}

}  // namespace tessera::detail

namespace tessera {

std::vector<NaturalNeighbor> natural_neighbor_coordinates(const Delaunay2& dt, double x, double y) {
  detail::NaturalNeighborQuery query(dt);
  query.evaluate(x, y, false);
  return query.neighbors();
}

}  // namespace tessera
