// The Delaunay triangulation of points in the plane.
//
// Exact: every decision is an exact predicate, and in-circle zeros are resolved by the
// kernel's lexicographic symbolic perturbation, so the triangulation of a point set is
// unique (whatever the input order, the labels, or the duplicates).
//
// The triangles are a Tds2 (tds2.hpp: the index picture, the half-edges, the infinite vertex
// closing the hull, the traversal). The public arrays below list finite triangles only.
//
// Vertex ids are input indices. A point equal to an earlier one is merged onto the first
// occurrence: vertex_of_input()[i] names the vertex that represents input point i.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "tessera/core.hpp"
#include "tessera/tds2.hpp"
#include "tessera/triangulation2.hpp"

namespace tessera {

// Where a query point lies (Delaunay2::locate): LocationKind (core.hpp), in_triangle being
// inside the triangle vertices[0..2], counter-clockwise, and outside_hull beyond the hull
// edge vertices[0] -> vertices[1] (counter-clockwise on the hull).
struct Location2 {
  LocationKind kind = LocationKind::none;
  std::uint32_t vertices[3] = {kNone, kNone, kNone};
};

// How to build it. All algorithms give the identical triangle set (the triangulation is
// unique under the perturbation); `incremental` is the fast one, the others are the
// algorithms the seed documents teach, kept selectable for study and cross-checking.
enum class Delaunay2Algorithm {
  incremental,         // BRIO + Hilbert order, visibility walk, Bowyer-Watson cavity
  lawson_flip,         // any triangulation, then flip non-Delaunay edges (seed 001)
  divide_and_conquer,  // Guibas and Stolfi
  lifting_map,         // lower convex hull of the points lifted to the paraboloid (seed 000)
};

// The algorithms by name: "incremental", "lawson_flip", "divide_and_conquer", "lifting_map".
std::optional<Delaunay2Algorithm> parse_delaunay2_algorithm(std::string_view name);
std::string_view delaunay2_algorithm_name(Delaunay2Algorithm algorithm);
std::vector<std::string_view> delaunay2_algorithm_names();

struct Delaunay2Options {
  std::uint64_t seed = 0;  // for the biased randomised insertion order
  Delaunay2Algorithm algorithm = Delaunay2Algorithm::incremental;
  // Threads for the incremental construction; 0: one per core (hardware_concurrency), at
  // most 63. The triangles are the same whatever the count (the triangulation is unique);
  // only their order in triangles() may differ.
  unsigned threads = 0;
};

// The state (points, triangles, vertex map) is the engine's (triangulation2.hpp), kept
// private.
class Delaunay2 : private detail::Triangulation2 {
public:
  Delaunay2() = default;
  // Builds the triangulation of interleaved coordinates x0, y0, x1, y1, ...
  // Throws InputError if a coordinate is not finite or the data leave the kernel's range.
  // The object keeps a copy of the coordinates (points()).
  explicit Delaunay2(std::span<const double> xy, const Delaunay2Options& options = {});
  // The same without the copy: the object takes the vector over (moved from only if the
  // construction succeeds; on an InputError it is left as it was).
  explicit Delaunay2(std::vector<double>&& xy, const Delaunay2Options& options = {});
  // The same from separate x and y arrays of equal length.
  Delaunay2(std::span<const double> x, std::span<const double> y,
            const Delaunay2Options& options = {});

  // Number of input points, and of distinct ones (the vertices).
  std::size_t input_size() const noexcept { return points_.size() / 2; }
  std::size_t vertex_count() const noexcept { return vertex_count_; }
  // -1 without points, 0 if all points coincide, 1 if they are collinear, else 2.
  int dimension() const noexcept { return dimension_; }
  std::span<const double> points() const noexcept { return points_; }
  std::span<const std::uint32_t> vertex_of_input() const noexcept { return vertex_of_input_; }

  // Finite triangles, counter-clockwise, three vertex ids each.
  std::vector<std::uint32_t> triangles() const;
  // Per finite triangle, the finite triangle across edge i (index into triangles()/3), or
  // kNone across a hull edge.
  std::vector<std::uint32_t> neighbors() const;
  // The convex hull as a counter-clockwise cycle of vertex ids, collinear hull points
  // included. In dimension 1: the vertices in order along their line; in dimension 0: the one vertex.
  std::vector<std::uint32_t> hull() const;
  std::size_t triangle_count() const noexcept { return finite_triangles_; }
  // Of the construction's insertions, how many several threads did at once (the others
  // went one by one: small rounds, and points whose change reached beyond a thread's part
  // of the plane). 0 with one thread.
  std::size_t parallel_insertions() const noexcept { return parallel_insertions_; }

  // ---- Dynamic operations. Ids stay input indices: an inserted point gets the next one.
  // Insertions and removals are exact and keep the triangulation the unique (perturbed)
  // Delaunay triangulation of the current points. Throws InputError for coordinates that
  // are not finite or leave the kernel's range together with the existing points.

  // Inserts one point; returns its id. A point equal to a vertex is merged onto it.
  std::uint32_t insert(double x, double y);
  // Inserts many (interleaved x, y), in a spatial order; returns the id of the first.
  std::uint32_t insert(std::span<const double> xy);
  // Removes the vertex of input point `id` (and every input merged onto it): their
  // vertex_of_input() becomes kNone; the hole is retriangulated exactly.
  void remove(std::uint32_t id);
  // Moves the vertex of input point `id` to (x, y), keeping its id.
  void move(std::uint32_t id, double x, double y);
  // Whether input point `id` is removed (ids beyond input_size() count as removed).
  bool removed(std::uint32_t id) const {
    return id >= vertex_of_input_.size() || vertex_of_input_[id] == kNone;
  }

  // Takes the storage out, leaving an empty object: the coordinates, vertex_of_input, and
  // the triangles; for structures built on a Delaunay triangulation (Cdt2), without
  // copying it.
  struct Storage {
    std::vector<double> points;
    std::vector<std::uint32_t> vertex_of_input;
    Tds2 tds;
  };
  Storage release() &&;

  // Half-edges pack a triangle index in 30 bits: at most this many points.
  static constexpr std::size_t kMaxPoints = (std::size_t{1} << 29) - 4;

  // ---- Queries (exact). `hint`: a vertex id near the query, where the walk starts.
  Location2 locate(double x, double y, std::uint32_t hint = kNone) const;
  // The vertex nearest to (x, y); among equidistant ones, the smallest id. kNone if empty.
  std::uint32_t nearest_vertex(double x, double y, std::uint32_t hint = kNone) const;
  // The k vertices nearest to (x, y), nearest first (ties: smaller id first).
  std::vector<std::uint32_t> nearest_vertices(double x, double y, std::size_t k,
                                              std::uint32_t hint = kNone) const;

  // All triangles, infinite and free slots included (tds2.hpp), in dimension 2 (empty
  // otherwise).
  const Tds2& tds() const noexcept { return tds_; }
  // Dimension 2: a triangle slot having vertex v (v a vertex), kNone otherwise; where the
  // traversal around v starts (Tds2::for_each_edge_from).
  std::uint32_t cell_of(std::uint32_t v) const noexcept {
    return dimension_ == 2 && !removed(v) && vertex_of_input_[v] == v ? vertex_cell_[v] : kNone;
  }
  // The raw slot where a walk from slot `start` (kNone: near the last change) ends: a
  // triangle containing (x, y), closed, or an infinite one whose hull edge (x, y) is strictly
  // beyond. Checks the query as locate() does; dimension 2 only (else kNone).
  std::uint32_t locate_slot(double x, double y, std::uint32_t start = kNone) const;

private:
  friend Validation validate(const Delaunay2& dt);
  // The weighted triangulation (regular2.hpp) is this engine with weights_ filled: the
  // members below decide by the power test then, and keep the hidden points.
  friend class Regular2;
  // Weighted (incremental only): builds the regular triangulation.
  Delaunay2(std::vector<double>&& xy, std::span<const double> weights, const Delaunay2Options& options);
  bool weighted() const noexcept { return !weights_.empty(); }
  detail::Triangulation2& engine() noexcept { return *this; }
  // Appends points (and, weighted, their weights) and inserts them; returns the first id.
  std::uint32_t append(std::span<const double> xy, std::span<const double> weights);
  // Inserts the vertices `ids` (their coordinates in points_), dimension 2.
  void insert_vertices(std::span<const std::uint32_t> ids);
  // Input `id` leaves its vertex (the other inputs merged onto it stay) and comes back at
  // xy, weighted with a new weight if `weight` is given.
  void relocate(std::uint32_t id, const double* xy, const double* weight);
  // Weighted: whether vertex v is hidden (kernel/hidden_points.hpp keeps the list).
  bool is_hidden_vertex(std::uint32_t v);
  // Insertion scratch (the cavity marks) sized to the storage.
  void prepare_insertion();
  // vertex_cell_ from the triangles.
  void index_vertex_cells();
  // Rebuilds everything from the live points (dimension changes are rare: a rebuild is
  // simpler than keeping a 1-dimensional structure dynamic).
  void rebuild_from_live_points();
  // InputError unless (x, y) is finite and within the kernel's range of the points.
  void check_query(double x, double y) const;
  // Walk for queries; start near `hint` when it is a vertex.
  std::uint32_t walk(const double* p, std::uint32_t hint) const;
  // Removes vertex v from a two-dimensional triangulation (vertex_of_input already updated);
  // weighted, the hidden points the hole held are inserted again.
  void remove_vertex(std::uint32_t v);
  // Range of the coordinates so far (for the range check of inserted points).
  void track_magnitudes(std::span<const double> xy);
  // Sets the storage from finite counter-clockwise triangles (input ids) that triangulate
  // the convex hull of the distinct points, adding the infinite triangles.
  void assemble(std::span<const std::uint32_t> finite_triangles);
};

// Checks a triangulation exactly: orientation of every triangle, neighbour symmetry, the
// empty-circle property of every edge (local Delaunay everywhere implies global, Delaunay's
// lemma), a convex hull, the Euler counts f = 2n - 2 - k and e = 3n - 3 - k (seed 000), and
// that every input point is a vertex or merged onto an identical one.
Validation validate(const Delaunay2& dt);

// Checks exactly that given triangles (three input indices each; a merged duplicate stands
// for the point it was merged onto) are a Delaunay triangulation of dt's points: each
// strictly counter-clockwise, no edge twice in one direction, boundary edges exactly the
// hull's (collinear hull points included), every distinct point a vertex, and every interior
// edge locally Delaunay (a cocircular tie may take either diagonal). At most 50 problems.
// Throws InputError for a count not a multiple of 3 or an index that names no live point.
Validation validate_triangles(const Delaunay2& dt, std::span<const std::uint32_t> triangles);

// Makes any given triangulation of the points Delaunay by edge flips (Lawson; seed 001).
// Input: counter-clockwise triangles (vertex indices into xy, interleaved x0, y0, x1, ...)
// forming a triangulation of the convex hull of the points they use. Returns the Delaunay
// triangles of those points, counter-clockwise, ties broken by the same perturbation as
// Delaunay2, so the result equals the triangles of a Delaunay2 of those points. Throws
// InputError if a triangle is not counter-clockwise (flat ones included), an edge is shared
// by more than two triangles or inconsistently oriented, an index is out of range, or the
// triangles do not form a disk whose boundary is a convex polygon.
std::vector<std::uint32_t> lawson_flip(std::span<const double> xy,
                                       std::span<const std::uint32_t> triangles);

}  // namespace tessera
