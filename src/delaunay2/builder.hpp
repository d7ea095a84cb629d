// Incremental construction of a Delaunay2: spatial order, visibility walk, Bowyer-Watson
// cavity (seed 001: the conflict zone of a new point is the set of triangles whose
// circumcircle contains it; it is star-shaped from the point, so re-triangulating it as a
// fan keeps the triangulation Delaunay).
#pragma once

#include <algorithm>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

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
// The triangle containing p (closed), or an infinite triangle whose hull edge p is strictly
// beyond: walks from t across edges that separate it from p. `coords` holds the points of
// the vertex numbers used in tri.
std::uint32_t visibility_walk(const Tds2& tds, const double* coords, const double* p, std::uint32_t t,
                              std::uint64_t& random);

template <ConflictTest2 C>
struct Builder2 {
  // Bulk construction of every point of target.points_ (and target.weights_, if any),
  // inserted in the given order (a permutation of the input indices).
  Builder2(detail::Triangulation2& target, std::vector<std::uint32_t> insertion_order);
  // Dynamic use on an existing two-dimensional triangulation.
  explicit Builder2(detail::Triangulation2& target);

  // Fills dt: triangles, and vertex_of_input (the duplicates merged).
  void build();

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
  std::uint32_t insert(std::uint32_t v, std::uint32_t hint);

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
};

using Delaunay2Builder = Builder2<InCircle2>;

}  // namespace tessera
