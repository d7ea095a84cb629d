// The combinatorial operations of a Cdt2, shared by construction, segment insertion and
// refinement: point insertion by splits and Lawson flips that never flip a constrained
// edge (seed 002: inserting a vertex into a CDT and flipping unconstrained non-locally-
// Delaunay edges gives the CDT of the enlarged set), edge lookup, and the exact segment walk.
//
// Flip picture (edge a-b opposite p in t, opposite q in n): t = (p, a, b), n = (q, b, a)
// become t = (p, a, q), n = (p, q, b).
//
//          a                     a
//        / | \                 /   \      (before | after)
//       p  |  q      ==>      p --- q
//        \ | /                 \   /       (before | after)
//          b                     b
#pragma once

#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "delaunay2/builder.hpp"
#include "tessera/cdt2.hpp"
#include "tessera/predicates.hpp"

namespace tessera {

struct Cdt2Kernel {
  explicit Cdt2Kernel(Cdt2& target) : c(target) {}


  const double* point(std::uint32_t v) const { return c.points_.data() + 2 * std::size_t{v}; }
  std::uint32_t vertex(std::uint32_t t, std::uint32_t i) const { return c.tds_.tri[3 * std::size_t{t} + i]; }
  bool is_infinite(std::uint32_t t) const { return c.tds_.is_infinite(t); }
  // Tail and head of half-edge h.
  std::uint32_t tail(HalfEdge h) const { return c.tds_.origin(h); }
  std::uint32_t head(HalfEdge h) const { return c.tds_.destination(h); }
  std::uint32_t vertex_triangle(std::uint32_t v) const { return c.vertex_tri_[v]; }
  HalfEdge twin(HalfEdge h) const { return c.tds_.twin(h); }
  bool constrained(HalfEdge h) const { return c.constraint_[h.slot()] != kNone; }

  void link(HalfEdge h, HalfEdge g) { c.tds_.link(h, g); }
  // Marks both sides of edge h with constraint id `id` (kNone clears).
  void set_constraint(HalfEdge h, std::uint32_t id) {
    c.constraint_[h.slot()] = id;
    c.constraint_[twin(h).slot()] = id;
  }
  std::uint32_t new_triangle();
  void free_triangle(std::uint32_t t);
  // Writes the corners of slot t and makes it the walk start of each.
  void set_triangle(std::uint32_t t, std::uint32_t a, std::uint32_t b, std::uint32_t d);
  // A new vertex at p (no triangle yet).
  std::uint32_t add_point(const double* p);
  // Removes the last point added (in no triangle).
  void drop_last_point();
  // Vertex v's attributes, linear along edge a-b (at v's projection, clamped to the edge) or
  // barycentric in triangle slot t (along the hull edge for an infinite one).
  void interpolate_on_edge(std::uint32_t v, std::uint32_t a, std::uint32_t b);
  void interpolate_in_triangle(std::uint32_t v, std::uint32_t t);

  // The triangle containing p (closed), or an infinite one whose hull edge p is beyond.
  std::uint32_t locate(const double* p, std::uint32_t start);
  // Inserts the point p: an existing vertex at p is returned as is; on an edge (constrained
  // or not) the edge is split; outside the hull the hull grows. `start`: a slot near p.
  std::uint32_t insert_point(const double* p, std::uint32_t start);
  // Inserts vertex v (already in points_) into triangle slot t, which contains it (closed), or
  // beyond the hull edge of infinite slot t. Returns the vertex at the point (v or an equal
  // one).
  std::uint32_t insert_in(std::uint32_t v, std::uint32_t t);
  // Splits the edge of half-edge h at vertex v (on it, or close enough that the four
  // triangles are positively oriented; returns false, changing nothing, otherwise). The two
  // halves keep the edge's constraint.
  bool split_edge(HalfEdge h, std::uint32_t v);
  // Splits constrained edge h at a vertex v strictly inside one of its two triangles (a
  // rounded split point off the edge, where a thin triangle on the other side could not take
  // it): that triangle is split at v, the constraint re-routed through v, and the sliver
  // between v and the old edge joins the other side's region. Returns false, changing
  // nothing, when v is in neither triangle.
  bool split_constrained_off(HalfEdge h, std::uint32_t v);
  void split_triangle(std::uint32_t t, std::uint32_t v);
  // Lawson flips from the queued half-edges (each opposite the new vertex in its triangle).
  void legalize();
  // Removes the constraint mark of edge h and restores the constrained Delaunay property.
  void unconstrain(HalfEdge h);
  bool should_flip(HalfEdge h) const;
  void flip(HalfEdge h);

  // The half-edge from u to w, or kNone. Rotates around u from its walk start.
  HalfEdge find_edge(std::uint32_t u, std::uint32_t w) const;
  // Inserts segment a-b as constraint `id` (see cdt2.hpp for the degenerate cases).
  void insert_segment(std::uint32_t a, std::uint32_t b, std::uint32_t id);
  HalfEdge triangulate_polygon(std::span<const std::uint32_t> chain, std::span<const HalfEdge> outside,
                                    std::size_t i, std::size_t j, std::int32_t region);

  Cdt2& c;
  std::vector<HalfEdge> flip_stack_, general_stack_;
  std::uint64_t walk_random_ = 0x2545f4914f6cdd1dull;
  // Segment insertion scratch.
  struct Piece {
    std::uint32_t a, b, id;
  };
  std::vector<Piece> pieces_;
  std::vector<std::uint32_t> crossed_, left_, right_;
  std::vector<HalfEdge> left_out_, right_out_;
  struct Hanging {
    std::uint32_t vertex, to, id;  // a vertex taken out of a cavity, its edge to `to` and its constraint
  };
  std::vector<Hanging> hanging_;
  void remove_spikes(std::vector<std::uint32_t>& chain, std::vector<HalfEdge>& outside);
  bool split_crossings_ = true;
  // Per inserted input segment: a constraint met that was already there, and how many
  // pieces were new (for Cdt2Report::merged_segments).
  std::uint32_t merged_onto_ = kNone;
  std::size_t fresh_pieces_ = 0;
  std::size_t crossing_budget_ = 0;
};

}  // namespace tessera
