// Sibson's natural-neighbour coordinates at a query point, and their derivatives, for
// interpolate() and natural_neighbor_coordinates() (interpolate.hpp).
#pragma once

#include <cstdint>
#include <vector>

#include "tessera/delaunay2.hpp"
#include "tessera/interpolate.hpp"

namespace tessera::detail {

// One query at a time over one triangulation; the scratch and the walk's start carry over
// from query to query (no allocation once warm).
class NaturalNeighborQuery {
public:
  explicit NaturalNeighborQuery(const Delaunay2& dt) : dt_(dt) {}

  enum class Where { outside, on_vertex, on_hull_edge, inside };
  // Locates (x, y) and, inside the hull, fills neighbors() (counter-clockwise) with their
  // weights and gradients(): two per neighbour, d(weight)/dx and d(weight)/dy.
  Where evaluate(double x, double y, bool with_gradients);
  const std::vector<NaturalNeighbor>& neighbors() const { return neighbors_; }
  const std::vector<double>& gradients() const { return gradients_; }
  // The slot the last walk ended in (a triangle containing the query, or infinite).
  std::uint32_t slot() const { return slot_; }

private:
  const Delaunay2& dt_;
  std::uint32_t slot_ = kNone;
  struct BoundaryEdge {
    std::uint32_t from, to, inside;  // counter-clockwise around the cavity; inside: its triangle
  };
  struct Frame {
    std::uint32_t triangle, next_edge, remaining;
  };
  std::vector<std::uint32_t> cavity_;
  std::vector<BoundaryEdge> boundary_;
  std::vector<Frame> stack_;
  std::vector<double> centers_;  // per cavity triangle (cavity_ order): circumcenter - q
  std::vector<double> polygon_;
  std::vector<NaturalNeighbor> neighbors_;
  std::vector<double> gradients_;
};

}  // namespace tessera::detail
