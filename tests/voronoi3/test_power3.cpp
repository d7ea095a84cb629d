// Power cells of Regular3 (Voronoi3 from a regular triangulation): they partition the
// region, every vertex has no smaller power distance to any site than to its own, faces
// are shared symmetrically, hidden points get empty cells, cells agree with a brute-force
// intersection of all radical planes, equal weights give the Voronoi cells, and the cheap
// path and any thread count give the same cells.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "../delaunay3/point_sets3.hpp"
#include "cells3_checks.hpp"
#include "tessera/error.hpp"
#include "tessera/regular3.hpp"
#include "tessera/voronoi3.hpp"

namespace tessera::test {
namespace {

// The points' extent (largest coordinate difference from the first point).
double extent_of(std::span<const double> xyz) {
  double extent = 0.0;
  for (std::size_t i = 0; i < xyz.size(); i += 3)
    for (int a = 0; a < 3; ++a) extent = std::max(extent, std::abs(xyz[i + a] - xyz[a]));
  return extent == 0.0 ? 1.0 : extent;
}

// Whether weights of the order of the extent squared are doubles in the kernel's range.
bool weights_fit(std::span<const double> xyz) {
  const double e = extent_of(xyz);
  return e > 1e-100 && e < 1e100;
}

// Weights uniform in [lo, hi] times the square of the points' extent.
std::vector<double> weights_for(std::span<const double> xyz, double lo, double hi, std::uint64_t seed) {
  const double extent = extent_of(xyz);
  Random rng(seed);
  std::vector<double> w(xyz.size() / 3);
  for (double& x : w) x = rng.uniform(lo, hi) * extent * extent;
  return w;
}

std::vector<std::int32_t> sorted(std::span<const std::int32_t> ids) {
  std::vector<std::int32_t> v(ids.begin(), ids.end());
  std::sort(v.begin(), v.end());
  return v;
}

TEST(PowerCells3, StandardSetsPartitionTheBox) {
  // Light weights (a few points hidden), heavy ones (most hidden), and negative ones.
  for (const PointSet3& s : standard_point_sets_3d(150, 7)) {
    // Weighted points on a line are not supported (Error); scaled sets: ScaledCoordinates.
    if (s.dimension < 2 || !weights_fit(s.xyz)) continue;
    const ClipRegion3 region = box_around(s.xyz);
    for (const auto& [lo, hi] : {std::pair{0.0, 1e-3}, std::pair{0.0, 0.05}, std::pair{-0.02, 0.01}}) {
      const std::vector<double> w = weights_for(s.xyz, lo, hi, 3);
      check_cells(s.name + " weights in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]", s.xyz, region,
                  region_volume(region, Frame(region)), true, w);
    }
  }
}

TEST(PowerCells3, EqualWeightsGiveTheVoronoiCells) {
  for (const PointSet3& s : standard_point_sets_3d(200, 13)) {
    if (s.dimension < 2 || !weights_fit(s.xyz)) continue;
    SCOPED_TRACE(s.name);
    const ClipRegion3 region = box_around(s.xyz);
    const std::vector<double> w(s.xyz.size() / 3, 0.25 * extent_of(s.xyz) * extent_of(s.xyz));
    for (const bool geometry : {true, false}) {
      Voronoi3Options options;
      options.geometry = geometry;
      const Voronoi3 voronoi(Delaunay3(s.xyz), region, options);
      const Voronoi3 power(Regular3(s.xyz, w), region, options);
      const Frame frame(region);
      const long double cube = std::pow(static_cast<long double>(frame.unit), 3);
      const long double box = region_volume(region, frame);
      if (!std::isnormal(static_cast<double>(box / cube) * 1e-10)) continue;
      ASSERT_EQ(voronoi.size(), power.size());
      for (std::size_t i = 0; i < voronoi.size(); ++i) {
        EXPECT_EQ(voronoi.representative()[i], power.representative()[i]);
        EXPECT_NEAR_L(voronoi.volume(i) * cube, power.volume(i) * cube, 1e-13L * box) << "cell " << i;
        EXPECT_EQ(sorted(voronoi.neighbors(i)), sorted(power.neighbors(i))) << "cell " << i;
      }
    }
  }
}

TEST(PowerCells3, AgreesWithBruteForce) {
  // 30 random weighted points, some outside the box, several hidden: each cell is the box
  // cut by the radical planes of all the others.
  Random rng(5);
  std::vector<double> xyz, w;
  for (int i = 0; i < 30; ++i) {
    for (int a = 0; a < 3; ++a) xyz.push_back(rng.uniform());
    w.push_back(rng.uniform(-0.01, 0.1));
  }
  // Lighter points next to three of them: hidden.
  for (int k = 0; k < 3; ++k) {
    for (int a = 0; a < 3; ++a) xyz.push_back(xyz[3 * k + a] + 0.01);
    w.push_back(w[k] - 0.01);
  }
  const ClipRegion3 region = ClipRegion3::box(0.1, 0.05, 0.0, 0.9, 1.0, 0.8);
  const Regular3 rt(xyz, w);
  ASSERT_GT(rt.hidden_count(), 0u);
  const Voronoi3 cells(rt, region);
  std::vector<std::array<long double, 3>> vertices;
  const std::size_t n = w.size();
  for (std::size_t i = 0; i < n; ++i) {
    const long double volume = brute_force_volume(brute_force_planes(region, xyz, i, w), vertices);
    EXPECT_NEAR_L(cells.volume(i), volume, 1e-12) << "cell " << i;
    if (rt.is_hidden(static_cast<std::uint32_t>(i))) {
      EXPECT_EQ(cells.volume(i), 0.0);
      EXPECT_TRUE(cells.neighbors(i).empty());
      EXPECT_TRUE(std::isnan(cells.centroid(i)[0]));
      EXPECT_TRUE(vertices.empty()) << "cell " << i;
      continue;
    }
    expect_same_vertices(cells.cell(i), vertices, i);
  }
}

TEST(PowerCells3, HiddenPointsAndSitesOutsideTheirCells) {
  // A heavy ball at the center hides the points inside it and pushes the radical planes of
  // its neighbours past them: their sites lie outside their own cells.
  Random rng(21);
  std::vector<double> xyz = {0.5, 0.5, 0.5}, w = {0.09};
  for (int i = 0; i < 300; ++i) {
    for (int a = 0; a < 3; ++a) xyz.push_back(rng.uniform());
    w.push_back(rng.uniform(0.0, 1e-4));
  }
  // Duplicates: a lighter copy of a point is hidden, an equal one merged.
  xyz.insert(xyz.end(), {xyz[3], xyz[4], xyz[5], xyz[6], xyz[7], xyz[8]});
  w.push_back(w[1] / 2);
  w.push_back(w[2]);
  const ClipRegion3 region = ClipRegion3::box(0, 0, 0, 1, 1, 1);
  const Regular3 rt(xyz, w);
  const Voronoi3 cells(rt, region);
  const std::size_t n = w.size();
  EXPECT_TRUE(rt.is_hidden(static_cast<std::uint32_t>(n - 2)));
  EXPECT_EQ(cells.representative()[n - 1], 2u);
  std::size_t hidden = 0, outside = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (rt.is_hidden(static_cast<std::uint32_t>(i))) {
      ++hidden;
      EXPECT_EQ(cells.volume(i), 0.0) << i;
      EXPECT_EQ(cells.cell(i).vertex_count(), 0u) << i;
      continue;
    }
    // Whether the site lies in its cell: on the inner side of every face's plane.
    const Cell3 c = cells.cell(i);
    const double* p = &xyz[3 * i];
    const double dx = p[0] - 0.5, dy = p[1] - 0.5, dz = p[2] - 0.5;
    if (i > 0 && dx * dx + dy * dy + dz * dz < 0.09 + 0.02 && c.vertex_count() > 0) {
      double m[3] = {0, 0, 0};
      for (std::size_t k = 0; k < c.vertex_count(); ++k)
        for (int a = 0; a < 3; ++a) m[a] += c.vertices[3 * k + a] / static_cast<double>(c.vertex_count());
      // The heavy center's neighbours: their cells lie beyond its sphere, the sites inside.
      const double mx = m[0] - 0.5, my = m[1] - 0.5, mz = m[2] - 0.5;
      if (mx * mx + my * my + mz * mz > dx * dx + dy * dy + dz * dz) ++outside;
    }
  }
  EXPECT_GT(hidden, 10u);
  EXPECT_GT(outside, 0u);
  check_cells("heavy center", xyz, region, region_volume(region, Frame(region)), true, w);
}

TEST(PowerCells3, ScaledCoordinatesAndWeights) {
  Random rng(8);
  std::vector<double> unit_xyz, unit_w;
  for (int i = 0; i < 120; ++i) {
    for (int a = 0; a < 3; ++a) unit_xyz.push_back(rng.uniform());
    unit_w.push_back(rng.uniform(0.0, 0.01));
  }
  const Voronoi3 reference(Regular3(unit_xyz, unit_w), ClipRegion3::box(0, 0, 0, 1, 1, 1));
  // Powers of ten, so weights scale exactly as the square of the coordinates would not: the
  // cells agree with the unscaled ones to rounding.
  for (const double scale : {1e-150, 1e-30, 1e30, 1e150}) {
    SCOPED_TRACE(scale);
    std::vector<double> xyz = unit_xyz, w = unit_w;
    for (double& x : xyz) x *= scale;
    for (double& x : w) x *= scale * scale;
    const ClipRegion3 region = ClipRegion3::box(0, 0, 0, scale, scale, scale);
    check_cells("scaled", xyz, region, region_volume(region, Frame(region)), true, w);
    const Voronoi3 cells(Regular3(xyz, w), region);
    const long double cube = static_cast<long double>(scale) * scale * scale;
    for (std::size_t i = 0; i < cells.size(); ++i) {
      if (std::isnormal(static_cast<double>(cube))) {
        EXPECT_NEAR_L(cells.volume(i) / cube, reference.volume(i), 1e-9L) << "cell " << i;
      }
      EXPECT_EQ(sorted(cells.neighbors(i)), sorted(reference.neighbors(i))) << "cell " << i;
    }
  }
}

TEST(PowerCells3, CheapPathAndThreadsGiveTheSameCells) {
  for (const PointSet3& s : standard_point_sets_3d(640, 17)) {
    if (s.name != "uniform" && s.name != "integer_grid" && s.name != "half_duplicates" && s.name != "coplanar_tilted")
      continue;
    SCOPED_TRACE(s.name);
    const std::vector<double> w = weights_for(s.xyz, 0.0, 2e-3, 4);
    const Regular3 rt(s.xyz, w);
    const ClipRegion3 region = box_around(s.xyz);
    Voronoi3Options options;
    options.threads = 1;
    const Voronoi3 full(rt, region, options);
    options.geometry = false;
    const Voronoi3 cheap(rt, region, options);
    const long double box = (static_cast<long double>(region.hi[0]) - region.lo[0]) *
                            (static_cast<long double>(region.hi[1]) - region.lo[1]) *
                            (static_cast<long double>(region.hi[2]) - region.lo[2]);
    long double total = 0;
    for (std::size_t i = 0; i < full.size(); ++i) {
      EXPECT_NEAR_L(full.volume(i), cheap.volume(i), 1e-13L * box) << "cell " << i;
      EXPECT_EQ(sorted(full.neighbors(i)), sorted(cheap.neighbors(i))) << "cell " << i;
      if (cheap.representative()[i] == i) total += cheap.volume(i);
    }
    EXPECT_NEAR_L(total, box, 1e-12L * box);
    for (const bool geometry : {true, false}) {
      options.geometry = geometry;
      options.threads = 1;
      const Voronoi3 one(rt, region, options);
      options.threads = 3;
      const Voronoi3 many(rt, region, options);
      for (std::size_t i = 0; i < one.size(); ++i) {
        ASSERT_EQ(one.volume(i), many.volume(i)) << "cell " << i;
        const auto a = one.neighbors(i), b = many.neighbors(i);
        ASSERT_TRUE(std::equal(a.begin(), a.end(), b.begin(), b.end())) << "cell " << i;
      }
    }
  }
}

TEST(PowerCells3, EveryPowerTestDegenerate) {
  // |p|^2 - w affine in p: all radical planes pass through one point, x0 = (0.15, -0.1,
  // 0.05) here, and every power test is 0. The cells are cones from x0: the hull points'
  // fill the region, the others' have no volume. They still tile the region exactly.
  Random rng(52);
  std::vector<double> xyz, w;
  for (int i = 0; i < 300; ++i) {
    for (int a = 0; a < 3; ++a) xyz.push_back(rng.uniform());
    const double* p = &xyz[xyz.size() - 3];
    w.push_back(p[0] * p[0] + p[1] * p[1] + p[2] * p[2] - (0.3 * p[0] - 0.2 * p[1] + 0.1 * p[2] + 0.05));
  }
  for (const auto& region : {ClipRegion3::box(0, 0, 0, 1, 1, 1), ClipRegion3::box(-0.5, -0.5, -0.5, 1.5, 1.5, 1.5)})
    check_cells("lifted plane", xyz, region, region_volume(region, Frame(region)), true, w);
}

TEST(PowerCells3, RadiusInFormatStrings) {
  // Two points in the box, and two far outside it whose planes miss it.
  const std::vector<double> xyz = {0.25, 0.5, 0.5, 0.75, 0.5, 0.5, 0.5, 0.5, 9.0, 0.5, 9.0, 0.5};
  const std::vector<double> w = {0.0625, 0.0, 0.0, 0.0};
  const Regular3 rt(xyz, w);
  const Voronoi3 cells(rt, ClipRegion3::box(0, 0, 0, 1, 1, 1));
  // The radical plane: |x - 0.25|^2 - 0.0625 = |x - 0.75|^2 at x = 0.5625 (all exact).
  EXPECT_EQ(format_cell(cells, xyz, 0, "%i %r %v", rt.weights()), "0 0.25 0.5625");
  EXPECT_EQ(format_cell(cells, xyz, 1, "%r", rt.weights()), "0");
  EXPECT_THROW(format_cell(cells, xyz, 0, "%r"), InputError);
  EXPECT_NO_THROW(check_cell_format("%i %r %v", false, true));
  EXPECT_THROW(check_cell_format("%i %r", true, false), InputError);
}

}  // namespace
}  // namespace tessera::test
