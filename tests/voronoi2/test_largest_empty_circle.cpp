// The largest empty circle centerd in the convex hull: known shapes, a case whose answer is
// on the hull boundary, and on random and degenerate sets: empty, centerd in the hull, and
// at least as large as the best of many sampled centers (brute force).
#include <gtest/gtest.h>

#include <cmath>

#include "point_sets.hpp"
#include "tessera/delaunay2.hpp"
#include "tessera/predicates.hpp"
#include "tessera/voronoi2.hpp"

namespace tessera::test {
namespace {

TEST(LargestEmptyCircle, KnownShapes) {
  const Delaunay2 square(std::vector<double>{0, 0, 1, 0, 1, 1, 0, 1});
  EmptyCircle c = largest_empty_circle(square);
  EXPECT_NEAR(c.center[0], 0.5, 1e-15);
  EXPECT_NEAR(c.center[1], 0.5, 1e-15);
  EXPECT_NEAR(c.radius, std::sqrt(0.5), 1e-15);
  // An obtuse triangle: its circumcenter is outside, so the answer is on the long side, where
  // the bisector of (0, 0) and (5, 1) crosses it: x^2 = (x - 5)^2 + 1, x = 2.6 (or 7.4).
  const Delaunay2 obtuse(std::vector<double>{0, 0, 10, 0, 5, 1});
  c = largest_empty_circle(obtuse);
  EXPECT_NEAR(c.radius, 2.6, 1e-14);
  EXPECT_NEAR(c.center[1], 0.0, 1e-15);
  EXPECT_EQ(c.sites[2], kNone);
  // Collinear: the middle of the largest gap.
  const Delaunay2 line(std::vector<double>{0, 0, 1, 0, 5, 0});
  c = largest_empty_circle(line);
  EXPECT_EQ(c.radius, 2.0);
  EXPECT_EQ(c.center[0], 3.0);
  // A grid: a cell's center, whatever the ties.
  std::vector<double> grid;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j) {
      grid.push_back(i);
      grid.push_back(j);
    }
  EXPECT_NEAR(largest_empty_circle(Delaunay2(grid)).radius, std::sqrt(0.5), 1e-14);
  EXPECT_EQ(largest_empty_circle(Delaunay2(std::vector<double>{})).radius, 0.0);
}

TEST(LargestEmptyCircle, BeatsSampledCentersAndIsEmpty) {
  for (const auto& set : standard_point_sets_2d(150, 51)) {
    if (set.collinear) continue;
    const Delaunay2 dt(set.xy);
    const EmptyCircle c = largest_empty_circle(dt);
    const auto hull = dt.hull();
    const auto& xy = set.xy;
    double scale = 0;
    for (const double v : xy) scale = std::max(scale, std::abs(v));
    auto nearest = [&](double x, double y) {
      double best = INFINITY;
      for (std::size_t i = 0; i < xy.size(); i += 2) best = std::min(best, std::hypot(xy[i] - x, xy[i + 1] - y));
      return best;
    };
    // Empty, and centerd in the hull, to the rounding of the center's coordinates (an ulp of
    // the data's magnitude: at 1e6 that is 1e-10, as large as the circle of points within
    // 1e-9 of (1e6, 1e6)).
    const double slack = 8 * (std::nextafter(scale, INFINITY) - scale);
    EXPECT_GE(nearest(c.center[0], c.center[1]), c.radius * (1 - 1e-9) - slack) << set.name;
    for (std::size_t k = 0; k < hull.size(); ++k) {
      const double* a = &xy[2 * std::size_t{hull[k]}];
      const double* b = &xy[2 * std::size_t{hull[(k + 1) % hull.size()]}];
      // The distance of the center beyond the hull edge (negative inside), scaled to the data.
      const double ex = (b[0] - a[0]) / scale, ey = (b[1] - a[1]) / scale;
      const double cross = (ex * (c.center[1] - a[1]) / scale - ey * (c.center[0] - a[0]) / scale) / std::hypot(ex, ey);
      EXPECT_GE(cross * scale, -1e-9 * c.radius - slack) << set.name;
    }
    // No sampled center inside the hull does better: barycentric samples of the triangles.
    Random rng(7);
    const auto tri = dt.triangles();
    double sampled = 0;
    for (int k = 0; k < 3000; ++k) {
      const std::size_t t = rng.next() % (tri.size() / 3);
      double u = rng.uniform(), v = rng.uniform();
      if (u + v > 1) u = 1 - u, v = 1 - v;
      const double* a = &xy[2 * std::size_t{tri[3 * t]}];
      const double* b = &xy[2 * std::size_t{tri[3 * t + 1]}];
      const double* d = &xy[2 * std::size_t{tri[3 * t + 2]}];
      sampled = std::max(sampled, nearest(a[0] + u * (b[0] - a[0]) + v * (d[0] - a[0]), a[1] + u * (b[1] - a[1]) + v * (d[1] - a[1])));
    }
    EXPECT_GE(c.radius * (1 + 1e-9) + slack, sampled) << set.name;
  }
}

}  // namespace
}  // namespace tessera::test
