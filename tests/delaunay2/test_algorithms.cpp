// The alternative construction algorithms of Delaunay2 (lawson_flip.cpp,
// divide_conquer.cpp, lifting_map.cpp) and the public lawson_flip(): every result passes
// the exact validator and is the very triangle set of the incremental algorithm (the
// perturbed Delaunay triangulation is unique).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <numeric>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "point_sets.hpp"
#include "tessera/delaunay2.hpp"
#include "tessera/error.hpp"
#include "tessera/predicates.hpp"
#include "triangle_sets.hpp"

namespace tessera::test {
namespace {


struct Algorithm {
  Delaunay2Algorithm algorithm;
  const char* name;
  int points;  // size of the standard point sets it is tested on
};
constexpr Algorithm kAlgorithms[] = {
    {Delaunay2Algorithm::lawson_flip, "lawson_flip", 1000},
    {Delaunay2Algorithm::divide_and_conquer, "divide_and_conquer", 1500},
    {Delaunay2Algorithm::lifting_map, "lifting_map", 1000},
};

// Builds xy with `algorithm` and checks it against the incremental triangulation.
void expect_matches_incremental(const std::vector<double>& xy, const Delaunay2& reference,
                                const Algorithm& algorithm, const std::string& what) {
  const std::string name = what + " / " + algorithm.name;
  const Delaunay2 dt(xy, {.algorithm = algorithm.algorithm});
  const Validation v = validate(dt);
  EXPECT_TRUE(v.ok()) << name << ": " << (v.problems.empty() ? "" : v.problems.front())
                      << (v.problems.size() > 1 ? " (and more)" : "");
  EXPECT_EQ(dt.dimension(), reference.dimension()) << name;
  EXPECT_EQ(dt.vertex_count(), reference.vertex_count()) << name;
  EXPECT_TRUE(canonical(dt) == canonical(reference)) << name << ": the triangle set differs from the incremental one";
  if (dt.dimension() < 2) {
    EXPECT_EQ(dt.hull(), reference.hull()) << name;
  }
}

void expect_all_match_incremental(const std::vector<double>& xy, const std::string& what) {
  const Delaunay2 reference(xy);
  ASSERT_TRUE(validate(reference).ok()) << what;
  for (const Algorithm& algorithm : kAlgorithms) expect_matches_incremental(xy, reference, algorithm, what);
}

TEST(Delaunay2Algorithms, StandardPointSetsMatchIncremental) {
  for (const Algorithm& algorithm : kAlgorithms)
    for (const std::uint64_t seed : {11u, 12u})
      for (const auto& set : standard_point_sets_2d(algorithm.points, seed)) {
        const Delaunay2 reference(set.xy);
        expect_matches_incremental(set.xy, reference, algorithm,
                                   set.name + " (seed " + std::to_string(seed) + ")");
      }
}

// Small sets full of degeneracies: duplicates, collinear runs, cocircular quadruples and
// tiny recursion leaves everywhere. Shapes: a 5 x 5 lattice, four vertical lines, and a
// line with points scattered near it.
TEST(Delaunay2Algorithms, SmallDegenerateSetsMatchIncremental) {
  Random rng(5);
  for (int n = 3; n <= 40; ++n)
    for (int trial = 0; trial < 12; ++trial) {
      std::vector<double> xy;
      for (int i = 0; i < n; ++i) {
        const int t = rng.integer(-20, 20);
        switch (trial % 3) {
          case 0: xy.insert(xy.end(), {double(rng.integer(0, 4)), double(rng.integer(0, 4))}); break;
          case 1: xy.insert(xy.end(), {double(rng.integer(0, 3)), double(rng.integer(0, 100))}); break;
          default: xy.insert(xy.end(), {double(t), rng.integer(0, 2) == 0 ? 2.0 * t : double(rng.integer(-3, 3))});
        }
      }
      expect_all_match_incremental(xy, "shape " + std::to_string(trial % 3) + ", n = " + std::to_string(n) +
                                           ", trial " + std::to_string(trial));
    }
}

TEST(Delaunay2Algorithms, DegenerateConfigurationsMatchIncremental) {
  // Three points, a square (four cocircular points), a square and its center.
  expect_all_match_incremental({0, 0, 1, 0, 0, 1}, "triangle");
  expect_all_match_incremental({0, 0, 1, 0, 1, 1, 0, 1}, "square");
  expect_all_match_incremental({0, 0, 2, 0, 2, 2, 0, 2, 1, 1}, "square and center");
  // The twelve lattice points of x^2 + y^2 = 25, all cocircular, with and without center.
  std::vector<double> circle;
  for (const auto& [x, y] : std::vector<std::pair<int, int>>{
           {5, 0}, {4, 3}, {3, 4}, {0, 5}, {-3, 4}, {-4, 3}, {-5, 0}, {-4, -3}, {-3, -4}, {0, -5}, {3, -4}, {4, -3}}) {
    circle.push_back(x);
    circle.push_back(y);
  }
  expect_all_match_incremental(circle, "cocircular 12");
  circle.insert(circle.end(), {0, 0});
  expect_all_match_incremental(circle, "cocircular 12 and center");
  // Long collinear runs with one point off the line, vertical, horizontal and slanted.
  for (const auto& [dx, dy] : std::vector<std::pair<double, double>>{{0, 1}, {1, 0}, {2, 3}}) {
    for (const double side : {1.0, -1.0}) {
      std::vector<double> xy;
      for (int i = 0; i < 50; ++i) {
        xy.push_back(dx * ((i * 37) % 50));
        xy.push_back(dy * ((i * 37) % 50));
      }
      xy.push_back(-dy * side * 3 + dx * 7);
      xy.push_back(dx * side * 3 + dy * 7);
      expect_all_match_incremental(xy, "line and one point");
    }
  }
  // The boundary of a 30 x 20 rectangle (many collinear hull points) and random inside.
  {
    Random rng(9);
    std::vector<double> xy;
    for (int x = 0; x <= 30; ++x)
      for (const int y : {0, 20}) xy.insert(xy.end(), {double(x), double(y)});
    for (int y = 1; y < 20; ++y)
      for (const int x : {0, 30}) xy.insert(xy.end(), {double(x), double(y)});
    for (int i = 0; i < 200; ++i) xy.insert(xy.end(), {rng.uniform(0, 30), rng.uniform(0, 20)});
    expect_all_match_incremental(xy, "rectangle boundary");
  }
  // Two parallel vertical lines: the halves of the divide and conquer are chains.
  {
    std::vector<double> xy;
    for (int i = 0; i < 64; ++i) xy.insert(xy.end(), {double(i % 2), double(i / 2)});
    expect_all_match_incremental(xy, "two vertical lines");
  }
}

// ---------------------------------------------------------------------------------------
// The public lawson_flip().

std::vector<double> lattice_circle() {
  // The points with integer coordinates on x^2 + y^2 = 5^6, sorted by angle.
  std::vector<std::pair<double, double>> points;
  for (int x = -125; x <= 125; ++x)
    for (const int sign : {1, -1}) {
      const int y = sign * static_cast<int>(std::lround(std::sqrt(double(15625 - x * x))));
      if (x * x + y * y == 15625 && !(y == 0 && sign < 0)) points.push_back({x, y});
    }
  std::sort(points.begin(), points.end(), [](const auto& a, const auto& b) {
    return std::atan2(a.second, a.first) < std::atan2(b.second, b.first);
  });
  std::vector<double> xy;
  for (const auto& [x, y] : points) xy.insert(xy.end(), {x, y});
  return xy;
}

// A fan from vertex 0 of a convex polygon given counter-clockwise.
std::vector<std::uint32_t> fan(std::size_t n) {
  std::vector<std::uint32_t> tri;
  for (std::uint32_t i = 1; i + 1 < n; ++i) tri.insert(tri.end(), {0, i, i + 1});
  return tri;
}

// An independent first triangulation: a lexicographic sweep that keeps the hull as a
// counter-clockwise vertex list (quadratic, for tests only).
std::vector<std::uint32_t> sweep(const std::vector<double>& xy) {
  const std::size_t n = xy.size() / 2;
  const auto P = [&](std::uint32_t v) { return &xy[2 * std::size_t{v}]; };
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    return std::pair{xy[2 * a], xy[2 * a + 1]} < std::pair{xy[2 * b], xy[2 * b + 1]};
  });
  std::size_t k = 2;
  while (orient2d(P(order[0]), P(order[1]), P(order[k])) == 0) ++k;
  std::vector<std::uint32_t> tri, hull;
  const bool left = orient2d(P(order[0]), P(order[1]), P(order[k])) > 0;
  for (std::size_t i = 0; i + 1 < k; ++i) {
    if (left) tri.insert(tri.end(), {order[i], order[i + 1], order[k]});
    else tri.insert(tri.end(), {order[i + 1], order[i], order[k]});
  }
  if (left) {
    hull.assign(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(k + 1));
  } else {
    hull.push_back(order[0]);
    hull.push_back(order[k]);
    for (std::size_t i = k - 1; i >= 1; --i) hull.push_back(order[i]);
  }
  for (std::size_t j = k + 1; j < n; ++j) {
    const std::uint32_t p = order[j];
    const std::size_t h = hull.size();
    std::vector<bool> sees(h);
    for (std::size_t i = 0; i < h; ++i) sees[i] = orient2d(P(hull[i]), P(hull[(i + 1) % h]), P(p)) < 0;
    std::size_t first = 0;
    while (!(sees[first] && !sees[(first + h - 1) % h])) ++first;
    std::vector<std::uint32_t> next_hull;
    std::size_t i = first;
    for (; sees[i % h]; ++i) tri.insert(tri.end(), {hull[(i + 1) % h], hull[i % h], p});
    next_hull.push_back(p);
    for (std::size_t s = i; s <= first + h; ++s) next_hull.push_back(hull[s % h]);
    hull = std::move(next_hull);
  }
  return tri;
}

TEST(LawsonFlip, FanOfConvexPolygonBecomesDelaunay) {
  // Exactly cocircular: the perturbation decides, as in Delaunay2.
  const std::vector<double> cocircular = lattice_circle();
  ASSERT_GE(cocircular.size() / 2, 20u);
  EXPECT_EQ(canonical(lawson_flip(cocircular, fan(cocircular.size() / 2))), canonical(Delaunay2(cocircular)));
  // Points of an ellipse: many flips.
  std::vector<double> ellipse;
  for (int i = 0; i < 200; ++i) {
    const double a = 2 * std::numbers::pi * i / 200;
    ellipse.insert(ellipse.end(), {3 * std::cos(a), std::sin(a)});
  }
  EXPECT_EQ(canonical(lawson_flip(ellipse, fan(200))), canonical(Delaunay2(ellipse)));
}

TEST(LawsonFlip, SweepOfRandomPointsBecomesDelaunay) {
  Random rng(21);
  std::vector<double> uniform;
  for (int i = 0; i < 1000; ++i) uniform.insert(uniform.end(), {rng.uniform(), rng.uniform()});
  const std::vector<std::uint32_t> first = sweep(uniform);
  ASSERT_EQ(first.size() / 3, Delaunay2(uniform).triangle_count());
  EXPECT_EQ(canonical(lawson_flip(uniform, first)), canonical(Delaunay2(uniform)));
  // Distinct lattice points: collinear and cocircular everywhere.
  std::set<std::pair<int, int>> seen;
  std::vector<double> lattice;
  while (seen.size() < 300) {
    const std::pair<int, int> p{rng.integer(0, 24), rng.integer(0, 24)};
    if (seen.insert(p).second) lattice.insert(lattice.end(), {double(p.first), double(p.second)});
  }
  EXPECT_EQ(canonical(lawson_flip(lattice, sweep(lattice))), canonical(Delaunay2(lattice)));
}

TEST(LawsonFlip, GridWithParallelDiagonalsBecomesTheIncrementalOne) {
  constexpr std::uint32_t side = 20;
  std::vector<double> xy;
  for (std::uint32_t y = 0; y < side; ++y)
    for (std::uint32_t x = 0; x < side; ++x) xy.insert(xy.end(), {double(x), double(y)});
  const auto id = [](std::uint32_t x, std::uint32_t y) { return y * side + x; };
  const auto reference = canonical(Delaunay2(xy));
  for (const bool rising : {true, false}) {
    std::vector<std::uint32_t> tri;
    for (std::uint32_t y = 0; y + 1 < side; ++y)
      for (std::uint32_t x = 0; x + 1 < side; ++x) {
        const std::uint32_t a = id(x, y), b = id(x + 1, y), c = id(x + 1, y + 1), d = id(x, y + 1);
        if (rising) tri.insert(tri.end(), {a, b, c, a, c, d});
        else tri.insert(tri.end(), {a, b, d, b, c, d});
      }
    const std::vector<std::uint32_t> result = lawson_flip(xy, tri);
    EXPECT_EQ(canonical(result), reference) << (rising ? "rising" : "falling") << " diagonals";
    // Already Delaunay: nothing changes.
    EXPECT_EQ(canonical(lawson_flip(xy, result)), reference);
  }
}

TEST(LawsonFlip, RejectsBadInput) {
  const std::vector<double> square = {0, 0, 1, 0, 1, 1, 0, 1, 2, 0};
  const std::vector<std::uint32_t> good = {0, 1, 2, 0, 2, 3};
  EXPECT_EQ(canonical(lawson_flip(square, good)).size(), 2u);
  EXPECT_TRUE(lawson_flip(square, {}).empty());
  // Clockwise, flat, and degenerate (repeated vertex) triangles.
  EXPECT_THROW(lawson_flip(square, std::vector<std::uint32_t>{0, 2, 1}), InputError);
  EXPECT_THROW(lawson_flip(square, std::vector<std::uint32_t>{0, 1, 2, 0, 3, 2}), InputError);
  EXPECT_THROW(lawson_flip(square, std::vector<std::uint32_t>{0, 1, 4}), InputError);
  EXPECT_THROW(lawson_flip(square, std::vector<std::uint32_t>{0, 1, 1}), InputError);
  // An edge of three triangles; two triangles on the same side of an edge.
  const std::vector<double> star = {0, 0, 1, 0, 0.5, 1, 0.5, 2, 0.5, 3};
  EXPECT_THROW(lawson_flip(star, std::vector<std::uint32_t>{0, 1, 2, 0, 1, 3, 0, 1, 4}), InputError);
  EXPECT_THROW(lawson_flip(star, std::vector<std::uint32_t>{0, 1, 2, 0, 1, 3}), InputError);
  // Index out of range, odd coordinate count, ids not in triples, NaN.
  EXPECT_THROW(lawson_flip(square, std::vector<std::uint32_t>{0, 1, 7}), InputError);
  EXPECT_THROW(lawson_flip(std::vector<double>{0, 0, 1}, good), InputError);
  EXPECT_THROW(lawson_flip(square, std::vector<std::uint32_t>{0, 1}), InputError);
  EXPECT_THROW(lawson_flip(std::vector<double>{0, 0, 1, 0, 1, NAN, 0, 1}, good), InputError);
  // A non-convex boundary: an L-shaped polygon, triangulated.
  const std::vector<double> ell = {0, 0, 2, 0, 2, 1, 1, 1, 1, 2, 0, 2};
  EXPECT_THROW(lawson_flip(ell, std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3, 0, 3, 4, 0, 4, 5}), InputError);
  // Two disjoint triangles: not one disk.
  const std::vector<double> two = {0, 0, 1, 0, 0, 1, 5, 5, 6, 5, 5, 6};
  EXPECT_THROW(lawson_flip(two, std::vector<std::uint32_t>{0, 1, 2, 3, 4, 5}), InputError);
  // A disk wound twice around a pentagon: its vertices are given twice (ids 1..5 and
  // 6..10 at the same places) and fanned from the center in the order 1, 2, ..., 10, 1.
  // Every triangle is counter-clockwise, every edge is shared correctly, the boundary turns
  // left at every vertex and v - e + f = 1: only the winding number betrays it.
  std::vector<double> pentagon = {0, 0};
  for (int i = 0; i < 10; ++i)
    pentagon.insert(pentagon.end(), {std::cos(2 * std::numbers::pi * i / 5), std::sin(2 * std::numbers::pi * i / 5)});
  std::vector<std::uint32_t> twice;
  for (std::uint32_t i = 0; i < 10; ++i) twice.insert(twice.end(), {0, 1 + i, 1 + (i + 1) % 10});
  EXPECT_THROW(lawson_flip(pentagon, twice), InputError);
}

}  // namespace
}  // namespace tessera::test
