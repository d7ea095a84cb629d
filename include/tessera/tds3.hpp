// The tetrahedron store of the 3D triangulations (Delaunay3): flat arrays of 32-bit ids, a
// free list, one infinite vertex closing the hull, the facet handle that reads the packed
// adjacency, and the walks around a vertex.
//
// Index conventions (one picture, used by every 3D algorithm):
//
//                 v3                tetrahedron t has vertices tet[4t..4t+3], positively
//                /|\                oriented: orient3d(v0, v1, v2, v3) > 0 (predicates.hpp:
//               / | \               v3 below the plane of v0, v1, v2 seen counter-clockwise
//              /  |  \              from above; CGAL's Orientation_3 has the opposite sign).
//             /   v2  \             Facet i of t is the triangle opposite vertex i; listed as
//            /  .    . \            kFacetVertex[i] it is counter-clockwise seen from outside
//          v0 ---------- v1         t:  0: (v1 v3 v2)  1: (v0 v2 v3)  2: (v0 v3 v1)  3: (v0 v1 v2).
//
// adj[4t+i] holds the mirror of facet (t, i), the same triangle seen from the cell across,
// packed as (t' << 2) | j; Facet is that code. Every hull triangle has an infinite cell
// beyond it, whose vertex list is positively oriented when kInfinite is replaced by any point
// strictly beyond the triangle. A free slot has tet[4t] == kFree and is on free_slots.
//
// The arrays are public for the engines that write them (insertion, removal); every other
// user reads through a const Tds3 and the traversal below.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <span>
#include <type_traits>
#include <vector>

#include "tessera/core.hpp"

namespace tessera {

// Facet `index` of cell `cell`: the triangle opposite its vertex `index`. next() is the
// facet of index + 1 (mod 4) of the same cell.
using Facet = CellSide<4>;

// A set of ids for one walk around a vertex, in a small open-addressing table that stays in
// L1, emptied entry by entry (no array of marks per cell, so each thread can have its own).
class IdSet {
public:
  // Whether id was new.
  bool insert(std::uint32_t id) {
    if (2 * (used_.size() + 1) > table_.size()) grow();
    const std::uint32_t mask = static_cast<std::uint32_t>(table_.size() - 1);
    for (std::uint32_t h = hash(id) & mask;; h = (h + 1) & mask) {
      if (table_[h] == id) return false;
      if (table_[h] == kNone) {
        table_[h] = id;
        used_.push_back(h);
        return true;
      }
    }
  }
  void clear() noexcept {
    for (const std::uint32_t h : used_) table_[h] = kNone;
    used_.clear();
  }

private:
  static std::uint32_t hash(std::uint32_t id) noexcept { return (id * 0x9E3779B1u) >> 7; }
  void grow() {
    std::vector<std::uint32_t> old;
    old.reserve(used_.size());
    for (const std::uint32_t h : used_) old.push_back(table_[h]);
    table_.assign(std::max<std::size_t>(64, 2 * table_.size()), kNone);
    used_.clear();
    for (const std::uint32_t id : old) insert(id);
  }
  std::vector<std::uint32_t> table_, used_;
};

struct Tds3 {
  std::vector<std::uint32_t> tet;         // 4 vertex ids per slot
  std::vector<std::uint32_t> adj;         // 4 Facet codes per slot (the mirrors)
  std::vector<std::uint32_t> free_slots;  // recycled slots

  static constexpr std::uint8_t kFacetVertex[4][3] = {{1, 3, 2}, {0, 2, 3}, {0, 3, 1}, {0, 1, 2}};

  // Slots, live and free, infinite and finite.
  std::size_t slot_count() const noexcept { return tet.size() / 4; }
  std::span<const std::uint32_t> raw_tetrahedra() const noexcept { return tet; }
  std::span<const std::uint32_t> raw_adjacency() const noexcept { return adj; }

  const std::uint32_t* vertices(std::uint32_t t) const noexcept { return &tet[4 * std::size_t{t}]; }
  std::uint32_t vertex(std::uint32_t t, std::uint32_t i) const noexcept { return tet[4 * std::size_t{t} + i]; }
  // The cell across facet i of t.
  std::uint32_t neighbor(std::uint32_t t, std::uint32_t i) const noexcept { return adj[4 * std::size_t{t} + i] >> 2; }
  Facet mirror(Facet f) const noexcept { return Facet::from_code(adj[f.slot()]); }
  // Vertex k (0..2) of facet f, counter-clockwise seen from outside f's cell.
  std::uint32_t facet_vertex(Facet f, int k) const noexcept {
    return vertex(f.cell(), kFacetVertex[f.index()][k]);
  }

  bool is_free(std::uint32_t t) const noexcept { return tet[4 * std::size_t{t}] == kFree; }
  // Live, without the infinite vertex (in dimension 2 the apex counts as finite).
  static bool is_finite(const std::uint32_t* c) noexcept {
    return (c[0] < kFree) & (c[1] < kFree) & (c[2] < kFree) & (c[3] < kFree);
  }
  bool is_finite(std::uint32_t t) const noexcept { return is_finite(vertices(t)); }
  static bool has_infinite(const std::uint32_t* c) noexcept {
    return (c[0] == kInfinite) | (c[1] == kInfinite) | (c[2] == kInfinite) | (c[3] == kInfinite);
  }
  bool is_infinite(std::uint32_t t) const noexcept { return has_infinite(vertices(t)); }
  // The index of vertex v in c, or -1.
  static int index_of(const std::uint32_t* c, std::uint32_t v) noexcept {
    return c[0] == v ? 0 : c[1] == v ? 1 : c[2] == v ? 2 : c[3] == v ? 3 : -1;
  }
  static int infinite_index(const std::uint32_t* c) noexcept { return index_of(c, kInfinite); }
  int index_of(std::uint32_t t, std::uint32_t v) const noexcept { return index_of(vertices(t), v); }

  // ---- Traversal (dimensions 2 and 3: the cells around a vertex are connected through
  // the facets that contain it).

  // f(t) for every cell t having vertex v (the star of v), breadth first from cell
  // `start`, which has it; `seen` is scratch, cleared first. f may return void, or false to
  // stop the walk early.
  template <class F>
  void for_each_cell_around(std::uint32_t v, std::uint32_t start, IdSet& seen, std::vector<std::uint32_t>& queue,
                            F&& f) const {
    seen.clear();
    queue.assign(1, start);
    seen.insert(start);
    for (std::size_t k = 0; k < queue.size(); ++k) {
      const std::uint32_t t = queue[k];
      if constexpr (std::is_same_v<decltype(f(t)), bool>) {
        if (!f(t)) return;
      } else {
        f(t);
      }
      const std::uint32_t* c = vertices(t);
      for (std::uint32_t i = 0; i < 4; ++i) {
        if (c[i] == v) continue;
        // The facet opposite c[i] contains v.
        const std::uint32_t n = neighbor(t, i);
        if (seen.insert(n)) queue.push_back(n);
      }
    }
  }
  // The same into `star` (the cells around v, `start` first).
  void star(std::uint32_t v, std::uint32_t start, IdSet& seen, std::vector<std::uint32_t>& star) const {
    for_each_cell_around(v, start, seen, star, [](std::uint32_t) {});
  }
  // f(u, t) for every vertex u joined to v by an edge (neither kInfinite nor kApex), with a
  // cell t of v's star having u, each u once; `seen` and `queue` are scratch.
  template <class F>
  void for_each_vertex_around(std::uint32_t v, std::uint32_t start, IdSet& seen, std::vector<std::uint32_t>& queue,
                              IdSet& seen_vertices, F&& f) const {
    seen_vertices.clear();
    for_each_cell_around(v, start, seen, queue, [&](std::uint32_t t) {
      const std::uint32_t* c = vertices(t);
      for (int i = 0; i < 4; ++i)
        if (c[i] != v && c[i] < kApex && seen_vertices.insert(c[i])) f(c[i], t);
    });
  }
  // Per vertex id below n, the first live cell slot having it (kNone for ids in no cell):
  // the starts of the walks around vertices, in one pass over the cells.
  std::vector<std::uint32_t> cell_per_vertex(std::size_t n) const {
    std::vector<std::uint32_t> out(n, kNone);
    for (std::uint32_t t = 0; t < slot_count(); ++t) {
      const std::uint32_t* c = vertices(t);
      if (c[0] == kFree) continue;
      for (int i = 0; i < 4; ++i)
        if (c[i] < kApex && out[c[i]] == kNone) out[c[i]] = t;
    }
    return out;
  }
  // f(t) for every cell t around the edge a-b, in ring order from cell t0, which has both
  // (each cell is left through its other facet holding a and b).
  template <class F>
  void for_each_cell_around_edge(std::uint32_t a, std::uint32_t b, std::uint32_t t0, F&& f) const {
    const std::uint32_t* c0 = vertices(t0);
    std::uint32_t x = 0;
    while (c0[x] == a || c0[x] == b) ++x;
    std::uint32_t y = 0;
    while (c0[y] == a || c0[y] == b || y == x) ++y;
    std::uint32_t shared = c0[x];  // the third vertex of the facet left through
    f(t0);
    // Leave t0 through the facet opposite c0[y] (it holds a, b, c0[x]).
    for (Facet h = mirror({t0, y}); h.cell() != t0;) {
      const std::uint32_t t = h.cell();
      f(t);
      // Entered through the facet opposite vertex h.index(); leave through the one opposite
      // `shared`, the other facet around the edge.
      const std::uint32_t entered = vertex(t, h.index());
      h = mirror({t, static_cast<std::uint32_t>(index_of(t, shared))});
      shared = entered;
    }
  }
  // f(t) for every finite cell slot, in slot order.
  template <class F>
  void for_each_finite_cell(F&& f) const {
    for (std::uint32_t t = 0; t < slot_count(); ++t)
      if (is_finite(t)) f(t);
  }
  std::size_t finite_cell_count() const noexcept {
    std::size_t n = 0;
    for (std::uint32_t t = 0; t < slot_count(); ++t) n += is_finite(t);
    return n;
  }
  // The finite cells' vertex ids, four each, in slot order.
  std::vector<std::uint32_t> finite_cells() const;
  // Per finite cell (finite_cells() order), the finite cell across facet i, as its rank in
  // that order, or kNone across a hull triangle.
  std::vector<std::uint32_t> finite_neighbors() const;
  // The same two lists into buffers of the caller's (Python's arrays), in two passes:
  // rank[t] (slot_count() entries) becomes the rank of finite slot t, kNone for the others,
  // and the count is returned; then `cells` and `neighbors` (4 * count entries each) are
  // written (either may be empty).
  std::uint32_t rank_finite(std::span<std::uint32_t> rank) const;
  void write_finite(std::span<const std::uint32_t> rank, std::span<std::uint32_t> cells,
                    std::span<std::uint32_t> neighbors) const;
  // The hull triangles (dimension 3), three vertex ids each, counter-clockwise seen from
  // outside.
  std::vector<std::uint32_t> hull_triangles() const;
  // f(g) for every hull triangle (dimension 3), as the facet g of the finite cell inside it
  // (facet_vertex(g, 0..2) is counter-clockwise seen from outside the hull), in slot order.
  template <class F>
  void for_each_hull_facet(F&& f) const {
    for (std::uint32_t t = 0; t < slot_count(); ++t) {
      if (is_free(t)) continue;
      if (const int i = infinite_index(vertices(t)); i >= 0) f(mirror({t, static_cast<std::uint32_t>(i)}));
    }
  }

  // What a validator finds wrong with the link of facet f of a live cell: its mirror is out
  // of range, free or not mutual ("is not mutual"), or does not hold the same triangle with
  // the opposite orientation ("does not share it reversed"); nullptr if the link is right.
  const char* check_link(Facet f) const noexcept {
    const Facet g = mirror(f);
    if (g.cell() >= slot_count() || is_free(g.cell()) || mirror(g) != f) return "is not mutual";
    const std::uint32_t mine[3] = {facet_vertex(f, 0), facet_vertex(f, 1), facet_vertex(f, 2)};
    const std::uint32_t theirs[3] = {facet_vertex(g, 2), facet_vertex(g, 1), facet_vertex(g, 0)};
    for (int r = 0; r < 3; ++r)
      if (mine[0] == theirs[r] && mine[1] == theirs[(r + 1) % 3] && mine[2] == theirs[(r + 2) % 3]) return nullptr;
    return "does not share it reversed";
  }

  // ---- Writing (the engines).

  // Makes f and g mirrors.
  void link(Facet f, Facet g) noexcept {
    adj[f.slot()] = g.code();
    adj[g.slot()] = f.code();
  }
  void clear() noexcept {
    tet.clear();
    adj.clear();
    free_slots.clear();
  }
};

}  // namespace tessera
