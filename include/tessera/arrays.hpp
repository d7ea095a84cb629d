// A triangulation as flat index arrays, and batch queries over arrays of points: what an
// array front end (numpy; scipy.spatial's Delaunay, ConvexHull and Voronoi) hands out. The
// Python module is a binding over these.
//
// A Simplices is made once per state of its triangulation and describes that state only:
// after an insertion, removal or move, make it again.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <utility>
#include <vector>

#include "tessera/core.hpp"

namespace tessera {

class Delaunay2;
class Delaunay3;
class Voronoi3;

// An allocator whose value-initialisation leaves the elements uninitialised: the arrays
// below are written once, and zeroing them first would touch 50 MB more at 10^6 points.
template <class T>
struct UninitializedAllocator : std::allocator<T> {
  template <class U>
  struct rebind {
    using other = UninitializedAllocator<U>;
  };
  UninitializedAllocator() = default;
  template <class U>
  UninitializedAllocator(const UninitializedAllocator<U>&) noexcept {}
  template <class U>
  void construct(U* p) noexcept {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};
using IndexArray = std::vector<std::uint32_t, UninitializedAllocator<std::uint32_t>>;

// The finite simplices, in the order Delaunay2::triangles() / Delaunay3::tetrahedra() list
// them (a triangulation's finite slots in storage order).
struct Simplices {
  // Vertices per simplex: 3 for triangles (a Delaunay2, or a Delaunay3 of dimension 2: its
  // planar triangles, counter-clockwise as Delaunay3::triangles() lists them), 4 for
  // tetrahedra (positively oriented), 0 when there are none (dimension < 2).
  std::size_t width = 0;
  IndexArray vertices;   // width ids per simplex
  IndexArray neighbors;  // per simplex, the simplex across the facet opposite vertex i; kNone on the hull
  IndexArray rank;       // per slot of the triangulation's Tds: its simplex, kNone for infinite and free slots

  std::size_t size() const noexcept { return width ? vertices.size() / width : 0; }
};
Simplices finite_simplices(const Delaunay2& dt);
Simplices finite_simplices(const Delaunay3& dt);

// Per input point, a simplex having its vertex as a corner; kNone for merged duplicates,
// removed points and in dimension < 2 (scipy's vertex_to_simplex).
std::vector<std::uint32_t> vertex_to_simplex(const Simplices& s, std::size_t input_size);

// Per query point (interleaved coordinates), the simplex containing it, closed, or kNone
// outside the hull (and, for a planar Delaunay3, off its plane; kNone everywhere without
// simplices). Exact. The queries are walked in Hilbert order, each from the previous
// answer. Throws RangeError (error.hpp) for a query that is not finite or leaves the
// kernel's range next to the points: its index() counts the query values, as `xy` does.
std::vector<std::uint32_t> find_simplices(const Delaunay2& dt, const Simplices& s, std::span<const double> xy);
std::vector<std::uint32_t> find_simplices(const Delaunay3& dt, const Simplices& s, std::span<const double> xyz);

// Per query point, the nearest vertex (ties: the smallest id), kNone without vertices; with
// k, the k nearest, nearest first, k per query, kNone-padded where there are fewer. Exact,
// in Hilbert order, each search starting near the previous answer. RangeError as
// find_simplices.
std::vector<std::uint32_t> nearest_vertices(const Delaunay2& dt, std::span<const double> xy);
std::vector<std::uint32_t> nearest_vertices(const Delaunay3& dt, std::span<const double> xyz);
std::vector<std::uint32_t> nearest_vertices(const Delaunay2& dt, std::span<const double> xy, std::size_t k);
std::vector<std::uint32_t> nearest_vertices(const Delaunay3& dt, std::span<const double> xyz, std::size_t k);

// Per input point i, a list: indices[offsets[i] .. offsets[i + 1]) (compressed rows).
struct Adjacency {
  std::vector<std::uint32_t> offsets;  // input_size + 1 entries
  std::vector<std::uint32_t> indices;
  std::span<const std::uint32_t> of(std::size_t i) const noexcept {
    return std::span<const std::uint32_t>(indices).subspan(offsets[i], offsets[i + 1] - offsets[i]);
  }
};

// The Delaunay neighbours of each input point (none for merged duplicates and removed
// points; along the line in dimension 1): scipy's vertex_neighbor_vertices. 2D: in the
// order of the simplices' edges; 3D: each neighbour once, in the order of the simplices.
Adjacency vertex_neighbors(const Delaunay2& dt, const Simplices& s);
Adjacency vertex_neighbors(const Delaunay3& dt, const Simplices& s);

// The simplices of each input point (compressed rows, in simplex order).
Adjacency vertex_simplices(const Simplices& s, std::size_t input_size);

// The Voronoi region of each input point as its Delaunay triangles (Voronoi vertices)
// counter-clockwise, kNone once where an unbounded region's two rays are (scipy's regions);
// empty for merged duplicates and removed points, and in dimension < 2 one kNone per vertex.
Adjacency voronoi_regions(const Delaunay2& dt, const Simplices& s);

// The vertices of the convex hull. 2D: the counter-clockwise cycle (Delaunay2::hull(); in
// dimension 1 the points along the line, extreme_only: its two ends). 3D: in increasing id
// order (dimension <= 1: the chain's ends).
// With `extreme_only`, only the corners of the hull polygon or polytope, without the points
// inside its edges and facets (scipy's ConvexHull.vertices). Exact.
std::vector<std::uint32_t> hull_vertices(const Delaunay2& dt, bool extreme_only);
std::vector<std::uint32_t> hull_vertices(const Delaunay3& dt, bool extreme_only);

// The hull's facets as rows of vertex ids (scipy's convex_hull). 2D: the edges of the
// counter-clockwise cycle (none below dimension 2). 3D, dimension 3: the triangles, counter-
// clockwise seen from outside; dimension 2: the planar hull edges, counter-clockwise as the
// planar triangles are (width 2); below: none. `width` receives the row length.
std::vector<std::uint32_t> hull_facets(const Delaunay2& dt);
std::vector<std::uint32_t> hull_facets(const Delaunay3& dt, const Simplices& s, std::size_t& width);

// scipy's `coplanar` rows for the merged duplicates: (input index, a simplex of the vertex it
// was merged onto, that vertex), three ids per row.
std::vector<std::uint32_t> duplicate_rows(std::span<const std::uint32_t> vertex_of_input,
                                          std::span<const std::uint32_t> vertex_to_simplex);

// A Voronoi3's cells as flat arrays, per input point (a merged duplicate repeats its
// representative's cell): cell i's vertices are rows vertex_offsets[i] .. vertex_offsets[i+1]
// of `vertices` (3 values each); its faces face_offsets[i] .. face_offsets[i+1], face f the
// loop loops[loop_offsets[f] .. loop_offsets[f+1]) of indices into the cell's own vertices
// (counter-clockwise seen from outside), with the id across it in face_neighbors (negative:
// a wall, voronoi3.hpp's kWall*); `neighbors` (neighbor_offsets) the sites across faces,
// walls left out, ascending, each once. Offsets are 64-bit: 10^8 cells have more than 2^31
// vertices. Without the cells' geometry (Voronoi3Options::geometry false) the vertices,
// loops and their offsets are left empty but for a leading 0.
struct CellArrays3 {
  std::vector<double> vertices, volumes, centroids;
  std::vector<std::int64_t> vertex_offsets, face_offsets, loop_offsets, neighbor_offsets;
  std::vector<std::int32_t> loops, face_neighbors, neighbors;
  std::vector<std::uint32_t> representative;
};
CellArrays3 cell_arrays(const Voronoi3& cells);

}  // namespace tessera
