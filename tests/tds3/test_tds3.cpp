// Tds3: the facet handles and the walks around vertices, on the cells of Delaunay3 (in
// space and on a plane), after a build and after insert, remove and move. Each traversal is
// checked against a brute-force reading of the cells.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <set>

#include "../delaunay3/point_sets3.hpp"
#include "random.hpp"
#include "tessera/delaunay3.hpp"
#include "tessera/tds3.hpp"

namespace tessera::test {
namespace {

std::array<std::uint32_t, 3> sorted_facet(const Tds3& tds, Facet f) {
  std::array<std::uint32_t, 3> a = {tds.facet_vertex(f, 0), tds.facet_vertex(f, 1), tds.facet_vertex(f, 2)};
  std::sort(a.begin(), a.end());
  return a;
}

// Mirrors are mutual, hold the same triangle, and list it the other way round (each is
// counter-clockwise seen from outside its own cell).
void check_handles(const Tds3& tds) {
  for (std::uint32_t t = 0; t < tds.slot_count(); ++t) {
    if (tds.is_free(t)) continue;
    for (std::uint32_t i = 0; i < 4; ++i) {
      const Facet f(t, i);
      ASSERT_EQ(f.cell(), t);
      ASSERT_EQ(f.index(), i);
      ASSERT_EQ(f.next().next().next().next(), f);
      const Facet g = tds.mirror(f);
      ASSERT_TRUE(g.valid());
      ASSERT_FALSE(tds.is_free(g.cell()));
      ASSERT_EQ(tds.mirror(g), f);
      ASSERT_EQ(tds.neighbor(t, i), g.cell());
      ASSERT_EQ(sorted_facet(tds, f), sorted_facet(tds, g));
      // Reversed orientation: g's vertex after f's first one is f's last one.
      const std::uint32_t a = tds.facet_vertex(f, 0);
      int k = 0;
      while (tds.facet_vertex(g, k) != a) ++k;
      ASSERT_EQ(tds.facet_vertex(g, (k + 1) % 3), tds.facet_vertex(f, 2));
    }
  }
}

void check_traversal(const Delaunay3& dt) {
  const Tds3& tds = dt.tds();
  check_handles(tds);
  const std::size_t n = dt.input_size();
  std::vector<std::set<std::uint32_t>> star(n), around(n);
  for (std::uint32_t t = 0; t < tds.slot_count(); ++t) {
    if (tds.is_free(t)) continue;
    const std::uint32_t* c = tds.vertices(t);
    for (int i = 0; i < 4; ++i) {
      if (c[i] >= kApex) continue;
      star[c[i]].insert(t);
      for (int j = 0; j < 4; ++j)
        if (j != i && c[j] < kApex) around[c[i]].insert(c[j]);
    }
  }
  const auto first = tds.cell_per_vertex(n);
  IdSet seen, seen_vertices;
  std::vector<std::uint32_t> queue;
  for (std::uint32_t v = 0; v < n; ++v) {
    const std::uint32_t start = dt.cell_of(v);
    if (dt.vertex_of_input()[v] != v) {
      EXPECT_EQ(start, kNone) << v;
      EXPECT_TRUE(star[v].empty()) << v;
      continue;
    }
    ASSERT_NE(start, kNone) << v;
    ASSERT_GE(tds.index_of(start, v), 0) << v;
    ASSERT_NE(first[v], kNone) << v;
    ASSERT_GE(tds.index_of(first[v], v), 0) << v;
    std::set<std::uint32_t> cells;
    tds.for_each_cell_around(v, start, seen, queue, [&](std::uint32_t t) { EXPECT_TRUE(cells.insert(t).second); });
    EXPECT_EQ(cells, star[v]) << v;
    std::vector<std::uint32_t> listed;
    tds.star(v, first[v], seen, listed);
    EXPECT_EQ(std::set<std::uint32_t>(listed.begin(), listed.end()), star[v]) << v;
    std::set<std::uint32_t> vertices;
    tds.for_each_vertex_around(v, start, seen, queue, seen_vertices, [&](std::uint32_t u, std::uint32_t t) {
      EXPECT_TRUE(vertices.insert(u).second);
      EXPECT_GE(tds.index_of(t, u), 0);
      EXPECT_GE(tds.index_of(t, v), 0);
    });
    EXPECT_EQ(vertices, around[v]) << v;
  }
  // Around every edge of the finite cells (dimension 3): the ring is every cell having both
  // ends, each once, consecutive ones sharing a facet that holds the edge.
  if (dt.dimension() == 3) {
    tds.for_each_finite_cell([&](std::uint32_t t0) {
      const std::uint32_t* c = tds.vertices(t0);
      for (int i = 0; i < 4; ++i)
        for (int j = i + 1; j < 4; ++j) {
          const std::uint32_t a = c[i], b = c[j];
          std::vector<std::uint32_t> ring;
          tds.for_each_cell_around_edge(a, b, t0, [&](std::uint32_t t) { ring.push_back(t); });
          std::set<std::uint32_t> expected;
          for (const std::uint32_t t : star[a])
            if (tds.index_of(t, b) >= 0) expected.insert(t);
          ASSERT_EQ(std::set<std::uint32_t>(ring.begin(), ring.end()), expected);
          ASSERT_EQ(ring.size(), expected.size());
          ASSERT_EQ(ring.front(), t0);
          for (std::size_t k = 0; k < ring.size(); ++k) {
            const std::uint32_t s = ring[k], u = ring[(k + 1) % ring.size()];
            bool adjacent = false;
            for (std::uint32_t f = 0; f < 4; ++f)
              adjacent |= tds.neighbor(s, f) == u && tds.vertex(s, f) != a && tds.vertex(s, f) != b;
            ASSERT_TRUE(adjacent) << "ring step " << k;
          }
        }
    });
  }
  // A walk that stops early visits a prefix.
  for (std::uint32_t v = 0; v < n; ++v) {
    if (dt.vertex_of_input()[v] != v) continue;
    int visits = 0;
    tds.for_each_cell_around(v, dt.cell_of(v), seen, queue, [&](std::uint32_t) { return ++visits < 2; });
    EXPECT_EQ(visits, std::min<int>(2, static_cast<int>(star[v].size())));
    break;
  }
  if (dt.dimension() == 3) {
    EXPECT_EQ(tds.finite_cells(), dt.tetrahedra());
    EXPECT_EQ(tds.finite_neighbors(), dt.neighbors());
    EXPECT_EQ(tds.hull_triangles(), dt.hull());
    EXPECT_EQ(tds.finite_cell_count(), dt.tetrahedron_count());
    std::size_t infinite = 0, facets = 0;
    for (std::uint32_t t = 0; t < tds.slot_count(); ++t) infinite += !tds.is_free(t) && tds.is_infinite(t);
    tds.for_each_hull_facet([&](Facet f) {
      EXPECT_TRUE(tds.is_finite(f.cell()));
      EXPECT_TRUE(tds.is_infinite(tds.mirror(f).cell()));
      ++facets;
    });
    EXPECT_EQ(facets, infinite);
  }
}

TEST(Tds3, HandlesAndTraversalOfEveryPointSet) {
  for (const auto& set : standard_point_sets_3d(250, 17)) {
    SCOPED_TRACE(set.name);
    const Delaunay3 dt(set.xyz, {.threads = 1});
    if (dt.dimension() < 2) {
      EXPECT_EQ(dt.cell_of(0), kNone);
      continue;
    }
    check_traversal(dt);
    if (HasFatalFailure()) return;
  }
}

TEST(Tds3, TraversalAfterInsertRemoveMove) {
  Random rng(9);
  for (const auto& set : standard_point_sets_3d(150, 4)) {
    SCOPED_TRACE(set.name);
    Delaunay3 dt(set.xyz, {.threads = 1});
    if (dt.dimension() < 2) continue;
    for (int step = 0; step < 24; ++step) {
      auto any = [&] { return static_cast<std::uint32_t>(rng.integer(0, static_cast<int>(dt.input_size()) - 1)); };
      const std::uint32_t id = any(), a = any(), b = any();
      // Midpoints of two inputs stay within the data's range (and on their plane or line).
      const auto p = dt.points();
      double q[3];
      for (int k = 0; k < 3; ++k) q[k] = (p[3 * a + k] + p[3 * b + k]) / 2;
      switch (step % 3) {
        case 0:
          dt.insert(q[0], q[1], q[2]);
          break;
        case 1:
          if (!dt.removed(id)) dt.remove(id);
          break;
        default:
          if (!dt.removed(id)) dt.move(id, q[0], q[1], q[2]);
      }
      if (dt.dimension() < 2) break;
      check_traversal(dt);
      if (HasFatalFailure()) return;
    }
  }
}

}  // namespace
}  // namespace tessera::test
