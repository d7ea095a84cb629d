// Bowyer-Watson insertion with a visibility walk; see builder.hpp.
#include <algorithm>
#include <cassert>
#include <cmath>
#include <numeric>
#include <span>

#include "builder.hpp"
#include "kernel/huge_pages.hpp"

namespace tessera {
namespace {

bool same_point(const double* a, const double* b) { return a[0] == b[0] && a[1] == b[1]; }

// p strictly inside the segment ab, for p on the line of ab.
bool strictly_between(const double* a, const double* b, const double* p) {
  const int k = a[0] != b[0] ? 0 : 1;
  return (a[k] < p[k] && p[k] < b[k]) || (b[k] < p[k] && p[k] < a[k]);
}

// Point k of the result is point order[k] of xy, scaled by 2^shift. Out of place: the
// loads are independent, so they overlap (in place, following the permutation's cycles,
// each waits for the previous one; this is four times faster at 10^6 points). The peak
// memory of a build comes later, when the triangles are there and xy is gone.
std::vector<double> gather_points(std::span<const double> xy, std::span<const std::uint32_t> order,
                                  int shift) {
  std::vector<double> out;
  out.reserve(xy.size());
  detail::advise_huge_pages(out);
  out.resize(xy.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    const double* p = &xy[2 * std::size_t{order[k]}];
    // ldexp, not a multiplication by 2^shift: for subnormal data 2^shift overflows.
    out[2 * k] = shift == 0 ? p[0] : std::ldexp(p[0], shift);
    out[2 * k + 1] = shift == 0 ? p[1] : std::ldexp(p[1], shift);
  }
  return out;
}

// The inverse, in place (here the triangles are built and a second array would raise the
// peak): point order[k] becomes point k scaled by 2^-shift. A walker takes the point at its
// start k and carries it along k's cycle of the permutation (k -> order[k] -> ...), each
// point it meets moving on in its place, until it reaches a start, where it leaves the
// point it carries. One walker is latency-bound (each step's address comes from the
// previous load), so sixteen walk at once, each covering the stretch of a cycle up to the
// next start: their cache misses overlap.
void scatter_points(std::vector<double>& xy, std::span<const std::uint32_t> order, int shift) {
  struct Point {
    double x, y;
  };
  auto scaled = [shift](Point p) {
    return shift == 0 ? p : Point{std::ldexp(p.x, -shift), std::ldexp(p.y, -shift)};
  };
  auto at = [&](std::size_t k) -> Point { return {xy[2 * k], xy[2 * k + 1]}; };
  auto put = [&](std::size_t k, Point p) {
    xy[2 * k] = p.x;
    xy[2 * k + 1] = p.y;
  };
  const std::size_t n = order.size();
  // taken: written or a start (the scan for new starts skips it); start: a walker began here.
  std::vector<std::uint64_t> taken((n + 63) / 64, 0), start((n + 63) / 64, 0);
  auto test = [](const std::vector<std::uint64_t>& bits, std::size_t k) { return bits[k / 64] >> (k % 64) & 1; };
  auto set = [](std::vector<std::uint64_t>& bits, std::size_t k) { bits[k / 64] |= std::uint64_t{1} << (k % 64); };
  struct Walker {
    Point carried;
    std::size_t to;
    bool busy;
  };
  constexpr std::size_t kWalkers = 16;
  Walker walkers[kWalkers] = {};
  std::size_t cursor = 0, busy = 0;
  auto launch = [&](Walker& w) {
    while (cursor < n && test(taken, cursor)) ++cursor;
    if (cursor == n) return;
    set(taken, cursor);
    set(start, cursor);
    w = {at(cursor), order[cursor], true};
    ++busy;
  };
  for (Walker& w : walkers) launch(w);
  while (busy > 0)
    for (Walker& w : walkers) {
      if (!w.busy) continue;
      if (test(start, w.to)) {  // the start's own point left with its walker
        put(w.to, scaled(w.carried));
        w.busy = false;
        --busy;
        launch(w);
        continue;
      }
      const Point next = at(w.to);
      put(w.to, scaled(w.carried));
      set(taken, w.to);
      w.carried = next;
      w.to = order[w.to];
    }
}

}  // namespace

bool Delaunay2Builder::in_conflict(std::uint32_t t, const double* p) const {
  const std::uint32_t* c = &dt.tds_.tri[3 * std::size_t{t}];
  // The infinite triangle (u, v, infinite) lies left of u -> v.
  auto beyond = [&](std::uint32_t u, std::uint32_t v) {
    const int o = orient2d(point(u), point(v), p);
    return o != 0 ? o > 0 : strictly_between(point(u), point(v), p);
  };
  if (c[0] == kInfinite) return beyond(c[1], c[2]);
  if (c[1] == kInfinite) return beyond(c[2], c[0]);
  if (c[2] == kInfinite) return beyond(c[0], c[1]);
  return incircle_sos(point(c[0]), point(c[1]), point(c[2]), p) > 0;
}

std::uint32_t visibility_walk(const Tds2& tds, const double* coords, const double* p, std::uint32_t t,
                              std::uint64_t& random) {
  auto point = [&](std::uint32_t v) { return coords + 2 * std::size_t{v}; };
  if (const int i = tds.infinite_index(t); i >= 0) t = tds.neighbor(t, static_cast<std::uint32_t>(i));
  std::uint32_t previous = kNone;
  for (;;) {
    if (tds.is_infinite(t)) return t;
    const std::uint32_t* c = tds.vertices(t);
    // Random first edge (stochastic walk, Devillers, Pion and Teillaud): cheap insurance;
    // the straight visibility walk terminates in a Delaunay triangulation anyway.
    random ^= random << 13;
    random ^= random >> 7;
    random ^= random << 17;
    const std::uint32_t first = static_cast<std::uint32_t>(random % 3);
    bool moved = false;
    for (std::uint32_t k = 0; k < 3; ++k) {
      const std::uint32_t i = (first + k) % 3;
      const std::uint32_t n = tds.neighbor(t, i);
      if (n == previous) continue;  // p is on this side of the edge we came through
      if (orient2d(point(c[next3(i)]), point(c[prev3(i)]), p) < 0) {
        previous = t;
        t = n;
        moved = true;
        break;
      }
    }
    if (!moved) return t;
  }
}

std::uint32_t Delaunay2Builder::locate(const double* p, std::uint32_t t) {
  return visibility_walk(dt.tds_, coords_, p, t, walk_random_);
}

std::uint32_t Delaunay2Builder::new_triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  const std::uint32_t t = dt.tds_.new_triangle(a, b, c);
  if (dt.in_cavity_.size() < dt.tds_.slot_count()) dt.in_cavity_.resize(dt.tds_.slot_count(), 0);
  if (!dt.vertex_cell_.empty())
    for (const std::uint32_t v : {a, b, c})
      if (v < kFree) dt.vertex_cell_[v] = t;
  finite_delta_ += (a != kInfinite && b != kInfinite && c != kInfinite);
  return t;
}

Delaunay2Builder::Delaunay2Builder(Delaunay2& target, std::vector<std::uint32_t> insertion_order)
    : dt(target), order_(std::move(insertion_order)) {
  // Data far from unit scale (1e-200, 1e+200) would defeat the floating-point filters
  // (underflow, overflow) and send every predicate down the exact path. Scaling every
  // coordinate by one power of two is exact within the kernel's range and changes the
  // sign of no predicate, so the points are brought near 1 while building.
  double largest = 0.0;
  for (const double x : dt.points_) largest = std::max(largest, std::abs(x));
  shift_ = largest == 0.0 || (largest > 0x1p-100 && largest < 0x1p100) ? 0 : -std::ilogb(largest);
  dt.points_ = gather_points(dt.points_, order_, shift_);
  coords_ = dt.points_.data();
}

Delaunay2Builder::Delaunay2Builder(Delaunay2& target)
    : dt(target), coords_(target.points_.data()) {}

void Delaunay2Builder::merge_duplicate(std::uint32_t v, std::uint32_t w, std::uint32_t t) {
  ++merged_;
  const bool v_first = input_of(v) < input_of(w);
  if (!order_.empty()) {
    merges_.push_back(v_first ? Merge{w, v} : Merge{v, w});
    if (!v_first) return;
  } else {
    auto& vertex_of_input = dt.vertex_of_input_;
    if (!v_first) {
      vertex_of_input[v] = w;
      return;
    }
    // Dynamic (move onto a later point): every input of w's class follows at once, and v
    // takes over w's triangle.
    for (auto& r : vertex_of_input)
      if (r == w) r = v;
    vertex_of_input[v] = v;
    if (!dt.vertex_cell_.empty()) {
      dt.vertex_cell_[v] = t;
      dt.vertex_cell_[w] = kNone;
    }
  }
  // v comes first in the input: it becomes the vertex in w's place. The points are equal
  // and the perturbation is lexicographic, so no predicate changes.
  dt.tds_.for_each_edge_from(w, t, [&](HalfEdge h) { dt.tds_.tri[3 * std::size_t{h.cell()} + next3(h.index())] = v; });
}

std::uint32_t Delaunay2Builder::insert(std::uint32_t v, std::uint32_t hint) {
  const double* p = point(v);
  const std::uint32_t t0 = locate(p, hint);
  if (!is_infinite(t0)) {
    const std::uint32_t* c = &dt.tds_.tri[3 * std::size_t{t0}];
    for (int i = 0; i < 3; ++i)
      if (same_point(point(c[i]), p)) {
        merge_duplicate(v, c[i], t0);
        return t0;
      }
  }
  assert(in_conflict(t0, p));

  // Depth-first tour of the conflict zone. Visiting each triangle's edges counter-clockwise
  // (increasing edge index) emits the zone's boundary edges in counter-clockwise order.
  cavity_.clear();
  boundary_.clear();
  stack_.clear();
  auto& in_cavity = dt.in_cavity_;
  in_cavity[t0] = 1;
  cavity_.push_back(t0);
  stack_.push_back({t0, 0, 3});
  while (!stack_.empty()) {
    Frame& f = stack_.back();
    if (f.remaining == 0) {
      stack_.pop_back();
      continue;
    }
    const std::uint32_t t = f.triangle, i = f.next_edge;
    f.next_edge = next3(i);
    --f.remaining;
    const HalfEdge h = dt.tds_.twin({t, i});
    const std::uint32_t n = h.cell();
    if (in_cavity[n]) continue;
    if (in_conflict(n, p)) {
      in_cavity[n] = 1;
      cavity_.push_back(n);
      stack_.push_back({n, next3(h.index()), 2});
    } else {
      const std::uint32_t* c = &dt.tds_.tri[3 * std::size_t{t}];
      boundary_.push_back({c[next3(i)], c[prev3(i)], h});
    }
  }

  // The fan: one triangle (from, to, v) per boundary edge; cavity slots are reused.
  for (const std::uint32_t t : cavity_) {
    in_cavity[t] = 0;
    dt.tds_.free_slots.push_back(t);
    finite_delta_ -= !is_infinite(t);
  }
  const std::size_t k = boundary_.size();
  assert(k == cavity_.size() + 2);
  std::uint32_t first = kNone, previous = kNone;
  for (std::size_t e = 0; e < k; ++e) {
    const BoundaryEdge& b = boundary_[e];
    const std::uint32_t t = new_triangle(b.from, b.to, v);
    link(HalfEdge(t, 2), b.outside);
    if (previous != kNone) link(HalfEdge(previous, 0), HalfEdge(t, 1));
    else first = t;
    previous = t;
  }
  link(HalfEdge(previous, 0), HalfEdge(first, 1));
  return previous;
}

void Delaunay2Builder::build() {
  // The first triangle: the first point, the first point distinct from it, and the first
  // point not on their line, in insertion order. The caller has handled the case of no
  // such triple (dimension < 2).
  const std::uint32_t n32 = static_cast<std::uint32_t>(order_.size());
  const std::uint32_t a = 0;
  std::uint32_t b = 1;
  while (same_point(point(b), point(a))) ++b;
  std::uint32_t c = b + 1;
  while (orient2d(point(a), point(b), point(c)) == 0) ++c;
  const std::uint32_t ib = b, ic = c;
  std::uint32_t bb = b;
  if (orient2d(point(a), point(b), point(c)) < 0) std::swap(bb, c);

  const std::size_t n = n32;
  dt.tds_.tri.reserve(6 * n + 12);
  dt.tds_.adj.reserve(6 * n + 12);
  dt.in_cavity_.reserve(2 * n + 4);
  detail::advise_huge_pages(dt.tds_.tri);
  detail::advise_huge_pages(dt.tds_.adj);
  detail::advise_huge_pages(dt.in_cavity_);
  // Triangle (a, bb, c) and the three infinite triangles beyond its edges.
  const std::uint32_t t = new_triangle(a, bb, c);
  const std::uint32_t t_bc = new_triangle(c, bb, kInfinite);  // beyond edge 0 (bb -> c)
  const std::uint32_t t_ca = new_triangle(a, c, kInfinite);   // beyond edge 1 (c -> a)
  const std::uint32_t t_ab = new_triangle(bb, a, kInfinite);  // beyond edge 2 (a -> bb)
  link(HalfEdge(t, 0), HalfEdge(t_bc, 2));
  link(HalfEdge(t, 1), HalfEdge(t_ca, 2));
  link(HalfEdge(t, 2), HalfEdge(t_ab, 2));
  // Around the infinite vertex: (c, bb, inf) meets (bb, a, inf) along bb-inf, and so on.
  link(HalfEdge(t_bc, 0), HalfEdge(t_ab, 1));
  link(HalfEdge(t_ab, 0), HalfEdge(t_ca, 1));
  link(HalfEdge(t_ca, 0), HalfEdge(t_bc, 1));

  std::uint32_t hint = t;
  for (std::uint32_t v = 1; v < n32; ++v)
    if (v != ib && v != ic) hint = insert(v, hint);
  dt.walk_start_ = hint;
  // Free slots are skipped by the exports; mark them.
  for (const std::uint32_t f : dt.tds_.free_slots) dt.tds_.tri[3 * std::size_t{f}] = kFree;

  // Back to input indices and input order.
  for (std::uint32_t& v : dt.tds_.tri)
    if (v < kFree) v = order_[v];
  scatter_points(dt.points_, order_, shift_);
  for (Merge& m : merges_) m = {order_[m.duplicate], order_[m.vertex]};
  // order_'s storage becomes vertex_of_input. Each merge points to a smaller input index,
  // so following them ends at the representative.
  std::vector<std::uint32_t>& vertex_of_input = dt.vertex_of_input_;
  vertex_of_input = std::move(order_);
  std::iota(vertex_of_input.begin(), vertex_of_input.end(), 0u);
  for (const Merge& m : merges_) vertex_of_input[m.duplicate] = m.vertex;
  for (const Merge& m : merges_) {
    std::uint32_t r = m.vertex;
    while (vertex_of_input[r] != r) r = vertex_of_input[r];
    vertex_of_input[m.duplicate] = r;
  }
}

}  // namespace tessera
