// The state of a triangulation of points in the plane, on which the 2D engine works: the
// points, the triangles (a Tds2), the map from inputs to vertices, and what degenerate
// dimensions need. The engine's insertion and validator (src/delaunay2/) are written once
// over this and a conflict test (src/delaunay2/conflict.hpp); Delaunay2 is this state with
// the empty-circle test and its public API. Weighted points (a regular triangulation) add
// their weights here, and points that end up in no triangle are `hidden`.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "tessera/core.hpp"
#include "tessera/hidden_grid.hpp"
#include "tessera/tds2.hpp"

namespace tessera::detail {

struct Triangulation2 {
  std::vector<double> points_;   // x, y per input
  std::vector<double> weights_;  // per input, or none (all zero: Delaunay)
  std::vector<std::uint32_t> vertex_of_input_;
  Tds2 tds_;
  std::vector<std::uint32_t> chain_;  // dimension <= 1: the vertices along the line
  // Inputs that are their own vertex but in no triangle (weighted points only: their power
  // distance to the triangles' orthogonal circles is positive), in the order they went.
  std::vector<std::uint32_t> hidden_;
  // The hidden inputs by place, made with the first removal that needs it; the inputs that
  // went into hidden_ and out of it since the last clear (for what one operation hid).
  HiddenGrid<2> hidden_grid_;
  std::vector<std::uint32_t> hid_log_, unhid_log_;
  // Insertion state: the cavity marks of the search.
  std::vector<std::uint8_t> in_cavity_;
  // Dimension 2: one triangle slot per vertex (where walks from a hint start, and where
  // removal finds the star); kNone for inputs that are not vertices.
  std::vector<std::uint32_t> vertex_cell_;
  double smallest_magnitude_ = 0.0, largest_magnitude_ = 0.0;
  std::size_t live_inputs_ = 0;   // input points not removed
  std::uint32_t walk_start_ = 0;  // a live triangle slot near the last change
  std::size_t vertex_count_ = 0;  // vertices in triangles (or in the chain)
  std::size_t finite_triangles_ = 0;
  std::size_t parallel_insertions_ = 0;  // of the construction, by several threads at once
  int dimension_ = -1;

  std::size_t input_size() const noexcept { return points_.size() / 2; }
};

}  // namespace tessera::detail
