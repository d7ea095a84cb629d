// The largest empty sphere centerd in the convex hull: known shapes (inside, on the
// boundary, coplanar, collinear), and on every 3D point set: empty, centerd in the hull, and
// at least as large as the best of many sampled centers (brute force).
#include <gtest/gtest.h>

#include <cmath>

#include "../delaunay3/point_sets3.hpp"
#include "random.hpp"
#include "tessera/voronoi3.hpp"

namespace tessera::test {
namespace {

double nearest_distance(const std::vector<double>& xyz, const double* c) {
  double best = INFINITY;
  for (std::size_t i = 0; i < xyz.size(); i += 3)
    best = std::min(best, std::hypot(xyz[i] - c[0], xyz[i + 1] - c[1], xyz[i + 2] - c[2]));
  return best;
}

TEST(LargestEmptySphere, KnownShapes) {
  // The cube's corners: its center.
  std::vector<double> cube;
  for (int i = 0; i < 8; ++i) cube.insert(cube.end(), {double(i & 1), double(i >> 1 & 1), double(i >> 2)});
  EmptySphere s = largest_empty_sphere(Delaunay3(cube));
  for (const double c : s.center) EXPECT_NEAR(c, 0.5, 1e-15);
  EXPECT_NEAR(s.radius, std::sqrt(0.75), 1e-15);
  // A regular tetrahedron: its circumcenter, defined by all four points.
  const std::vector<double> regular{1, 1, 1, 1, -1, -1, -1, 1, -1, -1, -1, 1};
  s = largest_empty_sphere(Delaunay3(regular));
  for (const double c : s.center) EXPECT_NEAR(c, 0.0, 1e-15);
  EXPECT_NEAR(s.radius, std::sqrt(3.0), 1e-15);
  EXPECT_NE(s.sites[3], kNone);
  // A flat tetrahedron whose circumcenter is far outside: the answer lies on the big face
  // z = 0 of the triangle (0,0,0), (10,0,0), (0,10,0), where the apex (2,2,0.1) is nearer than
  // the circumcenter's radius; it is at least the sampled best and the sphere is empty.
  const std::vector<double> flat{0, 0, 0, 10, 0, 0, 0, 10, 0, 2, 2, 0.1};
  s = largest_empty_sphere(Delaunay3(flat));
  EXPECT_GE(nearest_distance(flat, s.center), s.radius * (1 - 1e-12));
  EXPECT_EQ(s.sites[3], kNone);  // on the boundary
  EXPECT_GT(s.radius, 4.0);      // (5, 5, 0) alone has 4.24 to the nearest point
  // Coplanar: the unit square tilted in space, centerd at its middle.
  const std::vector<double> square{0, 0, 0, 1, 0, 1, 1, 1, 1, 0, 1, 0};
  s = largest_empty_sphere(Delaunay3(square));
  EXPECT_NEAR(s.center[0], 0.5, 1e-15);
  EXPECT_NEAR(s.center[1], 0.5, 1e-15);
  EXPECT_NEAR(s.center[2], 0.5, 1e-15);
  EXPECT_NEAR(s.radius, std::sqrt(0.75), 1e-15);
  // Collinear: the middle of the largest gap.
  s = largest_empty_sphere(Delaunay3(std::vector<double>{0, 0, 0, 1, 2, 2, 4, 8, 8}));
  EXPECT_EQ(s.center[0], 2.5);
  EXPECT_EQ(s.radius, 4.5);
  EXPECT_EQ(largest_empty_sphere(Delaunay3(std::vector<double>{})).radius, 0.0);
  s = largest_empty_sphere(Delaunay3(std::vector<double>{1, 2, 3, 1, 2, 3}));
  EXPECT_EQ(s.radius, 0.0);
  EXPECT_EQ(s.center[2], 3.0);
}

TEST(LargestEmptySphere, BeatsSampledCentersAndIsEmpty) {
  for (const auto& set : standard_point_sets_3d(120, 61)) {
    if (set.dimension < 2) continue;
    const Delaunay3 dt(set.xyz);
    const EmptySphere s = largest_empty_sphere(dt);
    const auto& xyz = set.xyz;
    double scale = 0;
    for (const double v : xyz) scale = std::max(scale, std::abs(v));
    // Tolerances: relative 1e-9 of the radius, plus a few ulps of the data's magnitude (the
    // rounding of the center's coordinates).
    const double slack = 8 * (std::nextafter(scale, INFINITY) - scale);
    EXPECT_GT(s.radius, 0.0) << set.name;
    EXPECT_GE(nearest_distance(xyz, s.center), s.radius * (1 - 1e-9) - slack) << set.name;
    Random rng(9);
    double sampled = 0;
    if (dt.dimension() == 3) {
      // Centerd in the hull: not beyond any hull triangle (outward normals).
      const auto hull = dt.hull();
      for (std::size_t k = 0; k < hull.size(); k += 3) {
        const double* a = dt.point(hull[k]);
        const double* b = dt.point(hull[k + 1]);
        const double* c = dt.point(hull[k + 2]);
        double u[3], v[3], w[3];
        for (int i = 0; i < 3; ++i) u[i] = (b[i] - a[i]) / scale, v[i] = (c[i] - a[i]) / scale, w[i] = (s.center[i] - a[i]) / scale;
        const double n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
        const double height = (n[0] * w[0] + n[1] * w[1] + n[2] * w[2]) / std::hypot(n[0], n[1], n[2]);
        ASSERT_LE(height * scale, 1e-9 * s.radius + slack) << set.name;
      }
      // Sampled centers: random barycentric points of random tetrahedra.
      const auto tets = dt.tetrahedra();
      for (int k = 0; k < 3000; ++k) {
        const std::size_t t = rng.next() % (tets.size() / 4);
        double w[4], sum = 0;
        for (double& x : w) sum += x = -std::log(1 - rng.uniform());
        double c[3] = {0, 0, 0};
        for (int j = 0; j < 4; ++j)
          for (int i = 0; i < 3; ++i) c[i] += w[j] / sum * dt.point(tets[4 * t + j])[i];
        sampled = std::max(sampled, nearest_distance(xyz, c));
      }
    } else {
      const auto tri = dt.triangles();
      for (int k = 0; k < 3000; ++k) {
        const std::size_t t = rng.next() % (tri.size() / 3);
        double w[3], sum = 0;
        for (double& x : w) sum += x = -std::log(1 - rng.uniform());
        double c[3] = {0, 0, 0};
        for (int j = 0; j < 3; ++j)
          for (int i = 0; i < 3; ++i) c[i] += w[j] / sum * dt.point(tri[3 * t + j])[i];
        sampled = std::max(sampled, nearest_distance(xyz, c));
      }
    }
    EXPECT_GE(s.radius * (1 + 1e-9) + slack, sampled) << set.name;
  }
}

}  // namespace
}  // namespace tessera::test
