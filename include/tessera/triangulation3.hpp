// The state of a triangulation of points in space, on which the 3D engine works: the
// points, the cells (a Tds3), the map from inputs to vertices, and what degenerate
// dimensions need. The engine (src/delaunay3/: builder, parallel passes, validator) is
// written once over this and a conflict test (src/delaunay3/conflict.hpp); Delaunay3 is
// this state with the empty-sphere test and its public API. Weighted points (a regular
// triangulation) add their weights here, and points that end up in no cell are `hidden`.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "tessera/core.hpp"
#include "tessera/hidden_grid.hpp"
#include "tessera/tds3.hpp"

namespace tessera::detail {

struct Triangulation3 {
  std::vector<double> points_;   // x, y, z per input
  std::vector<double> weights_;  // per input, or none (all zero: Delaunay)
  std::vector<std::uint32_t> vertex_of_input_;
  Tds3 tds_;
  std::vector<std::uint32_t> chain_;  // dimension <= 1: the vertices along the line
  // Inputs that are their own vertex but in no cell (weighted points only: their power
  // distance to the cells' orthogonal spheres is positive), in the order they went.
  std::vector<std::uint32_t> hidden_;
  // The hidden inputs by place, made with the first removal that needs it.
  HiddenGrid<3> hidden_grid_;
  // The inputs that went into hidden_ and out of it since the last clear (for what one
  // operation hid).
  std::vector<std::uint32_t> hid_log_, unhid_log_;
  // From the first removal on: per vertex, a cell that had it when it was written. Checked
  // before use (insertions leave stale entries), a walk otherwise.
  std::vector<std::uint32_t> vertex_cell_;
  // Insertion state: the marks of the cavity search, two bits per cell (in the cavity;
  // tested and not in conflict), packed: 1 byte per 4 cells.
  std::vector<std::uint64_t> cell_marks_;
  double apex_[3] = {0.0, 0.0, 0.0};
  std::uint32_t walk_start_ = 0;  // a live cell near the last change
  // A cell near the last query's point, where the next query's walk starts (queries in a
  // coherent order then walk a few steps). Queries may run concurrently: any live cell is a
  // correct start, so a relaxed atomic is enough.
  struct LastQuery {
    std::atomic<std::uint32_t> cell{kNone};
    LastQuery() = default;
    LastQuery(const LastQuery& other) : cell(other.cell.load(std::memory_order_relaxed)) {}
    LastQuery& operator=(const LastQuery& other) {
      cell.store(other.cell.load(std::memory_order_relaxed), std::memory_order_relaxed);
      return *this;
    }
  };
  mutable LastQuery last_query_;
  double smallest_magnitude_ = 0.0, largest_magnitude_ = 0.0;
  std::size_t vertex_count_ = 0;  // vertices in cells (or in the chain)
  std::size_t live_inputs_ = 0;   // input points not removed
  std::size_t finite_cells_ = 0;
  std::size_t parallel_insertions_ = 0;
  int dimension_ = -1;
  int plane_axis_ = -1;
  bool apex_below_ = true;  // along plane_axis_ (dimension 2)

  std::size_t input_size() const noexcept { return points_.size() / 3; }
  const double* point(std::uint32_t v) const noexcept {
    return v == kApex ? apex_ : points_.data() + 3 * std::size_t{v};
  }
  // The vertex-to-cell map's entries for cell t's vertices, if the map is kept.
  void note_cell(std::uint32_t t) noexcept {
    if (vertex_cell_.empty()) return;
    for (std::size_t i = 0; i < 4; ++i) {
      const std::uint32_t v = tds_.tet[4 * std::size_t{t} + i];
      if (v < kApex) vertex_cell_[v] = t;
    }
  }
};

}  // namespace tessera::detail
