// The adversarial inputs of the 2D issue at full size, each validated exactly. Label
// "adversarial": run in the Release configuration (scripts/test), a few seconds each.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "random.hpp"
#include "tessera/delaunay2.hpp"
#include "triangle_sets.hpp"

namespace tessera::test {
namespace {

void expect_valid(const Delaunay2& dt, std::size_t vertices, int dimension) {
  const Validation v = validate(dt);
  EXPECT_TRUE(v.ok()) << (v.problems.empty() ? "" : v.problems.front());
  EXPECT_EQ(dt.vertex_count(), vertices);
  EXPECT_EQ(dt.dimension(), dimension);
}

TEST(Adversarial2, IntegerGrid1000x1000) {
  std::vector<double> xy;
  for (int i = 0; i < 1000; ++i)
    for (int j = 0; j < 1000; ++j) {
      xy.push_back(i);
      xy.push_back(j);
    }
  const Delaunay2 dt(xy);
  expect_valid(dt, 1000000, 2);
  EXPECT_EQ(dt.triangle_count(), 2u * 999 * 999);
}

// Removal where every hole is cocircular: a tenth of a 400 x 400 grid, in random order,
// then the same triangles as a fresh build of the rest.
TEST(Adversarial2, RemoveATenthOfAGrid) {
  std::vector<double> xy;
  for (int i = 0; i < 400; ++i)
    for (int j = 0; j < 400; ++j) {
      xy.push_back(i);
      xy.push_back(j);
    }
  Delaunay2 dt(xy);
  Random rng(31);
  std::vector<bool> gone(xy.size() / 2, false);
  for (int k = 0; k < 16000; ++k) {
    const auto id = static_cast<std::uint32_t>(rng.next() % gone.size());
    if (gone[id]) continue;
    dt.remove(id);
    gone[id] = true;
  }
  const std::size_t left = static_cast<std::size_t>(std::count(gone.begin(), gone.end(), false));
  expect_valid(dt, left, 2);
  std::vector<double> rest;
  std::vector<std::uint32_t> ids;
  for (std::uint32_t i = 0; i < gone.size(); ++i)
    if (!gone[i]) {
      ids.push_back(i);
      rest.push_back(xy[2 * i]);
      rest.push_back(xy[2 * i + 1]);
    }
  auto expected = Delaunay2(rest).triangles();
  for (auto& v : expected) v = ids[v];
  EXPECT_EQ(canonical(dt.triangles()), canonical(expected));
}

TEST(Adversarial2, HundredThousandPointsOnACircle) {
  std::vector<double> xy;
  for (int i = 0; i < 100000; ++i) {
    const double a = 2 * std::numbers::pi * i / 100000;
    xy.push_back(std::cos(a));
    xy.push_back(std::sin(a));
  }
  const Delaunay2 dt(xy);
  expect_valid(dt, 100000, 2);
  EXPECT_EQ(dt.hull().size(), 100000u);  // every point is extreme (in double, as rounded)
}

TEST(Adversarial2, AllCollinear) {
  Random rng(1);
  std::vector<double> xy;
  for (int i = 0; i < 100000; ++i) {
    const double t = rng.integer(-1000000, 1000000);
    xy.push_back(0.5 + 3 * t);
    xy.push_back(-2 + 7 * t);
  }
  const Delaunay2 dt(xy);
  const Validation v = validate(dt);
  EXPECT_TRUE(v.ok()) << (v.problems.empty() ? "" : v.problems.front());
  EXPECT_EQ(dt.dimension(), 1);
  EXPECT_EQ(dt.triangle_count(), 0u);
}

TEST(Adversarial2, HalfThePointsDuplicated) {
  Random rng(2);
  std::vector<double> xy;
  for (int i = 0; i < 100000; ++i) {
    xy.push_back(rng.uniform());
    xy.push_back(rng.uniform());
  }
  for (int i = 0; i < 100000; i += 2) {
    xy.push_back(xy[2 * i]);
    xy.push_back(xy[2 * i + 1]);
  }
  const Delaunay2 dt(xy);
  expect_valid(dt, 100000, 2);
  for (std::uint32_t i = 0; i < 50000; ++i) EXPECT_EQ(dt.vertex_of_input()[100000 + i], 2 * i);
}

class Scaled : public ::testing::TestWithParam<double> {};
TEST_P(Scaled, UniformAndGridScaled) {
  Random rng(3);
  std::vector<double> uniform, grid;
  for (int i = 0; i < 100000; ++i) {
    uniform.push_back(rng.uniform() * GetParam());
    uniform.push_back(rng.uniform() * GetParam());
  }
  for (int i = 0; i < 300; ++i)
    for (int j = 0; j < 300; ++j) {
      grid.push_back(i * GetParam());
      grid.push_back(j * GetParam());
    }
  expect_valid(Delaunay2(uniform), 100000, 2);
  expect_valid(Delaunay2(grid), 90000, 2);
}
INSTANTIATE_TEST_SUITE_P(Adversarial2, Scaled, ::testing::Values(1e-200, 1e200));

TEST(Adversarial2, TenThousandPointsWithin1e9Of1e6) {
  Random rng(4);
  std::vector<double> xy;
  for (int i = 0; i < 10000; ++i) {
    xy.push_back(1e6 + rng.uniform() * 1e-9);
    xy.push_back(1e6 + rng.uniform() * 1e-9);
  }
  const Delaunay2 dt(xy);
  const Validation v = validate(dt);
  EXPECT_TRUE(v.ok()) << (v.problems.empty() ? "" : v.problems.front());
  // 1e-9 is about 8.6 ulps of 1e6: the points fall on a 9 x 9 grid of doubles, so most
  // coincide; every distinct one must be a vertex.
  std::vector<std::pair<double, double>> distinct;
  for (std::size_t i = 0; i < xy.size(); i += 2) distinct.push_back({xy[i], xy[i + 1]});
  std::sort(distinct.begin(), distinct.end());
  distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
  EXPECT_EQ(dt.vertex_count(), distinct.size());
  EXPECT_GT(distinct.size(), 50u);
}

TEST(Adversarial2, NearCollinearTriplesOneUlpOff) {
  std::vector<double> xy;
  for (int i = 0; i < 30000; ++i) {
    const double x = 0.5 + i * 0x1p-30;
    xy.push_back(x);
    xy.push_back(i % 3 == 1 ? std::nextafter(x, 2.0) : i % 3 == 2 ? std::nextafter(x, 0.0) : x);
  }
  const Delaunay2 dt(xy);
  const Validation v = validate(dt);
  EXPECT_TRUE(v.ok()) << (v.problems.empty() ? "" : v.problems.front());
  EXPECT_EQ(dt.dimension(), 2);
}

}  // namespace
}  // namespace tessera::test
