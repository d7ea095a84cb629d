// Dynamic operations and queries of Delaunay2: after every change the triangulation is
// validated exactly and compared with a fresh build of the same live points.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "point_sets.hpp"
#include "tessera/delaunay2.hpp"
#include "tessera/error.hpp"
#include "tessera/predicates.hpp"
#include "triangle_sets.hpp"

namespace tessera::test {
namespace {

using Triangles = std::vector<Triangle>;

// The triangles a fresh build of the live points gives, in the dynamic object's ids.
Triangles fresh_triangles(const Delaunay2& dt) {
  std::vector<std::uint32_t> ids;
  std::vector<double> xy;
  for (std::uint32_t i = 0; i < dt.input_size(); ++i)
    if (!dt.removed(i)) {
      ids.push_back(i);
      xy.push_back(dt.points()[2 * i]);
      xy.push_back(dt.points()[2 * i + 1]);
    }
  const Delaunay2 fresh(xy);
  auto t = fresh.triangles();
  for (auto& v : t) v = ids[v];
  return canonical(t);
}

void expect_consistent(const Delaunay2& dt, const std::string& what) {
  const Validation v = validate(dt);
  ASSERT_TRUE(v.ok()) << what << ": " << v.problems.front();
  ASSERT_EQ(canonical(dt.triangles()), fresh_triangles(dt)) << what;
}

TEST(Delaunay2Dynamic, InsertOneByOneEqualsBatchBuild) {
  for (const auto& set : standard_point_sets_2d(300, 21)) {
    const std::size_t n = set.xy.size() / 2;
    Delaunay2 dt(std::span<const double>(set.xy).first(2 * (n / 2)));
    for (std::size_t i = n / 2; i < n; ++i) {
      const std::uint32_t id = dt.insert(set.xy[2 * i], set.xy[2 * i + 1]);
      ASSERT_EQ(id, i);
    }
    expect_consistent(dt, set.name + " one by one");
    Delaunay2 batch(std::span<const double>(set.xy).first(2 * (n / 3)));
    batch.insert(std::span<const double>(set.xy).subspan(2 * (n / 3)));
    expect_consistent(batch, set.name + " batch");
    EXPECT_EQ(canonical(batch.triangles()), canonical(Delaunay2(set.xy).triangles())) << set.name;
  }
}

TEST(Delaunay2Dynamic, RemoveInRandomOrder) {
  for (const auto& set : standard_point_sets_2d(250, 22)) {
    Delaunay2 dt(set.xy);
    Random rng(5);
    std::vector<std::uint32_t> order(dt.input_size());
    for (std::uint32_t i = 0; i < order.size(); ++i) order[i] = i;
    for (std::size_t i = order.size(); i > 1; --i) std::swap(order[i - 1], order[rng.next() % i]);
    std::size_t removed = 0;
    for (const std::uint32_t id : order) {
      if (dt.removed(id)) continue;
      dt.remove(id);
      ++removed;
      if (removed % 25 == 0 || dt.vertex_count() < 6) expect_consistent(dt, set.name + " after " + std::to_string(removed));
      if (dt.vertex_count() <= 3) break;
    }
    expect_consistent(dt, set.name + " final");
  }
}

TEST(Delaunay2Dynamic, RemoveHullVerticesAndGridCorners) {
  std::vector<double> xy;
  for (int i = 0; i < 12; ++i)
    for (int j = 0; j < 12; ++j) {
      xy.push_back(i);
      xy.push_back(j);
    }
  Delaunay2 dt(xy);
  for (const std::uint32_t corner : {0u, 11u, 132u, 143u, 5u, 66u}) {
    dt.remove(corner);
    expect_consistent(dt, "grid without " + std::to_string(corner));
  }
  // Down to a collinear rest: the dimension drops and comes back.
  Delaunay2 small(std::vector<double>{0, 0, 1, 0, 2, 0, 1, 1});
  small.remove(3);
  EXPECT_EQ(small.dimension(), 1);
  small.insert(1, -1);
  EXPECT_EQ(small.dimension(), 2);
  expect_consistent(small, "small");
}

// A vertex of high degree whose link is cocircular: the hole is filled by the perturbed
// in-circle decisions alone, and must match a fresh build of the rest.
TEST(Delaunay2Dynamic, RemoveTheCenterOfCocircularPoints) {
  std::vector<double> xy{0.0, 0.0};
  for (const auto& [x, y] : std::vector<std::pair<double, double>>{
           {5, 0}, {4, 3}, {3, 4}, {0, 5}, {-3, 4}, {-4, 3}, {-5, 0}, {-4, -3}, {-3, -4},
           {0, -5}, {3, -4}, {4, -3}}) {
    xy.push_back(x);
    xy.push_back(y);
  }
  for (int k = 0; k < 200; ++k) {  // and many nearly cocircular ones, with the center
    const double a = 2 * std::numbers::pi * k / 200;
    xy.push_back(100 + 7 * std::cos(a));
    xy.push_back(7 * std::sin(a));
  }
  xy.push_back(100);
  xy.push_back(0);
  Delaunay2 dt(xy);
  dt.remove(0);
  expect_consistent(dt, "exact circle");
  dt.remove(static_cast<std::uint32_t>(dt.input_size() - 1));
  expect_consistent(dt, "nearly cocircular");
}

TEST(Delaunay2Dynamic, MoveKeepsIds) {
  Random rng(8);
  std::vector<double> xy;
  for (int i = 0; i < 400; ++i) {
    xy.push_back(rng.uniform());
    xy.push_back(rng.uniform());
  }
  Delaunay2 dt(xy);
  for (int k = 0; k < 200; ++k) {
    const auto id = static_cast<std::uint32_t>(rng.next() % 400);
    dt.move(id, rng.uniform(), rng.uniform());
    EXPECT_EQ(dt.vertex_of_input()[id], id);
  }
  expect_consistent(dt, "moved");
  // Onto another point: merged, then away again.
  dt.move(7, dt.points()[2 * 3], dt.points()[2 * 3 + 1]);
  EXPECT_EQ(dt.vertex_of_input()[7], 3u);
  expect_consistent(dt, "merged");
  dt.move(3, 0.5, 0.5);
  EXPECT_EQ(dt.vertex_of_input()[7], 7u);
  expect_consistent(dt, "separated");
}

TEST(Delaunay2Dynamic, DuplicatesAndBadInput) {
  Delaunay2 dt(std::vector<double>{0, 0, 1, 0, 0, 1});
  EXPECT_EQ(dt.insert(1, 0), 3u);
  EXPECT_EQ(dt.vertex_of_input()[3], 1u);
  dt.remove(1);  // removes input 3 with it
  EXPECT_TRUE(dt.removed(3));
  EXPECT_THROW(dt.remove(1), InputError);
  EXPECT_THROW(dt.remove(99), InputError);
  EXPECT_THROW(dt.insert(NAN, 0), InputError);
  EXPECT_THROW(dt.insert(1e-300, 0), InputError);  // spread against 1
}

// Regressions from review: moving a point onto a later equal one, and ties among four
// cocircular nearest vertices that are not all neighbours.
TEST(Delaunay2Dynamic, MoveOntoALaterEqualPoint) {
  Delaunay2 dt(std::vector<double>{0, 0, 1, 0, 0, 1, 0, 0});
  EXPECT_EQ(dt.vertex_count(), 3u);
  dt.move(0, 0, 0);
  EXPECT_EQ(dt.vertex_count(), 3u);
  EXPECT_EQ(dt.vertex_of_input()[3], 0u);
  expect_consistent(dt, "moved in place");
  dt.remove(0);
  EXPECT_TRUE(dt.removed(3));
  Delaunay2 square(std::vector<double>{0, 0, 1, 0, 0, 1, 1, 1, 0.5, 0.2});
  square.move(0, 1, 1);
  EXPECT_EQ(square.vertex_count(), 4u);
  EXPECT_EQ(square.vertex_of_input()[3], 0u);
  expect_consistent(square, "moved onto 3");
  EXPECT_EQ(square.nearest_vertices(1, 1, 2).size(), 2u);
}

TEST(Delaunay2Queries, NearestTieTakesTheSmallestId) {
  Delaunay2 dt(std::vector<double>{1, 1, 0, 0, 1, 0, 0, 1});
  dt.insert(10, 10);
  EXPECT_EQ(dt.nearest_vertex(0.5, 0.5, 1), 0u);
  // Every labelling of a square, queried at its center.
  std::vector<int> perm = {0, 1, 2, 3};
  const double corners[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  do {
    std::vector<double> xy;
    for (int k : perm) {
      xy.push_back(corners[k][0]);
      xy.push_back(corners[k][1]);
    }
    const Delaunay2 sq(xy);
    for (std::uint32_t hint = 0; hint < 4; ++hint) EXPECT_EQ(sq.nearest_vertex(0.5, 0.5, hint), 0u);
  } while (std::next_permutation(perm.begin(), perm.end()));
}

TEST(Delaunay2Queries, BadQueriesAreInputErrors) {
  const Delaunay2 dt(std::vector<double>{0, 0, 1, 0, 0, 1});
  EXPECT_THROW(dt.nearest_vertex(NAN, 0), InputError);
  EXPECT_THROW(dt.locate(0, INFINITY), InputError);
  EXPECT_THROW(dt.nearest_vertices(1e-300, 0, 2), InputError);
}

TEST(Delaunay2, SubnormalOnlyInput) {
  const Delaunay2 dt(std::vector<double>{0, 0, 0x1p-1073, 0, 0, 0x1p-1073, 0x1p-1073, 0x1p-1073});
  EXPECT_EQ(dt.dimension(), 2);
  EXPECT_TRUE(validate(dt).ok());
  EXPECT_EQ(dt.triangle_count(), 2u);
}

TEST(Delaunay2Queries, LocateKinds) {
  const Delaunay2 dt(std::vector<double>{0, 0, 2, 0, 2, 2, 0, 2});
  EXPECT_EQ(dt.locate(2, 2).kind, LocationKind::on_vertex);
  EXPECT_EQ(dt.locate(2, 2).vertices[0], 2u);
  const Location2 edge = dt.locate(1, 0);
  EXPECT_EQ(edge.kind, LocationKind::on_edge);
  EXPECT_EQ(std::min(edge.vertices[0], edge.vertices[1]), 0u);
  EXPECT_EQ(std::max(edge.vertices[0], edge.vertices[1]), 1u);
  const Location2 inside = dt.locate(0.5, 0.25);
  EXPECT_EQ(orient2d(&dt.points()[2 * inside.vertices[0]], &dt.points()[2 * inside.vertices[1]],
                     &dt.points()[2 * inside.vertices[2]]),
            1);
  EXPECT_EQ(dt.locate(0.5, 0.25).kind, LocationKind::in_triangle);
  const Location2 out = dt.locate(1, -1);
  EXPECT_EQ(out.kind, LocationKind::outside_hull);
  EXPECT_EQ(out.vertices[0], 0u);  // hull edge 0 -> 1, counter-clockwise
  EXPECT_EQ(out.vertices[1], 1u);
  EXPECT_EQ(Delaunay2(std::vector<double>{}).locate(0, 0).kind, LocationKind::none);
}

TEST(Delaunay2Queries, NearestAgreesWithBruteForce) {
  for (const auto& set : standard_point_sets_2d(500, 23)) {
    const Delaunay2 dt(set.xy);
    Random rng(2);
    const std::span<const double> pts = dt.points();
    for (int q = 0; q < 60; ++q) {
      // Queries at random points of the data's box and exactly at data points.
      const std::size_t j = rng.next() % dt.input_size();
      const std::size_t i = rng.next() % dt.input_size();
      const double x = q % 2 ? pts[2 * i] : 0.5 * (pts[2 * i] + pts[2 * j]);
      const double y = q % 2 ? pts[2 * i + 1] : 0.5 * (pts[2 * i + 1] + pts[2 * j + 1]);
      const double p[2] = {x, y};
      std::vector<std::uint32_t> all;
      for (std::uint32_t v = 0; v < dt.input_size(); ++v)
        if (dt.vertex_of_input()[v] == v) all.push_back(v);
      std::sort(all.begin(), all.end(), [&](std::uint32_t a, std::uint32_t b) {
        const int s = compare_distance2d(p, &pts[2 * a], &pts[2 * b]);
        return s < 0 || (s == 0 && a < b);
      });
      ASSERT_EQ(dt.nearest_vertex(x, y), all.front()) << set.name << " query " << q;
      const std::size_t k = std::min<std::size_t>(12, all.size());
      all.resize(k);
      ASSERT_EQ(dt.nearest_vertices(x, y, k), all) << set.name << " query " << q;
    }
  }
}

}  // namespace
}  // namespace tessera::test
