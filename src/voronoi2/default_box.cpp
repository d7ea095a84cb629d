// The default clip box of the Voronoi cells, in 2D and 3D (voronoi2.hpp, voronoi3.hpp).
#include <algorithm>
#include <cmath>

#include "tessera/voronoi2.hpp"
#include "tessera/voronoi3.hpp"

namespace tessera {
namespace {

// lo[0..d) and hi[0..d) of the grown bounding box of n points of dimension d.
void grown_box(std::span<const double> p, std::size_t d, double margin, double* lo, double* hi) {
  if (p.size() < d) {
    std::fill(lo, lo + d, 0.0);
    std::fill(hi, hi + d, 1.0);
    return;
  }
  std::copy(p.begin(), p.begin() + static_cast<std::ptrdiff_t>(d), lo);
  std::copy(p.begin(), p.begin() + static_cast<std::ptrdiff_t>(d), hi);
  for (std::size_t i = 0; i + d <= p.size(); i += d)
    for (std::size_t a = 0; a < d; ++a) lo[a] = std::min(lo[a], p[i + a]), hi[a] = std::max(hi[a], p[i + a]);
  double side = 0.0, magnitude = 1.0;
  for (std::size_t a = 0; a < d; ++a) side = std::max(side, hi[a] - lo[a]), magnitude = std::max(magnitude, std::fabs(lo[a]));
  double grow = margin * side;
  if (!(grow > 0)) grow = margin * magnitude;  // a single point
  if (!std::isfinite(grow)) grow = side;       // a span beyond the double range
  for (std::size_t a = 0; a < d; ++a) lo[a] -= grow, hi[a] += grow;
}

}  // namespace

std::array<double, 4> default_clip_box(std::span<const double> xy, double margin) {
  double lo[2], hi[2];
  grown_box(xy, 2, margin, lo, hi);
  return {lo[0], lo[1], hi[0], hi[1]};
}

ClipRegion3 default_clip_region(std::span<const double> xyz, double margin) {
  ClipRegion3 r;
  grown_box(xyz, 3, margin, r.lo, r.hi);
  return r;
}

}  // namespace tessera
