// The triangle store every 2D triangulation is made of (Delaunay2, Cdt2): flat arrays of
// 32-bit ids, a free list, one infinite vertex closing the hull, and the half-edge handle
// that reads the packed adjacency.
//
// Index conventions (one picture, used by every 2D algorithm):
//
//              v2                 triangle t has vertices tri[3t], tri[3t+1], tri[3t+2],
//             /  \                counter-clockwise; edge i of t is the edge opposite
//     edge 1 /    \ edge 0        vertex i, from v(i+1) to v(i+2) (mod 3): its origin and
//           /  t   \              destination. Its twin is the same edge seen from the
//         v0 ------ v1            triangle on the other side, running the other way.
//            edge 2
//
// adj[3t+i] holds the twin of half-edge (t, i) packed as (t' << 2) | j, a shift rather than
// 3t'+j so that walking needs no division; HalfEdge is that code. Every hull edge (u, v),
// counter-clockwise on the hull, has the infinite triangle (v, u, kInfinite) beyond it.
// A free slot has tri[3t] == kFree and is on free_slots.
//
// The arrays are public for the engines that write them (insertion, removal, flips); every
// other user reads through a const Tds2 and the traversal below.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "tessera/core.hpp"

namespace tessera {

inline constexpr std::uint32_t next3(std::uint32_t i) noexcept { return i == 2 ? 0 : i + 1; }
inline constexpr std::uint32_t prev3(std::uint32_t i) noexcept { return i == 0 ? 2 : i - 1; }

// Edge `index` of triangle `cell()`, directed from v(index+1) to v(index+2). next() and
// prev() are the next and previous half-edges of the same triangle, counter-clockwise:
// next() starts where this one ends.
using HalfEdge = CellSide<3>;

struct Tds2 {
  std::vector<std::uint32_t> tri;         // 3 vertex ids per slot
  std::vector<std::uint32_t> adj;         // 3 HalfEdge codes per slot (the twins)
  std::vector<std::uint32_t> free_slots;  // recycled slots

  // Slots, live and free, infinite and finite.
  std::size_t slot_count() const noexcept { return tri.size() / 3; }
  std::span<const std::uint32_t> raw_triangles() const noexcept { return tri; }
  std::span<const std::uint32_t> raw_adjacency() const noexcept { return adj; }

  std::uint32_t vertex(std::uint32_t t, std::uint32_t i) const noexcept { return tri[3 * std::size_t{t} + i]; }
  const std::uint32_t* vertices(std::uint32_t t) const noexcept { return &tri[3 * std::size_t{t}]; }
  // The triangle across edge i of t.
  std::uint32_t neighbor(std::uint32_t t, std::uint32_t i) const noexcept { return adj[3 * std::size_t{t} + i] >> 2; }
  HalfEdge twin(HalfEdge h) const noexcept { return HalfEdge::from_code(adj[h.slot()]); }
  std::uint32_t origin(HalfEdge h) const noexcept { return vertex(h.cell(), next3(h.index())); }
  std::uint32_t destination(HalfEdge h) const noexcept { return vertex(h.cell(), prev3(h.index())); }

  bool is_free(std::uint32_t t) const noexcept { return tri[3 * std::size_t{t}] == kFree; }
  // The index of the infinite vertex in t, or -1.
  int infinite_index(std::uint32_t t) const noexcept {
    const std::uint32_t* c = vertices(t);
    return c[0] == kInfinite ? 0 : c[1] == kInfinite ? 1 : c[2] == kInfinite ? 2 : -1;
  }
  bool is_infinite(std::uint32_t t) const noexcept {
    const std::uint32_t* c = vertices(t);
    return c[0] == kInfinite || c[1] == kInfinite || c[2] == kInfinite;
  }
  bool is_finite(std::uint32_t t) const noexcept { return !is_free(t) && !is_infinite(t); }
  // The index of vertex v in t, or -1.
  int index_of(std::uint32_t t, std::uint32_t v) const noexcept {
    const std::uint32_t* c = vertices(t);
    return c[0] == v ? 0 : c[1] == v ? 1 : c[2] == v ? 2 : -1;
  }

  // ---- Traversal (dimension 2: every vertex has a closed ring of triangles, the infinite
  // ones included).

  // The half-edge of t leaving vertex v (a vertex of t).
  HalfEdge edge_from(std::uint32_t t, std::uint32_t v) const noexcept {
    return {t, prev3(static_cast<std::uint32_t>(index_of(t, v)))};
  }
  // The next half-edge leaving the origin of h, counter-clockwise around it.
  HalfEdge rotate_ccw(HalfEdge h) const noexcept { return twin(h.prev()); }
  // f(h) for every half-edge h leaving v, counter-clockwise from the one in triangle t
  // (which has v): the edges around v, to the infinite vertex too; h.cell() runs through
  // the star of v.
  template <class F>
  void for_each_edge_from(std::uint32_t v, std::uint32_t t, F&& f) const {
    const HalfEdge first = edge_from(t, v);
    HalfEdge h = first;
    do {
      f(h);
      h = rotate_ccw(h);
    } while (h != first);
  }
  // f(u, t) for every finite vertex u joined to v by an edge, counter-clockwise from
  // triangle t (which has v), with a triangle t having both.
  template <class F>
  void for_each_vertex_around(std::uint32_t v, std::uint32_t t, F&& f) const {
    for_each_edge_from(v, t, [&](HalfEdge h) {
      if (const std::uint32_t u = destination(h); u != kInfinite) f(u, h.cell());
    });
  }
  // f(t) for every finite triangle slot, in slot order.
  template <class F>
  void for_each_finite_triangle(F&& f) const {
    for (std::uint32_t t = 0; t < slot_count(); ++t)
      if (is_finite(t)) f(t);
  }
  std::size_t finite_triangle_count() const noexcept;
  // The finite triangles' vertex ids, three each, in slot order.
  std::vector<std::uint32_t> finite_triangles() const;
  // Per finite triangle (finite_triangles() order), the finite triangle across edge i, as
  // its rank in that order, or kNone across a hull edge.
  std::vector<std::uint32_t> finite_neighbors() const;
  // The same two lists into buffers of the caller's (Python's arrays), in two passes:
  // rank[t] (slot_count() entries) becomes the rank of finite slot t, kNone for the others,
  // and the count is returned; then `triangles` and `neighbors` (3 * count entries each)
  // are written.
  std::uint32_t rank_finite(std::span<std::uint32_t> rank) const;
  void write_finite(std::span<const std::uint32_t> rank, std::span<std::uint32_t> triangles,
                    std::span<std::uint32_t> neighbors) const;
  // f(h) for every hull edge, as the half-edge of the finite triangle inside it (its origin
  // to its destination is counter-clockwise on the hull), in slot order.
  template <class F>
  void for_each_hull_edge(F&& f) const {
    for (std::uint32_t t = 0; t < slot_count(); ++t) {
      if (is_free(t)) continue;
      if (const int i = infinite_index(t); i >= 0) f(twin({t, static_cast<std::uint32_t>(i)}));
    }
  }

  // What a validator finds wrong with the link of half-edge h of a live triangle: its twin
  // is out of range, free or not mutual ("not mutual"), or does not hold the same edge
  // reversed ("not shared"); nullptr if the link is right.
  const char* check_link(HalfEdge h) const noexcept {
    const HalfEdge g = twin(h);
    if (g.cell() >= slot_count() || g.index() == 3 || is_free(g.cell()) || twin(g) != h) return "is not mutual";
    if (origin(g) != destination(h) || destination(g) != origin(h)) return "does not share it";
    return nullptr;
  }

  // ---- Writing (the engines).

  // Makes h and g twins.
  void link(HalfEdge h, HalfEdge g) noexcept {
    adj[h.slot()] = g.code();
    adj[g.slot()] = h.code();
  }
  // A slot for the triangle (a, b, c): a free one, else a new one at the end (the arrays
  // grow by one slot; callers with side arrays compare slot_count()). Inline: the insertion
  // loop makes about six per point.
  std::uint32_t new_triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    std::uint32_t t;
    if (!free_slots.empty()) {
      t = free_slots.back();
      free_slots.pop_back();
    } else {
      t = static_cast<std::uint32_t>(slot_count());
      tri.resize(tri.size() + 3);
      adj.resize(adj.size() + 3, kNone);
    }
    std::uint32_t* v = &tri[3 * std::size_t{t}];
    v[0] = a;
    v[1] = b;
    v[2] = c;
    return t;
  }
  void free_triangle(std::uint32_t t) {
    tri[3 * std::size_t{t}] = kFree;
    free_slots.push_back(t);
  }
  void clear() noexcept {
    tri.clear();
    adj.clear();
    free_slots.clear();
  }
};

// The finite triangles around every vertex at once, as a CSR built by a counting sort over
// the triangle array: for loops over all vertices (Voronoi cells) at 10^6 points.
//
// Why not walk each vertex's star through the adjacency (Tds2::for_each_edge_from): a walk
// is a chain of dependent loads, and the triangles around a vertex lie far apart in memory
// (the randomised insertion rounds create them at different times), so every step waits for
// a cache and TLB miss. The counting sort reads the triangles in order and scatters
// independent stores; afterwards the corners of one vertex are adjacent, and the loads that
// order them are independent of each other, so the processor overlaps their misses.
class VertexStars {
public:
  // Vertex ids below vertex_count; the Tds2 must outlive this and stay unchanged.
  VertexStars(const Tds2& tds, std::size_t vertex_count);

  // A finite triangle around a vertex: its slot, the vertex's corner in it, and the slot of
  // the next triangle counter-clockwise around the vertex (possibly an infinite one).
  struct Corner {
    std::uint32_t slot, corner, next;
  };

  // The finite triangles around v, counter-clockwise. For a hull vertex the first has the
  // hull edge leaving v and the last the hull edge entering it; returns whether v is on the
  // hull. `star` is overwritten (a reused buffer).
  bool around(std::uint32_t v, std::vector<Corner>& star, std::vector<Corner>& scratch) const;

  // Hints the cache to fetch what around(v) and a reader of the triangles' vertices and of
  // `centers` (two per slot) will load: called a few vertices ahead.
  void prefetch(std::uint32_t v, const double* centers) const noexcept;

private:
  const Tds2& tds_;
  std::vector<std::uint32_t> first_;                 // vertex_count + 1 offsets into corners_
  std::unique_ptr<std::uint32_t[]> corners_;        // HalfEdge(slot, corner) codes, by vertex
};

}  // namespace tessera
