// Tds2: the half-edge handles and the traversal, on the triangles of Delaunay2 and Cdt2,
// after a build and after every kind of change (insert, remove, move). Each traversal is
// checked against a brute-force reading of the finite triangles.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <utility>

#include "point_sets.hpp"
#include "random.hpp"
#include "tessera/cdt2.hpp"
#include "tessera/delaunay2.hpp"
#include "tessera/tds2.hpp"

namespace tessera::test {
namespace {

// The handles agree with the arrays: twins are mutual, run the other way, and a triangle's
// three half-edges form a cycle.
void check_handles(const Tds2& tds) {
  for (std::uint32_t t = 0; t < tds.slot_count(); ++t) {
    if (tds.is_free(t)) continue;
    for (std::uint32_t i = 0; i < 3; ++i) {
      const HalfEdge h(t, i);
      ASSERT_EQ(h.cell(), t);
      ASSERT_EQ(h.index(), i);
      ASSERT_EQ(h.next().next().next(), h);
      ASSERT_EQ(h.next().prev(), h);
      ASSERT_EQ(tds.origin(h.next()), tds.destination(h));
      const HalfEdge g = tds.twin(h);
      ASSERT_TRUE(g.valid());
      ASSERT_FALSE(tds.is_free(g.cell()));
      ASSERT_EQ(tds.twin(g), h);
      ASSERT_EQ(tds.origin(g), tds.destination(h));
      ASSERT_EQ(tds.destination(g), tds.origin(h));
      ASSERT_EQ(tds.neighbor(t, i), g.cell());
    }
  }
}

// Around every vertex: the edges from it are exactly its edges among the triangles (to the
// infinite vertex iff it is on the hull), counter-clockwise, each in a triangle of its star.
template <class Triangulation>
void check_traversal(const Triangulation& tr, std::size_t point_count) {
  const Tds2& tds = tr.tds();
  check_handles(tds);
  std::vector<std::set<std::uint32_t>> expected(point_count);
  std::vector<std::size_t> star_size(point_count, 0);
  for (std::uint32_t t = 0; t < tds.slot_count(); ++t) {
    if (tds.is_free(t)) continue;
    for (std::uint32_t i = 0; i < 3; ++i) {
      const std::uint32_t v = tds.vertex(t, i);
      if (v == kInfinite) continue;
      expected[v].insert(tds.vertex(t, next3(i)));
      expected[v].insert(tds.vertex(t, prev3(i)));
      ++star_size[v];
    }
  }
  for (std::uint32_t v = 0; v < point_count; ++v) {
    const std::uint32_t start = tr.cell_of(v);
    if (tr.vertex_of_input()[v] != v) {
      EXPECT_EQ(start, kNone) << v;
      EXPECT_TRUE(expected[v].empty()) << v;
      continue;
    }
    ASSERT_NE(start, kNone) << v;
    ASSERT_GE(tds.index_of(start, v), 0) << v;
    std::set<std::uint32_t> seen;
    std::size_t count = 0;
    tds.for_each_edge_from(v, start, [&](HalfEdge h) {
      EXPECT_EQ(tds.origin(h), v);
      EXPECT_TRUE(seen.insert(tds.destination(h)).second) << "edge listed twice";
      // Counter-clockwise: the next edge from v is the third side of h's triangle.
      EXPECT_EQ(tds.destination(tds.rotate_ccw(h)), tds.destination(h.next()));
      ++count;
    });
    EXPECT_EQ(seen, expected[v]) << v;
    EXPECT_EQ(count, star_size[v]) << v;
  }
  // Finite triangles and their neighbours, in the same order as the engine's own lists.
  std::vector<std::uint32_t> finite;
  tds.for_each_finite_triangle([&](std::uint32_t t) { finite.insert(finite.end(), tds.vertices(t), tds.vertices(t) + 3); });
  EXPECT_EQ(finite, tds.finite_triangles());
  EXPECT_EQ(tds.finite_triangle_count(), finite.size() / 3);
  const auto neighbors = tds.finite_neighbors();
  ASSERT_EQ(neighbors.size(), finite.size());
  for (std::size_t k = 0; k < neighbors.size(); ++k) {
    if (neighbors[k] == kNone) continue;
    // Across edge i the neighbour holds the edge's two vertices.
    const std::uint32_t a = finite[k - k % 3 + (k % 3 + 1) % 3], b = finite[k - k % 3 + (k % 3 + 2) % 3];
    const std::uint32_t* n = &finite[3 * std::size_t{neighbors[k]}];
    EXPECT_TRUE(std::count(n, n + 3, a) == 1 && std::count(n, n + 3, b) == 1);
  }
  // The hull edges chain into one counter-clockwise cycle.
  std::vector<std::pair<std::uint32_t, std::uint32_t>> hull;
  tds.for_each_hull_edge([&](HalfEdge h) {
    EXPECT_TRUE(tds.is_finite(h.cell()));
    EXPECT_TRUE(tds.is_infinite(tds.twin(h).cell()));
    hull.push_back({tds.origin(h), tds.destination(h)});
  });
  std::set<std::uint32_t> origins, destinations;
  for (const auto& [a, b] : hull) {
    origins.insert(a);
    destinations.insert(b);
  }
  EXPECT_EQ(origins.size(), hull.size());
  EXPECT_EQ(origins, destinations);
}

TEST(Tds2, HandlesAndTraversalOfEveryPointSet) {
  for (const auto& set : standard_point_sets_2d(300, 11)) {
    SCOPED_TRACE(set.name);
    const Delaunay2 dt(set.xy);
    if (dt.dimension() < 2) {
      EXPECT_EQ(dt.cell_of(0), kNone);
      continue;
    }
    check_traversal(dt, dt.input_size());
    EXPECT_EQ(dt.tds().finite_triangles(), dt.triangles());
    EXPECT_EQ(dt.tds().finite_neighbors(), dt.neighbors());
  }
}

TEST(Tds2, TraversalAfterInsertRemoveMove) {
  Random rng(5);
  for (const auto& set : standard_point_sets_2d(200, 3)) {
    SCOPED_TRACE(set.name);
    Delaunay2 dt(set.xy);
    if (dt.dimension() < 2) continue;
    for (int step = 0; step < 30; ++step) {
      auto any = [&] { return static_cast<std::uint32_t>(rng.integer(0, static_cast<int>(dt.input_size()) - 1)); };
      const std::uint32_t id = any(), a = any(), b = any();
      // Midpoints of two inputs stay within the data's range (1e-200 and 1e200 sets too).
      const auto p = dt.points();
      const double x = (p[2 * a] + p[2 * b]) / 2, y = (p[2 * a + 1] + p[2 * b + 1]) / 2;
      switch (step % 3) {
        case 0:
          dt.insert(x, y);
          break;
        case 1:
          if (!dt.removed(id)) dt.remove(id);
          break;
        default:
          if (!dt.removed(id)) dt.move(id, x, y);
      }
      if (dt.dimension() < 2) break;
      check_traversal(dt, dt.input_size());
      if (HasFatalFailure()) return;
    }
  }
}

TEST(Tds2, CdtTraversalAndConstrainedEdges) {
  // A square with a crossing pair of diagonals and a duplicate point.
  const std::vector<double> xy = {0, 0, 4, 0, 4, 4, 0, 4, 1, 2, 3, 2, 0, 0};
  const std::vector<std::uint32_t> segments = {0, 2, 1, 3, 4, 5};
  Cdt2 cdt(xy, segments);
  cdt.insert(2.5, 0.5);
  cdt.insert(1, 3.5);
  check_traversal(cdt, cdt.point_count());
  // Every constrained edge is found among the edges around its endpoint.
  const auto edges = cdt.constrained_edges();
  ASSERT_FALSE(edges.empty());
  for (std::size_t k = 0; k < edges.size(); k += 2) {
    bool found = false;
    cdt.tds().for_each_edge_from(edges[k], cdt.cell_of(edges[k]), [&](HalfEdge h) {
      if (cdt.tds().destination(h) == edges[k + 1]) {
        found = true;
        EXPECT_NE(cdt.raw_constraints()[h.slot()], kNone);
      }
    });
    EXPECT_TRUE(found) << edges[k] << "-" << edges[k + 1];
  }
}

}  // namespace
}  // namespace tessera::test
