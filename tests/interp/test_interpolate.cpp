// Interpolation: linear functions reproduced exactly by both methods, Sibson weights checked
// against the Voronoi cells themselves (the areas a point takes when inserted), continuity
// across edges, gradients against finite differences, degenerate and bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "random.hpp"
#include "tessera/delaunay2.hpp"
#include "tessera/error.hpp"
#include "tessera/interpolate.hpp"
#include "tessera/voronoi2.hpp"

namespace tessera::test {
namespace {

std::vector<double> random_points(std::size_t n, std::uint64_t seed) {
  Random rng(seed);
  std::vector<double> xy(2 * n);
  for (double& v : xy) v = rng.uniform();
  return xy;
}

std::vector<double> sample(std::span<const double> xy, double (*f)(double, double)) {
  std::vector<double> values(xy.size() / 2);
  for (std::size_t i = 0; i < values.size(); ++i) values[i] = f(xy[2 * i], xy[2 * i + 1]);
  return values;
}

double plane(double x, double y) { return 2.0 + 3.0 * x - 5.0 * y; }
double wave(double x, double y) { return std::sin(3 * x) * std::cos(2 * y); }

// Queries inside the hull of points uniform in [0, 1]^2: a shrunken square.
std::vector<double> inner_queries(std::size_t n, std::uint64_t seed) {
  Random rng(seed);
  std::vector<double> q(2 * n);
  for (double& v : q) v = 0.1 + 0.8 * rng.uniform();
  return q;
}

TEST(Interpolate, BothMethodsReproduceLinearFunctions) {
  const auto xy = random_points(2000, 1);
  const Delaunay2 dt(xy);
  const auto values = sample(xy, plane);
  const auto q = inner_queries(3000, 2);
  for (const auto method : {InterpolationMethod::linear, InterpolationMethod::natural_neighbor}) {
    const auto r = interpolate(dt, values, q, method);
    for (std::size_t k = 0; k < r.size(); ++k) {
      ASSERT_NEAR(r[k].value, plane(q[2 * k], q[2 * k + 1]), 1e-11) << k;
      ASSERT_NEAR(r[k].gradient[0], 3.0, 1e-7) << k;
      ASSERT_NEAR(r[k].gradient[1], -5.0, 1e-7) << k;
    }
  }
}

// The weight of each neighbour is the area its Voronoi cell loses when the query point is
// inserted: measured with the clipped cells of the triangulation before and after.
TEST(Interpolate, SibsonWeightsAreTheAreasTaken) {
  const auto xy = random_points(300, 3);
  const Delaunay2 before(xy);
  const ClippedCells2 old_cells = clip_cells(before, -10, -10, 11, 11);
  const auto q = inner_queries(20, 4);
  for (std::size_t k = 0; k < q.size() / 2; ++k) {
    const auto coordinates = natural_neighbor_coordinates(before, q[2 * k], q[2 * k + 1]);
    ASSERT_FALSE(coordinates.empty());
    Delaunay2 after(xy);
    const std::uint32_t id = after.insert(q[2 * k], q[2 * k + 1]);
    const ClippedCells2 new_cells = clip_cells(after, -10, -10, 11, 11);
    double sum = 0.0;
    for (const auto& c : coordinates) {
      const double taken = old_cells.area[c.vertex] - new_cells.area[c.vertex];
      EXPECT_NEAR(c.weight, taken / new_cells.area[id], 1e-9) << k;
      EXPECT_GE(c.weight, 0.0);
      sum += c.weight;
    }
    EXPECT_NEAR(sum, 1.0, 1e-12);
    // Exactly the neighbours of the new vertex: every other cell keeps its area.
    std::size_t changed = 0;
    for (std::size_t i = 0; i < xy.size() / 2; ++i)
      changed += std::abs(old_cells.area[i] - new_cells.area[i]) > 1e-12;
    EXPECT_EQ(changed, coordinates.size()) << k;
  }
}

TEST(Interpolate, ContinuousAcrossEdgesAndAtDataPoints) {
  const auto xy = random_points(500, 5);
  const Delaunay2 dt(xy);
  const auto values = sample(xy, wave);
  const auto tri = dt.triangles();
  std::vector<double> q;
  for (std::size_t t = 0; t < 200; ++t) {
    // The midpoint of an edge, and points 1e-9 to either side of it.
    const double* a = &xy[2 * std::size_t{tri[3 * t]}];
    const double* b = &xy[2 * std::size_t{tri[3 * t + 1]}];
    const double mx = 0.5 * (a[0] + b[0]), my = 0.5 * (a[1] + b[1]);
    const double nx = -(b[1] - a[1]), ny = b[0] - a[0];
    for (const double s : {0.0, 1e-9, -1e-9}) {
      q.push_back(mx + s * nx);
      q.push_back(my + s * ny);
    }
  }
  for (const auto method : {InterpolationMethod::linear, InterpolationMethod::natural_neighbor}) {
    const auto r = interpolate(dt, values, q, method);
    for (std::size_t k = 0; k + 2 < r.size(); k += 3) {
      if (std::isnan(r[k].value)) continue;  // a hull edge, queried from outside
      EXPECT_NEAR(r[k + 1].value, r[k].value, 1e-7) << k;
      if (!std::isnan(r[k + 2].value)) {
        EXPECT_NEAR(r[k + 2].value, r[k].value, 1e-7) << k;
      }
    }
  }
  // At the data points: their values, and one neighbour of weight 1.
  const auto at_points = interpolate(dt, values, xy, InterpolationMethod::natural_neighbor);
  for (std::size_t i = 0; i < values.size(); ++i) EXPECT_DOUBLE_EQ(at_points[i].value, values[i]);
  const auto one = natural_neighbor_coordinates(dt, xy[8], xy[9]);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0].vertex, 4u);
  EXPECT_EQ(one[0].weight, 1.0);
}

TEST(Interpolate, GradientsAreTheDerivatives) {
  const auto xy = random_points(400, 6);
  const Delaunay2 dt(xy);
  const auto values = sample(xy, wave);
  const auto q = inner_queries(200, 7);
  const double h = 1e-6;
  for (const auto method : {InterpolationMethod::linear, InterpolationMethod::natural_neighbor}) {
    const auto r = interpolate(dt, values, q, method);
    std::vector<double> shifted;
    for (std::size_t k = 0; k < q.size() / 2; ++k)
      for (const auto& [dx, dy] : {std::pair{h, 0.0}, {-h, 0.0}, {0.0, h}, {0.0, -h}}) {
        shifted.push_back(q[2 * k] + dx);
        shifted.push_back(q[2 * k + 1] + dy);
      }
    const auto s = interpolate(dt, values, shifted, method);
    std::size_t agree = 0;
    for (std::size_t k = 0; k < r.size(); ++k) {
      const double gx = (s[4 * k].value - s[4 * k + 1].value) / (2 * h);
      const double gy = (s[4 * k + 2].value - s[4 * k + 3].value) / (2 * h);
      // The linear interpolant jumps in gradient across edges: a query within h of one
      // may disagree; the natural-neighbour one is C1 away from the data points.
      agree += std::abs(gx - r[k].gradient[0]) < 1e-4 && std::abs(gy - r[k].gradient[1]) < 1e-4;
    }
    EXPECT_GE(agree, method == InterpolationMethod::linear ? r.size() * 95 / 100 : r.size()) << static_cast<int>(method);
  }
}

// On a square grid every query at a cell center is cocircular with the cell's corners: the
// four take a quarter each, whatever diagonal the triangulation chose.
TEST(Interpolate, CocircularGrid) {
  std::vector<double> xy;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j) {
      xy.push_back(i);
      xy.push_back(j);
    }
  const Delaunay2 dt(xy);
  for (const auto& [x, y] : {std::pair{4.5, 4.5}, {0.5, 0.5}, {7.5, 2.5}}) {
    const auto c = natural_neighbor_coordinates(dt, x, y);
    ASSERT_EQ(c.size(), 4u);
    for (const auto& n : c) EXPECT_NEAR(n.weight, 0.25, 1e-14);
  }
  // On a hull edge: linear along it; outside: nothing.
  const auto edge = natural_neighbor_coordinates(dt, 0.0, 2.25);
  ASSERT_EQ(edge.size(), 2u);
  EXPECT_NEAR(edge[0].weight + edge[1].weight, 1.0, 1e-15);
  EXPECT_TRUE(natural_neighbor_coordinates(dt, -1.0, 2.0).empty());
  const std::vector<double> values(100, 1.0), outside = {-1.0, 2.0};
  EXPECT_TRUE(std::isnan(interpolate(dt, values, outside)[0].value));
}

// Far from unit scale the constructions are scaled by a power of two: the same values, and
// gradients in the data's units.
TEST(Interpolate, TinyAndHugeCoordinates) {
  for (const double scale : {1e-200, 1e200}) {
    auto xy = random_points(500, 9);
    for (double& v : xy) v *= scale;
    const Delaunay2 dt(xy);
    std::vector<double> values(xy.size() / 2);
    for (std::size_t i = 0; i < values.size(); ++i) values[i] = plane(xy[2 * i] / scale, xy[2 * i + 1] / scale);
    auto q = inner_queries(200, 10);
    for (double& v : q) v *= scale;
    for (const auto method : {InterpolationMethod::linear, InterpolationMethod::natural_neighbor}) {
      const auto r = interpolate(dt, values, q, method);
      for (std::size_t k = 0; k < r.size(); ++k) {
        ASSERT_NEAR(r[k].value, plane(q[2 * k] / scale, q[2 * k + 1] / scale), 1e-10) << scale << " " << k;
        ASSERT_NEAR(r[k].gradient[0] * scale, 3.0, 1e-6) << scale << " " << k;
        ASSERT_NEAR(r[k].gradient[1] * scale, -5.0, 1e-6) << scale << " " << k;
      }
    }
  }
}

TEST(Interpolate, BadInput) {
  const auto xy = random_points(50, 8);
  const Delaunay2 dt(xy);
  const std::vector<double> values(50, 0.0), short_values(49, 0.0);
  const std::vector<double> nan_query = {0.5, NAN}, odd = {0.5};
  EXPECT_THROW(interpolate(dt, short_values, std::vector<double>{0.5, 0.5}), InputError);
  EXPECT_THROW(interpolate(dt, values, nan_query), InputError);
  EXPECT_THROW(interpolate(dt, values, odd), InputError);
  // Collinear points span no area: NaN everywhere, no error.
  const Delaunay2 line(std::vector<double>{0, 0, 1, 1, 2, 2});
  const std::vector<double> three(3, 1.0), q = {1.0, 1.0};
  EXPECT_TRUE(std::isnan(interpolate(line, three, q)[0].value));
}

}  // namespace
}  // namespace tessera::test
