// Interpolation of values given at the points of a Delaunay2 (seed 001).
//
//   linear            the triangulated irregular network: the plane through the triangle's
//                     three values (C0; its gradient is the triangle's).
//   natural neighbour Sibson's interpolant: the query point q takes part of the Voronoi cell
//                     of each of its natural neighbours when inserted; the weight of a
//                     neighbour is the share of q's new cell taken from its cell. The weights
//                     are non-negative, sum to 1, reproduce linear functions exactly, and are
//                     continuous (C1 away from the data points). The gradient is the exact
//                     derivative of the interpolant: d(area taken from v)/dq is l_v/d_v times
//                     (m_v - q), for the new Voronoi edge between q and v of length l_v and
//                     midpoint m_v, and d_v = |v - q|.
//
// Which triangles and neighbours take part is decided exactly (orient2d, incircle); the
// weights and values are computed in double relative to q. Outside the convex hull both
// give NaN; on the hull boundary the natural-neighbour value is its limit there, the linear
// interpolation along the hull edge. At a data point: its value. The natural-neighbour
// gradient is NaN on the hull boundary and at the data points (Sibson's interpolant is not
// differentiable there).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace tessera {

class Delaunay2;

struct Interpolated {
  double value;
  double gradient[2];
};

enum class InterpolationMethod { linear, natural_neighbor };

// Evaluates at every query (x, y interleaved). `values` has one value per input point of dt
// (a merged duplicate's own value is not used: the first occurrence's is). Queries in a
// spatially coherent order (a raster, a path) are fastest: each walk starts where the
// previous query ended. Throws InputError for a wrong number of values or a query that is
// not finite or leaves the kernel's range with the points.
std::vector<Interpolated> interpolate(const Delaunay2& dt, std::span<const double> values,
                                      std::span<const double> queries,
                                      InterpolationMethod method = InterpolationMethod::natural_neighbor);

// The natural neighbours of (x, y) and their Sibson weights (summing to 1), in
// counter-clockwise order around the point; empty outside the convex hull. On a data point:
// that vertex with weight 1; on the hull boundary: the edge's two ends, linearly.
struct NaturalNeighbor {
  std::uint32_t vertex;
  double weight;
};
std::vector<NaturalNeighbor> natural_neighbor_coordinates(const Delaunay2& dt, double x, double y);

}  // namespace tessera
