// Point sets for the 3D triangulation tests, and tetrahedron sets compared as sets.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <string>
#include <vector>

#include "random.hpp"
#include "tessera/delaunay3.hpp"

namespace tessera::test {

struct PointSet3 {
  std::string name;
  std::vector<double> xyz;
  int dimension = 3;
};

// About n points of each kind.
inline std::vector<PointSet3> standard_point_sets_3d(int n, std::uint64_t seed) {
  Random rng(seed);
  std::vector<PointSet3> sets;
  auto add = [&](std::string name, auto&& point, int dimension = 3) {
    PointSet3 s{std::move(name), {}, dimension};
    for (int i = 0; i < n; ++i) {
      const std::array<double, 3> p = point(i);
      s.xyz.insert(s.xyz.end(), p.begin(), p.end());
    }
    sets.push_back(std::move(s));
  };
  using P = std::array<double, 3>;
  add("uniform", [&](int) { return P{rng.uniform(), rng.uniform(), rng.uniform()}; });
  add("gaussian_clusters", [&](int i) {
    auto g = [&] {
      return std::sqrt(-2 * std::log(1 - rng.uniform())) * std::cos(2 * std::numbers::pi * rng.uniform());
    };
    return P{(i % 5) * 10.0 + 0.1 * g(), (i % 3) * 7.0 + 0.1 * g(), (i % 2) * 4.0 + 0.1 * g()};
  });
  const int side = std::max(2, static_cast<int>(std::cbrt(n)));
  add("integer_grid", [&](int i) {
    return P{double(i % side), double(i / side % side), double(i / side / side % side)};
  });
  add("shuffled_grid_with_repeats", [&](int) {
    return P{double(rng.integer(0, side)), double(rng.integer(0, side)), double(rng.integer(0, side))};
  });
  add("sphere", [&](int i) {  // Fibonacci sphere: rounded, so nearly but not exactly cospherical
    const double z = 1 - (2 * i + 1.0) / n, r = std::sqrt(1 - z * z);
    const double a = i * std::numbers::pi * (3 - std::sqrt(5.0));
    return P{r * std::cos(a), r * std::sin(a), z};
  });
  {
    // Exactly cospherical: integer points of x^2 + y^2 + z^2 = 15^2 (and the center).
    std::vector<P> lattice;
    for (int x = -15; x <= 15; ++x)
      for (int y = -15; y <= 15; ++y)
        for (int z = -15; z <= 15; ++z)
          if (x * x + y * y + z * z == 225) lattice.push_back(P{double(x), double(y), double(z)});
    add("lattice_sphere_with_center", [&, lattice](int i) {
      return i == 0 ? P{0, 0, 0} : lattice[static_cast<std::size_t>(i) % lattice.size()];
    });
  }
  add("coplanar_tilted", [&](int) {
    const double s = rng.integer(-500, 500), t = rng.integer(-500, 500);
    return P{s, t, 3 * s - 2 * t + 7};  // exactly on 3x - 2y - z + 7 = 0
  }, 2);
  add("coplanar_lattice_circles", [&](int i) {
    const int r = 1 + i % 7;
    const double a = 2 * std::numbers::pi * (i / 7) / 12;
    return P{std::round(r * 10 * std::cos(a)), 5.0, std::round(r * 10 * std::sin(a))};
  }, 2);
  add("collinear", [&](int) {
    const double t = rng.integer(-1000, 1000);
    return P{3 + 2 * t, -1 + 5 * t, 4 - t};
  }, 1);
  add("half_duplicates", [&](int i) {
    static P last{};
    if (i % 2 == 0) last = P{rng.uniform(), rng.uniform(), rng.uniform()};
    return last;
  });
  add("tiny_1e-200", [&](int) { return P{rng.uniform() * 1e-200, rng.uniform() * 1e-200, rng.uniform() * 1e-200}; });
  add("huge_1e200", [&](int) { return P{rng.uniform() * 1e200, rng.uniform() * 1e200, rng.uniform() * 1e200}; });
  add("grid_scaled_1e-200", [&](int i) {
    return P{(i % side) * 1e-200, (i / side % side) * 1e-200, (i / side / side % side) * 1e-200};
  });
  add("grid_scaled_1e200", [&](int i) {
    return P{(i % side) * 1e200, (i / side % side) * 1e200, (i / side / side % side) * 1e200};
  });
  add("near_1e6_within_1e-9", [&](int) {
    return P{1e6 + rng.uniform() * 1e-9, 1e6 + rng.uniform() * 1e-9, 1e6 + rng.uniform() * 1e-9};
  });
  return sets;
}

using Tetrahedron = std::array<std::uint32_t, 4>;

// Each tetrahedron permuted evenly (orientation kept) to start at its smallest vertex, then
// its last three rotated to put the smallest of them second; then sorted.
inline std::vector<Tetrahedron> canonical_tetrahedra(const std::vector<std::uint32_t>& t) {
  std::vector<Tetrahedron> out;
  for (std::size_t i = 0; i + 3 < t.size(); i += 4) {
    Tetrahedron a = {t[i], t[i + 1], t[i + 2], t[i + 3]};
    const auto k = static_cast<std::size_t>(std::min_element(a.begin(), a.end()) - a.begin());
    if (k != 0) {
      std::swap(a[0], a[k]);  // two transpositions: an even permutation
      const std::size_t o1 = k == 1 ? 2 : 1, o2 = k == 3 ? 2 : 3;
      std::swap(a[o1], a[o2]);
    }
    std::rotate(a.begin() + 1, std::min_element(a.begin() + 1, a.end()), a.end());
    out.push_back(a);
  }
  std::sort(out.begin(), out.end());
  return out;
}

inline std::vector<Tetrahedron> canonical(const Delaunay3& dt) {
  return canonical_tetrahedra(dt.tetrahedra());
}

}  // namespace tessera::test
