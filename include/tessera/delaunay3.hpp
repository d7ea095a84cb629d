// The Delaunay triangulation of points in space.
//
// Exact: every decision is an exact predicate, and in-sphere zeros are resolved by the
// kernel's lexicographic symbolic perturbation, so the tetrahedralisation of a point set is
// unique (whatever the input order, the labels, or the duplicates).
//
// The cells are a Tds3 (tds3.hpp: the index picture, the facets, the infinite vertex
// closing the hull, the walks around a vertex). Replacing vertex i of a positively oriented
// tetrahedron by a point p gives a positively oriented one iff p is strictly on the side of
// facet i where vertex i is: the walk and the insertion use nothing else. The public arrays
// list finite tetrahedra only.
//
// Vertex ids are input indices. A point equal to an earlier one is merged onto the first
// occurrence: vertex_of_input()[i] names the vertex that represents input point i, or is
// kNone once the point is removed.
//
// Degenerate dimensions are valid results: all points on one plane give the 2D Delaunay
// triangulation of that plane (dimension 2; triangles()), on one line the vertices in order
// along it (dimension 1; chain()), all equal one vertex (dimension 0).
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "tessera/core.hpp"
#include "tessera/tds3.hpp"
#include "tessera/triangulation3.hpp"

namespace tessera {

// Where a query point lies (Delaunay3::locate): LocationKind (core.hpp), on_facet being
// inside the triangle vertices[0..2] (dimension 3: a facet; 2: a planar triangle), in_cell
// inside the tetrahedron vertices[0..3], positively oriented, and outside_hull, in
// dimension 3, strictly beyond the hull triangle vertices[0..2] (outward oriented); in lower
// dimensions off the plane, line or point, or beyond the planar hull edge vertices[0] ->
// vertices[1] / the chain's ends.
struct Location3 {
  LocationKind kind = LocationKind::none;
  std::uint32_t vertices[4] = {kNone, kNone, kNone, kNone};
};

struct Delaunay3Options {
  std::uint64_t seed = 0;  // for the biased randomised insertion order
  // Threads for the construction; 0: one per core (std::thread::hardware_concurrency),
  // at most 63. The result is the same whatever the count: the triangulation is unique.
  unsigned threads = 0;
};

// The state (points, cells, vertex map) is the engine's (triangulation3.hpp), kept private.
class Delaunay3 : private detail::Triangulation3 {
public:
  Delaunay3() = default;
  // Builds the triangulation of interleaved coordinates x0, y0, z0, x1, ...
  // Throws InputError if a coordinate is not finite or the data leave the kernel's range.
  explicit Delaunay3(std::span<const double> xyz, const Delaunay3Options& options = {});
  // The same, taking the vector: it is emptied (its memory freed) once the build holds the
  // points, and left as it was on an InputError. (The build keeps its own copy in insertion
  // order either way, so the peak is the span constructor's; as Delaunay2's.)
  explicit Delaunay3(std::vector<double>&& xyz, const Delaunay3Options& options = {});

  // Number of input points, and of distinct ones (the vertices).
  std::size_t input_size() const noexcept { return points_.size() / 3; }
  std::size_t vertex_count() const noexcept { return vertex_count_; }
  // -1 without points, 0 if all points coincide, 1 if collinear, 2 if coplanar, else 3.
  int dimension() const noexcept { return dimension_; }
  std::span<const double> points() const noexcept { return points_; }
  std::span<const std::uint32_t> vertex_of_input() const noexcept { return vertex_of_input_; }

  // Dimension 3: finite tetrahedra, positively oriented, four vertex ids each.
  std::vector<std::uint32_t> tetrahedra() const;
  // Per finite tetrahedron, the finite tetrahedron across facet i (index into
  // tetrahedra()/4), or kNone across a hull triangle.
  std::vector<std::uint32_t> neighbors() const;
  // Dimension 3: the hull triangles, counter-clockwise seen from outside (outward normals).
  std::vector<std::uint32_t> hull() const;
  // Dimension 2: the Delaunay triangles of the plane, all counter-clockwise in the
  // projection onto the coordinate plane normal to axis plane_axis(), taken in cyclic
  // order: (y, z) for axis 0, (z, x) for axis 1, (x, y) for axis 2.
  std::vector<std::uint32_t> triangles() const;
  int plane_axis() const noexcept { return plane_axis_; }
  // Dimension 2, finite cell t of tds() (a cone on a planar triangle): the positions in t of
  // that triangle's vertices, in the order triangles() lists them. The triangle across its
  // edge opposite the k-th is the cone across facet corners[k].
  std::array<std::uint32_t, 3> planar_corners(std::uint32_t t) const noexcept {
    std::uint32_t a = 0;
    while (tds_.vertex(t, a) != kApex) ++a;
    const std::uint8_t* f = Tds3::kFacetVertex[a];
    return apex_below_ ? std::array<std::uint32_t, 3>{f[0], f[1], f[2]} : std::array<std::uint32_t, 3>{f[0], f[2], f[1]};
  }
  // Dimension <= 1: the vertices in order along their line (dimension 0: the one vertex).
  std::span<const std::uint32_t> chain() const noexcept { return chain_; }
  // Finite tetrahedra (dimension 3) or triangles (dimension 2).
  std::size_t tetrahedron_count() const noexcept { return dimension_ == 3 ? finite_cells_ : 0; }
  std::size_t triangle_count() const noexcept { return dimension_ == 2 ? finite_cells_ : 0; }
  // Of the construction's insertions (every distinct point but the first few), how many
  // several threads did at once; the others went one by one (small rounds, and points whose
  // change reached beyond a thread's part of space). 0 with one thread.
  std::size_t parallel_insertions() const noexcept { return parallel_insertions_; }

  // ---- Dynamic operations. Ids stay input indices: an inserted point gets the next one.
  // Insertion is exact and keeps the triangulation the unique (perturbed) Delaunay
  // triangulation of the points. Throws InputError for coordinates that are not finite or
  // leave the kernel's range together with the existing points. Removal is exact too: the
  // result is the triangulation a build without the point would give.

  // Inserts one point; returns its id. A point equal to a vertex is merged onto it.
  std::uint32_t insert(double x, double y, double z);
  // Inserts many (interleaved x, y, z), in a spatial order; returns the id of the first.
  std::uint32_t insert(std::span<const double> xyz);
  // Removes the vertex of input point `id` (and every input merged onto it): their
  // vertex_of_input() becomes kNone. The dimension may drop (the rest coplanar, ...).
  void remove(std::uint32_t id);
  // Moves input point `id` to (x, y, z), keeping its id; other inputs merged onto its
  // vertex stay where they were.
  void move(std::uint32_t id, double x, double y, double z);
  // Whether input point `id` is removed (ids beyond input_size() count as removed).
  bool removed(std::uint32_t id) const {
    return id >= vertex_of_input_.size() || vertex_of_input_[id] == kNone;
  }

  // Cells pack their index in 30 bits (about 6.7 cells per point for uniform data; inputs
  // with more than 2^30 cells throw Error).
  static constexpr std::size_t kMaxPoints = (std::size_t{1} << 27) - 8;

  // ---- Queries (exact). `hint` (a vertex id near the query) is used once a removal has
  // made the vertex-to-cell map (4 B per point, not kept by a build alone); otherwise each
  // walk starts where the previous query's ended, so queries in a spatially coherent order
  // are fast.
  Location3 locate(double x, double y, double z, std::uint32_t hint = kNone) const;
  // The vertex nearest to (x, y, z); among equidistant ones, the smallest id. kNone if empty.
  std::uint32_t nearest_vertex(double x, double y, double z, std::uint32_t hint = kNone) const;
  // The k vertices nearest to (x, y, z), nearest first (ties: smaller id first).
  std::vector<std::uint32_t> nearest_vertices(double x, double y, double z, std::size_t k) const;

  // The raw slot where a walk from slot `start` (kNone: near the last query) ends: a cell
  // containing (x, y, z), closed, or an infinite one whose hull triangle the point is
  // strictly beyond. Checks the query as locate() does; kNone in dimension < 2 and, in
  // dimension 2, off the plane.
  std::uint32_t locate_slot(double x, double y, double z, std::uint32_t start = kNone) const;

  // All cells, infinite and free slots included (tds3.hpp), in dimensions 2 and 3. In
  // dimension 2 every finite cell has the extra vertex kApex, a point off the plane
  // (apex()): the planar triangulation is its link (see delaunay3.cpp).
  const Tds3& tds() const noexcept { return tds_; }
  // Dimensions 2 and 3: a cell having vertex v, kNone if v is no vertex (removed, or merged
  // onto another); where the walks around v start (Tds3::for_each_cell_around). Without a
  // vertex-to-cell map (a build alone keeps none) this searches the cells.
  std::uint32_t cell_of(std::uint32_t v) const;
  const double* apex() const noexcept { return apex_; }
  // Coordinates of a vertex id, the apex included.
  const double* point(std::uint32_t v) const noexcept {
    return v == kApex ? apex_ : points_.data() + 3 * std::size_t{v};
  }

private:
  friend Validation validate(const Delaunay3& dt);
  // The weighted triangulation (regular3.hpp) is this engine with weights_ filled: every
  // member below decides by the power test then, and keeps the hidden points.
  friend class Regular3;
  // Weighted: builds the regular triangulation (the weights checked with the points).
  Delaunay3(std::span<const double> xyz, std::span<const double> weights, const Delaunay3Options& options);
  bool weighted() const noexcept { return !weights_.empty(); }
  detail::Triangulation3& engine() noexcept { return *this; }
  // Appends points (and, weighted, their weights) and inserts them; returns the first id.
  std::uint32_t append(std::span<const double> xyz, std::span<const double> weights);
  // Input `id` (a point equal to vertex v merged onto it, or v itself) leaves; weighted, it
  // may then come back with a new weight: the other inputs merged onto v stay.
  void relocate(std::uint32_t id, const double* xyz, const double* weight);
  // Weighted: whether vertex v is hidden (kernel/hidden_points.hpp keeps the list).
  bool is_hidden_vertex(std::uint32_t v);
  // Weighted, after a removal: the hidden inputs in the box [lo, hi] are inserted again
  // (those the cells still hide are hidden again by the insertion).
  void restore_hidden(const double* lo, const double* hi);
  // Inserts the vertices `ids` (their coordinates in points_) in that order (dimension 2
  // or 3, no change of dimension).
  void insert_vertices(std::span<const std::uint32_t> ids);
  // Rebuilds everything from the points not removed, keeping their ids (a change of
  // dimension).
  void rebuild();
  // Takes vertex v out of a triangulation of dimension 2 or 3 (vertex_of_input updated);
  // false when the rest has a lower dimension, which only a rebuild gives.
  bool remove_vertex(std::uint32_t v);
  // Input `id` takes over vertex v (an equal point) as its representative.
  void rename_vertex(std::uint32_t v, std::uint32_t id);
  // cell_of(v) for a vertex of the cells (removal takes v out of vertex_of_input first).
  std::uint32_t find_cell(std::uint32_t v) const;
  // The cells having vertex v (dimensions 2 and 3); makes the vertex-to-cell map.
  std::vector<std::uint32_t> star_of(std::uint32_t v);
  void check_query(const double* p) const;
  // Dimension 2: whether p lies on the plane of the points.
  bool on_plane(const double* p) const;
  // A walk for queries from near `hint`: a cell containing p (closed) or an infinite cell
  // whose hull triangle p is strictly beyond.
  std::uint32_t walk(const double* p, std::uint32_t hint) const;
  void track_magnitudes(std::span<const double> xyz);
};

// Checks a triangulation exactly: orientation of every finite cell, neighbour symmetry,
// the empty-sphere property across every interior facet (local Delaunay everywhere
// implies global, Delaunay's lemma), a convex hull, the Euler relation, and that every
// input point is a vertex or merged onto an identical one.
Validation validate(const Delaunay3& dt);

}  // namespace tessera
