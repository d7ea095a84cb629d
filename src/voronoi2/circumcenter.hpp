// Voronoi vertices of a Delaunay2: the circumcenters of its finite triangles, shared by the
// Voronoi2 class and the cell clipping.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "tessera/delaunay2.hpp"

namespace tessera::detail {

// Circumcenter of the counter-clockwise, non-collinear triangle a, b, c.
void circumcenter(const double* a, const double* b, const double* c, double* center) noexcept;
// Its power center (the center of the circle orthogonal to the three weighted points; w
// holds their weights): the circumcenter for w == nullptr.
void power_center(const double* a, const double* b, const double* c, const double* w, double* center) noexcept;

// Two coordinates per raw triangle slot of dt (dimension 2): the circumcenters of the finite
// triangles (other slots are left uninitialised); with weights (one per input), their power
// centers. Triangles with one circumcircle (joined across edges whose four points are
// exactly cocircular; weighted, whose power test is 0) all take the value of the first.
std::unique_ptr<double[]> slot_circumcenters(const Delaunay2& dt, std::span<const double> weights = {});

}  // namespace tessera::detail

namespace tessera::detail {

// A hint to fetch the cache line at p: the loops over triangles and vertices issue them a
// few iterations ahead, because their loads go to random places (vertex ids are input
// indices) and would otherwise each wait for memory in turn.
inline void prefetch(const void* p) noexcept {
#if defined(__GNUC__)
  __builtin_prefetch(p);
#else
  (void)p;
#endif
}

// The unit vector along (x, y), scaled first so that tiny and huge vectors normalise too.
inline void unit_vector(double x, double y, double* out) noexcept {
  const double m = std::max(std::abs(x), std::abs(y));
  x /= m;
  y /= m;
  const double length = std::sqrt(x * x + y * y);
  out[0] = x / length;
  out[1] = y / length;
}

// The unit normal on the right of the directed segment from -> to: out of the hull for a
// counter-clockwise hull edge, and the direction of the Voronoi edge of (from, to) away
// from the triangle on its left.
inline void right_normal(const double* from, const double* to, double* out) noexcept {
  unit_vector(to[1] - from[1], from[0] - to[0], out);
}

}  // namespace tessera::detail
