// The optimality of the Delaunay triangulation (seed 003), as experiments: on random point
// sets, the Delaunay triangulation is at least as good as every triangulation reached from it
// by random edge flips, for each criterion the seeds prove; the CRA functional fails below
// alpha = 1 on the thesis' own quadrilateral (Example 2). Also the measures on known shapes.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "random_flips.hpp"
#include "tessera/delaunay2.hpp"
#include "tessera/error.hpp"
#include "tessera/predicates.hpp"
#include "tessera/quality.hpp"

namespace tessera::test {
namespace {

TEST(Quality, DelaunayBeatsEveryFlippedTriangulation) {
  constexpr double kSlack = 1e-12;  // the measures are computed in double
  int compared = 0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    Random rng(seed);
    std::vector<double> xy;
    for (int i = 0; i < 40; ++i) {
      xy.push_back(rng.uniform());
      xy.push_back(rng.uniform());
    }
    const Delaunay2 dt(xy);
    const auto dt_tri = dt.triangles();
    const TriangulationQuality best = triangulation_quality(xy, dt_tri);
    std::vector<double> z(xy.size() / 2);
    for (double& h : z) h = rng.uniform();
    std::vector<std::uint32_t> tri = dt_tri;
    for (int step = 0; step < 30; ++step) {
      ASSERT_TRUE(random_flip(xy, tri, rng));
      const TriangulationQuality q = triangulation_quality(xy, tri);
      EXPECT_GE(best.min_angle, q.min_angle - kSlack);
      EXPECT_GE(compare_lexicographic(best.angles, q.angles), 0);
      EXPECT_LE(compare_lexicographic(best.circumradii, q.circumradii), 0);
      EXPECT_LE(best.sum_circumradii, q.sum_circumradii * (1 + kSlack));
      EXPECT_GE(best.sum_inradii, q.sum_inradii * (1 - kSlack));
      EXPECT_LE(best.harmonic_index, q.harmonic_index * (1 + kSlack));
      EXPECT_LE(best.rajan, q.rajan * (1 + kSlack));
      EXPECT_GE(best.voronoi_functional, q.voronoi_functional - kSlack * std::abs(q.voronoi_functional));
      EXPECT_LE(best.cra1, q.cra1 * (1 + kSlack));
      EXPECT_LE(best.cra2, q.cra2 * (1 + kSlack));
      EXPECT_LE(best.max_enclosing_radius, q.max_enclosing_radius * (1 + kSlack));
      for (const double a : {1.0, 2.0, 3.0})
        EXPECT_LE(circumradius_power_sum(xy, dt_tri, a), circumradius_power_sum(xy, tri, a) * (1 + kSlack));
      EXPECT_LE(roughness(xy, dt_tri, z), roughness(xy, tri, z) * (1 + kSlack));
      EXPECT_NEAR(q.area, best.area, 1e-12);  // flips keep the domain
      ++compared;
    }
  }
  EXPECT_EQ(compared, 12 * 30);
}

// Seed 003, Example 2: a = d = c = 1, b = 2.91, p = |BD| = 1.9369. t_BD = {ABD, BCD} is the
// Delaunay triangulation, yet the CRA functional prefers t_AC for small alpha.
TEST(Quality, CraFailsBelowOneOnTheThesisExample) {
  const double p = 1.9369, b = 2.91;
  const double cx = (b * b - 1 + p * p) / (2 * p);
  const std::vector<double> xy = {p / 2, std::sqrt(1 - p * p / 4),  // A
                                  0, 0,                             // B
                                  cx, -std::sqrt(b * b - cx * cx),  // C
                                  p, 0};                            // D
  const std::vector<std::uint32_t> t_bd = {0, 1, 3, 1, 2, 3}, t_ac = {0, 1, 2, 0, 2, 3};
  const Delaunay2 dt(xy);
  std::vector<std::uint32_t> ours = dt.triangles();
  EXPECT_EQ(ours.size(), 6u);
  const TriangulationQuality q_bd = triangulation_quality(xy, t_bd);
  EXPECT_EQ(compare_lexicographic(triangulation_quality(dt).angles, q_bd.angles), 0);  // DT is t_BD
  // The thesis' table: R_A = 2.0059, S_A = 0.2414 (triangle ABD), to the 4 digits its p has.
  EXPECT_NEAR(triangulation_quality(xy, std::vector<std::uint32_t>{0, 1, 3}).circumradii[0], 2.0059, 1e-3);
  EXPECT_NEAR(triangulation_quality(xy, std::vector<std::uint32_t>{0, 1, 3}).area, 0.2414, 1e-4);
  auto F = [&](double alpha) { return cra_functional(xy, t_ac, alpha) - cra_functional(xy, t_bd, alpha); };
  EXPECT_LT(F(0.05), 0.0);  // the Delaunay triangulation is not the minimum
  for (const double alpha : {1.0, 1.5, 2.0, 3.0}) EXPECT_GT(F(alpha), 0.0) << alpha;
}

TEST(Quality, KnownShapes) {
  // An equilateral triangle of side 2: angles 60, R = 2/sqrt(3), inradius 1/sqrt(3),
  // harmonic index 12 / sqrt(3), Voronoi functional Area * (12 - 16/3), D = 0.
  const std::vector<double> xy = {0, 0, 2, 0, 1, std::sqrt(3.0)};
  const std::vector<std::uint32_t> t = {0, 1, 2};
  const TriangulationQuality q = triangulation_quality(xy, t);
  EXPECT_NEAR(q.min_angle, 60.0, 1e-12);
  EXPECT_NEAR(q.max_angle, 60.0, 1e-12);
  EXPECT_NEAR(q.circumradii[0], 2 / std::sqrt(3.0), 1e-15);
  EXPECT_NEAR(q.sum_inradii, 1 / std::sqrt(3.0), 1e-15);
  EXPECT_NEAR(q.harmonic_index, 12 / std::sqrt(3.0), 1e-13);
  EXPECT_NEAR(q.voronoi_functional, std::sqrt(3.0) * (12 - 16.0 / 3), 1e-13);
  EXPECT_NEAR(q.d_functional, 0.0, 1e-15);
  EXPECT_NEAR(q.radius_edge_ratios[0], 1 / std::sqrt(3.0), 1e-15);
  // A right triangle: the enclosing circle is on the hypotenuse, the circumcircle too.
  const std::vector<double> right = {0, 0, 4, 0, 0, 3};
  EXPECT_NEAR(triangulation_quality(right, t).max_enclosing_radius, 2.5, 1e-15);
  EXPECT_NEAR(roughness(right, t, std::vector<double>{0, 4, 3}), 6 * 2.0, 1e-12);  // |grad| = sqrt 2
  // Angles and scale-free measures are the same at 1e-200 and 1e+200.
  for (const double scale : {1e-200, 1e200}) {
    std::vector<double> scaled = xy;
    for (double& v : scaled) v *= scale;
    const TriangulationQuality s = triangulation_quality(scaled, t);
    EXPECT_NEAR(s.min_angle, 60.0, 1e-12) << scale;
    EXPECT_NEAR(s.harmonic_index, 12 / std::sqrt(3.0), 1e-12) << scale;
    EXPECT_NEAR(s.circumradii[0] / scale, 2 / std::sqrt(3.0), 1e-14) << scale;
    EXPECT_NEAR(s.radius_edge_ratios[0], 1 / std::sqrt(3.0), 1e-14) << scale;
  }
  // In space: a regular tetrahedron of edge 2 sqrt 2 (alternate corners of a cube of side 2)
  // needs its circumsphere, radius sqrt 3; a flat "sliver" (a square's corners, one lifted a
  // little) the sphere on its diagonal; and at 1e200 the same, scaled.
  const std::vector<double> cube = {1, 1, 1, 1, -1, -1, -1, 1, -1, -1, -1, 1};
  const std::vector<std::uint32_t> tet = {0, 1, 2, 3};
  EXPECT_NEAR(max_enclosing_radius(cube, tet), std::sqrt(3.0), 1e-14);
  const std::vector<double> sliver = {0, 0, 0, 1, 0, 0, 1, 1, 1e-3, 0, 1, 0};
  EXPECT_NEAR(max_enclosing_radius(sliver, tet), std::sqrt(2.0) / 2 * std::sqrt(1 + 1e-6 / 2), 1e-6);
  std::vector<double> huge = cube;
  for (double& v : huge) v *= 1e200;
  EXPECT_NEAR(max_enclosing_radius(huge, tet) / 1e200, std::sqrt(3.0), 1e-13);
  EXPECT_THROW(max_enclosing_radius(cube, std::vector<std::uint32_t>{0, 1, 2, 7}), InputError);
  // Errors: clockwise, out of range, wrong heights.
  EXPECT_THROW(triangulation_quality(xy, std::vector<std::uint32_t>{0, 2, 1}), InputError);
  EXPECT_THROW(triangulation_quality(xy, std::vector<std::uint32_t>{0, 1, 5}), InputError);
  EXPECT_THROW(roughness(xy, t, std::vector<double>{1, 2}), InputError);
  EXPECT_EQ(compare_lexicographic(std::vector<double>{1, 2}, std::vector<double>{1, 3}), -1);
  EXPECT_EQ(compare_lexicographic(std::vector<double>{1, 2}, std::vector<double>{1, 2 + 1e-15}), 0);
}

// In d dimensions: the corner simplex {0, e1, ..., ed} needs the ball around its face
// e1 ... ed (radius sqrt((d - 1) / d), which holds 0); a needle needs the ball on its long
// edge; the same at 1e200; and in 2D and 3D the same as the dedicated measures.
TEST(Quality, MaxEnclosingRadiusInDDimensions) {
  for (int d = 2; d <= 8; ++d) {
    std::vector<double> corner(static_cast<std::size_t>(d * (d + 1)), 0.0);
    std::vector<std::uint32_t> simplex;
    for (int i = 0; i <= d; ++i) simplex.push_back(static_cast<std::uint32_t>(i));
    for (int i = 1; i <= d; ++i) corner[static_cast<std::size_t>(i * d + i - 1)] = 1.0;
    EXPECT_NEAR(max_enclosing_radius(corner, simplex, d), std::sqrt((d - 1.0) / d), 1e-14) << d;
    std::vector<double> needle(static_cast<std::size_t>(d * (d + 1)), 0.0);
    needle[static_cast<std::size_t>(d)] = 10.0;  // point 1 at 10 e1; the others near 5 e1
    for (int i = 2; i <= d; ++i) {
      needle[static_cast<std::size_t>(i * d)] = 5.0;
      needle[static_cast<std::size_t>(i * d + i - 1)] = 0.1;
    }
    EXPECT_NEAR(max_enclosing_radius(needle, simplex, d), 5.0, 1e-14) << d;
    for (double& v : needle) v *= 1e200;
    EXPECT_NEAR(max_enclosing_radius(needle, simplex, d) / 1e200, 5.0, 1e-13) << d;
  }
  Random rng(5);
  std::vector<double> xy, xyz;
  for (int i = 0; i < 300; ++i) xy.push_back(rng.uniform());
  for (int i = 0; i < 300; ++i) xyz.push_back(rng.uniform());
  const Delaunay2 dt(xy);
  EXPECT_NEAR(max_enclosing_radius(xy, dt.triangles(), 2), triangulation_quality(dt).max_enclosing_radius, 1e-14);
  // 3D: every tetrahedron of 100 random points against its circumsphere or a smaller sphere
  // through 2 or 3 of its corners (the enclosing radius never exceeds the circumradius).
  std::vector<std::uint32_t> tets;
  for (std::uint32_t i = 0; i + 3 < 100; i += 4) tets.insert(tets.end(), {i, i + 1, i + 2, i + 3});
  for (std::size_t t = 0; t < tets.size(); t += 4) {
    const std::span<const std::uint32_t> one(&tets[t], 4);
    const double r = max_enclosing_radius(xyz, one);
    double longest = 0;
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) {
        const double* a = &xyz[3 * std::size_t{one[i]}];
        const double* b = &xyz[3 * std::size_t{one[j]}];
        longest = std::max(longest, std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]));
      }
    EXPECT_GE(r, longest / 2 * (1 - 1e-14));  // at least half the longest edge
    EXPECT_LE(r, longest / std::sqrt(8.0 / 3.0) * (1 + 1e-12) + 1e-300);  // Jung's theorem in 3D
  }
  EXPECT_THROW(max_enclosing_radius(xy, dt.triangles(), 13), InputError);
  EXPECT_THROW(max_enclosing_radius(xy, dt.triangles(), 0), InputError);
}

}  // namespace
}  // namespace tessera::test
