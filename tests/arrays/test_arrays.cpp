// The flat arrays and batch queries of tessera/arrays.hpp, checked against the
// triangulations' own lists and exact predicates, on the standard point sets (grids,
// duplicates, collinear, huge and tiny magnitudes) and in 3D on grids and coplanar points.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <utility>

#include "point_sets.hpp"
#include "random.hpp"
#include "tessera/arrays.hpp"
#include "tessera/cdt2.hpp"
#include "tessera/delaunay2.hpp"
#include "tessera/delaunay3.hpp"
#include "tessera/error.hpp"
#include "tessera/predicates.hpp"
#include "tessera/proximity.hpp"
#include "tessera/voronoi2.hpp"
#include "tessera/voronoi3.hpp"

namespace tessera {
namespace {

using test::Random;

// Whether p lies in the closed triangle t of s (exact).
bool in_triangle(const Delaunay2& dt, const Simplices& s, std::uint32_t t, const double* p) {
  const double* xy = dt.points().data();
  const std::uint32_t* c = &s.vertices[3 * std::size_t{t}];
  for (int i = 0; i < 3; ++i)
    if (orient2d(xy + 2 * std::size_t{c[(i + 1) % 3]}, xy + 2 * std::size_t{c[(i + 2) % 3]}, p) < 0) return false;
  return true;
}

// Whether p lies outside the hull (strictly beyond some hull edge).
bool outside_hull(const Delaunay2& dt, const double* p) {
  const auto h = dt.hull();
  const double* xy = dt.points().data();
  for (std::size_t k = 0; k < h.size(); ++k)
    if (orient2d(xy + 2 * std::size_t{h[k]}, xy + 2 * std::size_t{h[(k + 1) % h.size()]}, p) < 0) return true;
  return false;
}

TEST(Arrays2, SimplicesAreTheTriangulationsLists) {
  for (const auto& set : test::standard_point_sets_2d(400, 3)) {
    SCOPED_TRACE(set.name);
    const Delaunay2 dt(set.xy);
    const Simplices s = finite_simplices(dt);
    const auto tri = dt.triangles(), nbr = dt.neighbors();
    ASSERT_EQ(s.vertices.size(), tri.size());
    EXPECT_TRUE(std::equal(tri.begin(), tri.end(), s.vertices.begin()));
    EXPECT_TRUE(std::equal(nbr.begin(), nbr.end(), s.neighbors.begin()));
    EXPECT_EQ(s.size(), dt.triangle_count());
    // A triangle per vertex, the first one having it; none for merged duplicates.
    const auto v2s = vertex_to_simplex(s, dt.input_size());
    std::vector<std::uint32_t> first(dt.input_size(), kNone);
    for (std::size_t k = 0; k < tri.size(); ++k)
      if (first[tri[k]] == kNone) first[tri[k]] = static_cast<std::uint32_t>(k / 3);
    EXPECT_EQ(v2s, first);
    for (std::uint32_t i = 0; i < dt.input_size(); ++i) {
      if (dt.vertex_of_input()[i] != i) {
        EXPECT_EQ(v2s[i], kNone);
      }
    }
  }
}

TEST(Arrays2, FindSimplicesAnswersExactly) {
  for (const auto& set : test::standard_point_sets_2d(400, 5)) {
    SCOPED_TRACE(set.name);
    const Delaunay2 dt(set.xy);
    const Simplices s = finite_simplices(dt);
    // The input points themselves (vertices: on several triangles), midpoints of input
    // pairs (on edges of grids) and points around the bounding box.
    std::vector<double> q(set.xy.begin(), set.xy.end());
    Random rng(9);
    const std::size_t n = set.xy.size() / 2;
    for (int k = 0; k < 200; ++k) {
      const std::size_t a = rng.integer(0, static_cast<int>(n) - 1), b = rng.integer(0, static_cast<int>(n) - 1);
      q.push_back(0.5 * (set.xy[2 * a] + set.xy[2 * b]));
      q.push_back(0.5 * (set.xy[2 * a + 1] + set.xy[2 * b + 1]));
    }
    const auto found = find_simplices(dt, s, q);
    ASSERT_EQ(found.size(), q.size() / 2);
    for (std::size_t k = 0; k < found.size(); ++k) {
      const double* p = &q[2 * k];
      if (found[k] == kNone) {
        EXPECT_TRUE(dt.dimension() < 2 || outside_hull(dt, p)) << "query " << k;
      } else {
        ASSERT_LT(found[k], s.size());
        EXPECT_TRUE(in_triangle(dt, s, found[k], p)) << "query " << k;
      }
    }
  }
}

TEST(Arrays2, QueryErrorsNameTheValue) {
  const Delaunay2 dt(std::vector<double>{0, 0, 1, 0, 0, 1, 1, 1});
  const Simplices s = finite_simplices(dt);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  try {
    find_simplices(dt, s, std::vector<double>{0.5, 0.5, 0.2, 0.2, 0.1, nan});
    FAIL() << "no error";
  } catch (const RangeError& e) {
    EXPECT_EQ(e.index(), 5u);
    EXPECT_EQ(e.point(), 2u);
    EXPECT_EQ(e.kind(), RangeIssue::Kind::not_finite);
  }
  try {
    nearest_vertices(dt, std::vector<double>{0.5, 0.5, 0.25, 1e300});
    FAIL() << "no error";
  } catch (const RangeError& e) {
    EXPECT_EQ(e.point(), 1u);  // the second query: 0.25 next to its own 1e300
    EXPECT_EQ(e.kind(), RangeIssue::Kind::spread);
  }
  try {
    nearest_vertices(dt, std::vector<double>{0.5, 0.5, 0.0, 1e300});
    FAIL() << "no error";
  } catch (const RangeError& e) {
    EXPECT_EQ(e.index(), 3u);  // 1e300, too far from the points' magnitudes
    EXPECT_EQ(e.kind(), RangeIssue::Kind::spread);
  }
}

TEST(Arrays2, NearestVerticesAreTheSingleQueries) {
  for (const auto& set : test::standard_point_sets_2d(300, 7)) {
    SCOPED_TRACE(set.name);
    const Delaunay2 dt(set.xy);
    std::vector<double> q;
    Random rng(2);
    for (int k = 0; k < 100; ++k) {
      const std::size_t a = rng.integer(0, static_cast<int>(set.xy.size() / 2) - 1);
      q.push_back(set.xy[2 * a] * (1 + 1e-3 * rng.uniform()));
      q.push_back(set.xy[2 * a + 1]);
    }
    const auto one = nearest_vertices(dt, q);
    const auto three = nearest_vertices(dt, q, 3);
    for (std::size_t k = 0; k < one.size(); ++k) {
      EXPECT_EQ(one[k], dt.nearest_vertex(q[2 * k], q[2 * k + 1]));
      const auto near = dt.nearest_vertices(q[2 * k], q[2 * k + 1], 3);
      for (std::size_t j = 0; j < 3; ++j) EXPECT_EQ(three[3 * k + j], j < near.size() ? near[j] : kNone);
    }
  }
}

TEST(Arrays2, VertexNeighborsAreTheDelaunayEdges) {
  for (const auto& set : test::standard_point_sets_2d(300, 11)) {
    SCOPED_TRACE(set.name);
    const Delaunay2 dt(set.xy);
    const Adjacency a = vertex_neighbors(dt, finite_simplices(dt));
    std::set<std::pair<std::uint32_t, std::uint32_t>> from_rows, edges;
    for (std::uint32_t v = 0; v < dt.input_size(); ++v)
      for (const std::uint32_t w : a.of(v)) {
        from_rows.emplace(std::min<std::uint32_t>(v, w), std::max<std::uint32_t>(v, w));
        EXPECT_NE(std::find(a.of(w).begin(), a.of(w).end(), v), a.of(w).end());  // symmetric
      }
    for (const Edge& e : delaunay_edges(dt)) edges.emplace(e.a, e.b);
    EXPECT_EQ(from_rows, edges);
  }
}

TEST(Arrays2, VoronoiRegionsTurnAroundEachVertex) {
  for (const auto& set : test::standard_point_sets_2d(300, 13)) {
    if (set.collinear) continue;
    SCOPED_TRACE(set.name);
    const Delaunay2 dt(set.xy);
    const Simplices s = finite_simplices(dt);
    const Adjacency r = voronoi_regions(dt, s);
    const std::vector<std::uint32_t> hull = dt.hull();
    const std::set<std::uint32_t> on_hull(hull.begin(), hull.end());
    std::vector<std::size_t> star(dt.input_size(), 0);
    for (const std::uint32_t v : s.vertices) ++star[v];
    for (std::uint32_t v = 0; v < dt.input_size(); ++v) {
      const auto cells = r.of(v);
      if (dt.vertex_of_input()[v] != v) {
        EXPECT_TRUE(cells.empty());
        continue;
      }
      const std::size_t rays = on_hull.count(v);
      ASSERT_EQ(cells.size(), star[v] + rays) << v;
      if (rays) {
        EXPECT_EQ(cells.back(), kNone);
      }
      // Consecutive triangles share an edge at v.
      for (std::size_t k = 0; k + 1 < cells.size() - rays; ++k) {
        const std::uint32_t t = cells[k], u = cells[k + 1];
        bool adjacent = false;
        for (int i = 0; i < 3; ++i) adjacent = adjacent || s.neighbors[3 * std::size_t{t} + i] == u;
        EXPECT_TRUE(adjacent) << v;
      }
    }
  }
}

TEST(Arrays2, HullVerticesWithAndWithoutCollinearPoints) {
  // A square with points inside its edges.
  const std::vector<double> xy = {0, 0, 1, 0, 2, 0, 2, 1, 2, 2, 1, 2, 0, 2, 0, 1, 1, 1};
  const Delaunay2 dt(xy);
  const auto all = hull_vertices(dt, false), corners = hull_vertices(dt, true);
  EXPECT_EQ(all.size(), 8u);
  EXPECT_EQ(std::set<std::uint32_t>(corners.begin(), corners.end()), (std::set<std::uint32_t>{0, 2, 4, 6}));
  EXPECT_EQ(hull_facets(dt).size(), 16u);
  const Delaunay2 line(std::vector<double>{0, 0, 2, 2, 1, 1});
  EXPECT_EQ(hull_vertices(line, true).size(), 2u);
  EXPECT_EQ(hull_vertices(line, false).size(), 3u);
  EXPECT_TRUE(hull_facets(line).empty());
}

TEST(Arrays2, DuplicateRows) {
  const Delaunay2 dt(std::vector<double>{0, 0, 1, 0, 0, 1, 1, 0});
  const Simplices s = finite_simplices(dt);
  const auto rows = duplicate_rows(dt.vertex_of_input(), vertex_to_simplex(s, dt.input_size()));
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0], 3u);
  EXPECT_EQ(rows[2], 1u);
  EXPECT_EQ(rows[1], 0u);
}

// ---- 3D

bool in_tetrahedron(const Delaunay3& dt, const Simplices& s, std::uint32_t t, const double* p) {
  const std::uint32_t* c = &s.vertices[4 * std::size_t{t}];
  const double* r[4] = {dt.point(c[0]), dt.point(c[1]), dt.point(c[2]), dt.point(c[3])};
  for (int i = 0; i < 4; ++i) {
    const double* saved = r[i];
    r[i] = p;
    const int side = orient3d(r[0], r[1], r[2], r[3]);
    r[i] = saved;
    if (side < 0) return false;
  }
  return true;
}

TEST(Arrays3, SimplicesAndQueriesOnAGrid) {
  std::vector<double> xyz;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      for (int k = 0; k < 6; ++k) xyz.insert(xyz.end(), {double(i), double(j), double(k)});
  const Delaunay3 dt(xyz);
  const Simplices s = finite_simplices(dt);
  ASSERT_EQ(s.width, 4u);
  const auto tets = dt.tetrahedra(), nbr = dt.neighbors();
  EXPECT_TRUE(std::equal(tets.begin(), tets.end(), s.vertices.begin()));
  EXPECT_TRUE(std::equal(nbr.begin(), nbr.end(), s.neighbors.begin()));
  std::vector<double> q;
  Random rng(4);
  for (int k = 0; k < 300; ++k) q.insert(q.end(), {rng.uniform(-1, 6), 0.5 * rng.integer(-2, 12), rng.uniform(-1, 6)});
  const auto found = find_simplices(dt, s, q);
  for (std::size_t k = 0; k < found.size(); ++k) {
    const double* p = &q[3 * k];
    const bool inside = p[0] >= 0 && p[0] <= 5 && p[1] >= 0 && p[1] <= 5 && p[2] >= 0 && p[2] <= 5;
    if (!inside) {
      EXPECT_EQ(found[k], kNone) << k;
    } else {
      ASSERT_NE(found[k], kNone) << k;
      EXPECT_TRUE(in_tetrahedron(dt, s, found[k], p)) << k;
    }
  }
  // Corners only: the 8 cube corners.
  EXPECT_EQ(hull_vertices(dt, true).size(), 8u);
  EXPECT_EQ(hull_vertices(dt, false).size(), 6u * 6 * 6 - 4u * 4 * 4);
  const Adjacency a = vertex_neighbors(dt, s);
  std::size_t pairs = 0;
  for (std::size_t v = 0; v < dt.input_size(); ++v) pairs += a.of(v).size();
  EXPECT_EQ(pairs, 2 * delaunay_edges(dt).size());
  std::size_t width = 0;
  EXPECT_EQ(hull_facets(dt, s, width).size(), dt.hull().size());
  EXPECT_EQ(width, 3u);
}

TEST(Arrays3, PlanarPointsGiveTrianglesAndNoneOffThePlane) {
  std::vector<double> xyz;
  Random rng(8);
  for (int k = 0; k < 200; ++k) {
    const double u = rng.integer(0, 1023) / 1024.0, v = rng.integer(0, 1023) / 1024.0;
    xyz.insert(xyz.end(), {u, v, 1 + u - v});  // the plane z = 1 + x - y, exactly
  }
  const Delaunay3 dt(xyz);
  ASSERT_EQ(dt.dimension(), 2);
  const Simplices s = finite_simplices(dt);
  ASSERT_EQ(s.width, 3u);
  EXPECT_EQ(s.size(), dt.triangle_count());
  std::vector<double> q = {0.5, 0.5, 1.0, 0.5, 0.5, 1.25, 5, 5, 1};
  const auto found = find_simplices(dt, s, q);
  EXPECT_NE(found[0], kNone);  // on the plane, inside
  EXPECT_EQ(found[1], kNone);  // off the plane
  EXPECT_EQ(found[2], kNone);  // on the plane, outside the hull
  std::size_t width = 0;
  const auto edges = hull_facets(dt, s, width);
  EXPECT_EQ(width, 2u);
  EXPECT_EQ(edges.size() / 2, hull_vertices(dt, false).size());
}

// ---- the other moves out of the front ends

TEST(FrontEndHelpers, OptionNamesRoundTrip) {
  for (const auto name : delaunay2_algorithm_names())
    EXPECT_EQ(delaunay2_algorithm_name(*parse_delaunay2_algorithm(name)), name);
  for (const auto name : graph_kind_names()) EXPECT_EQ(graph_kind_name(*parse_graph_kind(name)), name);
  EXPECT_FALSE(parse_graph_kind("mst"));
  EXPECT_FALSE(parse_delaunay2_algorithm(""));
}

TEST(FrontEndHelpers, ProximityGraphByKind) {
  Random rng(1);
  std::vector<double> xy;
  for (int k = 0; k < 200; ++k) xy.insert(xy.end(), {rng.uniform(), rng.uniform()});
  const Delaunay2 dt(xy);
  EXPECT_EQ(proximity_graph(dt, GraphKind::emst), euclidean_mst(dt));
  EXPECT_EQ(proximity_graph(dt, GraphKind::knn, 4), k_nearest_neighbor_graph(dt, 4));
  EXPECT_EQ(proximity_graph(dt, GraphKind::delaunay), delaunay_edges(dt));
}

TEST(FrontEndHelpers, ConstructionErrorsCarryTheIndex) {
  std::vector<double> xy = {0, 0, 1, 0, 0, 1, 0.5, 0.5};
  xy[7] = std::numeric_limits<double>::infinity();
  try {
    Delaunay2 dt(xy);
    FAIL() << "no error";
  } catch (const RangeError& e) {
    EXPECT_EQ(e.index(), 7u);
    EXPECT_EQ(e.point(), 3u);
    EXPECT_EQ(e.dimension(), 2);
  }
  Delaunay3 dt3(std::vector<double>{0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1});
  try {
    dt3.insert(std::vector<double>{0.2, 0.2, 0.2, 0.1, 1e-300, 0.1});
    FAIL() << "no error";
  } catch (const RangeError& e) {
    EXPECT_EQ(e.index(), 4u);  // among the new values
    EXPECT_EQ(e.point(), 1u);
    EXPECT_EQ(e.kind(), RangeIssue::Kind::spread);
  }
}

TEST(FrontEndHelpers, ValidateTrianglesFindsAFlippedEdge) {
  // A convex quadrilateral whose Delaunay diagonal is 1-3: point 3 is inside the circle of
  // the flat triangle 0 1 2.
  const std::vector<double> xy = {0, 0, 2, -0.2, 4, 0, 2, 3};
  const Delaunay2 dt(xy);
  const auto good = dt.triangles();
  EXPECT_TRUE(validate_triangles(dt, good).ok());
  // The other diagonal, 0-2.
  const std::vector<std::uint32_t> bad = {0, 1, 2, 0, 2, 3};
  const Validation v = validate_triangles(dt, bad);
  ASSERT_FALSE(v.ok());
  EXPECT_NE(v.problems.front().find("not Delaunay"), std::string::npos) << v.problems.front();
  EXPECT_THROW(validate_triangles(dt, std::vector<std::uint32_t>{0, 1, 9}), InputError);
}

TEST(FrontEndHelpers, CdtErrorsNameTheirParts) {
  const std::vector<double> xy = {0, 0, 2, 0, 2, 2, 0, 2};
  try {
    Cdt2 cdt(xy, std::vector<std::uint32_t>{0, 1, 1, 7});
    FAIL() << "no error";
  } catch (const SegmentError& e) {
    EXPECT_EQ(e.segment(), 1u);
  }
  try {
    Cdt2 cdt(xy, std::vector<std::uint32_t>{0, 2, 1, 3}, {}, Cdt2Options{.split_crossings = false});
    FAIL() << "no error";
  } catch (const CrossingSegmentsError& e) {
    EXPECT_EQ(std::set<std::size_t>({e.first(), e.second()}), (std::set<std::size_t>{0, 1}));
  }
  Cdt2 cdt(xy, std::vector<std::uint32_t>{0, 1, 1, 2, 2, 3, 3, 0});
  try {
    cdt.set_domain({DomainRule::enclosed, {1, 1, 5, 5}, {}});
    FAIL() << "no error";
  } catch (const SeedError& e) {
    EXPECT_EQ(e.kind(), SeedError::Kind::hole);
    EXPECT_EQ(e.index(), 1u);
    EXPECT_EQ(e.detail(), " at (5, 5) lies outside the triangulation");
  }
  Cdt2 line(std::vector<double>{0, 0, 1, 1, 2, 2}, std::vector<std::uint32_t>{0, 2});
  EXPECT_THROW(line.set_domain({DomainRule::hull, {}, {Region2{1, 1, 3, -1}}}), SeedError);
}

TEST(FrontEndHelpers, SymmetricThreeDimensionalCalls) {
  Random rng(5);
  std::vector<double> xyz;
  for (int k = 0; k < 300; ++k) xyz.insert(xyz.end(), {rng.uniform(), rng.uniform(), rng.uniform()});
  const Delaunay3 copied(xyz);
  std::vector<double> moved = xyz;
  const Delaunay3 taken(std::move(moved));
  EXPECT_TRUE(moved.empty());
  EXPECT_EQ(taken.tetrahedra(), copied.tetrahedra());
  std::vector<double> bad = {0, 0, 0, 1, std::numeric_limits<double>::quiet_NaN(), 0};
  EXPECT_THROW(Delaunay3(std::move(bad)), RangeError);
  EXPECT_EQ(bad.size(), 6u);  // left as it was
  const ClipRegion3 box = default_clip_region(xyz);
  const Voronoi3 cells = clip_cells(copied, box);
  const Voronoi3 direct(copied, box);
  ASSERT_EQ(cells.size(), direct.size());
  for (std::size_t i = 0; i < cells.size(); ++i) EXPECT_EQ(cells.volume(i), direct.volume(i));
}

TEST(FrontEndHelpers, DefaultClipBox) {
  const auto box = default_clip_box(std::vector<double>{0, 0, 10, 5});
  EXPECT_EQ(box, (std::array<double, 4>{-1, -1, 11, 6}));
  const auto single = default_clip_box(std::vector<double>{3, -20});
  EXPECT_EQ(single, (std::array<double, 4>{1, -22, 5, -18}));
  const auto none = default_clip_box({});
  EXPECT_EQ(none, (std::array<double, 4>{0, 0, 1, 1}));
  const ClipRegion3 r = default_clip_region(std::vector<double>{0, 0, 0, 1, 2, 4});
  EXPECT_DOUBLE_EQ(r.lo[2], -0.4);
  EXPECT_DOUBLE_EQ(r.hi[0], 1.4);
}

}  // namespace
}  // namespace tessera
