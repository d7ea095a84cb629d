// Incremental construction of a Delaunay3: spatial order, visibility walk, Bowyer-Watson
// cavity (seed 001: the conflict zone of a new point is the set of tetrahedra whose
// circumsphere contains it; it is star-shaped from the point, so joining its boundary
// triangles to the point keeps the triangulation Delaunay).
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "kernel/xorshift.hpp"
#include "conflict.hpp"
#include "tessera/predicates.hpp"
#include "tessera/triangulation3.hpp"

namespace tessera {

// The builder works on explicit state (the target's arrays and its own scratch), so that
// several of them can work on one triangulation: the parallel build runs one per thread
// (parallel.cpp), sharing the triangulation in one of two ways (Sharing). Either way an
// insertion that meets a cell it may not touch gives up before its first write, changing
// nothing, and is retried later.
//
// Bulk construction numbers vertices in insertion order, with their coordinates copied in
// that order: consecutive insertions then touch neighbouring memory, which is what makes a
// spatial order pay off beyond the cache sizes. The result is renumbered to input indices
// at the end (the perturbation is lexicographic, so numbering is free). After construction
// the same machinery serves dynamic insertion, with input indices and the object's own
// coordinates.
//
// The conflict test C (conflict.hpp) is the only geometry in which the triangulations
// differ: Delaunay3Builder for Delaunay3, Builder3<PowerTest3> for weighted points.
template <ConflictTest3 C>
struct Builder3 {
  static_assert(kApex < kFree && kApex < kInfinite);

  // Bulk construction of every point of xyz, in the given order (copied with it, so the
  // order may be freed after); dimension 2 (target.apex_ set) or 3.
  // The weights, if any, are target.weights_ (input order).
  Builder3(detail::Triangulation3& target, std::span<const double> xyz, std::span<const std::uint32_t> insertion_order,
           unsigned threads = 1);
  // Dynamic use on an existing triangulation of dimension 2 or 3.
  explicit Builder3(detail::Triangulation3& target);
  // A concurrent worker beside `main` (sharing its coordinates), tagged 1..63.
  Builder3(Builder3& main, std::uint8_t tag);

  // Fills dt's cells, numbered by insertion rank. `first` holds the positions in the
  // insertion order of an affinely independent start (three in dimension 2).
  void build(std::span<const std::uint32_t> first, unsigned threads = 1);
  // Then back to input indices, with the insertion order, whose storage becomes
  // vertex_of_input.
  void renumber(std::vector<std::uint32_t>& insertion_order, unsigned threads = 1);

  const double* point(std::uint32_t v) const {
    return v == kApex ? apex_ : coords_ + 3 * std::size_t{v};
  }
  const std::uint32_t* cell(std::uint32_t t) const { return &dt.tds_.tet[4 * std::size_t{t}]; }

  // Cell containing p (closed), or an infinite cell whose hull triangle p is strictly
  // beyond; walks from `start` across facets that separate it from p.
  std::uint32_t locate(const double* p, std::uint32_t start);
  // Whether p (of vertex v) is in conflict with t (Delaunay: in its circumsphere). For an
  // infinite cell: strictly beyond its hull triangle, or in its plane and in conflict with
  // the finite cell across it, which decides exactly with the same perturbation (the limit
  // of the sphere as the infinite vertex recedes: in the plane, the test of the triangle).
  [[gnu::always_inline]] bool in_conflict(std::uint32_t t, const double* p, std::uint32_t v) const {
    const std::uint32_t* c = cell(t);
    // One test for the common case, four finite vertices none of which is the apex: the
    // special ids are the largest, so any of them makes the bitwise or at least kApex
    // (a finite cell with huge ids may go the general way too, which is only slower).
    if ((c[0] | c[1] | c[2] | c[3]) < kApex) [[likely]] {
      const double* q = coords_;
      return conflict_.in_conflict(q + 3 * std::size_t{c[0]}, q + 3 * std::size_t{c[1]}, q + 3 * std::size_t{c[2]},
                            q + 3 * std::size_t{c[3]}, p, c, v);
    }
    if (Tds3::infinite_index(c) < 0) return finite_conflict(t, p, v);
    return infinite_conflict(t, p, v);
  }
  bool infinite_conflict(std::uint32_t t, const double* p, std::uint32_t v) const;
  bool finite_conflict(std::uint32_t t, const double* p, std::uint32_t v) const {
    const std::uint32_t* c = cell(t);
    return conflict_.in_conflict(point(c[0]), point(c[1]), point(c[2]), point(c[3]), p, c, v);
  }
  // How an insertion shares the triangulation with other threads.
  enum class Sharing {
    kAlone,
    // A worker owns every cell it reads or writes: it acquires each one (an atomic byte per
    // cell naming its owner) before reading it. Before its first write it holds the walk's
    // cells, the cavity and the cells around it, so no other thread can see a half-made
    // change.
    kOwnerBytes,
    // A worker with a slab of space, among workers with disjoint slabs, reads only cells
    // whose vertices are all in its slab, and their neighbours, and writes only the former.
    // No other worker writes either (a neighbour has three vertices in this slab, so it is
    // in no other): nothing is locked, and no memory per cell is needed.
    kSlab,
  };
  // Inserts vertex v; returns a cell incident to it (the next walk's start), or, when v is
  // hidden, the cell containing it.
  std::uint32_t insert(std::uint32_t v, std::uint32_t hint) { return insert_impl<Sharing::kAlone>(v, hint); }
  // The same for a worker: kNone when it gave up (then nothing was changed and v is to be
  // inserted later).
  template <Sharing S>
  std::uint32_t insert_impl(std::uint32_t v, std::uint32_t hint);
  // Cell ids are below this (adjacencies pack 4 * cell + facet in 32 bits).
  static constexpr std::size_t kMaxCells = std::size_t{1} << 30;
  // Inserts the points of ranks [begin, end) with `threads` workers (parallel.cpp); rounds
  // smaller than this go one by one.
  static constexpr std::uint32_t kParallelRound = 2048;
  std::uint32_t insert_parallel(std::uint32_t begin, std::uint32_t end, unsigned threads, std::uint32_t hint);
  // Ranks [begin, end), or those listed (ascending).
  struct Ranks {
    std::uint32_t begin = 0, end = 0;
    std::span<const std::uint32_t> list;
    std::size_t size() const { return list.empty() ? end - begin : list.size(); }
    std::uint32_t operator[](std::size_t k) const {
      return list.empty() ? begin + static_cast<std::uint32_t>(k) : list[k];
    }
  };
  // Passes of `threads` workers (S: kOwnerBytes or kSlab) over `ranks`, one worker per slab
  // along `axis` (equal shares of the points), each taking its points in the order given,
  // until `keep` or fewer are left, or too few for another pass. Returns the points given
  // back and those left, ascending.
  struct SlabPasses {
    int axis = 0;
    std::size_t keep = 0;
    std::uint8_t* owners = nullptr;  // kOwnerBytes: one per cell up to `most`
    std::size_t most = kMaxCells;    // cells the reserves may reach
  };
  template <Sharing S>
  std::vector<std::uint32_t> insert_in_slabs(const Ranks& ranks, unsigned threads, std::uint32_t& hint,
                                             const SlabPasses& how, std::vector<std::uint32_t>* left = nullptr);
  // Fewer points than this left for a pass go one by one.
  static constexpr std::size_t kParallelRest = 256;
  // Their parts (parallel.cpp).
  using Workers = std::vector<std::unique_ptr<Builder3>>;
  void grow_to(std::size_t limit, unsigned threads);
  Workers make_workers(unsigned threads, std::uint8_t* owners, std::atomic<std::size_t>& next);
  void join_workers(const Workers& workers, std::size_t next, std::size_t limit);
  std::uint32_t live_cell(std::span<const std::uint32_t> last) const;

  // A free slot, else the next unused one; the arrays grow in the out-of-line part (the
  // insertion loop takes about 27 cells per point: this stays inlined there).
  std::uint32_t new_cell() {
    if (!dt.tds_.free_slots.empty()) [[likely]] {
      const std::uint32_t t = dt.tds_.free_slots.back();
      dt.tds_.free_slots.pop_back();
      return t;
    }
    if (4 * (used_cells_ + 1) <= dt.tds_.tet.size()) return static_cast<std::uint32_t>(used_cells_++);
    return grow_cells();
  }
  std::uint32_t grow_cells();
  // Facet codes as stored in adj (tds3.hpp).
  void link(std::uint32_t h, std::uint32_t g) { dt.tds_.link(Facet::from_code(h), Facet::from_code(g)); }
  // Point v equals vertex w: v is merged onto w (renumber() then makes the smallest input
  // index of each class its vertex).
  void merge_duplicate(std::uint32_t v, std::uint32_t w);
  // C::kHides: the vertices of the cavity's cells that are on none of its boundary facets
  // go to hidden_ (the cavity took all their cells).
  void hide_swallowed_vertices();

  detail::Triangulation3& dt;
  // Workers: the owner bytes (kOwnerBytes: owner tag in the low 6 bits, the cavity marks in
  // the top 2 while owned), this worker's tag, the cells it holds, its own free cells (kept
  // owned, so that nobody else walks into them), and the cells it may take from the shared
  // reserve [*next_cell_, cell_limit_).
  // (Plain bytes reached through std::atomic_ref, so that the array can be mapped zeroed:
  // the pages of cells a round never reaches are then never resident; parallel.cpp.)
  std::uint8_t* owner_ = nullptr;
  std::atomic_ref<std::uint8_t> owner(std::size_t t) const { return std::atomic_ref<std::uint8_t>(owner_[t]); }
  bool out_of_cells_ = false;  // the pass's reserve ran out
  std::uint8_t tag_ = 0;
  std::vector<std::uint32_t> held_, own_free_;
  std::atomic<std::size_t>* next_cell_ = nullptr;
  std::size_t cell_limit_ = 0;
  static constexpr std::size_t kChunk = 1024;
  // The worker's slab: lo <= coordinate `slab_axis_` < hi (x for kOwnerBytes). A live
  // cell is in it if its points are; the infinite vertex and the apex of dimension 2 count
  // as in every slab (a cell has at most two of those, so each facet has a point, and a
  // neighbour of a cell in one slab is still in no other). kOwnerBytes: cells in its slab
  // stay held from the first touch to the end of the round (no other worker's points are
  // near them), so the worker takes them without a locked instruction after the first time.
  double slab_lo_ = 0.0, slab_hi_ = 0.0;
  int slab_axis_ = 0;
  bool in_slab(const double* p) const { return p[slab_axis_] >= slab_lo_ && p[slab_axis_] < slab_hi_; }
  bool in_slab(const std::uint32_t* c) const {
    for (int i = 0; i < 4; ++i) {
      if (c[i] < kApex) [[likely]] {
        if (!in_slab(point(c[i]))) return false;
      } else if (c[i] == kFree) {
        return false;
      }
    }
    return true;
  }
  std::size_t chunk_next_ = 0, chunk_end_ = 0;  // the run of reserve cells being used
  std::size_t stable_cells_ = 0;  // cells made before the round: safe to try as starts
  bool worker_ = false;
  bool acquire(std::uint32_t t) {
    // A plain load first: most calls meet a cell this worker holds already, and a locked
    // instruction would wait for every load in flight.
    std::uint8_t expected = owner(t).load(std::memory_order_relaxed);
    if (expected != 0) return (expected & 63) == tag_;
    if (owner(t).compare_exchange_strong(expected, tag_, std::memory_order_acquire)) {
      held_.push_back(t);
      return true;
    }
    return (expected & 63) == tag_;
  }
  void release_held() {
    for (const std::uint32_t t : held_) owner(t).store(0, std::memory_order_release);
    held_.clear();
  }
  // Gives up an insertion during its cavity search: the marks go (of the cavity and of the
  // cells found not in conflict, beyond the boundary facets found so far), then what it
  // took.
  template <Sharing S>
  void abandon() {
    for (const std::uint32_t t : cavity_) clear_mark<S>(t);
    for (const std::uint32_t f : boundary_) clear_mark<S>(dt.tds_.adj[f] >> 2);
    if constexpr (S == Sharing::kOwnerBytes) release_held();
  }
  bool bulk_ = false;  // vertices numbered by insertion rank (else by input index)
  std::size_t points_ = 0;
  // Bulk: coordinates in insertion order; after the build, their storage becomes the
  // object's copy of the points (its pages are resident already: memory that is new to
  // the process costs more than copying into it).
  std::vector<double> xyz_;
  const double* coords_ = nullptr;              // xyz_, or dt.points_ when dynamic
  // Bulk: the weights in insertion order, if any.
  std::vector<double> ranked_weights_;
  C conflict_;
  // Vertices in no cell (C::kHides): inserted in conflict with none, or whose last cell a
  // cavity took; bulk: ranks, input indices after renumber().
  std::vector<std::uint32_t> hidden_;
  // Scratch of hide_swallowed_vertices: an open-addressing set of vertex ids, each entry
  // tagged with the insertion's stamp (stamp << 32 | id), so that it is never cleared.
  std::vector<std::uint64_t> vertex_slots_;
  std::uint32_t vertex_stamp_ = 0;
  double apex_[3] = {0.0, 0.0, 0.0};            // dimension 2: the apex, scaled like coords_
  // Cavity marks, two bits per cell, in cell_marks_. A kOwnerBytes worker keeps them in the
  // owner bytes of the cells it holds. A kSlab worker keeps those of the insertion at hand in
  // a small table of its own (a word of cell_marks_ holds other workers' cells too; and the
  // last part of the build then leaves cell_marks_ alone, so that its pages are never
  // resident at the peak): open addressing by cell, each entry tagged with the insertion's
  // stamp, so that older ones count as empty and nothing is ever cleared. (Its probe loops
  // branch unpredictably: alone, the bitmap is faster.)
  static constexpr std::uint32_t kInCavity = 1, kRejected = 2;
  struct MarkSlot {
    std::uint32_t cell = 0, tag = 0;  // tag: stamp | mark
  };
  std::vector<MarkSlot> mark_slots_;  // a power of two of them, at most a quarter in use
  int mark_shift_ = 32;               // 32 - log2(size)
  std::uint32_t mark_stamp_ = 0;      // a multiple of 4; 0: no entries
  std::size_t mark_count_ = 0;
  std::size_t mark_slot(std::uint32_t t) const { return (t * 0x9E3779B1u) >> mark_shift_; }
  void start_marks() {
    mark_stamp_ += 4;
    mark_count_ = 0;
    if (mark_stamp_ == 0) [[unlikely]] {
      for (MarkSlot& e : mark_slots_) e.tag = 0;
      mark_stamp_ = 4;
    }
  }
  void mark_room(std::size_t k) {
    if (4 * (mark_count_ + k) > mark_slots_.size()) [[unlikely]] grow_marks(k);
  }
  void grow_marks(std::size_t k);
  template <Sharing S = Sharing::kAlone>
  std::uint32_t mark(std::uint32_t t) const {
    if constexpr (S == Sharing::kOwnerBytes) return owner(t).load(std::memory_order_relaxed) >> 6;
    if constexpr (S == Sharing::kSlab) {
      const std::size_t mask = mark_slots_.size() - 1;
      for (std::size_t s = mark_slot(t);; s = (s + 1) & mask) {
        const MarkSlot e = mark_slots_[s];
        if ((e.tag & ~3u) != mark_stamp_) return 0;
        if (e.cell == t) return e.tag & 3;
      }
    }
    return static_cast<std::uint32_t>(dt.cell_marks_[t >> 5] >> (2 * (t & 31))) & 3;
  }
  template <Sharing S = Sharing::kAlone>
  void set_mark(std::uint32_t t, std::uint32_t m) {
    if constexpr (S == Sharing::kOwnerBytes) {
      owner(t).store(static_cast<std::uint8_t>(tag_ | m << 6), std::memory_order_relaxed);
    } else if constexpr (S == Sharing::kSlab) {
      const std::size_t mask = mark_slots_.size() - 1;
      for (std::size_t s = mark_slot(t);; s = (s + 1) & mask) {
        MarkSlot& e = mark_slots_[s];
        if ((e.tag & ~3u) != mark_stamp_) {
          e = {t, mark_stamp_ | m};
          ++mark_count_;
          return;
        }
        if (e.cell == t) {
          e.tag = mark_stamp_ | m;
          return;
        }
      }
    } else {
      dt.cell_marks_[t >> 5] |= std::uint64_t{m} << (2 * (t & 31));
    }
  }
  // Alone, no cell is marked between insertions, and the marks are not read after the
  // cavity search: clearing the mark of one of its cells may clear the whole word. (kSlab:
  // the marks go with the next stamp.)
  template <Sharing S = Sharing::kAlone>
  void clear_mark(std::uint32_t t) {
    if constexpr (S == Sharing::kOwnerBytes) owner(t).store(tag_, std::memory_order_relaxed);
    else if constexpr (S == Sharing::kAlone) dt.cell_marks_[t >> 5] = 0;
  }
  // Duplicates, bulk: (rank, rank of the vertex it was merged onto), in the order found;
  // vertex_of_input is made from them at the end (not held during the build: memory).
  std::vector<std::pair<std::uint32_t, std::uint32_t>> merged_onto_;
  std::ptrdiff_t finite_delta_ = 0;  // finite cells made minus destroyed
  std::size_t merged_ = 0;           // insertions that met an equal vertex
  // The cavity search appends to these without branching on the outcome of each test
  // (the outcomes are unpredictable): every candidate entry is written, and the count
  // advances by the outcome. Room is made before each step.
  template <class T>
  struct Scratch {
    std::vector<T> items;
    std::size_t size = 0;
    void make_room(std::size_t k) {
      if (size + k > items.size()) [[unlikely]]
        items.resize(std::max(2 * items.size(), size + k + 64));
    }
    T* begin() { return items.data(); }
    T* end() { return items.data() + size; }
  };
  Scratch<std::uint32_t> cavity_;
  // The cavity's boundary facets, as 4 * cell + facet of a cavity cell; once the new cells
  // are made, of the new cell on each (the new vertex takes the position of the facet's
  // opposite vertex, so the facet index is the same).
  Scratch<std::uint32_t> boundary_;
  // The new cells' facets through the new vertex, by the boundary edge they hold, directed
  // as seen from outside the cell: the cell across holds it reversed (linking pass 2).
  struct EdgeSlot {
    std::uint64_t edge;
    std::uint32_t facet;  // 4 * cell + facet
    std::uint32_t stamp;  // the slot is in use in the insertion with this stamp
  };
  std::vector<EdgeSlot> edge_slots_;
  std::uint32_t edge_stamp_ = 0;
  void link_new_cells();
  // Cells in use; the arrays grow in chunks (the insertion loop would otherwise resize
  // them cell by cell) and are trimmed to this when the builder is done.
  std::size_t used_cells_ = 0;
  void trim();
  ~Builder3() {
    if (!worker_) trim();
  }
  Builder3(const Builder3&) = delete;
  Builder3& operator=(const Builder3&) = delete;
  std::uint64_t walk_random_ = 0x2545f4914f6cdd1dull;
};

using Delaunay3Builder = Builder3<InSphere3>;

// The walk of locate(), shared with the queries: from cell t across facets whose plane
// separates it from p (visibility walk; terminates in a Delaunay triangulation,
// Edelsbrunner's acyclicity theorem).
// `visit(t)` is called before cell t is read; when it returns false the walk gives up
// (kNone): a worker acquires the cells there, or checks that they are in its slab.
template <class Point, class Visit>
std::uint32_t visibility_walk3(const std::uint32_t* tet, const std::uint32_t* adj, Point point,
                               const double* p, std::uint32_t t, std::uint64_t& random, Visit&& visit) {
  if (!visit(t)) return kNone;
  auto infinite = [&](std::uint32_t s) { return Tds3::has_infinite(tet + 4 * std::size_t{s}); };
  if (const int i = Tds3::infinite_index(tet + 4 * std::size_t{t}); i >= 0) {
    t = Facet::from_code(adj[4 * std::size_t{t} + static_cast<std::uint32_t>(i)]).cell();
    if (!visit(t)) return kNone;
  }
  std::uint32_t previous = kNone;
  for (;;) {
    const std::uint32_t* c = tet + 4 * std::size_t{t};
    // The next cell is one of the neighbours: their vertices are loaded while the
    // orientations are computed (the walk is a chain of dependent cache misses).
    for (std::uint32_t i = 0; i < 4; ++i) __builtin_prefetch(tet + 4 * std::size_t{adj[4 * std::size_t{t} + i] >> 2});
    const double* q[4] = {point(c[0]), point(c[1]), point(c[2]), point(c[3])};
    // Random first facet (stochastic walk, Devillers, Pion and Teillaud): cheap insurance.
    const std::uint32_t first = static_cast<std::uint32_t>(detail::xorshift(random) & 3);
    bool moved = false;
    for (std::uint32_t k = 0; k < 4; ++k) {
      const std::uint32_t i = (first + k) & 3;
      const std::uint32_t n = adj[4 * std::size_t{t} + i] >> 2;
      if (n == previous) continue;  // p is on this side of the facet we came through
      const double* r[4] = {q[0], q[1], q[2], q[3]};
      r[i] = p;
      if (orient3d(r[0], r[1], r[2], r[3]) < 0) {
        if (!visit(n)) return kNone;
        previous = t;
        t = n;
        moved = true;
        break;
      }
    }
    if (!moved) return t;
    if (infinite(t)) return t;
  }
}

template <class Point>
std::uint32_t visibility_walk3(const std::uint32_t* tet, const std::uint32_t* adj, Point point,
                               const double* p, std::uint32_t t, std::uint64_t& random) {
  return visibility_walk3(tet, adj, point, p, t, random, [](std::uint32_t) { return true; });
}

}  // namespace tessera
