// Point insertion into a CDT: split the triangle or edge holding the point, then Lawson
// flips of the unconstrained edges opposite it (see kernel.hpp).
#include <algorithm>
#include <stdexcept>

#include "kernel.hpp"

namespace tessera {

std::uint32_t Cdt2Kernel::new_triangle() {
  // The corners are written by set_triangle.
  const std::uint32_t t = c.tds_.new_triangle(kFree, kFree, kFree);
  c.constraint_.resize(c.tds_.tri.size(), kNone);
  c.region_.resize(c.tds_.slot_count(), -1);
  for (int i = 0; i < 3; ++i) c.constraint_[3 * std::size_t{t} + i] = kNone;
  return t;
}

void Cdt2Kernel::free_triangle(std::uint32_t t) {
  for (int i = 0; i < 3; ++i) {
    c.tds_.tri[3 * std::size_t{t} + i] = kFree;
    c.tds_.adj[3 * std::size_t{t} + i] = kNone;
    c.constraint_[3 * std::size_t{t} + i] = kNone;
  }
  c.region_[t] = -1;
  c.tds_.free_triangle(t);
}

void Cdt2Kernel::set_triangle(std::uint32_t t, std::uint32_t a, std::uint32_t b, std::uint32_t d) {
  std::uint32_t* v = &c.tds_.tri[3 * std::size_t{t}];
  v[0] = a;
  v[1] = b;
  v[2] = d;
  for (int i = 0; i < 3; ++i)
    if (v[i] != kInfinite) c.vertex_tri_[v[i]] = t;
  if (a != kInfinite && b != kInfinite && d != kInfinite) c.last_slot_ = t;
}

std::uint32_t Cdt2Kernel::add_point(const double* p) {
  const std::uint32_t v = static_cast<std::uint32_t>(c.points_.size() / 2);
  c.points_.push_back(p[0]);
  c.points_.push_back(p[1]);
  c.vertex_of_input_.push_back(v);
  c.vertex_tri_.push_back(kNone);
  c.vertex_segment_.push_back(kNone);
  c.attributes_.resize(c.attributes_.size() + c.attribute_count_, 0.0);
  return v;
}

void Cdt2Kernel::drop_last_point() {
  c.points_.resize(c.points_.size() - 2);
  c.vertex_of_input_.pop_back();
  c.vertex_tri_.pop_back();
  c.vertex_segment_.pop_back();
  c.attributes_.resize(c.attributes_.size() - c.attribute_count_);
}

void Cdt2Kernel::interpolate_on_edge(std::uint32_t v, std::uint32_t a, std::uint32_t b) {
  const std::size_t k = c.attribute_count_;
  if (k == 0) return;
  const double* p = point(v);
  const double* pa = point(a);
  const double* pb = point(b);
  const double dx = pb[0] - pa[0], dy = pb[1] - pa[1];
  const double s = std::clamp(((p[0] - pa[0]) * dx + (p[1] - pa[1]) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
  double* out = &c.attributes_[k * v];
  const double* x = &c.attributes_[k * a];
  const double* y = &c.attributes_[k * b];
  for (std::size_t j = 0; j < k; ++j) out[j] = (1 - s) * x[j] + s * y[j];
}

void Cdt2Kernel::interpolate_in_triangle(std::uint32_t v, std::uint32_t t) {
  const std::size_t k = c.attribute_count_;
  if (k == 0) return;
  const std::uint32_t a = vertex(t, 0), b = vertex(t, 1), d = vertex(t, 2);
  if (a == kInfinite || b == kInfinite || d == kInfinite) {
    const std::uint32_t i = a == kInfinite ? 0 : b == kInfinite ? 1 : 2;
    interpolate_on_edge(v, vertex(t, next3(i)), vertex(t, prev3(i)));
    return;
  }
  const double* p = point(v);
  const double* pa = point(a);
  const double* pb = point(b);
  const double* pd = point(d);
  auto twice_area = [](const double* x, const double* y, const double* z) {
    return (y[0] - x[0]) * (z[1] - x[1]) - (y[1] - x[1]) * (z[0] - x[0]);
  };
  const double whole = twice_area(pa, pb, pd);
  const double wa = twice_area(p, pb, pd) / whole, wb = twice_area(pa, p, pd) / whole, wd = 1 - wa - wb;
  double* out = &c.attributes_[k * v];
  for (std::size_t j = 0; j < k; ++j)
    out[j] = wa * c.attributes_[k * a + j] + wb * c.attributes_[k * b + j] + wd * c.attributes_[k * d + j];
}

std::uint32_t Cdt2Kernel::locate(const double* p, std::uint32_t start) {
  if (start >= c.tds_.tri.size() / 3 || c.tds_.tri[3 * std::size_t{start}] == kFree) start = c.last_slot_;
  if (start >= c.tds_.tri.size() / 3 || c.tds_.tri[3 * std::size_t{start}] == kFree) {
    start = 0;
    while (c.tds_.tri[3 * std::size_t{start}] == kFree) ++start;
  }
  // The stochastic visibility walk terminates in any triangulation, not only Delaunay ones
  // (Devillers, Pion and Teillaud), so it serves the CDT as it is.
  return visibility_walk(c.tds_, c.points_.data(), p, start, walk_random_);
}

std::uint32_t Cdt2Kernel::insert_point(const double* p, std::uint32_t start) {
  const std::uint32_t t = locate(p, start);
  for (int i = 0; i < 3; ++i) {
    const std::uint32_t w = vertex(t, static_cast<std::uint32_t>(i));
    if (w != kInfinite && point(w)[0] == p[0] && point(w)[1] == p[1]) return w;
  }
  return insert_in(add_point(p), t);
}

std::uint32_t Cdt2Kernel::insert_in(std::uint32_t v, std::uint32_t t) {
  const double* p = point(v);
  if (!is_infinite(t)) {
    int zero = -1;
    for (std::uint32_t i = 0; i < 3; ++i) {
      const std::uint32_t w = vertex(t, i);
      if (point(w)[0] == p[0] && point(w)[1] == p[1]) {
        // Equal to a corner: the new point was not needed.
        if (v + 1 == c.points_.size() / 2) drop_last_point();
        return w;
      }
      if (orient2d(point(vertex(t, next3(i))), point(vertex(t, prev3(i))), p) == 0) zero = static_cast<int>(i);
    }
    if (zero >= 0) {
      if (!split_edge(HalfEdge(t, static_cast<std::uint32_t>(zero)), v))
        throw std::logic_error("Cdt2: a point on an edge could not split it");
      legalize();
      return v;
    }
  }
  split_triangle(t, v);
  legalize();
  return v;
}

void Cdt2Kernel::split_triangle(std::uint32_t t, std::uint32_t v) {
  interpolate_in_triangle(v, t);
  const std::uint32_t a = vertex(t, 0), b = vertex(t, 1), d = vertex(t, 2);
  const HalfEdge out[3] = {twin(HalfEdge(t, 0)), twin(HalfEdge(t, 1)), twin(HalfEdge(t, 2))};
  const std::uint32_t cons[3] = {c.constraint_[3 * std::size_t{t}], c.constraint_[3 * std::size_t{t} + 1],
                                 c.constraint_[3 * std::size_t{t} + 2]};
  const std::int32_t region = c.region_[t];
  const bool beyond_hull = is_infinite(t);
  const std::uint32_t ta = t, tb = new_triangle(), tc = new_triangle();
  for (std::size_t k = 0; k < 3; ++k) c.constraint_[3 * std::size_t{ta} + k] = kNone;
  // ta = (v, b, d), tb = (a, v, d), tc = (a, b, v): corner k replaced by v in triangle k.
  set_triangle(ta, v, b, d);
  set_triangle(tb, a, v, d);
  set_triangle(tc, a, b, v);
  c.region_[ta] = c.region_[tb] = c.region_[tc] = region;
  const std::uint32_t tk[3] = {ta, tb, tc};
  for (std::uint32_t k = 0; k < 3; ++k) {
    link(HalfEdge(tk[k], k), out[k]);
    c.constraint_[3 * std::size_t{tk[k]} + k] = cons[k];
  }
  link(HalfEdge(ta, 1), HalfEdge(tb, 0));
  link(HalfEdge(ta, 2), HalfEdge(tc, 0));
  link(HalfEdge(tb, 2), HalfEdge(tc, 1));
  // Beyond the hull (region -1 before): the new finite triangle is in the domain only when
  // the domain is the hull.
  const std::int32_t outside = c.domain_.rule == DomainRule::hull ? 0 : -1;
  for (const std::uint32_t s : tk) c.region_[s] = is_infinite(s) ? -1 : (beyond_hull ? outside : region);
  flip_stack_.push_back(HalfEdge(ta, 0));
  flip_stack_.push_back(HalfEdge(tb, 1));
  flip_stack_.push_back(HalfEdge(tc, 2));
}

bool Cdt2Kernel::split_edge(HalfEdge h, std::uint32_t v) {
  const std::uint32_t t = h.cell(), i = h.index();
  const HalfEdge g = twin(h);
  const std::uint32_t n = g.cell(), j = g.index();
  const std::uint32_t a = vertex(t, i), b = tail(h), d_ = head(h), e = vertex(n, j);
  const double* p = point(v);
  // The finite ones of t1 = (a, b, v), t2 = (a, v, d), n1 = (e, d, v), n2 = (e, v, b) must be
  // positively oriented. On a hull edge (an infinite side) that is all: the hull may bend by
  // the rounding of v, which only constrained hull edges (boundaries) see (an unconstrained
  // one is only split by a point exactly on it, from insert_in).
  auto side_ok = [&](std::uint32_t apex, std::uint32_t from, std::uint32_t to) {
    if (apex == kInfinite) return c.constraint_[h.slot()] != kNone || orient2d(point(from), point(to), p) == 0;
    return orient2d(point(apex), point(from), p) > 0 && orient2d(point(apex), p, point(to)) > 0;
  };
  if (!side_ok(a, b, d_) || !side_ok(e, d_, b)) return false;
  interpolate_on_edge(v, b, d_);

  const std::uint32_t id = c.constraint_[h.slot()];
  const HalfEdge t_ab = twin(HalfEdge(t, prev3(i)));  // outside a -> b
  const HalfEdge t_da = twin(HalfEdge(t, next3(i)));  // outside d -> a
  const HalfEdge n_ed = twin(HalfEdge(n, prev3(j)));  // outside e -> d
  const HalfEdge n_be = twin(HalfEdge(n, next3(j)));  // outside b -> e
  const std::uint32_t c_ab = c.constraint_[HalfEdge(t, prev3(i)).slot()];
  const std::uint32_t c_da = c.constraint_[HalfEdge(t, next3(i)).slot()];
  const std::uint32_t c_ed = c.constraint_[HalfEdge(n, prev3(j)).slot()];
  const std::uint32_t c_be = c.constraint_[HalfEdge(n, next3(j)).slot()];
  const std::int32_t rt = c.region_[t], rn = c.region_[n];
  const std::uint32_t t1 = t, t2 = new_triangle(), n1 = n, n2 = new_triangle();
  set_triangle(t1, a, b, v);
  set_triangle(t2, a, v, d_);
  set_triangle(n1, e, d_, v);
  set_triangle(n2, e, v, b);
  c.region_[t1] = c.region_[t2] = rt;
  c.region_[n1] = c.region_[n2] = rn;
  for (const std::uint32_t s : {t1, t2, n1, n2})
    for (std::size_t k = 0; k < 3; ++k) c.constraint_[3 * std::size_t{s} + k] = kNone;
  link(HalfEdge(t1, 0), HalfEdge(n2, 0));
  link(HalfEdge(t1, 1), HalfEdge(t2, 2));
  link(HalfEdge(t2, 0), HalfEdge(n1, 0));
  link(HalfEdge(n1, 1), HalfEdge(n2, 2));
  link(HalfEdge(t1, 2), t_ab);
  link(HalfEdge(t2, 1), t_da);
  link(HalfEdge(n1, 2), n_ed);
  link(HalfEdge(n2, 1), n_be);
  c.constraint_[HalfEdge(t1, 2).slot()] = c_ab;
  c.constraint_[HalfEdge(t2, 1).slot()] = c_da;
  c.constraint_[HalfEdge(n1, 2).slot()] = c_ed;
  c.constraint_[HalfEdge(n2, 1).slot()] = c_be;
  if (id != kNone) {
    set_constraint(HalfEdge(t1, 0), id);
    set_constraint(HalfEdge(t2, 0), id);
    if (c.vertex_segment_[v] == kNone) c.vertex_segment_[v] = id;
  }
  flip_stack_.push_back(HalfEdge(t1, 2));
  flip_stack_.push_back(HalfEdge(t2, 1));
  flip_stack_.push_back(HalfEdge(n1, 2));
  flip_stack_.push_back(HalfEdge(n2, 1));
  return true;
}

bool Cdt2Kernel::split_constrained_off(HalfEdge h, std::uint32_t v) {
  const std::uint32_t id = c.constraint_[h.slot()];
  const double* p = point(v);
  const int side = orient2d(point(tail(h)), point(head(h)), p);
  if (id == kNone || side == 0) return false;
  // The half-edge whose triangle (to its left) holds v.
  const HalfEdge g = side > 0 ? h : twin(h);
  const std::uint32_t t = g.cell(), i = g.index();
  if (is_infinite(t)) return false;
  const std::uint32_t apex = vertex(t, i), b = tail(g), d = head(g);
  if (orient2d(point(d), point(apex), p) <= 0 || orient2d(point(apex), point(b), p) <= 0) return false;
  const HalfEdge outer = twin(g);
  const std::int32_t beyond = is_infinite(outer.cell()) ? -1 : c.region_[outer.cell()];
  split_triangle(t, v);
  // split_triangle replaces corner i by v in the triangle over edge g: that is the sliver
  // (v, b, d), now on the far side of the constraint b - v - d.
  const std::uint32_t sliver = twin(outer).cell();
  set_constraint(HalfEdge(sliver, i), kNone);
  set_constraint(HalfEdge(sliver, next3(i)), id);
  set_constraint(HalfEdge(sliver, prev3(i)), id);
  c.region_[sliver] = beyond;
  if (c.vertex_segment_[v] == kNone) c.vertex_segment_[v] = id;
  interpolate_on_edge(v, b, d);  // a segment split, whichever triangle took the point
  return true;
}

bool Cdt2Kernel::should_flip(HalfEdge h) const {
  if (constrained(h)) return false;
  const std::uint32_t t = h.cell(), i = h.index();
  const HalfEdge g = twin(h);
  const std::uint32_t p = vertex(t, i), a = vertex(t, next3(i)), b = vertex(t, prev3(i));
  const std::uint32_t q = vertex(g.cell(), g.index());
  if (q == kInfinite || p == kInfinite) return false;
  // Beyond the hull: flip while the new vertex sees a reflex hull vertex (convexity).
  if (a == kInfinite) return orient2d(point(p), point(q), point(b)) > 0;
  if (b == kInfinite) return orient2d(point(p), point(a), point(q)) > 0;
  if (incircle_sos(point(p), point(a), point(b), point(q)) <= 0) return false;
  // Always convex in exact arithmetic when q is in the circle; checked as insurance.
  return orient2d(point(p), point(a), point(q)) > 0 && orient2d(point(p), point(q), point(b)) > 0;
}

void Cdt2Kernel::flip(HalfEdge h) {
  const std::uint32_t t = h.cell(), i = h.index();
  const HalfEdge g = twin(h);
  const std::uint32_t n = g.cell(), j = g.index();
  const std::uint32_t p = vertex(t, i), a = vertex(t, next3(i)), b = vertex(t, prev3(i));
  const std::uint32_t q = vertex(n, j);
  const HalfEdge A1 = twin(HalfEdge(t, next3(i))), A2 = twin(HalfEdge(t, prev3(i)));
  const HalfEdge B1 = twin(HalfEdge(n, next3(j))), B2 = twin(HalfEdge(n, prev3(j)));
  const std::uint32_t cA1 = c.constraint_[HalfEdge(t, next3(i)).slot()];
  const std::uint32_t cA2 = c.constraint_[HalfEdge(t, prev3(i)).slot()];
  const std::uint32_t cB1 = c.constraint_[HalfEdge(n, next3(j)).slot()];
  const std::uint32_t cB2 = c.constraint_[HalfEdge(n, prev3(j)).slot()];
  const std::int32_t region = std::max(c.region_[t], c.region_[n]);
  set_triangle(t, p, a, q);
  set_triangle(n, p, q, b);
  link(HalfEdge(t, 0), B1);
  link(HalfEdge(t, 1), HalfEdge(n, 2));
  link(HalfEdge(t, 2), A2);
  link(HalfEdge(n, 0), B2);
  link(HalfEdge(n, 1), A1);
  std::uint32_t* ct = &c.constraint_[3 * std::size_t{t}];
  std::uint32_t* cn = &c.constraint_[3 * std::size_t{n}];
  ct[0] = cB1;
  ct[1] = kNone;
  ct[2] = cA2;
  cn[0] = cB2;
  cn[1] = cA1;
  cn[2] = kNone;
  c.region_[t] = is_infinite(t) ? -1 : region;
  c.region_[n] = is_infinite(n) ? -1 : region;
  flip_stack_.push_back(HalfEdge(t, 0));
  flip_stack_.push_back(HalfEdge(n, 0));
}

void Cdt2Kernel::unconstrain(HalfEdge h) {
  set_constraint(h, kNone);
  // The edge may not be locally Delaunay: general Lawson flips from it (each flip queues the
  // four edges of its quadrilateral).
  general_stack_.assign({h});
  while (!general_stack_.empty()) {
    const HalfEdge e = general_stack_.back();
    general_stack_.pop_back();
    const std::uint32_t t = e.cell();
    if (c.tds_.tri[3 * std::size_t{t}] == kFree) continue;
    const HalfEdge g = should_flip(e) ? e : should_flip(twin(e)) ? twin(e) : HalfEdge{};
    if (!g.valid()) continue;
    flip(g);
    flip_stack_.clear();
    const std::uint32_t a = g.cell(), b = twin(HalfEdge(a, 1)).cell();
    general_stack_.insert(general_stack_.end(), {HalfEdge(a, 0), HalfEdge(a, 2), HalfEdge(b, 0), HalfEdge(b, 1)});
  }
}

void Cdt2Kernel::legalize() {
  while (!flip_stack_.empty()) {
    const HalfEdge h = flip_stack_.back();
    flip_stack_.pop_back();
    if (should_flip(h)) flip(h);
  }
}

HalfEdge Cdt2Kernel::find_edge(std::uint32_t u, std::uint32_t w) const {
  const std::uint32_t start = c.vertex_tri_[u];
  if (start == kNone) return {};
  const HalfEdge first = c.tds_.edge_from(start, u);
  HalfEdge h = first;
  do {
    if (c.tds_.destination(h) == w) return h;
    h = c.tds_.rotate_ccw(h);
  } while (h != first);
  return {};
}

}  // namespace tessera
