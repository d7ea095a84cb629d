// Removal and moving in Delaunay3: after every change the triangulation is validated
// exactly and compared with a fresh build of the same live points (the triangulation is
// unique, so the two must be identical).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <numeric>

#include "point_sets3.hpp"
#include "tessera/delaunay3.hpp"
#include "tessera/error.hpp"
#include "tessera/predicates.hpp"
#include "tessera/proximity.hpp"
#include "tessera/voronoi3.hpp"

namespace tessera::test {
namespace {

// What a triangulation is, in ids, whatever its dimension: tetrahedra, the triangles of the
// plane (vertex sets: the two builds may project onto different planes), or the chain.
struct Shape {
  int dimension;
  std::vector<Tetrahedron> tetrahedra;
  std::vector<std::array<std::uint32_t, 3>> triangles;
  std::vector<std::uint32_t> chain;
  bool operator==(const Shape&) const = default;
};

Shape shape_of(const Delaunay3& dt, const std::vector<std::uint32_t>& id) {
  auto map = [&](std::vector<std::uint32_t> v) {
    for (auto& u : v) u = id[u];
    return v;
  };
  Shape s{dt.dimension(), canonical_tetrahedra(map(dt.tetrahedra())), {}, {}};
  const auto t = map(dt.triangles());
  for (std::size_t i = 0; i < t.size(); i += 3) {
    std::array<std::uint32_t, 3> a = {t[i], t[i + 1], t[i + 2]};
    std::sort(a.begin(), a.end());
    s.triangles.push_back(a);
  }
  std::sort(s.triangles.begin(), s.triangles.end());
  s.chain = map(std::vector<std::uint32_t>(dt.chain().begin(), dt.chain().end()));
  // A chain read either way is the same line.
  if (s.chain.size() > 1 && s.chain.front() > s.chain.back()) std::reverse(s.chain.begin(), s.chain.end());
  return s;
}

Shape fresh_shape(const Delaunay3& dt) {
  std::vector<std::uint32_t> ids;
  std::vector<double> xyz;
  for (std::uint32_t i = 0; i < dt.input_size(); ++i)
    if (!dt.removed(i)) {
      ids.push_back(i);
      xyz.insert(xyz.end(), dt.point(i), dt.point(i) + 3);
    }
  return shape_of(Delaunay3(xyz), ids);
}

void expect_consistent(const Delaunay3& dt, const std::string& what) {
  const Validation v = validate(dt);
  ASSERT_TRUE(v.ok()) << what << ": " << v.problems.front();
  std::vector<std::uint32_t> identity(dt.input_size());
  std::iota(identity.begin(), identity.end(), 0u);
  ASSERT_TRUE(shape_of(dt, identity) == fresh_shape(dt)) << what << ": not the fresh build's triangulation";
}

std::vector<std::uint32_t> shuffled_ids(std::size_t n, std::uint64_t seed) {
  std::vector<std::uint32_t> ids(n);
  std::iota(ids.begin(), ids.end(), 0u);
  Random rng(seed);
  for (std::size_t i = n; i > 1; --i) std::swap(ids[i - 1], ids[rng.next() % i]);
  return ids;
}

TEST(Delaunay3Dynamic, RemovalGivesTheTriangulationOfTheRest) {
  for (const PointSet3& set : standard_point_sets_3d(250, 41)) {
    Delaunay3 dt(set.xyz);
    const auto order = shuffled_ids(dt.input_size(), 7);
    std::size_t step = 0;
    for (const std::uint32_t id : order) {
      if (dt.removed(id)) continue;  // went with the vertex it was merged onto
      dt.remove(id);
      EXPECT_TRUE(dt.removed(id));
      if (++step % 25 == 0 || dt.vertex_count() < 12) {
        ASSERT_NO_FATAL_FAILURE(expect_consistent(dt, set.name + " after " + std::to_string(step) + " removals"));
      }
    }
    EXPECT_EQ(dt.vertex_count(), 0u) << set.name;
    EXPECT_EQ(dt.dimension(), -1) << set.name;
  }
}

TEST(Delaunay3Dynamic, EveryRemovalOnDegenerateGrids) {
  // Cospherical and coplanar everywhere: flat links at corners and faces, cospherical holes.
  for (const int side : {3, 5}) {
    std::vector<double> xyz;
    for (int i = 0; i < side; ++i)
      for (int j = 0; j < side; ++j)
        for (int k = 0; k < side; ++k) xyz.insert(xyz.end(), {double(i), double(j), double(k)});
    Delaunay3 dt(xyz);
    for (const std::uint32_t id : shuffled_ids(dt.input_size(), side)) {
      dt.remove(id);
      ASSERT_NO_FATAL_FAILURE(expect_consistent(dt, "grid " + std::to_string(side) + " without " + std::to_string(id)));
    }
  }
}

TEST(Delaunay3Dynamic, CornersAndCenterOfACube) {
  // The corners' links are flat once their neighbours are gone; the center's hole is
  // bounded by eight cospherical points.
  std::vector<double> xyz = {0.5, 0.5, 0.5};
  for (int c = 0; c < 8; ++c) xyz.insert(xyz.end(), {double(c & 1), double(c >> 1 & 1), double(c >> 2 & 1)});
  Delaunay3 dt(xyz);
  dt.remove(0);
  expect_consistent(dt, "center removed");
  EXPECT_TRUE(dt.tetrahedron_count() == 5 || dt.tetrahedron_count() == 6);  // a cube's
  dt.remove(8);
  expect_consistent(dt, "a corner removed");
  for (std::uint32_t id = 1; id < 8; ++id) {
    dt.remove(id);
    expect_consistent(dt, "corner " + std::to_string(id) + " removed");
  }
}

TEST(Delaunay3Dynamic, RemovingADuplicateRemovesItsVertex) {
  std::vector<double> xyz = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 1, 1, 0, 0, 0.2, 0.3, 0.1};
  Delaunay3 dt(xyz);  // input 5 is a duplicate of 1
  ASSERT_EQ(dt.vertex_of_input()[5], 1u);
  dt.remove(5);
  EXPECT_TRUE(dt.removed(1));
  EXPECT_TRUE(dt.removed(5));
  expect_consistent(dt, "duplicate removed");
  EXPECT_THROW(dt.remove(1), InputError);
  EXPECT_THROW(dt.remove(99), InputError);
}

TEST(Delaunay3Dynamic, PlanarAndCollinearRemovals) {
  for (const PointSet3& set : standard_point_sets_3d(120, 5)) {
    if (set.dimension == 3) continue;
    Delaunay3 dt(set.xyz);
    std::size_t step = 0;
    for (const std::uint32_t id : shuffled_ids(dt.input_size(), 3)) {
      if (dt.removed(id)) continue;
      dt.remove(id);
      if (++step % 10 == 0) {
        ASSERT_NO_FATAL_FAILURE(expect_consistent(dt, set.name));
      }
    }
  }
}

TEST(Delaunay3Dynamic, RemoveThenInsertAndQuery) {
  Random rng(9);
  std::vector<double> xyz;
  for (int i = 0; i < 3000; ++i) xyz.push_back(rng.uniform());
  Delaunay3 dt(xyz);
  for (std::uint32_t id = 0; id < 1000; id += 2) dt.remove(id);
  expect_consistent(dt, "half of the first thousand removed");
  for (int q = 0; q < 200; ++q) {
    const double p[3] = {rng.uniform(), rng.uniform(), rng.uniform()};
    const std::uint32_t v = dt.nearest_vertex(p[0], p[1], p[2]);
    ASSERT_FALSE(dt.removed(v));
    for (std::uint32_t u = 0; u < dt.input_size(); ++u) {
      if (dt.removed(u)) continue;
      ASSERT_LE(compare_distance3d(p, dt.point(v), dt.point(u)), 0);
    }
    const Location3 at = dt.locate(p[0], p[1], p[2]);
    ASSERT_TRUE(at.kind == LocationKind::in_cell || at.kind == LocationKind::outside_hull);
    for (const std::uint32_t u : at.vertices) {
      if (u == kNone) continue;
      ASSERT_FALSE(dt.removed(u));
    }
  }
  // Removed coordinates come back as new points.
  const std::uint32_t id = dt.insert(xyz[0], xyz[1], xyz[2]);
  EXPECT_EQ(id, 1000u);
  expect_consistent(dt, "a removed point inserted again");
}

TEST(Delaunay3Dynamic, MoveKeepsTheIdAndTheTriangulation) {
  Random rng(13);
  std::vector<double> xyz;
  for (int i = 0; i < 600; ++i) xyz.push_back(double(rng.integer(0, 6)));  // duplicates, cospherical
  Delaunay3 dt(xyz);
  for (int step = 0; step < 120; ++step) {
    const auto id = static_cast<std::uint32_t>(rng.integer(0, 199));
    if (dt.removed(id)) continue;
    dt.move(id, rng.integer(0, 6), rng.integer(0, 6), rng.integer(0, 6));
    ASSERT_FALSE(dt.removed(id));
    if (step % 10 == 0) {
      ASSERT_NO_FATAL_FAILURE(expect_consistent(dt, "move " + std::to_string(step)));
    }
  }
  expect_consistent(dt, "after the moves");
  EXPECT_THROW(dt.move(1000, 0, 0, 0), InputError);
  EXPECT_THROW(dt.move(0, 0, 0, std::nan("")), InputError);
}

TEST(Delaunay3Dynamic, MoveChangesTheDimension) {
  Delaunay3 dt(std::vector<double>{0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0});
  ASSERT_EQ(dt.dimension(), 2);
  dt.move(3, 0.3, 0.3, 2);
  EXPECT_EQ(dt.dimension(), 3);
  expect_consistent(dt, "lifted off the plane");
  dt.move(3, 2, 0, 0);
  EXPECT_EQ(dt.dimension(), 2);
  expect_consistent(dt, "back on the plane");
  dt.move(2, 3, 0, 0);
  EXPECT_EQ(dt.dimension(), 1);
  expect_consistent(dt, "onto the line");
  dt.move(0, 1, 0, 0);  // onto point 1: 0 becomes the vertex of both
  EXPECT_EQ(dt.vertex_of_input()[1], 0u);
  expect_consistent(dt, "merged onto a larger id");
}

TEST(Delaunay3Dynamic, VoronoiCellsAndGraphsAfterRemovals) {
  Random rng(21);
  std::vector<double> xyz;
  for (int i = 0; i < 1500; ++i) xyz.push_back(rng.uniform());
  Delaunay3 dt(xyz);
  for (std::uint32_t id = 0; id < 500; id += 3) dt.remove(id);
  const Voronoi3 cells(dt, ClipRegion3{});
  double total = 0.0;
  for (std::uint32_t i = 0; i < dt.input_size(); ++i) {
    if (dt.removed(i)) {
      EXPECT_EQ(cells.volume(i), 0.0);
      EXPECT_TRUE(cells.neighbors(i).empty());
      EXPECT_TRUE(cells.cell(i).vertices.empty());
      continue;
    }
    total += cells.volume(i);
    for (const std::int32_t u : cells.neighbors(i)) {
      EXPECT_TRUE(u < 0 || !dt.removed(static_cast<std::uint32_t>(u)));
    }
  }
  EXPECT_NEAR(total, 1.0, 1e-12);
  // The nearest-neighbour graph: live points only, each nearest by brute force.
  const auto nearest = nearest_neighbors(dt);
  for (std::uint32_t i = 0; i < dt.input_size(); i += 7) {
    if (dt.removed(i)) continue;
    const std::uint32_t j = nearest[i];
    ASSERT_FALSE(dt.removed(j));
    for (std::uint32_t u = 0; u < dt.input_size(); ++u) {
      if (u == i || dt.removed(u)) continue;
      ASSERT_LE(compare_distance3d(dt.point(i), dt.point(j), dt.point(u)), 0);
    }
  }
}

}  // namespace
}  // namespace tessera::test
