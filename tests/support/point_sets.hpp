// Point sets for the triangulation tests: random, clustered, grids, circles, collinear,
// duplicates, huge and tiny magnitudes, near-degenerate.
#pragma once

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "random.hpp"

namespace tessera::test {

struct PointSet2 {
  std::string name;
  std::vector<double> xy;
  bool collinear = false;
};

// About n points of each kind.
inline std::vector<PointSet2> standard_point_sets_2d(int n, std::uint64_t seed) {
  Random rng(seed);
  std::vector<PointSet2> sets;
  auto add = [&](std::string name, auto&& point, bool collinear = false) {
    PointSet2 s{std::move(name), {}, collinear};
    for (int i = 0; i < n; ++i) {
      const auto [x, y] = point(i);
      s.xy.push_back(x);
      s.xy.push_back(y);
    }
    sets.push_back(std::move(s));
  };
  add("uniform", [&](int) { return std::pair{rng.uniform(), rng.uniform()}; });
  add("gaussian_clusters", [&](int i) {
    const double cx = (i % 5) * 10.0, cy = (i % 3) * 7.0;
    const double r = std::sqrt(-2 * std::log(1 - rng.uniform())) * 0.1, a = 2 * std::numbers::pi * rng.uniform();
    return std::pair{cx + r * std::cos(a), cy + r * std::sin(a)};
  });
  const int side = static_cast<int>(std::sqrt(n));
  add("integer_grid", [&](int i) { return std::pair{double(i % side), double(i / side % side)}; });
  add("shuffled_grid", [&](int) { return std::pair{double(rng.integer(0, side)), double(rng.integer(0, side))}; });
  add("circle", [&](int i) {
    const double a = 2 * std::numbers::pi * i / n;
    return std::pair{std::cos(a), std::sin(a)};
  });
  // Exactly cocircular: the 12 lattice points of x^2 + y^2 = 5^4 * 2 and their multiples... keep
  // it simple: points of the circle of radius 5^3 with integer coordinates, repeated.
  {
    std::vector<std::pair<double, double>> lattice;
    const int r2 = 5 * 5 * 5 * 5 * 5 * 5;  // 15625 = 125^2, many representations
    for (int x = -125; x <= 125; ++x) {
      const int y = static_cast<int>(std::lround(std::sqrt(double(r2 - x * x))));
      if (x * x + y * y == r2) {
        lattice.push_back({double(x), double(y)});
        if (y != 0) lattice.push_back({double(x), double(-y)});
      }
    }
    add("lattice_circle_with_center", [&, lattice](int i) {
      return i == 0 ? std::pair{0.0, 0.0} : lattice[static_cast<std::size_t>(i) % lattice.size()];
    });
  }
  add("collinear", [&](int) {
    const double t = rng.integer(-1000, 1000);
    return std::pair{3 + 2 * t, -1 + 5 * t};
  }, true);
  add("half_duplicates", [&](int i) {
    static double last_x = 0, last_y = 0;
    if (i % 2 == 1) return std::pair{last_x, last_y};
    last_x = rng.uniform();
    last_y = rng.uniform();
    return std::pair{last_x, last_y};
  });
  add("tiny_1e-200", [&](int) { return std::pair{rng.uniform() * 1e-200, rng.uniform() * 1e-200}; });
  add("huge_1e200", [&](int) { return std::pair{rng.uniform() * 1e200, rng.uniform() * 1e200}; });
  add("grid_scaled_1e-200", [&](int i) { return std::pair{(i % side) * 1e-200, (i / side % side) * 1e-200}; });
  add("near_1e6_within_1e-9", [&](int) { return std::pair{1e6 + rng.uniform() * 1e-9, 1e6 + rng.uniform() * 1e-9}; });
  add("near_collinear_1ulp", [&](int i) {
    const double x = 0.5 + i * 0x1p-40;
    const double y = x;  // on the diagonal, then 1 ulp off for every third point
    return std::pair{x, i % 3 == 0 ? std::nextafter(y, 2.0) : y};
  });
  return sets;
}

}  // namespace tessera::test
