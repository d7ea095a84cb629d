// Bowyer-Watson insertion with a visibility walk; see builder.hpp. The definitions of
// Builder3's members over any conflict test, instantiated one test per source file
// (insert.cpp: Delaunay, insert_power.cpp: weighted points): the insertion loop is inlined
// as far as GCC's limits allow within its unit, and a second instantiation in the same unit
// makes it inline less (the Delaunay build was 20% slower).
#pragma once
#include <algorithm>
#include <array>
#include <bit>
#include <cassert>
#include <cmath>
#include <iterator>
#include <numeric>

#include "kernel/xorshift.hpp"
#include "builder.hpp"
#include "tessera/delaunay3.hpp"
#include "points3.hpp"
#include "kernel/huge_pages.hpp"
#include "kernel/workers.hpp"
#include "tessera/error.hpp"
#include "tessera/spatial_sort.hpp"

namespace tessera {

template <ConflictTest3 C>
bool Builder3<C>::infinite_conflict(std::uint32_t t, const double* p, std::uint32_t v) const {
  const std::uint32_t* c = cell(t);
  const int i = Tds3::infinite_index(c);
  // Positively oriented with p in place of the infinite vertex iff p is strictly beyond
  // the hull triangle.
  const double* r[4];
  for (int k = 0; k < 4; ++k) r[k] = k == i ? p : point(c[k]);
  const int o = orient3d(r[0], r[1], r[2], r[3]);
  if (o != 0) return o > 0;
  // In the hull triangle's plane: the sphere through it and any point inside meets the
  // plane in its circumcircle, and the perturbed in-sphere sign of p does not depend on
  // that fourth point (its cofactor is the zero orientation of the plane), so the finite
  // cell across decides, consistently with its own test.
  return finite_conflict(dt.tds_.adj[4 * std::size_t{t} + static_cast<std::size_t>(i)] >> 2, p, v);
}

template <ConflictTest3 C>
std::uint32_t Builder3<C>::locate(const double* p, std::uint32_t t) {
  if (dt.dimension_ == 3)  // no cell has the apex
    return visibility_walk3(
        dt.tds_.tet.data(), dt.tds_.adj.data(), [q = coords_](std::uint32_t v) { return q + 3 * std::size_t{v}; }, p, t,
        walk_random_);
  return visibility_walk3(
      dt.tds_.tet.data(), dt.tds_.adj.data(), [this](std::uint32_t v) { return point(v); }, p, t,
      walk_random_);
}

template <ConflictTest3 C>
std::uint32_t Builder3<C>::grow_cells() {
  const std::size_t t = used_cells_++;
  if (4 * used_cells_ > dt.tds_.tet.size()) {
    if (t >= kMaxCells) throw Error("Delaunay3: more than 2^30 cells");
    const std::size_t cells = std::min(kMaxCells, used_cells_ + 4096);
    dt.tds_.tet.resize(4 * cells);
    dt.tds_.adj.resize(4 * cells, kNone);
    dt.cell_marks_.resize((cells + 31) / 32, 0);
  }
  return static_cast<std::uint32_t>(t);
}

template <ConflictTest3 C>
void Builder3<C>::grow_marks(std::size_t k) {
  std::size_t size = std::max<std::size_t>(256, mark_slots_.size());
  while (4 * (mark_count_ + k) > size) size *= 2;
  std::vector<MarkSlot> old(size);
  old.swap(mark_slots_);
  mark_shift_ = 32 - std::countr_zero(size);
  mark_count_ = 0;
  for (const MarkSlot& e : old)
    if (mark_stamp_ != 0 && (e.tag & ~3u) == mark_stamp_) set_mark<Sharing::kSlab>(e.cell, e.tag & 3);
}

// (cell_marks_ keeps its size: covering more cells is harmless, and resizing it would
// write it.)
template <ConflictTest3 C>
void Builder3<C>::trim() {
  dt.tds_.tet.resize(4 * used_cells_);
  dt.tds_.adj.resize(4 * used_cells_);
}

template <ConflictTest3 C>
Builder3<C>::Builder3(detail::Triangulation3& target, std::span<const double> xyz,
                      std::span<const std::uint32_t> insertion_order, unsigned threads)
    : dt(target), bulk_(true), points_(insertion_order.size()), conflict_(nullptr) {
  const std::size_t n = insertion_order.size();
  xyz_.reserve(3 * n);
  detail::advise_huge_pages(xyz_);
  if (threads > 1) detail::populate_pages(xyz_.data(), 3 * n * sizeof(double), threads);
  xyz_.resize(3 * n);
  // Data far from unit scale (1e-200, 1e+200) would defeat the floating-point filters
  // (underflow, overflow) and send every predicate down the exact path. Scaling every
  // coordinate by one power of two is exact within the kernel's range and changes the
  // sign of no predicate, so the copy is brought near 1. (The target has the largest
  // magnitude of its points already.)
  const double largest = dt.largest_magnitude_;
  const int shift =
      largest == 0.0 || (largest > 0x1p-100 && largest < 0x1p100) ? 0 : -std::ilogb(largest);
  auto scaled = [shift](double x) { return shift == 0 ? x : std::ldexp(x, shift); };
  // The gather in insertion order (random reads), with the range of each axis and whether
  // every coordinate is an integer (for small_integers_).
  double low_x = INFINITY, low_y = INFINITY, low_z = INFINITY;
  double high_x = -INFINITY, high_y = -INFINITY, high_z = -INFINITY;
  bool integers = true;
  double* out = xyz_.data();
  const auto count = static_cast<std::ptrdiff_t>(n);
#pragma omp parallel for num_threads(static_cast<int>(threads)) if (threads > 1) schedule(static) \
    reduction(min : low_x, low_y, low_z) reduction(max : high_x, high_y, high_z) reduction(&& : integers)
  for (std::ptrdiff_t k = 0; k < count; ++k) {
    const double* q = &xyz[3 * std::size_t{insertion_order[static_cast<std::size_t>(k)]}];
    double* r = out + 3 * static_cast<std::size_t>(k);
    for (int j = 0; j < 3; ++j) r[j] = scaled(q[j]);
    integers = integers && r[0] == std::trunc(r[0]) && r[1] == std::trunc(r[1]) && r[2] == std::trunc(r[2]);
    low_x = std::min(low_x, r[0]);
    low_y = std::min(low_y, r[1]);
    low_z = std::min(low_z, r[2]);
    high_x = std::max(high_x, r[0]);
    high_y = std::max(high_y, r[1]);
    high_z = std::max(high_z, r[2]);
  }
  for (int j = 0; j < 3; ++j) apex_[j] = scaled(dt.apex_[j]);
  coords_ = xyz_.data();
  if (!dt.weights_.empty()) {
    // (Weights are squared distances: the coordinates' scaling by 2^shift scales them by
    // 2^(2 shift), which changes no sign either.)
    ranked_weights_.resize(n);
    for (std::size_t k = 0; k < n; ++k) ranked_weights_[k] = std::ldexp(dt.weights_[insertion_order[k]], 2 * shift);
    conflict_ = C(ranked_weights_.data());
  }
  if constexpr (requires { conflict_.small_integers; })
    conflict_.small_integers = dt.dimension_ == 3 && integers && high_x - low_x < 512 && high_y - low_y < 512 &&
                               high_z - low_z < 512;
}

template <ConflictTest3 C>
Builder3<C>::Builder3(detail::Triangulation3& target)
    : dt(target),
      coords_(target.points_.data()),
      conflict_(target.weights_.empty() ? nullptr : target.weights_.data()),
      used_cells_(target.tds_.tet.size() / 4) {
  std::copy(target.apex_, target.apex_ + 3, apex_);
}

template <ConflictTest3 C>
Builder3<C>::Builder3(Builder3& main, std::uint8_t tag)
    : dt(main.dt),
      tag_(tag),
      worker_(true),
      bulk_(main.bulk_),
      points_(main.points_),
      coords_(main.coords_),
      conflict_(main.conflict_) {
  std::copy(main.apex_, main.apex_ + 3, apex_);
  walk_random_ ^= std::uint64_t{tag} * 0x9e3779b97f4a7c15ull;
  held_.reserve(512);
}

template <ConflictTest3 C>
void Builder3<C>::merge_duplicate(std::uint32_t v, std::uint32_t w) {
  ++merged_;
  // Dynamic: v is the newest input, w its vertex. Bulk: which comes first in the input is
  // settled at the end. The points are equal and the perturbation is lexicographic, so
  // which of them is the vertex changes no predicate.
  if (bulk_) merged_onto_.push_back({v, w});
  else dt.vertex_of_input_[v] = w;
}

// The boundary is a triangulated sphere around p: each of its edges is in two boundary
// triangles, and the new cells on those meet across the facet spanned by the edge and p,
// which each of them sees with the edge in the opposite direction. So every such facet is
// entered in a small hash table under its directed edge, then linked to the facet entered
// under the reversed edge. (Turning around each edge through the old cavity takes fewer
// instructions, but its loops end unpredictably; so does a table that links an edge on
// its second visit. Here almost every probe hits its slot at once.)
template <ConflictTest3 C>
void Builder3<C>::link_new_cells() {
  const std::size_t entries = 3 * boundary_.size;
  std::size_t slots = std::max<std::size_t>(edge_slots_.size(), 512);
  while (slots < 4 * entries) slots *= 2;
  if (slots != edge_slots_.size() || ++edge_stamp_ == 0) {
    edge_slots_.assign(slots, EdgeSlot{0, 0, 0});
    edge_stamp_ = 1;
  }
  const int shift = 64 - std::countr_zero(slots);
  const std::size_t mask = slots - 1;
  const std::uint32_t stamp = edge_stamp_;
  EdgeSlot* table = edge_slots_.data();
  auto slot_of = [shift](std::uint64_t edge) {
    return static_cast<std::size_t>((edge * 0x9e3779b97f4a7c15ull) >> shift);
  };
  // A new cell with the new vertex at position f has the boundary triangle u0 u1 u2 at the
  // positions kFacetVertex[f] = x0 x1 x2; its facet x_k holds the edge u_{k+2} -> u_{k+1},
  // directed as the facet is seen counter-clockwise from outside, after the new vertex.
  auto edge = [](std::uint32_t from, std::uint32_t to) { return std::uint64_t{from} << 32 | to; };
  const std::uint32_t* tet = dt.tds_.tet.data();
  for (const std::uint32_t f : boundary_) {
    const std::uint32_t* c = tet + 4 * std::size_t{f >> 2};
    const std::uint8_t* x = Tds3::kFacetVertex[f & 3];
    const std::uint32_t u0 = c[x[0]], u1 = c[x[1]], u2 = c[x[2]];
    auto enter = [&](std::uint64_t e, std::uint32_t j) {
      std::size_t s = slot_of(e);
      while (table[s].stamp == stamp) s = (s + 1) & mask;
      table[s] = {e, (f & ~3u) | j, stamp};
    };
    enter(edge(u2, u1), x[0]);
    enter(edge(u0, u2), x[1]);
    enter(edge(u1, u0), x[2]);
  }
  std::uint32_t* adj = dt.tds_.adj.data();
  for (const std::uint32_t f : boundary_) {
    const std::uint32_t* c = tet + 4 * std::size_t{f >> 2};
    const std::uint8_t* x = Tds3::kFacetVertex[f & 3];
    const std::uint32_t u0 = c[x[0]], u1 = c[x[1]], u2 = c[x[2]];
    // The cell across holds the same edge reversed.
    auto join = [&](std::uint64_t reversed, std::uint32_t j) {
      std::size_t s = slot_of(reversed);
      for (std::size_t probes = 0; (table[s].edge != reversed) | (table[s].stamp != stamp); ++probes) {
        if (probes == mask) throw Error("Delaunay3: the cavity boundary is not a closed surface");
        s = (s + 1) & mask;
      }
      adj[(f & ~std::size_t{3}) + j] = table[s].facet;
    };
    join(edge(u1, u2), x[0]);
    join(edge(u2, u0), x[1]);
    join(edge(u0, u1), x[2]);
  }
}

template <ConflictTest3 C>
template <typename Builder3<C>::Sharing S>
std::uint32_t Builder3<C>::insert_impl(std::uint32_t v, std::uint32_t hint) {
  constexpr bool kOwners = S == Sharing::kOwnerBytes, kSlab = S == Sharing::kSlab;
  const double* p = point(v);
  std::uint32_t t0;
  if constexpr (kSlab) {
    // The hint is a cell of this worker's (or the start its pass found), so it is live.
    t0 = visibility_walk3(
        dt.tds_.tet.data(), dt.tds_.adj.data(), [this](std::uint32_t u) { return point(u); }, p, hint, walk_random_,
        [this](std::uint32_t t) { return in_slab(cell(t)); });
    if (t0 == kNone) return kNone;
  } else if constexpr (kOwners) {
    // A live start the worker holds: its hint, unless another thread freed or holds it;
    // then some other cell that was there before the round.
    for (int attempt = 0; !acquire(hint) || cell(hint)[0] == kFree; ++attempt) {
      release_held();
      if (attempt == 32) return kNone;
      hint = static_cast<std::uint32_t>(detail::xorshift(walk_random_) % stable_cells_);
    }
    t0 = visibility_walk3(
        dt.tds_.tet.data(), dt.tds_.adj.data(), [this](std::uint32_t u) { return point(u); }, p, hint, walk_random_,
        [this](std::uint32_t t) { return acquire(t); });
    if (t0 == kNone) {
      release_held();
      return kNone;
    }
  } else {
    t0 = locate(p, hint);
  }
  const std::uint32_t* c0 = cell(t0);
  if (Tds3::infinite_index(c0) < 0)
    for (int i = 0; i < 4; ++i)
      if (detail::same_point(point(c0[i]), p) && conflict_.duplicate(v, c0[i])) {
        merge_duplicate(v, c0[i]);
        if constexpr (kOwners) release_held();
        return t0;
      }
  if constexpr (C::kHides) {
    if constexpr (kOwners) {
      // (The test of an infinite cell reads the finite cell across.)
      const int infinite = Tds3::infinite_index(c0);
      if (infinite >= 0 && !acquire(dt.tds_.adj[4 * std::size_t{t0} + static_cast<std::size_t>(infinite)] >> 2)) {
        release_held();
        return kNone;
      }
    }
    // In conflict with no cell iff not with the one containing it (the conflict zone, when
    // there is one, contains p: seed 000's lower hull of the lifted points seen from below).
    if (!in_conflict(t0, p, v)) {
      hidden_.push_back(v);
      if constexpr (kOwners) release_held();
      return t0;
    }
  }
  assert(in_conflict(t0, p, v));

  // Search of the conflict zone (connected: it is star-shaped from p), breadth first
  // through the cavity list itself. Cells found not in conflict are marked too, so that
  // each is tested once. For each cavity cell, its unmarked neighbours are gathered first,
  // then tested; the outcomes steer counts, not branches.
  std::uint32_t* adj = dt.tds_.adj.data();
  cavity_.size = boundary_.size = 0;
  cavity_.make_room(1);
  if constexpr (kSlab) {
    start_marks();
    mark_room(1);
  }
  set_mark<S>(t0, kInCavity);
  cavity_.items[0] = t0;
  cavity_.size = 1;
  for (std::size_t next = 0; next < cavity_.size; ++next) {
    cavity_.make_room(4);
    boundary_.make_room(4);
    if constexpr (kSlab) mark_room(4);
    std::uint32_t* cavity = cavity_.items.data();
    std::uint32_t* boundary = boundary_.items.data();
    const std::uint32_t t = cavity[next];
    std::uint32_t untested[4];
    std::uint32_t count = 0;
    for (std::uint32_t i = 0; i < 4; ++i) {
      const std::uint32_t n = adj[4 * std::size_t{t} + i] >> 2;
      // The neighbour's adjacency is read if it joins the cavity, written if not.
      __builtin_prefetch(adj + 4 * std::size_t{n});
      __builtin_prefetch(cell(n));
      if constexpr (kOwners)
        if (!acquire(n)) {
          abandon<S>();
          return kNone;
        }
      const std::uint32_t m = mark<S>(n);
      untested[count] = i;
      count += m == 0;
      boundary[boundary_.size] = t << 2 | i;
      boundary_.size += m == kRejected;
    }
    for (std::uint32_t k = 0; k < count; ++k) {
      const std::uint32_t i = untested[k];
      const std::uint32_t n = adj[4 * std::size_t{t} + i] >> 2;
      // (Checked here rather than with the cell above: reading the cell there would wait for
      // its cache line, here it has arrived.)
      if constexpr (kOwners) {
        // An infinite cell's conflict test reads the finite cell across its hull triangle.
        const int infinite = Tds3::infinite_index(cell(n));
        if (infinite >= 0 && !acquire(adj[4 * std::size_t{n} + static_cast<std::size_t>(infinite)] >> 2)) {
          abandon<S>();
          return kNone;
        }
      }
      if constexpr (kSlab)
        if (!in_slab(cell(n))) {  // (the marked cells passed this before)
          abandon<S>();
          return kNone;
        }
      const bool conflict = in_conflict(n, p, v);
      set_mark<S>(n, kRejected - std::uint32_t{conflict});  // kInCavity if in conflict
      cavity[cavity_.size] = n;
      cavity_.size += conflict;
      boundary[boundary_.size] = t << 2 | i;
      boundary_.size += !conflict;
    }
  }

  const std::size_t k = boundary_.size;
  if constexpr (kOwners || kSlab) {
    // Cells for the new ones, before the first write: the worker's own free cells, then the
    // shared reserve. If that runs out, the insertion is left for later.
    while (own_free_.size() < k) {
      if (chunk_next_ == chunk_end_) {
        // A run of cells at a time: one atomic step per run, and runs of different
        // workers share no cache line.
        chunk_next_ = next_cell_->fetch_add(kChunk, std::memory_order_relaxed);
        chunk_end_ = std::min(chunk_next_ + kChunk, cell_limit_);
        if (chunk_next_ >= cell_limit_) {
          chunk_next_ = chunk_end_ = 0;
          out_of_cells_ = true;
          abandon<S>();
          return kNone;
        }
      }
      const std::size_t t = chunk_next_++;
      if constexpr (kOwners) owner(t).store(tag_, std::memory_order_relaxed);
      dt.tds_.tet[4 * t] = kFree;
      own_free_.push_back(static_cast<std::uint32_t>(t));
    }
  }

  if constexpr (C::kHides) hide_swallowed_vertices();

  // The new cells, one per boundary facet, joined to the cells beyond it. They take slots
  // freed by earlier insertions: the cavity's own cells are read below, and freed after.
  std::uint32_t last = kNone;
  for (std::uint32_t& f : boundary_) {
    std::uint32_t t;
    if constexpr (kOwners || kSlab) {
      t = own_free_.back();
      own_free_.pop_back();
      if constexpr (kOwners) held_.push_back(t);  // released with the others below
    } else {
      t = new_cell();
    }
    std::uint32_t* c = &dt.tds_.tet[4 * std::size_t{t}];
    const std::uint32_t facet = f & 3;
    std::copy(cell(f >> 2), cell(f >> 2) + 4, c);
    c[facet] = v;
    finite_delta_ += !Tds3::has_infinite(c);
    const std::uint32_t outside = dt.tds_.adj[f];
    clear_mark<S>(outside >> 2);  // found not in conflict
    link(t << 2 | facet, outside);  // the other three: link_new_cells
    f = t << 2 | facet;
    last = t;
  }
  link_new_cells();
  // The cavity's cells are free (marked for the exports and for stale hints).
  for (const std::uint32_t t : cavity_) {
    finite_delta_ -= !Tds3::has_infinite(cell(t));
    dt.tds_.tet[4 * std::size_t{t}] = kFree;
    if constexpr (kOwners || kSlab) {
      if constexpr (kOwners) owner(t).store(tag_, std::memory_order_relaxed);  // kept, without its mark
      own_free_.push_back(t);
    } else {
      clear_mark(t);
      dt.tds_.free_slots.push_back(t);
    }
  }
  if constexpr (kOwners) {
    // The rest goes back, after every write (release order), except free cells and cells
    // inside the worker's slab (but not on the hull: points of other slabs beyond it may
    // see them).
    for (const std::uint32_t t : held_) {
      const std::uint32_t* c = cell(t);
      if (c[0] == kFree || (in_slab(c) && !Tds3::has_infinite(c))) owner(t).store(tag_, std::memory_order_relaxed);
      else owner(t).store(0, std::memory_order_release);
    }
    held_.clear();
  }
  return last;
}

template <ConflictTest3 C>
void Builder3<C>::hide_swallowed_vertices() {
  // The boundary's vertices go into a small set; a vertex of the cavity's cells that is not
  // in it yet is on no boundary facet: swallowed (entered too, so that it counts once).
  // (Sorting the two lists instead took 40% of the weighted build.)
  std::size_t size = 64;
  while (size < 2 * (3 * boundary_.size + 4 * cavity_.size)) size *= 2;
  if (vertex_slots_.size() < size) {
    vertex_slots_.assign(size, 0);
    vertex_stamp_ = 0;
  }
  if (++vertex_stamp_ == 0) {
    std::fill(vertex_slots_.begin(), vertex_slots_.end(), 0);
    vertex_stamp_ = 1;
  }
  const std::size_t mask = vertex_slots_.size() - 1;
  const std::uint64_t tag = std::uint64_t{vertex_stamp_} << 32;
  auto enter = [&](std::uint32_t v) {  // whether v was not in the set
    for (std::size_t h = (v * 0x9E3779B1u) & mask;; h = (h + 1) & mask) {
      const std::uint64_t e = vertex_slots_[h];
      if ((e >> 32) != vertex_stamp_) {
        vertex_slots_[h] = tag | v;
        return true;
      }
      if (static_cast<std::uint32_t>(e) == v) return false;
    }
  };
  for (const std::uint32_t f : boundary_)
    for (const std::uint8_t x : Tds3::kFacetVertex[f & 3]) enter(cell(f >> 2)[x]);
  for (const std::uint32_t t : cavity_)
    for (int i = 0; i < 4; ++i)
      if (const std::uint32_t u = cell(t)[i]; u < kApex && enter(u)) hidden_.push_back(u);
}

template <ConflictTest3 C>
void Builder3<C>::build(std::span<const std::uint32_t> first, unsigned threads) {
  const std::uint32_t n32 = static_cast<std::uint32_t>(points_);
  const std::size_t n = n32;
  // About 6.7 n cells for uniform points (and fewer for most inputs): reserved once so that
  // the insertion loop allocates nothing.
  const std::size_t expected = n + n / 8 * 53 + 64;
  dt.tds_.tet.reserve(4 * expected);
  dt.tds_.adj.reserve(4 * expected);
  dt.cell_marks_.reserve(expected / 32 + 1);
  detail::advise_huge_pages(dt.tds_.tet);
  detail::advise_huge_pages(dt.tds_.adj);

  std::uint32_t v[4] = {first[0], first[1], first[2], first.size() > 3 ? first[3] : kApex};
  if (orient3d(point(v[0]), point(v[1]), point(v[2]), point(v[3])) < 0) std::swap(v[0], v[1]);
  assert(orient3d(point(v[0]), point(v[1]), point(v[2]), point(v[3])) > 0);
  std::uint32_t cells[5];
  cells[0] = new_cell();
  std::copy(v, v + 4, &dt.tds_.tet[4 * std::size_t{cells[0]}]);
  ++finite_delta_;
  for (std::uint32_t i = 0; i < 4; ++i) {
    // Beyond facet i: its triangle reversed (counter-clockwise seen from inside), then the
    // infinite vertex.
    const std::uint8_t* f = Tds3::kFacetVertex[i];
    const std::uint32_t t = new_cell();
    std::uint32_t* c = &dt.tds_.tet[4 * std::size_t{t}];
    c[0] = v[f[0]];
    c[1] = v[f[2]];
    c[2] = v[f[1]];
    c[3] = kInfinite;
    cells[i + 1] = t;
  }
  // Link facets with equal vertex sets.
  for (int a = 0; a < 5; ++a)
    for (std::uint32_t i = 0; i < 4; ++i)
      for (int b = a + 1; b < 5; ++b)
        for (std::uint32_t j = 0; j < 4; ++j) {
          const std::uint32_t* ca = cell(cells[a]);
          const std::uint32_t* cb = cell(cells[b]);
          std::uint32_t fa[3], fb[3], ka = 0, kb = 0;
          for (std::uint32_t q = 0; q < 4; ++q) {
            if (q != i) fa[ka++] = ca[q];
            if (q != j) fb[kb++] = cb[q];
          }
          std::sort(fa, fa + 3);
          std::sort(fb, fb + 3);
          if (std::equal(fa, fa + 3, fb)) link(cells[a] << 2 | i, cells[b] << 2 | j);
        }

  // Round by round of the insertion order (brio_round_offsets); the large rounds, after the
  // start's points, in parallel. Points within a round follow the Hilbert curve, so the
  // workers, each given a stretch of it, meet only where their stretches touch.
  std::uint32_t hint = cells[0];
  const std::uint32_t last_first = *std::max_element(first.begin(), first.end());
  const std::vector<std::uint32_t> rounds = brio_round_offsets(n);
  for (std::size_t r = 0; r + 1 < rounds.size(); ++r) {
    std::uint32_t begin = rounds[r];
    const std::uint32_t end = rounds[r + 1];
    if (threads > 1 && begin > last_first && end - begin >= kParallelRound) {
      hint = insert_parallel(begin, end, threads, hint);
      continue;
    }
    for (; begin < end; ++begin)
      if (std::find(first.begin(), first.end(), begin) == first.end()) hint = insert(begin, hint);
  }
  dt.walk_start_ = hint;

  trim();
  coords_ = nullptr;
}

template <ConflictTest3 C>
void Builder3<C>::renumber(std::vector<std::uint32_t>& order, unsigned threads) {
  std::uint32_t* tet = dt.tds_.tet.data();
  const std::ptrdiff_t entries = static_cast<std::ptrdiff_t>(dt.tds_.tet.size());
#pragma omp parallel for num_threads(static_cast<int>(threads)) if (threads > 1) schedule(static)
  for (std::ptrdiff_t k = 0; k < entries; ++k)
    if (tet[k] < kApex) tet[k] = order[tet[k]];
  // Merged points in input indices: each names the vertex it met, the first of its class
  // inserted (r).
  for (auto& [from, to] : merged_onto_) {
    from = order[from];
    to = order[to];
  }
  for (std::uint32_t& h : hidden_) h = order[h];
  // The order's storage becomes vertex_of_input (peak memory).
  auto& rep = dt.vertex_of_input_;
  rep = std::move(order);
  std::iota(rep.begin(), rep.end(), 0u);
  if (merged_onto_.empty()) return;
  // r collects the smallest input index of its class (m), then each member follows r to m.
  for (const auto& [from, to] : merged_onto_) rep[from] = to;
  for (const auto& [from, to] : merged_onto_) rep[to] = std::min(rep[to], from);
  bool renamed = false;
  for (const auto& [from, to] : merged_onto_) {
    rep[from] = rep[rep[from]];
    renamed |= rep[to] != to;
  }
  // Classes whose vertex is not their first input: the cells take that input's index.
  if (renamed) {
    for (std::uint32_t& u : dt.tds_.tet)
      if (u < kApex) u = rep[u];
    for (std::uint32_t& h : hidden_) h = rep[h];
  }
}

// The members defined here, one by one (an explicit instantiation of the whole class
// would emit every inline member too).
#define TESSERA_BUILDER3(C)                                                                                      \
  template Builder3<C>::Builder3(detail::Triangulation3&, std::span<const double>, std::span<const std::uint32_t>, \
                                 unsigned);                                                                      \
  template Builder3<C>::Builder3(detail::Triangulation3&);                                                       \
  template Builder3<C>::Builder3(Builder3&, std::uint8_t);                                                       \
  template bool Builder3<C>::infinite_conflict(std::uint32_t, const double*, std::uint32_t) const;               \
  template std::uint32_t Builder3<C>::locate(const double*, std::uint32_t);                                      \
  template std::uint32_t Builder3<C>::grow_cells();                                                              \
  template void Builder3<C>::grow_marks(std::size_t);                                                            \
  template void Builder3<C>::trim();                                                                             \
  template void Builder3<C>::merge_duplicate(std::uint32_t, std::uint32_t);                                      \
  template void Builder3<C>::link_new_cells();                                                                   \
  template void Builder3<C>::hide_swallowed_vertices();                                                          \
  template void Builder3<C>::build(std::span<const std::uint32_t>, unsigned);                                    \
  template void Builder3<C>::renumber(std::vector<std::uint32_t>&, unsigned);                                    \
  template std::uint32_t Builder3<C>::insert_impl<Builder3<C>::Sharing::kAlone>(std::uint32_t, std::uint32_t);   \
  template std::uint32_t Builder3<C>::insert_impl<Builder3<C>::Sharing::kOwnerBytes>(std::uint32_t, std::uint32_t); \
  template std::uint32_t Builder3<C>::insert_impl<Builder3<C>::Sharing::kSlab>(std::uint32_t, std::uint32_t);

}  // namespace tessera
