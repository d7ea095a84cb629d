// Incremental construction of a Delaunay2: spatial order, visibility walk, Bowyer-Watson
// cavity (seed 001: the conflict zone of a new point is the set of triangles whose
// circumcircle contains it; it is star-shaped from the point, so re-triangulating it as a
// fan keeps the triangulation Delaunay).
#pragma once

#include <algorithm>
#include <cstdint>
#include <atomic>
#include <memory>
#include <span>
#include <vector>

#include "kernel/xorshift.hpp"
#include "conflict.hpp"
#include "tessera/predicates.hpp"
#include "tessera/triangulation2.hpp"

namespace tessera {

// The builder works on vertices numbered in insertion order, with the coordinates
// rearranged into that order: consecutive insertions then touch neighbouring memory, which
// is what makes a spatial order pay off beyond the cache sizes. At the end the triangles
// are renumbered to input indices and the coordinates put back in place (the perturbation
// is lexicographic, so numbering is free). The object's coordinates are the only copy
// throughout, which keeps the peak memory of a build one coordinate array lower.
//
// After construction the same machinery serves the dynamic operations, with vertices
// numbered by input index (the second constructor).
//
// The conflict test C (conflict.hpp) is the only geometry in which the triangulations
// differ: Delaunay2Builder for Delaunay2, Builder2<PowerTest2> for weighted points.
//
// Several builders can work on one triangulation: the parallel build (parallel.cpp) runs
// one worker per slab of space, each reading only triangles whose vertices are all in its
// slab, and their neighbours, and writing only the former; an insertion that meets another
// triangle gives up before its first write, changing nothing, and is retried later.

// The triangle containing p (closed), or an infinite triangle whose hull edge p is strictly
// beyond: walks from t across edges that separate it from p. `coords` holds the points of
// the vertex numbers used in tri. `visit(t)` is called before triangle t is read; when it
// returns false the walk gives up (kNone).
template <class Visit>
std::uint32_t visibility_walk(const Tds2& tds, const double* coords, const double* p, std::uint32_t t,
                              std::uint64_t& random, Visit&& visit) {
  auto point = [&](std::uint32_t v) { return coords + 2 * std::size_t{v}; };
  if (!visit(t)) return kNone;
  if (const int i = tds.infinite_index(t); i >= 0) {
    t = tds.neighbor(t, static_cast<std::uint32_t>(i));
    if (!visit(t)) return kNone;
  }
  std::uint32_t previous = kNone;
  for (;;) {
    if (tds.is_infinite(t)) return t;
    const std::uint32_t* c = tds.vertices(t);
    // Random first edge (stochastic walk, Devillers, Pion and Teillaud): cheap insurance;
    // the straight visibility walk terminates in a Delaunay triangulation anyway.
    const std::uint32_t first = static_cast<std::uint32_t>(detail::xorshift(random) % 3);
    bool moved = false;
    for (std::uint32_t k = 0; k < 3; ++k) {
      const std::uint32_t i = (first + k) % 3;
      const std::uint32_t n = tds.neighbor(t, i);
      if (n == previous) continue;  // p is on this side of the edge we came through
      if (orient2d(point(c[next3(i)]), point(c[prev3(i)]), p) < 0) {
        if (!visit(n)) return kNone;
        previous = t;
        t = n;
        moved = true;
        break;
      }
    }
    if (!moved) return t;
  }
}

std::uint32_t visibility_walk(const Tds2& tds, const double* coords, const double* p, std::uint32_t t,
                              std::uint64_t& random);

template <ConflictTest2 C>
struct Builder2 {
  // Bulk construction of every point of target.points_ (and target.weights_, if any),
  // inserted in the given order (a permutation of the input indices).
  Builder2(detail::Triangulation2& target, std::vector<std::uint32_t> insertion_order, unsigned threads = 1);
  // Dynamic use on an existing two-dimensional triangulation.
  explicit Builder2(detail::Triangulation2& target);
  // A worker of a parallel pass beside `main` (parallel.cpp), numbered `worker`.
  Builder2(Builder2& main, unsigned worker);

  // Fills dt: triangles, and vertex_of_input (the duplicates merged). The rounds of the
  // insertion order with at least kParallelRound points go to `threads` workers.
  void build(unsigned threads = 1);

  const double* point(std::uint32_t v) const { return coords_ + 2 * std::size_t{v}; }
  std::uint32_t input_of(std::uint32_t v) const {
    return order_.empty() ? v : order_[v];
  }
  bool is_infinite(std::uint32_t t) const { return dt.tds_.is_infinite(t); }

  // Triangle containing p (closed), or an infinite triangle whose hull edge p is strictly
  // beyond; walks from `start` across edges that separate it from p.
  std::uint32_t locate(const double* p, std::uint32_t start);
  // Whether p (of vertex v) is in conflict with t (Delaunay: in its circumcircle). For an
  // infinite triangle: strictly beyond its hull edge, or on the edge's line and in conflict
  // with the finite triangle across, the limit of the circle as the infinite vertex
  // recedes (Delaunay: on the open hull edge).
  [[gnu::always_inline]] bool in_conflict(std::uint32_t t, const double* p, std::uint32_t v) const {
    const std::uint32_t* c = &dt.tds_.tri[3 * std::size_t{t}];
    // (The infinite vertex has the largest id: one comparison finds a finite triangle.)
    if (std::max({c[0], c[1], c[2]}) < kInfinite) [[likely]]
      return conflict_.in_conflict(point(c[0]), point(c[1]), point(c[2]), p, c, v);
    return infinite_conflict(t, p, v);
  }
  bool infinite_conflict(std::uint32_t t, const double* p, std::uint32_t v) const;
  // Inserts vertex v; returns a triangle incident to it (the next walk's start), or, when v
  // is hidden, the triangle containing it.
  std::uint32_t insert(std::uint32_t v, std::uint32_t hint) { return insert_impl<false>(v, hint); }
  // The same for a worker of a parallel pass (kSlab): kNone when it gave up (nothing was
  // changed; v is to be inserted later).
  template <bool kSlab>
  std::uint32_t insert_impl(std::uint32_t v, std::uint32_t hint);

  std::uint32_t new_triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c);
  void link(HalfEdge h, HalfEdge g) { dt.tds_.link(h, g); }
  // Point v equals vertex w: keep the smaller input index as the vertex.
  void merge_duplicate(std::uint32_t v, std::uint32_t w, std::uint32_t t);

  // C::kHides: the vertices of the cavity's triangles that are on none of its boundary
  // edges go to hidden_ (the cavity took all their triangles).
  void hide_swallowed_vertices();

  detail::Triangulation2& dt;
  std::vector<std::uint32_t> order_;  // bulk: insertion rank -> input index
  int shift_ = 0;                     // bulk: coordinates scaled by 2^shift_ while building
  const double* coords_ = nullptr;    // dt.points_
  std::vector<double> ranked_weights_;  // bulk: the weights in insertion order, if any
  C conflict_;
  // Vertices in no triangle (C::kHides); bulk: ranks, input indices after build().
  std::vector<std::uint32_t> hidden_;
  std::vector<std::uint32_t> swallowed_, kept_;  // scratch of hide_swallowed_vertices
  struct Merge {
    std::uint32_t duplicate, vertex;  // bulk: insertion ranks of two equal points
  };
  std::vector<Merge> merges_;
  std::ptrdiff_t finite_delta_ = 0;             // finite triangles made minus destroyed
  std::size_t merged_ = 0;                      // insertions that met an equal vertex
  std::vector<std::uint32_t> cavity_;
  struct BoundaryEdge {
    std::uint32_t from, to;  // edge from -> to, seen from inside the cavity
    HalfEdge outside;
  };
  std::vector<BoundaryEdge> boundary_;
  struct Frame {
    std::uint32_t triangle, next_edge, remaining;
  };
  std::vector<Frame> stack_;
  std::uint64_t walk_random_ = 0x2545f4914f6cdd1dull;

  // ---- The parallel build (parallel.cpp).
  static constexpr std::uint32_t kParallelRound = 4096;  // smaller rounds go one by one
  static constexpr std::size_t kParallelRest = 256;      // fewer points left: one by one
  // Inserts the points of ranks [begin, end) with `threads` workers: slabs by x, then the
  // points given back in slabs by y, then the rest one by one. Returns the next hint.
  std::uint32_t insert_parallel(std::uint32_t begin, std::uint32_t end, unsigned threads, std::uint32_t hint);
  // One pass of `threads` workers over `ranks` (ascending), one slab along `axis` each;
  // returns the ranks given back, ascending.
  std::vector<std::uint32_t> insert_in_slabs(std::span<const std::uint32_t> ranks, unsigned threads, int axis,
                                             std::uint32_t& hint);
  // A worker's slab: lo <= coordinate `slab_axis_` < hi. A triangle is in it if its finite
  // vertices are (the infinite vertex counts as in every slab: a triangle has two finite
  // vertices, so a neighbour of one in a slab, sharing an edge, is in no other).
  int slab_axis_ = 0;
  double slab_lo_ = 0.0, slab_hi_ = 0.0;
  bool in_slab(const double* p) const { return p[slab_axis_] >= slab_lo_ && p[slab_axis_] < slab_hi_; }
  bool in_slab(std::uint32_t t) const {
    const std::uint32_t* c = dt.tds_.vertices(t);
    for (int i = 0; i < 3; ++i)
      if (c[i] == kFree || (c[i] != kInfinite && !in_slab(point(c[i])))) return false;
    return true;
  }
  // A worker's free slots (its cavities', reused by its next insertion) and its run of the
  // pass's reserve [*next_slot_, slot_limit_), taken kChunk at a time (one atomic step per
  // run, and runs of different workers share no cache line).
  std::vector<std::uint32_t> own_free_;
  std::atomic<std::size_t>* next_slot_ = nullptr;
  std::size_t slot_limit_ = 0, chunk_next_ = 0, chunk_end_ = 0;
  static constexpr std::size_t kChunk = 1024;
  bool take_slots(std::size_t k);  // own_free_ holds k slots, or false (the reserve ran out)
  std::size_t parallel_insertions_ = 0;  // a worker's
};

using Delaunay2Builder = Builder2<InCircle2>;

}  // namespace tessera
