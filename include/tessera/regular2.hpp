// The regular (weighted Delaunay) triangulation of weighted points in the plane, the dual
// of their power diagram (seed 000: Laguerre geometry; seed 001).
//
// A weighted point (p, w) is the disk of centre p and squared radius w (negative weights
// allowed); the power distance of x to it is |x - p|^2 - w. A triangle is in the
// triangulation iff every other weighted point has positive power distance to the circle
// orthogonal to its three (power_test2d_sos, with the same lexicographic perturbation as
// Delaunay2's in-circle test: with all weights equal the triangles are Delaunay2's). A
// point whose power cell is empty is in no triangle: it is hidden. hidden() lists them,
// hider_of() names the triangle that hides one, and a removal brings back the points that
// only the removed vertex's triangles were hiding, so the result is always the
// triangulation a fresh build of the live points gives.
//
// It is Delaunay2's incremental engine (builder, parallel passes, removal, validator) over
// the power test; ids are input indices; a point equal to another with the same weight is
// merged onto it (vertex_of_input); one with a smaller weight at the same place is hidden.
// Weighted points on one line or at one point are not supported yet (Error).
#pragma once

#include <span>
#include <vector>

#include "tessera/delaunay2.hpp"

namespace tessera {

class Regular2;
namespace detail {
// The engine under rt, read-only, for the library's own power cells, writers and bindings
// (its triangles and points are rt's). Not for users: its Delaunay-only queries
// (validate, nearest_vertex) do not know the weights.
const Delaunay2& engine_of(const Regular2& rt) noexcept;
}  // namespace detail

class Regular2 : private Delaunay2 {
public:
  Regular2() = default;
  // Builds the triangulation of interleaved coordinates x0, y0, x1, ... with one weight per
  // point (the incremental algorithm; options.algorithm must be it). Throws InputError for a
  // wrong count, RangeError (an InputError) for a value that is not finite or leaves the
  // kernel's range (a weight counts by its square root).
  Regular2(std::span<const double> xy, std::span<const double> weights, const Delaunay2Options& options = {});

  using Delaunay2::cell_of;
  using Delaunay2::dimension;
  using Delaunay2::hull;
  using Delaunay2::input_size;
  using Delaunay2::kMaxPoints;
  using Delaunay2::locate;
  using Delaunay2::locate_slot;
  using Delaunay2::neighbors;
  using Delaunay2::parallel_insertions;
  using Delaunay2::points;
  using Delaunay2::removed;
  using Delaunay2::tds;
  using Delaunay2::triangle_count;
  using Delaunay2::triangles;
  using Delaunay2::vertex_count;  // vertices in triangles: hidden points are not counted
  using Delaunay2::vertex_of_input;

  const double* point(std::uint32_t id) const { return &points_.at(2 * std::size_t{id}); }
  std::span<const double> weights() const noexcept { return weights_; }
  double weight(std::uint32_t id) const { return weights_.at(id); }

  // ---- Hidden points: live inputs that are their own vertex but in no triangle.
  // Sorted input ids.
  std::vector<std::uint32_t> hidden() const;
  std::size_t hidden_count() const noexcept { return hidden_.size(); }
  // Whether input `id` is hidden (an input merged onto a hidden point is too).
  bool is_hidden(std::uint32_t id) const;
  // What hides input `id` (a hidden one): where its point lies, as locate() says: inside
  // the triangle in_triangle, or on an edge or a vertex whose triangles all hide it (a
  // vertex at the same place with a larger weight: on_vertex). Throws InputError unless
  // `id` is hidden.
  Location2 hider_of(std::uint32_t id) const;

  // ---- Dynamic operations, exact; the result is the triangulation a fresh build of the
  // live weighted points gives. Each sets last_hidden(): the inputs the operation hid (a
  // new point itself among them when it lands hidden).
  std::uint32_t insert(double x, double y, double w);
  // Many at once (interleaved x, y, one weight each), in a spatial order; returns the id of
  // the first.
  std::uint32_t insert(std::span<const double> xy, std::span<const double> weights);
  // Removes input `id` (and the inputs merged onto it); the points its triangles alone were
  // hiding come back.
  void remove(std::uint32_t id);
  // Moves input `id` to (x, y), keeping its id and weight.
  void move(std::uint32_t id, double x, double y);
  // Gives input `id` a new weight, keeping its place.
  void set_weight(std::uint32_t id, double w);
  std::span<const std::uint32_t> last_hidden() const noexcept { return last_hidden_; }

  // The vertex of smallest power distance |p - v|^2 - w_v to (x, y) (the power cell
  // containing it; ties: the smallest id); kNone if there is none. Exact.
  std::uint32_t nearest_power_vertex(double x, double y) const { return nearest_vertex(x, y); }

private:
  friend Validation validate(const Regular2& rt);
  friend const Delaunay2& detail::engine_of(const Regular2& rt) noexcept;
  template <class F>
  void noting_hidden(F&& operation);
  const detail::Triangulation2& state() const noexcept { return *this; }
  std::vector<std::uint32_t> last_hidden_;
};

// Checks the triangulation exactly, as validate(const Delaunay2&) does but with the power
// test across every interior edge, and every hidden point hidden (in conflict with no
// triangle): together they say it is the regular triangulation of the live weighted points.
Validation validate(const Regular2& rt);

}  // namespace tessera
