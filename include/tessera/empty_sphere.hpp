// The largest empty sphere centred in the convex hull (the 3D analogue of
// largest_empty_circle in voronoi2.hpp).
#pragma once

#include <cstdint>

#include "tessera/delaunay3.hpp"

namespace tessera {

// The largest sphere with no point inside whose centre lies in the convex hull. Its centre is
// a Voronoi vertex inside the hull, a point where a Voronoi edge crosses a hull triangle, or
// where a Voronoi face crosses a hull edge. Which Voronoi vertices lie inside the hull is
// decided exactly (orient3d_circumcentre); the crossings with the hull boundary are the
// vertices of the Voronoi cells restricted to each hull triangle, clipped in double; the
// largest radius wins. Coplanar points (dimension 2): the same restricted cells in each
// triangle of the plane; collinear: the middle of the largest gap. `sites` are the points on
// the sphere that define the centre: four inside, three or two on the boundary (the rest
// kNone).
struct EmptySphere {
  double centre[3] = {0.0, 0.0, 0.0};
  double radius = 0.0;
  std::uint32_t sites[4] = {kNone, kNone, kNone, kNone};
};
EmptySphere largest_empty_sphere(const Delaunay3& dt);

}  // namespace tessera
