// Bowyer-Watson insertion with a visibility walk; see builder.hpp. The definitions of
// Builder2's members over any conflict test, instantiated one test per source file
// (insert.cpp: Delaunay, insert_power.cpp: weighted points), as in 3D (a second
// instantiation in one unit makes GCC inline less into the insertion loop).
#pragma once

#include <algorithm>
#include <cassert>
#include <cmath>
#include <iterator>
#include <numeric>
#include <span>

#include "builder.hpp"
#include "tessera/spatial_sort.hpp"
#include "kernel/huge_pages.hpp"
#include "kernel/workers.hpp"

namespace tessera {
namespace detail {

// Point k of the result is point order[k] of xy, scaled by 2^shift (insert.cpp).
std::vector<double> gather_points(std::span<const double> xy, std::span<const std::uint32_t> order, int shift,
                                  unsigned threads = 1);
// The inverse, in place: point order[k] becomes point k scaled by 2^-shift.
void scatter_points(std::vector<double>& xy, std::span<const std::uint32_t> order, int shift);

inline bool same_point2(const double* a, const double* b) { return a[0] == b[0] && a[1] == b[1]; }

}  // namespace detail

template <ConflictTest2 C>
bool Builder2<C>::infinite_conflict(std::uint32_t t, const double* p, std::uint32_t v) const {
  const std::uint32_t* c = &dt.tds_.tri[3 * std::size_t{t}];
  const int i = c[0] == kInfinite ? 0 : c[1] == kInfinite ? 1 : 2;
  // The infinite triangle (u, w, infinite) lies left of u -> w. On the line of u w, the
  // circle (orthogonal circle) of the finite triangle across meets the line where that of
  // the infinite one does in the limit (Delaunay: p strictly between u and w).
  const auto k = static_cast<std::uint32_t>(i);
  const int o = orient2d(point(c[next3(k)]), point(c[prev3(k)]), p);
  if (o != 0) return o > 0;
  const std::uint32_t across = dt.tds_.neighbor(t, k);
  const std::uint32_t* d = &dt.tds_.tri[3 * std::size_t{across}];
  return conflict_.in_conflict(point(d[0]), point(d[1]), point(d[2]), p, d, v);
}

template <ConflictTest2 C>
std::uint32_t Builder2<C>::locate(const double* p, std::uint32_t t) {
  return visibility_walk(dt.tds_, coords_, p, t, walk_random_);
}

template <ConflictTest2 C>
std::uint32_t Builder2<C>::new_triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  const std::uint32_t t = dt.tds_.new_triangle(a, b, c);
  if (!dt.vertex_cell_.empty())
    for (const std::uint32_t v : {a, b, c})
      if (v < kFree) dt.vertex_cell_[v] = t;
  finite_delta_ += (a != kInfinite && b != kInfinite && c != kInfinite);
  return t;
}

template <ConflictTest2 C>
Builder2<C>::Builder2(detail::Triangulation2& target, std::vector<std::uint32_t> insertion_order, unsigned threads)
    : dt(target), order_(std::move(insertion_order)), conflict_(nullptr) {
  // Data far from unit scale (1e-200, 1e+200) would defeat the floating-point filters
  // (underflow, overflow) and send every predicate down the exact path. Scaling every
  // coordinate by one power of two is exact within the kernel's range and changes the
  // sign of no predicate, so the points are brought near 1 while building.
  double largest = 0.0;
  for (const double x : dt.points_) largest = std::max(largest, std::abs(x));
  shift_ = largest == 0.0 || (largest > 0x1p-100 && largest < 0x1p100) ? 0 : -std::ilogb(largest);
  dt.points_ = detail::gather_points(dt.points_, order_, shift_, threads);
  coords_ = dt.points_.data();
  if (!dt.weights_.empty()) {
    // (Weights are squared lengths: scaled by 2^(2 shift), which changes no sign either.)
    ranked_weights_.resize(order_.size());
    for (std::size_t k = 0; k < order_.size(); ++k) ranked_weights_[k] = std::ldexp(dt.weights_[order_[k]], 2 * shift_);
    conflict_ = C(ranked_weights_.data());
  }
}

template <ConflictTest2 C>
Builder2<C>::Builder2(detail::Triangulation2& target)
    : dt(target), coords_(target.points_.data()), conflict_(target.weights_.empty() ? nullptr : target.weights_.data()) {}

template <ConflictTest2 C>
void Builder2<C>::merge_duplicate(std::uint32_t v, std::uint32_t w, std::uint32_t t) {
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

template <ConflictTest2 C>
template <bool kSlab>
std::uint32_t Builder2<C>::insert_impl(std::uint32_t v, std::uint32_t hint) {
  const double* p = point(v);
  std::uint32_t t0;
  if constexpr (kSlab) {
    t0 = visibility_walk(dt.tds_, coords_, p, hint, walk_random_, [this](std::uint32_t t) { return in_slab(t); });
    if (t0 == kNone) return kNone;
  } else {
    t0 = locate(p, hint);
  }
  if (!is_infinite(t0)) {
    const std::uint32_t* c = &dt.tds_.tri[3 * std::size_t{t0}];
    for (int i = 0; i < 3; ++i)
      if (detail::same_point2(point(c[i]), p) && conflict_.duplicate(v, c[i])) {
        // (A worker leaves duplicates for later: the merge renames v's star, which may
        // reach beyond its slab.)
        if constexpr (kSlab) return kNone;
        merge_duplicate(v, c[i], t0);
        return t0;
      }
  }
  if constexpr (C::kHides) {
    // In conflict with no triangle iff not with the one containing it (conflict.hpp).
    if (!in_conflict(t0, p, v)) {
      hidden_.push_back(v);
      return t0;
    }
  }
  assert(in_conflict(t0, p, v));

  // Depth-first tour of the conflict zone. Visiting each triangle's edges counter-clockwise
  // (increasing edge index) emits the zone's boundary edges in counter-clockwise order.
  cavity_.clear();
  boundary_.clear();
  stack_.clear();
  auto& in_cavity = dt.in_cavity_;
  // Marks for every triangle there is (the new ones of earlier changes included).
  if (in_cavity.size() < dt.tds_.slot_count()) [[unlikely]]
    in_cavity.resize(std::max(dt.tds_.slot_count(), in_cavity.capacity()), 0);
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
    if constexpr (kSlab) {
      // (Checked before n's mark is read: the marks of other slabs are other workers'.)
      if (!in_slab(n)) {
        for (const std::uint32_t s : cavity_) in_cavity[s] = 0;
        return kNone;
      }
    }
    if (in_cavity[n]) continue;
    if (in_conflict(n, p, v)) {
      in_cavity[n] = 1;
      cavity_.push_back(n);
      stack_.push_back({n, next3(h.index()), 2});
    } else {
      const std::uint32_t* c = &dt.tds_.tri[3 * std::size_t{t}];
      boundary_.push_back({c[next3(i)], c[prev3(i)], h});
    }
  }

  const std::size_t k = boundary_.size();
  assert(k == cavity_.size() + 2 || C::kHides);  // (a swallowed vertex: two fewer)
  if constexpr (kSlab) {
    // Slots for the new triangles before the first write: the cavity's, then the worker's.
    if (k > cavity_.size() && !take_slots(k - cavity_.size())) {
      for (const std::uint32_t s : cavity_) in_cavity[s] = 0;
      return kNone;
    }
  }
  if constexpr (C::kHides) hide_swallowed_vertices();

  // The fan: one triangle (from, to, v) per boundary edge; cavity slots are reused.
  for (const std::uint32_t t : cavity_) {
    in_cavity[t] = 0;
    if constexpr (kSlab) own_free_.push_back(t);
    else dt.tds_.free_slots.push_back(t);
    finite_delta_ -= !is_infinite(t);
  }
  std::uint32_t first = kNone, previous = kNone;
  for (std::size_t e = 0; e < k; ++e) {
    const BoundaryEdge& b = boundary_[e];
    std::uint32_t t;
    if constexpr (kSlab) {
      t = own_free_.back();
      own_free_.pop_back();
      std::uint32_t* c = &dt.tds_.tri[3 * std::size_t{t}];
      c[0] = b.from;
      c[1] = b.to;
      c[2] = v;
      finite_delta_ += b.from != kInfinite && b.to != kInfinite;
    } else {
      t = new_triangle(b.from, b.to, v);
    }
    link(HalfEdge(t, 2), b.outside);
    if (previous != kNone) link(HalfEdge(previous, 0), HalfEdge(t, 1));
    else first = t;
    previous = t;
  }
  link(HalfEdge(previous, 0), HalfEdge(first, 1));
  if constexpr (C::kHides && !kSlab) {
    // A swallowed vertex leaves fewer new triangles than the cavity had: the slots not
    // reused, last on the free list, are marked free (the exports and walks skip them).
    const auto& free = dt.tds_.free_slots;
    for (std::size_t j = free.size() - std::min(free.size(), cavity_.size() - std::min(cavity_.size(), k)); j < free.size(); ++j)
      dt.tds_.tri[3 * std::size_t{free[j]}] = kFree;
  }
  return previous;
}

template <ConflictTest2 C>
void Builder2<C>::build(unsigned threads) {
  // The first triangle: the first point, the first point distinct from it, and the first
  // point not on their line, in insertion order. The caller has handled the case of no
  // such triple (dimension < 2).
  const std::uint32_t n32 = static_cast<std::uint32_t>(order_.size());
  const std::uint32_t a = 0;
  std::uint32_t b = 1;
  while (detail::same_point2(point(b), point(a))) ++b;
  std::uint32_t c = b + 1;
  while (orient2d(point(a), point(b), point(c)) == 0) ++c;
  const std::uint32_t ib = b, ic = c;
  std::uint32_t bb = b;
  if (orient2d(point(a), point(b), point(c)) < 0) std::swap(bb, c);

  const std::size_t n = n32;
  // 2n + 4 triangles at most (fewer on the hull), and the parallel passes' slack (each
  // pass reserves two runs per worker beyond what its points need; the runs' unused ends
  // are free slots after it). Capacity that is never written is never resident.
  const std::size_t most = 2 * n + 4 + (threads > 1 ? 64 * threads * kChunk : 0);
  dt.tds_.tri.reserve(3 * most);
  dt.tds_.adj.reserve(3 * most);
  dt.in_cavity_.reserve(most);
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

  // Round by round of the insertion order (brio_round_offsets); the large rounds, after the
  // first triangle's points, in parallel.
  std::uint32_t hint = t;
  const std::vector<std::uint32_t> rounds = brio_round_offsets(n);
  for (std::size_t r = 0; r + 1 < rounds.size(); ++r) {
    std::uint32_t begin = std::max<std::uint32_t>(rounds[r], 1);
    const std::uint32_t end = rounds[r + 1];
    if (threads > 1 && begin > ic && end - begin >= kParallelRound) {
      hint = insert_parallel(begin, end, threads, hint);
      continue;
    }
    for (; begin < end; ++begin)
      if (begin != ib && begin != ic) hint = insert(begin, hint);
  }
  dt.walk_start_ = hint;
  // Free slots are skipped by the exports; mark them.
  for (const std::uint32_t f : dt.tds_.free_slots) dt.tds_.tri[3 * std::size_t{f}] = kFree;

  // Back to input indices and input order.
  std::uint32_t* tri = dt.tds_.tri.data();
  const auto entries = static_cast<std::ptrdiff_t>(dt.tds_.tri.size());
#pragma omp parallel for num_threads(static_cast<int>(threads)) if (threads > 1) schedule(static)
  for (std::ptrdiff_t e = 0; e < entries; ++e)
    if (tri[e] < kFree) tri[e] = order_[tri[e]];
  detail::scatter_points(dt.points_, order_, shift_);
  for (Merge& m : merges_) m = {order_[m.duplicate], order_[m.vertex]};
  for (std::uint32_t& h : hidden_) h = order_[h];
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

template <ConflictTest2 C>
void Builder2<C>::hide_swallowed_vertices() {
  swallowed_.clear();
  for (const std::uint32_t t : cavity_)
    for (int i = 0; i < 3; ++i)
      if (dt.tds_.tri[3 * std::size_t{t} + i] != kInfinite) swallowed_.push_back(dt.tds_.tri[3 * std::size_t{t} + i]);
  kept_.clear();
  for (const BoundaryEdge& e : boundary_) kept_.insert(kept_.end(), {e.from, e.to});
  detail::append_difference(swallowed_, kept_, hidden_);
}

// The members defined here, one by one (an explicit instantiation of the whole class
// would emit every inline member too).
#define TESSERA_BUILDER2(C)                                                                       \
  template Builder2<C>::Builder2(detail::Triangulation2&, std::vector<std::uint32_t>, unsigned);  \
  template Builder2<C>::Builder2(detail::Triangulation2&);                                        \
  template bool Builder2<C>::infinite_conflict(std::uint32_t, const double*, std::uint32_t) const; \
  template std::uint32_t Builder2<C>::locate(const double*, std::uint32_t);                       \
  template std::uint32_t Builder2<C>::new_triangle(std::uint32_t, std::uint32_t, std::uint32_t);  \
  template void Builder2<C>::merge_duplicate(std::uint32_t, std::uint32_t, std::uint32_t);        \
  template std::uint32_t Builder2<C>::insert_impl<false>(std::uint32_t, std::uint32_t);           \
  template std::uint32_t Builder2<C>::insert_impl<true>(std::uint32_t, std::uint32_t);            \
  template void Builder2<C>::build(unsigned);                                                     \
  template void Builder2<C>::hide_swallowed_vertices();

}  // namespace tessera
