// The union of balls from the alpha complex: closed forms for two and three balls and for
// a grid of equal balls, a quadrature for three coplanar balls with a triple
// intersection, and Monte Carlo (with its standard error) for random weighted balls in
// space and disks in the plane, totals and per ball. The volume (inclusion-exclusion over
// the complex) and the sum of the per-ball volumes (power faces) are computed apart and
// must agree.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

#include "tessera/alpha.hpp"
#include "tessera/delaunay3.hpp"
#include "tessera/regular2.hpp"
#include "tessera/regular3.hpp"

namespace tessera::test {
namespace {

constexpr double kPi = std::numbers::pi;

double ball(double r) { return 4.0 / 3.0 * kPi * r * r * r; }
// The lens B1 n B2 of radii r1, r2 at distance d (they cross).
double lens(double r1, double r2, double d) {
  return kPi * (r1 + r2 - d) * (r1 + r2 - d) * (d * d + 2 * d * r1 - 3 * r1 * r1 + 2 * d * r2 + 6 * r1 * r2 - 3 * r2 * r2) /
         (12 * d);
}
// The cap of sphere r cut by the plane at distance h from its centre: area, and the
// volume of the ball beyond the plane.
double cap_area(double r, double h) { return 2 * kPi * r * (r - h); }
double cap_volume(double r, double h) { return kPi * (r - h) * (r - h) * (2 * r + h) / 3.0; }

double sum(const std::vector<double>& v) {
  double s = 0.0;
  for (const double x : v) s += x;
  return s;
}

void expect_consistent(const UnionOfBalls& u) {
  EXPECT_NEAR(sum(u.ball_volume), u.volume, 1e-10 * u.volume);
  EXPECT_NEAR(sum(u.ball_area), u.area, 1e-10 * u.area);
}

TEST(UnionOfBalls, TwoBallsExactly) {
  // Two crossing balls, and two small balls far from them and each other.
  const double r1 = 1.0, r2 = 0.7, d = 1.2;
  const std::vector<double> p = {0, 0, 0, d, 0, 0, 10, 10, 0, -10, 5, 10};
  const std::vector<double> w = {r1 * r1, r2 * r2, 0.01, 0.04};
  const UnionOfBalls u = AlphaComplex(Regular3(p, w)).union_of_balls();
  const double h1 = (d * d + r1 * r1 - r2 * r2) / (2 * d), h2 = d - h1;
  const double far_volume = ball(0.1) + ball(0.2), far_area = 4 * kPi * (0.01 + 0.04);
  EXPECT_NEAR(u.volume, ball(r1) + ball(r2) - lens(r1, r2, d) + far_volume, 1e-12);
  EXPECT_NEAR(u.area, 4 * kPi * (r1 * r1 + r2 * r2) - cap_area(r1, h1) - cap_area(r2, h2) + far_area, 1e-12);
  // Each ball's share: the ball less its cap beyond the radical plane.
  EXPECT_NEAR(u.ball_volume[0], ball(r1) - cap_volume(r1, h1), 1e-12);
  EXPECT_NEAR(u.ball_volume[1], ball(r2) - cap_volume(r2, h2), 1e-12);
  EXPECT_NEAR(u.ball_area[0], 4 * kPi * r1 * r1 - cap_area(r1, h1), 1e-12);
  EXPECT_NEAR(u.ball_volume[2], ball(0.1), 1e-14);
  expect_consistent(u);
}

TEST(UnionOfBalls, ThreeBallsOnALineExactly) {
  // Equal balls at 0, 1, 2 on a line: the outer two cross, but inside the middle one, and
  // the complex (a chain of two edges) counts only the two lenses.
  const double r = 1.2;
  const std::vector<double> p = {0, 0, 0, 1, 0, 0, 2, 0, 0};
  const UnionOfBalls u = AlphaComplex(Delaunay3(p)).union_of_balls(r * r);
  EXPECT_NEAR(u.volume, 3 * ball(r) - 2 * lens(r, r, 1.0), 1e-12);
  EXPECT_NEAR(u.area, 3 * 4 * kPi * r * r - 4 * cap_area(r, 0.5), 1e-12);
  EXPECT_NEAR(u.ball_volume[1], ball(r) - 2 * cap_volume(r, 0.5), 1e-12);
  expect_consistent(u);
}

TEST(UnionOfBalls, ThreeBallsWithoutATriplePointExactly) {
  // An equilateral triangle of side 1, radius between 1/2 and 1/sqrt(3): three lenses, no
  // common point.
  const double r = 0.55;
  const std::vector<double> p = {0, 0, 0, 1, 0, 0, 0.5, std::sqrt(0.75), 0};
  const UnionOfBalls u = AlphaComplex(Delaunay3(p)).union_of_balls(r * r);
  EXPECT_NEAR(u.volume, 3 * ball(r) - 3 * lens(r, r, 1.0), 1e-12);
  EXPECT_NEAR(u.area, 3 * 4 * kPi * r * r - 6 * cap_area(r, 0.5), 1e-12);
  expect_consistent(u);
}

TEST(UnionOfBalls, ThreeBallsWithATriplePointAgainstAQuadrature) {
  // Coplanar centres: the union's volume is the integral over the plane of twice the
  // largest half-chord, computed here on a fine grid (midpoint rule).
  const std::vector<double> c = {0, 0, 1, 0, 0.4, 0.8};
  const std::vector<double> r = {0.7, 0.65, 0.6};
  const std::vector<double> p = {c[0], c[1], 0, c[2], c[3], 0, c[4], c[5], 0};
  const std::vector<double> w = {r[0] * r[0], r[1] * r[1], r[2] * r[2]};
  const AlphaComplex ac{Regular3(p, w)};
  ASSERT_EQ(ac.dimension(), 2);
  ASSERT_EQ(ac.classify(2, 0, 0.0), AlphaClass::interior);  // the three balls share points
  const UnionOfBalls u = ac.union_of_balls();
  const int n = 3000;
  const double x0 = -0.8, y0 = -0.8, h = 2.6 / n;
  double volume = 0.0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double x = x0 + (i + 0.5) * h, y = y0 + (j + 0.5) * h;
      double best = 0.0;
      for (int k = 0; k < 3; ++k) {
        const double q = r[k] * r[k] - (x - c[2 * k]) * (x - c[2 * k]) - (y - c[2 * k + 1]) * (y - c[2 * k + 1]);
        best = std::max(best, q);
      }
      volume += 2 * std::sqrt(best) * h * h;
    }
  EXPECT_NEAR(u.volume, volume, 2e-5 * volume);
  expect_consistent(u);
}

TEST(UnionOfBalls, GridOfEqualBallsExactly) {
  // 4 x 4 x 4 unit grid, radius 0.6: only the 144 axis neighbours cross (every cube's
  // corners are cospherical: ties everywhere).
  std::vector<double> p;
  for (int i = 0; i < 64; ++i) p.insert(p.end(), {double(i % 4), double(i / 4 % 4), double(i / 16)});
  const double r = 0.6;
  const UnionOfBalls u = AlphaComplex(Delaunay3(p)).union_of_balls(r * r);
  EXPECT_NEAR(u.volume, 64 * ball(r) - 144 * lens(r, r, 1.0), 1e-10);
  EXPECT_NEAR(u.area, 64 * 4 * kPi * r * r - 288 * cap_area(r, 0.5), 1e-10);
  expect_consistent(u);
}

// Monte Carlo: points in a box, each in the union or not, assigned to the ball of least
// power; points on each sphere, exposed or not. Deviations in standard errors.
struct Estimate {
  double volume = 0.0, volume_error = 0.0, worst_ball_volume = 0.0, worst_ball_area = 0.0;
};

Estimate monte_carlo(int dim, const std::vector<double>& p, const std::vector<double>& w, const UnionOfBalls& u,
                     double lo, double hi) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> uniform(lo, hi);
  std::normal_distribution<double> normal;
  const std::size_t n = w.size();
  const long samples = 1000000;
  std::vector<long> hits(n);
  long total = 0;
  for (long s = 0; s < samples; ++s) {
    double x[3];
    for (int k = 0; k < dim; ++k) x[k] = uniform(rng);
    double best = 0.0;
    std::size_t who = n;
    for (std::size_t i = 0; i < n; ++i) {
      double d2 = -w[i];
      for (int k = 0; k < dim; ++k) d2 += (x[k] - p[dim * i + k]) * (x[k] - p[dim * i + k]);
      if (d2 <= best) best = d2, who = i;
    }
    if (who < n) ++total, ++hits[who];
  }
  Estimate e;
  const double box = std::pow(hi - lo, dim);
  e.volume = box * double(total) / samples;
  e.volume_error = box * std::sqrt(double(total)) / samples;
  for (std::size_t i = 0; i < n; ++i) {
    const double error = box * std::sqrt(double(hits[i]) + 1.0) / samples;
    e.worst_ball_volume = std::max(e.worst_ball_volume, std::fabs(box * double(hits[i]) / samples - u.ball_volume[i]) / error);
    const int m = 4000;
    int exposed = 0;
    for (int s = 0; s < m; ++s) {
      double v[3], len = 0.0, x[3];
      for (int k = 0; k < dim; ++k) v[k] = normal(rng), len += v[k] * v[k];
      for (int k = 0; k < dim; ++k) x[k] = p[dim * i + k] + std::sqrt(w[i]) * v[k] / std::sqrt(len);
      bool covered = false;
      for (std::size_t j = 0; j < n && !covered; ++j) {
        if (j == i) continue;
        double d2 = 0.0;
        for (int k = 0; k < dim; ++k) d2 += (x[k] - p[dim * j + k]) * (x[k] - p[dim * j + k]);
        covered = d2 < w[j];
      }
      exposed += !covered;
    }
    const double full = dim == 3 ? 4 * kPi * w[i] : 2 * kPi * std::sqrt(w[i]);
    const double area_error = full * std::sqrt(double(exposed) + 1.0) / m;
    e.worst_ball_area = std::max(e.worst_ball_area, std::fabs(full * exposed / m - u.ball_area[i]) / area_error);
  }
  return e;
}

std::vector<double> random_weights(std::mt19937_64& rng, std::size_t n, double lo, double hi) {
  std::uniform_real_distribution<double> radius(lo, hi);
  std::vector<double> w(n);
  for (double& x : w) x = std::pow(radius(rng), 2);
  return w;
}

TEST(UnionOfBalls, RandomBallsAgainstMonteCarlo) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::vector<double> p(3 * 60);
  for (double& x : p) x = uniform(rng);
  const std::vector<double> w = random_weights(rng, 60, 0.1, 0.25);
  const UnionOfBalls u = AlphaComplex(Regular3(p, w)).union_of_balls();
  expect_consistent(u);
  const Estimate e = monte_carlo(3, p, w, u, -0.3, 1.3);
  EXPECT_NEAR(u.volume, e.volume, 5 * e.volume_error);
  // The largest of 60 deviations: under 5 standard errors.
  EXPECT_LT(e.worst_ball_volume, 5.0);
  EXPECT_LT(e.worst_ball_area, 5.0);
}

TEST(UnionOfBalls, RandomDisksAgainstMonteCarlo) {
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::vector<double> p(2 * 80);
  for (double& x : p) x = uniform(rng);
  const std::vector<double> w = random_weights(rng, 80, 0.05, 0.15);
  const UnionOfBalls u = AlphaComplex(Regular2(p, w)).union_of_balls();
  expect_consistent(u);
  const Estimate e = monte_carlo(2, p, w, u, -0.2, 1.2);
  EXPECT_NEAR(u.volume, e.volume, 5 * e.volume_error);
  EXPECT_LT(e.worst_ball_volume, 5.0);
  EXPECT_LT(e.worst_ball_area, 5.0);
}

TEST(UnionOfBalls, TiedGridWithTripleOverlapsAgainstMonteCarlo) {
  // Radius 0.9 on the unit grid: past the cubes' circumradius sqrt(3)/2, so triangles and
  // (tied, cospherical) tetrahedra are in the complex.
  std::vector<double> p;
  for (int i = 0; i < 27; ++i) p.insert(p.end(), {double(i % 3), double(i / 3 % 3), double(i / 9)});
  const std::vector<double> w(27, 0.9 * 0.9);
  const AlphaComplex ac{Delaunay3(p)};
  std::size_t tetrahedra = 0;
  for (std::uint32_t t = 0; t < ac.count(3); ++t) tetrahedra += ac.classify(3, t, w[0]) == AlphaClass::interior;
  EXPECT_GT(tetrahedra, 0u);
  const UnionOfBalls u = ac.union_of_balls(w[0]);
  expect_consistent(u);
  const Estimate e = monte_carlo(3, p, w, u, -0.9, 2.9);
  EXPECT_NEAR(u.volume, e.volume, 5 * e.volume_error);
  EXPECT_LT(e.worst_ball_volume, 5.0);
  EXPECT_LT(e.worst_ball_area, 5.0);
}

TEST(UnionOfBalls, ScalesWithHugeAndTinyCoordinates) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::vector<double> p(3 * 100);
  for (double& x : p) x = uniform(rng);
  const std::vector<double> w = random_weights(rng, 100, 0.08, 0.2);
  const UnionOfBalls u = AlphaComplex(Regular3(p, w)).union_of_balls();
  for (const int e : {40, -40}) {
    std::vector<double> q = p, v = w;
    for (double& x : q) x = std::ldexp(x, e);
    for (double& x : v) x = std::ldexp(x, 2 * e);
    const UnionOfBalls s = AlphaComplex(Regular3(q, v)).union_of_balls();
    EXPECT_NEAR(std::ldexp(s.volume, -3 * e), u.volume, 1e-12 * u.volume);
    EXPECT_NEAR(std::ldexp(s.area, -2 * e), u.area, 1e-12 * u.area);
  }
}

TEST(UnionOfBalls, UnweightedAtZeroIsEmptyAndNanIsRejected) {
  const std::vector<double> p = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
  const AlphaComplex ac{Delaunay3(p)};
  const UnionOfBalls u = ac.union_of_balls(0.0);
  EXPECT_EQ(u.volume, 0.0);
  EXPECT_EQ(u.area, 0.0);
  ASSERT_EQ(u.ball_volume.size(), 4u);
  // A large alpha: the balls cover the hull; the union is a union of four big balls.
  const UnionOfBalls big = ac.union_of_balls(100.0);
  expect_consistent(big);
  EXPECT_GT(big.volume, ball(10.0));
  EXPECT_THROW(ac.union_of_balls(std::nan("")), std::invalid_argument);
  EXPECT_EQ(AlphaComplex().union_of_balls().volume, 0.0);
}

}  // namespace
}  // namespace tessera::test
