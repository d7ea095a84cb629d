// The adversarial inputs of the 3D issue at full size, each validated exactly. Label
// "adversarial": run in the Release configuration (scripts/test), seconds each.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "point_sets3.hpp"
#include "random.hpp"
#include "tessera/delaunay3.hpp"

namespace tessera::test {
namespace {

void expect_valid(const Delaunay3& dt, std::size_t vertices, int dimension) {
  const Validation v = validate(dt);
  EXPECT_TRUE(v.ok()) << (v.problems.empty() ? "" : v.problems.front());
  EXPECT_EQ(dt.vertex_count(), vertices);
  EXPECT_EQ(dt.dimension(), dimension);
}

std::vector<double> grid(int side, double scale = 1.0) {
  std::vector<double> xyz;
  xyz.reserve(3 * std::size_t(side) * side * side);
  for (int i = 0; i < side; ++i)
    for (int j = 0; j < side; ++j)
      for (int k = 0; k < side; ++k) xyz.insert(xyz.end(), {i * scale, j * scale, k * scale});
  return xyz;
}

// Every unit cube cospherical; the perturbation cuts each into tetrahedra of total volume 1.
TEST(Adversarial3, IntegerGrid100x100x100) {
  const Delaunay3 dt(grid(100));
  expect_valid(dt, 1000000, 3);
  // The default build is parallel (one thread per core); a sequential one in another
  // insertion order gives the same tetrahedra.
  const Delaunay3 other(grid(100), {.seed = 5, .threads = 1});
  EXPECT_EQ(canonical(other), canonical(dt));
}

TEST(Adversarial3, HundredThousandPointsOnASphere) {
  std::vector<double> xyz;
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    const double z = 1 - (2 * i + 1.0) / n, r = std::sqrt(1 - z * z);
    const double a = i * std::numbers::pi * (3 - std::sqrt(5.0));
    xyz.insert(xyz.end(), {r * std::cos(a), r * std::sin(a), z});
  }
  const Delaunay3 dt(xyz);
  expect_valid(dt, 100000, 3);
}

// Seed 001's quadratic example: (m - 1)^2 tetrahedra for m points on each of two skew lines.
TEST(Adversarial3, TwoThousandPointsOnTwoSkewLines) {
  const int m = 1000;
  std::vector<double> xyz;
  for (int i = 0; i < m; ++i) xyz.insert(xyz.end(), {double(i), 0, 0});
  for (int i = 0; i < m; ++i) xyz.insert(xyz.end(), {0, double(i) - m / 2, 1});
  const Delaunay3 dt(xyz);
  expect_valid(dt, 2 * m, 3);
  EXPECT_EQ(dt.tetrahedron_count(), std::size_t(m - 1) * std::size_t(m - 1));
}

TEST(Adversarial3, AllCoplanar) {
  Random rng(1);
  std::vector<double> xyz;
  for (int i = 0; i < 100000; ++i) {
    const double s = rng.integer(-100000, 100000), t = rng.integer(-100000, 100000);
    xyz.insert(xyz.end(), {s, t, 2 * s + 3 * t - 1});
  }
  const Delaunay3 dt(xyz);
  const Validation v = validate(dt);
  EXPECT_TRUE(v.ok()) << (v.problems.empty() ? "" : v.problems.front());
  EXPECT_EQ(dt.dimension(), 2);
}

TEST(Adversarial3, AllCollinear) {
  Random rng(2);
  std::vector<double> xyz;
  for (int i = 0; i < 100000; ++i) {
    const double t = rng.integer(-1000000, 1000000);
    xyz.insert(xyz.end(), {0.5 + 3 * t, -2 + 7 * t, 1 - t});
  }
  const Delaunay3 dt(xyz);
  const Validation v = validate(dt);
  EXPECT_TRUE(v.ok()) << (v.problems.empty() ? "" : v.problems.front());
  EXPECT_EQ(dt.dimension(), 1);
}

TEST(Adversarial3, HalfThePointsDuplicated) {
  Random rng(3);
  std::vector<double> xyz;
  for (int i = 0; i < 3 * 100000; ++i) xyz.push_back(rng.uniform());
  for (int i = 0; i < 100000; i += 2) xyz.insert(xyz.end(), {xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]});
  const Delaunay3 dt(xyz);
  expect_valid(dt, 100000, 3);
  for (std::uint32_t i = 0; i < 50000; ++i) EXPECT_EQ(dt.vertex_of_input()[100000 + i], 2 * i);
}

class Scaled3 : public ::testing::TestWithParam<double> {};
TEST_P(Scaled3, UniformAndGridScaled) {
  Random rng(4);
  std::vector<double> uniform;
  for (int i = 0; i < 3 * 100000; ++i) uniform.push_back(rng.uniform() * GetParam());
  expect_valid(Delaunay3(uniform), 100000, 3);
  expect_valid(Delaunay3(grid(40, GetParam())), 64000, 3);
}
INSTANTIATE_TEST_SUITE_P(Adversarial3, Scaled3, ::testing::Values(1e-200, 1e200));

}  // namespace
}  // namespace tessera::test
