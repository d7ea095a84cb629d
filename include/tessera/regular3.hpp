// The regular (weighted Delaunay) triangulation of weighted points in space, the dual of
// their power diagram (seed 000: Laguerre geometry; seed 001).
//
// A weighted point (p, w) is the ball of centre p and squared radius w (negative weights
// allowed); the power distance of x to it is |x - p|^2 - w. A cell is in the triangulation
// iff every other weighted point has positive power distance to the sphere orthogonal to
// the cell's four (power_test3d_sos, with the same lexicographic perturbation as
// Delaunay3's in-sphere test: with all weights equal the cells are Delaunay3's, cell for
// cell). A point whose power cell is empty is in no cell: it is hidden. hidden() lists
// them, hider_of() names the cell that hides one, and a removal brings back the points
// that only the removed vertex's cells were hiding, so the result is always the
// triangulation a fresh build of the live points gives.
//
// It is Delaunay3's engine (builder, parallel passes, removal, validator) over the power
// test, so everything Delaunay3 offers reads the same here: ids are input indices; a point
// equal to another with the same weight is merged onto it (vertex_of_input); one with a
// smaller weight at the same place is hidden. Coplanar points give the regular
// triangulation of their plane (dimension 2). Weighted points on one line or at one point
// are not supported yet (Error).
#pragma once

#include <span>
#include <vector>

#include "tessera/delaunay3.hpp"

namespace tessera {

class Regular3;
namespace detail {
// The engine under rt, read-only, for the library's own power cells, writers and bindings
// (its cells and points are rt's). Not for users: its Delaunay-only queries (validate,
// nearest_vertex) do not know the weights.
const Delaunay3& engine_of(const Regular3& rt) noexcept;
}  // namespace detail

class Regular3 : private Delaunay3 {
public:
  Regular3() = default;
  // Builds the triangulation of interleaved coordinates x0, y0, z0, x1, ... with one
  // weight per point. Throws InputError for a wrong count, RangeError (an InputError) for a
  // value that is not finite or leaves the kernel's range (a weight counts by its square
  // root).
  Regular3(std::span<const double> xyz, std::span<const double> weights, const Delaunay3Options& options = {});

  using Delaunay3::apex;
  using Delaunay3::cell_of;
  using Delaunay3::chain;
  using Delaunay3::dimension;
  using Delaunay3::hull;
  using Delaunay3::input_size;
  using Delaunay3::kMaxPoints;
  using Delaunay3::locate;
  using Delaunay3::locate_slot;
  using Delaunay3::neighbors;
  using Delaunay3::parallel_insertions;
  using Delaunay3::planar_corners;
  using Delaunay3::plane_axis;
  using Delaunay3::point;
  using Delaunay3::points;
  using Delaunay3::removed;
  using Delaunay3::tds;
  using Delaunay3::tetrahedra;
  using Delaunay3::tetrahedron_count;
  using Delaunay3::triangle_count;
  using Delaunay3::triangles;
  using Delaunay3::vertex_count;  // vertices in cells: hidden points are not counted
  using Delaunay3::vertex_of_input;

  std::span<const double> weights() const noexcept { return weights_; }
  double weight(std::uint32_t id) const { return weights_.at(id); }

  // ---- Hidden points: live inputs that are their own vertex but in no cell.
  // Sorted input ids.
  std::vector<std::uint32_t> hidden() const;
  std::size_t hidden_count() const noexcept { return hidden_.size(); }
  // Whether input `id` is hidden (an input merged onto a hidden point is too).
  bool is_hidden(std::uint32_t id) const;
  // What hides input `id` (a hidden one): where its point lies, as locate() says: inside
  // the cell in_cell, or on a facet, an edge or a vertex whose cells all hide it (a
  // vertex at the same place with a larger weight: on_vertex). Throws InputError unless
  // `id` is hidden.
  Location3 hider_of(std::uint32_t id) const;

  // ---- Dynamic operations, exact; the result is the triangulation a fresh build of the
  // live weighted points gives. Each sets last_hidden(): the inputs the operation hid (a
  // new point itself among them when it lands hidden).
  std::uint32_t insert(double x, double y, double z, double w);
  // Many at once (interleaved x, y, z, one weight each), in a spatial order; returns the id
  // of the first.
  std::uint32_t insert(std::span<const double> xyz, std::span<const double> weights);
  // Removes input `id` (and the inputs merged onto it); the points its cells alone were
  // hiding come back.
  void remove(std::uint32_t id);
  // Moves input `id` to (x, y, z), keeping its id and weight.
  void move(std::uint32_t id, double x, double y, double z);
  // Gives input `id` a new weight, keeping its place.
  void set_weight(std::uint32_t id, double w);
  std::span<const std::uint32_t> last_hidden() const noexcept { return last_hidden_; }

  // The vertex of smallest power distance |p - v|^2 - w_v to (x, y, z) (the power cell
  // containing it; ties: the smallest id); kNone if there is none. Exact.
  std::uint32_t nearest_power_vertex(double x, double y, double z) const;

private:
  friend Validation validate(const Regular3& rt);
  friend const Delaunay3& detail::engine_of(const Regular3& rt) noexcept;
  // Runs an operation and records in last_hidden_ what it hid.
  template <class F>
  void noting_hidden(F&& operation);
  const detail::Triangulation3& state() const noexcept { return *this; }
  std::vector<std::uint32_t> last_hidden_;
};

// Checks the triangulation exactly, as validate(const Delaunay3&) does but with the power
// test across every interior facet, and every hidden point hidden (in conflict with no
// cell): together they say it is the regular triangulation of the live weighted points.
Validation validate(const Regular3& rt);

}  // namespace tessera
