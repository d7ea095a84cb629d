// Delaunay2 on generated inputs, every result checked by the library's exact validator.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>

#include "point_sets.hpp"
#include "tessera/arrays.hpp"
#include "tessera/delaunay2.hpp"
#include "tessera/error.hpp"
#include "triangle_sets.hpp"

namespace tessera::test {
namespace {

void expect_valid(const Delaunay2& dt, const std::string& what) {
  const Validation v = validate(dt);
  EXPECT_TRUE(v.ok()) << what << ": " << (v.problems.empty() ? "" : v.problems.front())
                      << (v.problems.size() > 1 ? " (and more)" : "");
}

TEST(Delaunay2, TinyInputs) {
  const Delaunay2 empty(std::vector<double>{});
  EXPECT_EQ(empty.dimension(), -1);
  EXPECT_TRUE(validate(empty).ok());
  const Delaunay2 one(std::vector<double>{1, 2});
  EXPECT_EQ(one.dimension(), 0);
  EXPECT_EQ(one.hull(), std::vector<std::uint32_t>{0});
  const Delaunay2 two(std::vector<double>{1, 2, 3, 4});
  EXPECT_EQ(two.dimension(), 1);
  EXPECT_EQ(two.hull().size(), 2u);
  const Delaunay2 same(std::vector<double>{1, 2, 1, 2, 1, 2});
  EXPECT_EQ(same.dimension(), 0);
  EXPECT_EQ(same.vertex_count(), 1u);
  EXPECT_EQ(same.vertex_of_input()[2], 0u);
  const Delaunay2 three(std::vector<double>{0, 0, 1, 0, 0, 1});
  EXPECT_EQ(three.dimension(), 2);
  EXPECT_EQ(three.triangle_count(), 1u);
  expect_valid(three, "three");
}

TEST(Delaunay2, CollinearGivesOrderedChain) {
  std::vector<double> xy;
  for (int i : {5, 1, 9, 3, 3, 7, 0}) {
    xy.push_back(i * 0.5);
    xy.push_back(1.0 - i * 0.25);
  }
  const Delaunay2 dt(xy);
  EXPECT_EQ(dt.dimension(), 1);
  EXPECT_EQ(dt.triangle_count(), 0u);
  EXPECT_EQ(dt.hull(), (std::vector<std::uint32_t>{6, 1, 3, 0, 5, 2}));
  EXPECT_EQ(dt.vertex_of_input()[4], 3u);
  expect_valid(dt, "collinear");
}

TEST(Delaunay2, GeneratorsGiveValidTriangulations) {
  for (const auto& set : standard_point_sets_2d(2000, 7)) {
    const Delaunay2 dt(set.xy);
    expect_valid(dt, set.name);
    EXPECT_EQ(dt.dimension(), set.collinear ? 1 : 2) << set.name;
  }
}

TEST(Delaunay2, UniqueWhateverTheInsertionOrder) {
  for (const auto& set : standard_point_sets_2d(1500, 8)) {
    const Delaunay2 a(set.xy, {.seed = 1});
    const Delaunay2 b(set.xy, {.seed = 99});
    EXPECT_EQ(canonical(a), canonical(b)) << set.name;
  }
}

// The perturbation is lexicographic, so the triangulation depends on the point set only:
// relabelling the input (a permutation) and adding duplicates change no triangle.
TEST(Delaunay2, UniqueWhateverTheLabelsAndDuplicates) {
  for (const auto& set : standard_point_sets_2d(1200, 9)) {
    const std::size_t n = set.xy.size() / 2;
    const Delaunay2 reference(set.xy);
    Random rng(n);
    std::vector<std::uint32_t> perm(n);  // new position -> original index
    for (std::uint32_t i = 0; i < n; ++i) perm[i] = i;
    for (std::size_t i = n; i > 1; --i) std::swap(perm[i - 1], perm[rng.next() % i]);
    std::vector<double> shuffled;
    for (const std::uint32_t i : perm) {
      shuffled.push_back(set.xy[2 * i]);
      shuffled.push_back(set.xy[2 * i + 1]);
    }
    // A copy of every tenth point at the end: duplicates merge, triangles stay.
    for (std::size_t i = 0; i < n; i += 10) {
      shuffled.push_back(set.xy[2 * perm[i]]);
      shuffled.push_back(set.xy[2 * perm[i] + 1]);
    }
    const Delaunay2 relabelled(shuffled);
    ASSERT_TRUE(validate(relabelled).ok()) << set.name;
    // Back to the reference's labels: the representative of each original point.
    auto t = relabelled.triangles();
    for (auto& v : t) v = reference.vertex_of_input()[perm[v]];
    auto expected = reference.triangles();
    EXPECT_EQ(canonical(t), canonical(expected)) << set.name;
  }
}

TEST(Delaunay2, DuplicatesMergeOntoFirstOccurrence) {
  Random rng(4);
  std::vector<double> xy;
  for (int i = 0; i < 500; ++i) {
    xy.push_back(rng.uniform());
    xy.push_back(rng.uniform());
  }
  const std::size_t distinct = xy.size() / 2;
  // Every point again, in another order, then the first 100 a third time.
  for (std::size_t i = distinct; i-- > 0;) {
    xy.push_back(xy[2 * i]);
    xy.push_back(xy[2 * i + 1]);
  }
  for (std::size_t i = 0; i < 100; ++i) {
    xy.push_back(xy[2 * i]);
    xy.push_back(xy[2 * i + 1]);
  }
  const Delaunay2 dt(xy);
  expect_valid(dt, "duplicates");
  EXPECT_EQ(dt.vertex_count(), distinct);
  for (std::size_t i = 0; i < distinct; ++i) {
    EXPECT_EQ(dt.vertex_of_input()[i], i);
    EXPECT_EQ(dt.vertex_of_input()[2 * distinct - 1 - i], i);
  }
}

// The parallel build (rounds of at least 4096 points; 20,000 points make two) gives the
// sequential one's triangles, with more threads than cores, on every standard point set:
// grids, cocircular lattices, duplicates (which the workers leave for later), 1e+-200.
TEST(Delaunay2, ParallelBuildIsTheSequentialOne) {
  for (const auto& set : standard_point_sets_2d(20000, 31)) {
    const Delaunay2 one(set.xy, {.seed = 0, .threads = 1});
    const Delaunay2 many(set.xy, {.seed = 0, .threads = 3});
    EXPECT_EQ(one.parallel_insertions(), 0u) << set.name;
    if (set.name == "uniform" || set.name == "integer_grid" || set.name == "gaussian_clusters") {
      EXPECT_GT(many.parallel_insertions(), set.xy.size() / 2 * 50 / 100) << set.name;
    }
    expect_valid(many, set.name);
    EXPECT_EQ(many.vertex_count(), one.vertex_count()) << set.name;
    EXPECT_TRUE(std::equal(many.vertex_of_input().begin(), many.vertex_of_input().end(),
                           one.vertex_of_input().begin(), one.vertex_of_input().end()))
        << set.name;
    EXPECT_EQ(canonical(many), canonical(one)) << set.name;
  }
}

TEST(Delaunay2, HullAndNeighbours) {
  // A square with its center: 4 triangles, hull = the square counter-clockwise.
  const Delaunay2 dt(std::vector<double>{0, 0, 2, 0, 2, 2, 0, 2, 1, 1});
  expect_valid(dt, "square");
  EXPECT_EQ(dt.triangle_count(), 4u);
  auto hull = dt.hull();
  std::rotate(hull.begin(), std::min_element(hull.begin(), hull.end()), hull.end());
  EXPECT_EQ(hull, (std::vector<std::uint32_t>{0, 1, 2, 3}));
  const auto nb = dt.neighbors();
  EXPECT_EQ(std::count(nb.begin(), nb.end(), kNone), 4);
  const auto vt = vertex_to_simplex(finite_simplices(dt), dt.input_size());
  const auto tri = dt.triangles();
  for (std::uint32_t v = 0; v < 5; ++v) {
    ASSERT_NE(vt[v], kNone);
    EXPECT_TRUE(tri[3 * vt[v]] == v || tri[3 * vt[v] + 1] == v || tri[3 * vt[v] + 2] == v);
  }
}

// Taking the vector over (no copy) gives the same triangulation, and the points come back
// in input order, bit for bit, after the build rearranged and scaled them in place.
TEST(Delaunay2, MovedInVectorGivesTheSame) {
  for (const auto& set : standard_point_sets_2d(1000, 12)) {
    const Delaunay2 copied(set.xy);
    std::vector<double> xy = set.xy;
    const Delaunay2 moved(std::move(xy));
    expect_valid(moved, set.name);
    EXPECT_EQ(canonical(moved), canonical(copied)) << set.name;
    EXPECT_TRUE(std::equal(moved.points().begin(), moved.points().end(), set.xy.begin(),
                           set.xy.end())) << set.name;
    EXPECT_TRUE(std::equal(moved.vertex_of_input().begin(), moved.vertex_of_input().end(),
                           copied.vertex_of_input().begin(), copied.vertex_of_input().end()))
        << set.name;
  }
  // Rejected input is not taken.
  std::vector<double> bad{0, 0, 1, NAN};
  EXPECT_THROW(Delaunay2(std::move(bad)), InputError);
  EXPECT_EQ(bad.size(), 4u);
}

TEST(Delaunay2, RejectsBadInput) {
  EXPECT_THROW(Delaunay2(std::vector<double>{1, 2, 3}), InputError);
  EXPECT_THROW(Delaunay2(std::vector<double>{1, 2, 3, NAN}), InputError);
  EXPECT_THROW(Delaunay2(std::vector<double>{0, 1}, std::vector<double>{1}), InputError);
}

}  // namespace
}  // namespace tessera::test
