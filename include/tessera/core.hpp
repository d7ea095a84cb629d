// What every triangulation shares: the sentinel ids of the index arrays, and the result of
// a validator.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace tessera {

// "No such cell or vertex" in every index array.
inline constexpr std::uint32_t kNone = 0xFFFFFFFFu;
// The vertex that closes the hull (as in CGAL): every hull edge (2D) or hull triangle (3D)
// has an infinite cell beyond it, so insertion outside the hull is no special case.
inline constexpr std::uint32_t kInfinite = 0xFFFFFFFEu;
// First vertex of a cell slot that is free (on the free list).
inline constexpr std::uint32_t kFree = 0xFFFFFFFDu;
// Delaunay3 of coplanar points: the extra vertex of every finite cell, a point off the plane
// whose link is the planar triangulation (delaunay3.hpp).
inline constexpr std::uint32_t kApex = 0xFFFFFFFCu;

// Where a query point lies (Delaunay2::locate, Delaunay3::locate), one list for both.
enum class LocationKind {
  none,                   // the triangulation has no vertex
  on_vertex,              // vertices[0] is the vertex at the point
  on_edge,                // on the open edge vertices[0] - vertices[1]
  in_triangle,            // inside the triangle vertices[0..2]
  on_facet = in_triangle, // the same seen in 3D: inside a facet (or a planar Delaunay3's triangle)
  in_cell,                // inside the tetrahedron vertices[0..3]
  outside_hull,           // beyond the hull (delaunay2.hpp, delaunay3.hpp say where)
};

// A side of a cell with `Sides` sides (3: an edge of a triangle, 4: a facet of a
// tetrahedron), packed as (cell << 2) | index: the form in which the adjacency arrays store
// the neighbour across a side together with the neighbour's index of that side, so that a
// walk needs no search. tds2.hpp names it HalfEdge, tds3.hpp Facet.
template <std::uint32_t Sides>
class CellSide {
  static_assert(Sides == 3 || Sides == 4);

public:
  constexpr CellSide() noexcept = default;  // none
  constexpr CellSide(std::uint32_t cell, std::uint32_t index) noexcept : code_(cell << 2 | index) {}
  // The handle of a packed adjacency entry (kNone gives none).
  static constexpr CellSide from_code(std::uint32_t code) noexcept {
    CellSide s;
    s.code_ = code;
    return s;
  }
  constexpr std::uint32_t code() const noexcept { return code_; }
  constexpr std::uint32_t cell() const noexcept { return code_ >> 2; }
  constexpr std::uint32_t index() const noexcept { return code_ & 3; }
  // Where the side across is stored: adj[slot()].
  constexpr std::size_t slot() const noexcept { return Sides * std::size_t{cell()} + index(); }
  // The next and previous sides of the same cell (index + 1, index - 1 mod Sides).
  constexpr CellSide next() const noexcept { return {cell(), index() + 1 == Sides ? 0 : index() + 1}; }
  constexpr CellSide prev() const noexcept { return {cell(), index() == 0 ? Sides - 1 : index() - 1}; }
  constexpr bool valid() const noexcept { return code_ != kNone; }
  friend constexpr bool operator==(CellSide, CellSide) noexcept = default;

private:
  std::uint32_t code_ = kNone;
};

// Result of a validator: empty `problems` means valid.
struct Validation {
  std::vector<std::string> problems;
  bool ok() const noexcept { return problems.empty(); }
};

}  // namespace tessera
