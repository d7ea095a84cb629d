// Delaunay3 on generated inputs, every result checked by the library's exact validator.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "point_sets3.hpp"
#include "tessera/delaunay2.hpp"
#include "tessera/delaunay3.hpp"
#include "tessera/error.hpp"
#include "tessera/predicates.hpp"
#include "triangle_sets.hpp"

namespace tessera::test {
namespace {

void expect_valid(const Delaunay3& dt, const std::string& what) {
  const Validation v = validate(dt);
  EXPECT_TRUE(v.ok()) << what << ": " << (v.problems.empty() ? "" : v.problems.front())
                      << (v.problems.size() > 1 ? " (and more)" : "");
}

std::vector<double> uniform_points(int n, std::uint64_t seed) {
  Random rng(seed);
  std::vector<double> xyz;
  for (int i = 0; i < 3 * n; ++i) xyz.push_back(rng.uniform());
  return xyz;
}

TEST(Delaunay3, TinyInputs) {
  const Delaunay3 empty(std::vector<double>{});
  EXPECT_EQ(empty.dimension(), -1);
  expect_valid(empty, "empty");
  const Delaunay3 one(std::vector<double>{1, 2, 3});
  EXPECT_EQ(one.dimension(), 0);
  EXPECT_EQ(one.chain().size(), 1u);
  expect_valid(one, "one");
  const Delaunay3 two(std::vector<double>{1, 2, 3, 4, 5, 6});
  EXPECT_EQ(two.dimension(), 1);
  EXPECT_EQ(two.chain().size(), 2u);
  expect_valid(two, "two");
  const Delaunay3 same(std::vector<double>{1, 2, 3, 1, 2, 3, 1, 2, 3});
  EXPECT_EQ(same.dimension(), 0);
  EXPECT_EQ(same.vertex_count(), 1u);
  EXPECT_EQ(same.vertex_of_input()[2], 0u);
  expect_valid(same, "same");
  const Delaunay3 three(std::vector<double>{0, 0, 0, 1, 0, 0, 0, 1, 0});
  EXPECT_EQ(three.dimension(), 2);
  EXPECT_EQ(three.triangle_count(), 1u);
  EXPECT_EQ(three.plane_axis(), 2);
  EXPECT_EQ(canonical(three.triangles()), (std::vector<Triangle>{{0, 1, 2}}));
  expect_valid(three, "three");
  const Delaunay3 four(std::vector<double>{0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1});
  EXPECT_EQ(four.dimension(), 3);
  EXPECT_EQ(four.tetrahedron_count(), 1u);
  EXPECT_EQ(four.hull().size(), 12u);
  expect_valid(four, "four");
  const auto t = four.tetrahedra();
  EXPECT_GT(orient3d(four.point(t[0]), four.point(t[1]), four.point(t[2]), four.point(t[3])), 0);
  EXPECT_EQ(four.neighbors(), std::vector<std::uint32_t>(4, kNone));
  // A bipyramid over a triangle: two tetrahedra sharing it, or three around the axis; with
  // the apexes far away the sphere of the triangle and one apex excludes the other: two.
  const Delaunay3 five(std::vector<double>{0, 0, 0, 1, 0, 0, 0, 1, 0, 0.3, 0.3, 5, 0.3, 0.3, -5});
  EXPECT_EQ(five.dimension(), 3);
  EXPECT_EQ(five.tetrahedron_count(), 2u);
  expect_valid(five, "five");
}

TEST(Delaunay3, OrientationConventions) {
  const std::vector<double> xyz = uniform_points(300, 1);
  const Delaunay3 dt(xyz);
  expect_valid(dt, "uniform");
  const auto tets = dt.tetrahedra();
  for (std::size_t i = 0; i < tets.size(); i += 4)
    EXPECT_GT(orient3d(dt.point(tets[i]), dt.point(tets[i + 1]), dt.point(tets[i + 2]), dt.point(tets[i + 3])), 0);
  // Hull triangles are outward: every vertex is on their inner side (orient3d >= 0).
  const auto hull = dt.hull();
  EXPECT_EQ(hull.size() % 3, 0u);
  for (std::size_t i = 0; i < hull.size(); i += 3)
    for (std::uint32_t v = 0; v < 300; v += 7)
      EXPECT_GE(orient3d(dt.point(hull[i]), dt.point(hull[i + 1]), dt.point(hull[i + 2]), dt.point(v)), 0);
  // Neighbours: symmetric, and kNone exactly once per hull triangle.
  const auto nb = dt.neighbors();
  std::size_t across_hull = 0;
  for (std::size_t t = 0; t < nb.size() / 4; ++t)
    for (int i = 0; i < 4; ++i) {
      const std::uint32_t u = nb[4 * t + i];
      if (u == kNone) {
        ++across_hull;
        continue;
      }
      EXPECT_NE(std::find(&nb[4 * std::size_t{u}], &nb[4 * std::size_t{u}] + 4, t), &nb[4 * std::size_t{u}] + 4);
    }
  EXPECT_EQ(across_hull, hull.size() / 3);
  // The hull is a triangulated sphere: 2k - 4 triangles on k vertices.
  std::vector<std::uint32_t> hull_vertices = hull;
  std::sort(hull_vertices.begin(), hull_vertices.end());
  hull_vertices.erase(std::unique(hull_vertices.begin(), hull_vertices.end()), hull_vertices.end());
  EXPECT_EQ(hull.size() / 3, 2 * hull_vertices.size() - 4);
}

TEST(Delaunay3, GeneratorsGiveValidTriangulations) {
  for (const auto& set : standard_point_sets_3d(2000, 7)) {
    const Delaunay3 dt(set.xyz);
    expect_valid(dt, set.name);
    EXPECT_EQ(dt.dimension(), set.dimension) << set.name;
  }
}

TEST(Delaunay3, UniqueWhateverTheInsertionOrder) {
  for (const auto& set : standard_point_sets_3d(1500, 8)) {
    const Delaunay3 a(set.xyz, {.seed = 1});
    const Delaunay3 b(set.xyz, {.seed = 99});
    expect_valid(a, set.name);
    expect_valid(b, set.name);
    if (set.dimension == 3) {
      EXPECT_EQ(canonical(a), canonical(b)) << set.name;
    } else if (set.dimension == 2) {
      EXPECT_EQ(canonical(a.triangles()), canonical(b.triangles())) << set.name;
    }
  }
}

// The parallel build (rounds of at least 8192 points, so 20,000 points make one) gives the
// sequential one's triangulation, with more threads than cores: on uniform points, a
// cospherical grid, duplicates and coplanar points.
// Enough points for the slab passes after the first (by y and z, for the points given back
// near the cuts between the slabs by x) to run too; hull points, duplicates and the apex of
// the coplanar case go through the workers as well.
TEST(Delaunay3, ParallelBuildIsTheSequentialOne) {
  for (const auto& set : standard_point_sets_3d(30000, 12)) {
    if (set.name != "uniform" && set.name != "integer_grid" && set.name != "half_duplicates" &&
        set.name != "coplanar_tilted" && set.name != "sphere" && set.name != "gaussian_clusters")
      continue;
    const Delaunay3 one(set.xyz, {.seed = 0, .threads = 1});
    const Delaunay3 many(set.xyz, {.seed = 0, .threads = 3});
    // The last round (half the points) ran in parallel, and few of its points were given
    // back; more near the clusters and on the sphere, where many cells are long.
    EXPECT_EQ(one.parallel_insertions(), 0u) << set.name;
    EXPECT_GT(many.parallel_insertions(), set.xyz.size() / 3 * (set.name == "sphere" ? 20 : 40) / 100) << set.name;
    expect_valid(many, set.name);
    EXPECT_EQ(many.vertex_count(), one.vertex_count()) << set.name;
    EXPECT_TRUE(std::equal(many.vertex_of_input().begin(), many.vertex_of_input().end(),
                           one.vertex_of_input().begin(), one.vertex_of_input().end()))
        << set.name;
    if (set.dimension == 3) EXPECT_EQ(canonical(many), canonical(one)) << set.name;
    else EXPECT_EQ(canonical(many.triangles()), canonical(one.triangles())) << set.name;
  }
}

// A 20^3 integer grid: every unit cube is cospherical. The perturbation still gives one
// triangulation: the same for every insertion order and for the relabelled input.
TEST(Delaunay3, CosphericalGridIsUnique) {
  std::vector<double> xyz;
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 20; ++j)
      for (int k = 0; k < 20; ++k) xyz.insert(xyz.end(), {double(i), double(j), double(k)});
  const Delaunay3 a(xyz, {.seed = 3});
  expect_valid(a, "grid");
  EXPECT_EQ(a.vertex_count(), 8000u);
  const Delaunay3 b(xyz, {.seed = 4});
  EXPECT_EQ(canonical(a), canonical(b));
  // Relabel by reversing the input: the same tetrahedra under the relabelling.
  std::vector<double> reversed;
  for (std::size_t v = 8000; v-- > 0;) reversed.insert(reversed.end(), &xyz[3 * v], &xyz[3 * v] + 3);
  const Delaunay3 c(reversed);
  std::vector<std::uint32_t> mapped = c.tetrahedra();
  for (auto& v : mapped) v = 7999 - v;
  EXPECT_EQ(canonical_tetrahedra(mapped), canonical(a));
  // The volume of the tetrahedra is the cube's: (19)^3 (exact in double: 6 * volume is an
  // integer per tetrahedron here).
  double six_volume = 0;
  const auto t = a.tetrahedra();
  for (std::size_t q = 0; q < t.size(); q += 4) {
    const double *p0 = a.point(t[q]), *p1 = a.point(t[q + 1]), *p2 = a.point(t[q + 2]), *p3 = a.point(t[q + 3]);
    const double u[3] = {p0[0] - p3[0], p0[1] - p3[1], p0[2] - p3[2]};
    const double v[3] = {p1[0] - p3[0], p1[1] - p3[1], p1[2] - p3[2]};
    const double w[3] = {p2[0] - p3[0], p2[1] - p3[1], p2[2] - p3[2]};
    six_volume += std::abs(u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
                           u[2] * (v[0] * w[1] - v[1] * w[0]));
  }
  EXPECT_EQ(six_volume, 6.0 * 19 * 19 * 19);
}

// Integer coordinates whose differences stay below 2^9 take a path without filters (the
// plain in-sphere determinant is exact there). The same points moved by half a unit, or
// spread to differences of 2^9, take the filtered one; the tetrahedra must not change.
TEST(Delaunay3, IntegerGridsWithAndWithoutTheExactPlainPath) {
  for (const double step : {73.0, 1.0}) {  // differences up to 511, then up to 6
    std::vector<double> xyz;
    for (int i = 0; i < 8; ++i)
      for (int j = 0; j < 8; ++j)
        for (int k = 0; k < 8; ++k) xyz.insert(xyz.end(), {step * i, step * j, step * k});
    xyz.insert(xyz.end(), {step * 3.5, step * 3.5, step * 3.5});  // cospherical with the 8 around it
    const Delaunay3 plain(xyz, {.seed = 5});
    expect_valid(plain, "integer grid");
    std::vector<double> moved = xyz;
    for (double& x : moved) x += 0.5;
    const Delaunay3 filtered(moved, {.seed = 5});
    expect_valid(filtered, "moved grid");
    EXPECT_EQ(canonical(plain), canonical(filtered)) << "step " << step;
    // One point at 512 from another: filtered too.
    std::vector<double> wide = xyz;
    wide.insert(wide.end(), {step * 7 + 512, 0.0, 0.0});
    const Delaunay3 a(wide, {.seed = 5});
    expect_valid(a, "wide grid");
    std::vector<double> wide_moved = wide;
    for (double& x : wide_moved) x += 0.5;
    EXPECT_EQ(canonical(a), canonical(Delaunay3(wide_moved, {.seed = 5}))) << "step " << step;
  }
}

// Small subsets of a 4 x 4 x 4 grid: coplanar hull facets, cospherical and coplanar
// subsets, duplicates and degenerate dimensions everywhere; every seed, and insertion one
// point at a time, give the same valid triangulation.
TEST(Delaunay3, SmallDegenerateSubsetsOfAGrid) {
  Random rng(17);
  for (int trial = 0; trial < 300; ++trial) {
    const int n = rng.integer(1, 40);
    std::vector<double> xyz;
    for (int i = 0; i < n; ++i)
      xyz.insert(xyz.end(), {double(rng.integer(0, 3)), double(rng.integer(0, 3)),
                             double(trial % 5 == 0 ? 1 : rng.integer(0, 3))});
    const Delaunay3 a(xyz, {.seed = 1});
    const Delaunay3 b(xyz, {.seed = std::uint64_t(trial) + 2});
    Delaunay3 c(std::vector<double>{});
    for (int i = 0; i < n; ++i) c.insert(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);
    const std::string name = "trial " + std::to_string(trial);
    expect_valid(a, name);
    expect_valid(b, name);
    expect_valid(c, name + " inserted");
    ASSERT_EQ(a.dimension(), b.dimension()) << name;
    ASSERT_EQ(a.dimension(), c.dimension()) << name;
    EXPECT_EQ(canonical(a), canonical(b)) << name;
    EXPECT_EQ(canonical(a), canonical(c)) << name;
    EXPECT_EQ(canonical(a.triangles()), canonical(b.triangles())) << name;
    EXPECT_EQ(canonical(a.triangles()), canonical(c.triangles())) << name;
    EXPECT_EQ(std::vector<std::uint32_t>(a.vertex_of_input().begin(), a.vertex_of_input().end()),
              std::vector<std::uint32_t>(c.vertex_of_input().begin(), c.vertex_of_input().end()))
        << name;
  }
}

TEST(Delaunay3, PointsOnASphere) {
  std::vector<double> xyz;
  const int n = 3000;
  for (int i = 0; i < n; ++i) {
    const double z = 1 - (2 * i + 1.0) / n, r = std::sqrt(1 - z * z);
    const double a = i * std::numbers::pi * (3 - std::sqrt(5.0));
    xyz.insert(xyz.end(), {r * std::cos(a), r * std::sin(a), z});
  }
  const Delaunay3 dt(xyz);
  expect_valid(dt, "sphere");
  EXPECT_EQ(dt.vertex_count(), 3000u);
}

// Two skew lines, m points on each (seed 001's quadratic example): every tetrahedron has an
// edge of each line (three points of one line are collinear), consecutive points (a point
// between would lie on an edge), and their volumes |s||t| d sin(angle) / 6 sum to the hull's
// only if every pair of segments appears: (m - 1)^2 tetrahedra.
TEST(Delaunay3, TwoSkewLinesGiveQuadraticSize) {
  for (const int m : {2, 3, 10, 150}) {
    std::vector<double> xyz;
    for (int i = 0; i < m; ++i) xyz.insert(xyz.end(), {double(i), 0, 0});
    for (int i = 0; i < m; ++i) xyz.insert(xyz.end(), {0, double(i) - m / 2, 1});
    const Delaunay3 dt(xyz);
    expect_valid(dt, "skew lines");
    EXPECT_EQ(dt.tetrahedron_count(), std::size_t(m - 1) * std::size_t(m - 1)) << m;
  }
}

TEST(Delaunay3, DuplicatesMergeOntoTheFirstOccurrence) {
  std::vector<double> xyz = uniform_points(500, 5);
  for (int i = 0; i < 500; i += 3) xyz.insert(xyz.end(), {xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]});
  // A duplicate before its original, too: the first in input order is the vertex.
  xyz.insert(xyz.begin(), {xyz[3 * 10], xyz[3 * 10 + 1], xyz[3 * 10 + 2]});
  const Delaunay3 dt(xyz);
  expect_valid(dt, "duplicates");
  EXPECT_EQ(dt.vertex_count(), 500u);
  EXPECT_EQ(dt.vertex_of_input()[11], 0u);  // the old point 10, now after its copy at 0
  for (int i = 0; i < 500; i += 3) {
    const std::uint32_t copy = static_cast<std::uint32_t>(501 + i / 3), original = static_cast<std::uint32_t>(1 + i);
    EXPECT_EQ(dt.vertex_of_input()[copy], original == 11 ? 0u : original);
  }
  const Delaunay3 clean(uniform_points(500, 5));
  std::vector<std::uint32_t> mapped = clean.tetrahedra();
  for (auto& v : mapped) v = v == 10 ? 0 : v + 1;
  EXPECT_EQ(canonical_tetrahedra(mapped), canonical(dt));
}

TEST(Delaunay3, ScaledByTinyAndHugeFactorsGivesTheSameTetrahedra) {
  const std::vector<double> xyz = uniform_points(1000, 6);
  const Delaunay3 reference(xyz);
  for (const double scale : {1e-200, 1e200, 0x1p-1000, 0x1p+1000}) {
    std::vector<double> scaled = xyz;
    for (double& x : scaled) x *= scale;
    const Delaunay3 dt(scaled);
    expect_valid(dt, "scaled");
    // Multiplication by a power of two is exact; by 1e-200 it rounds, which may change
    // the triangulation, so only the powers of two are compared.
    if (scale == 0x1p-1000 || scale == 0x1p+1000) {
      EXPECT_EQ(canonical(dt), canonical(reference));
    }
  }
}

// Coplanar points on a plane parallel to a coordinate plane: the projection preserves
// circles there, so the triangles are Delaunay2's of the projected points (same
// perturbation order: the lexicographic order of the points is that of their projection).
TEST(Delaunay3, CoplanarAgreesWithDelaunay2) {
  Random rng(11);
  std::vector<double> xy;
  for (int i = 0; i < 800; ++i) xy.insert(xy.end(), {double(rng.integer(0, 30)), double(rng.integer(0, 30))});
  const Delaunay2 reference(xy);
  std::vector<double> on_z, on_x;
  for (std::size_t i = 0; i < xy.size(); i += 2) {
    on_z.insert(on_z.end(), {xy[i], xy[i + 1], -3.5});
    on_x.insert(on_x.end(), {2.0, xy[i], xy[i + 1]});  // (y, z) for axis 0: ccw kept
  }
  for (const auto& xyz : {on_z, on_x}) {
    const Delaunay3 dt(xyz);
    expect_valid(dt, "coplanar");
    ASSERT_EQ(dt.dimension(), 2);
    EXPECT_EQ(dt.vertex_count(), reference.vertex_count());
    EXPECT_EQ(canonical(dt.triangles()), canonical(reference));
    EXPECT_EQ(dt.triangle_count(), reference.triangle_count());
    EXPECT_TRUE(dt.tetrahedra().empty());
  }
}

TEST(Delaunay3, CollinearGivesOrderedChain) {
  std::vector<double> xyz;
  for (int i : {5, 1, 9, 3, 3, 7, 0}) xyz.insert(xyz.end(), {i * 0.5, 1.0 - i * 0.25, 2.0 + i});
  const Delaunay3 dt(xyz);
  EXPECT_EQ(dt.dimension(), 1);
  const auto chain = dt.chain();
  EXPECT_EQ(std::vector<std::uint32_t>(chain.begin(), chain.end()), (std::vector<std::uint32_t>{6, 1, 3, 0, 5, 2}));
  EXPECT_EQ(dt.vertex_of_input()[4], 3u);
  expect_valid(dt, "collinear");
}

TEST(Delaunay3, BadInputThrows) {
  EXPECT_THROW(Delaunay3(std::vector<double>{1, 2}), InputError);
  EXPECT_THROW(Delaunay3(std::vector<double>{1, 2, std::nan("")}), InputError);
  EXPECT_THROW(Delaunay3(std::vector<double>{1, 2, 1e-300, 1e300, 0, 0}), InputError);
}

TEST(Delaunay3, InsertAfterBuildEqualsAFullBuild) {
  const std::vector<double> xyz = uniform_points(1200, 12);
  const Delaunay3 full(xyz);
  Delaunay3 dt(std::span<const double>(xyz.data(), 1800));
  for (std::size_t i = 600; i < 900; ++i)
    EXPECT_EQ(dt.insert(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]), i);
  EXPECT_EQ(dt.insert(std::span<const double>(xyz.data() + 2700, 900)), 900u);
  expect_valid(dt, "inserted");
  EXPECT_EQ(canonical(dt), canonical(full));
  EXPECT_EQ(dt.insert(xyz[3], xyz[4], xyz[5]), 1200u);  // a duplicate of point 1
  EXPECT_EQ(dt.vertex_of_input()[1200], 1u);
  expect_valid(dt, "duplicate inserted");
}

TEST(Delaunay3, InsertRaisesTheDimension) {
  Delaunay3 dt(std::vector<double>{});
  dt.insert(0, 0, 0);
  EXPECT_EQ(dt.dimension(), 0);
  dt.insert(1, 1, 1);
  EXPECT_EQ(dt.dimension(), 1);
  dt.insert(2, 2, 2);
  EXPECT_EQ(dt.dimension(), 1);
  dt.insert(1, 0, 0);
  EXPECT_EQ(dt.dimension(), 2);
  expect_valid(dt, "plane");
  for (int i = 0; i < 50; ++i) dt.insert(i * 0.1, i * 0.03, i * 0.03);  // on the plane y = z
  EXPECT_EQ(dt.dimension(), 2);
  expect_valid(dt, "plane after insertions");
  dt.insert(0, 0, 1);
  EXPECT_EQ(dt.dimension(), 3);
  expect_valid(dt, "space");
  std::vector<double> all(dt.points().begin(), dt.points().end());
  EXPECT_EQ(canonical(dt), canonical(Delaunay3(all)));
}

TEST(Delaunay3, LocateReportsEveryKind) {
  std::vector<double> xyz;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) xyz.insert(xyz.end(), {double(i), double(j), double(k)});
  const Delaunay3 dt(xyz);
  expect_valid(dt, "grid");
  const Location3 vertex = dt.locate(1, 1, 1);
  EXPECT_EQ(vertex.kind, LocationKind::on_vertex);
  EXPECT_EQ(vertex.vertices[0], 13u);
  const Location3 edge = dt.locate(0.5, 0, 0);  // a hull edge of the grid
  EXPECT_EQ(edge.kind, LocationKind::on_edge);
  EXPECT_EQ(std::min(edge.vertices[0], edge.vertices[1]), 0u);
  EXPECT_EQ(std::max(edge.vertices[0], edge.vertices[1]), 9u);
  const Location3 inside = dt.locate(0.1, 0.2, 0.3);
  EXPECT_EQ(inside.kind, LocationKind::in_cell);
  EXPECT_GT(orient3d(dt.point(inside.vertices[0]), dt.point(inside.vertices[1]), dt.point(inside.vertices[2]),
                     dt.point(inside.vertices[3])), 0);
  const Location3 outside = dt.locate(5, 1, 1);
  EXPECT_EQ(outside.kind, LocationKind::outside_hull);
  const double p[3] = {5, 1, 1};
  EXPECT_LT(orient3d(dt.point(outside.vertices[0]), dt.point(outside.vertices[1]), dt.point(outside.vertices[2]), p), 0);
  // On a facet: a point of the hull square x = 0 that is on no edge of its triangles; the
  // hull squares are split by one diagonal, so a point near a corner, off both diagonals.
  const Location3 facet = dt.locate(0, 0.1, 0.2);
  EXPECT_EQ(facet.kind, LocationKind::on_facet);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(dt.point(facet.vertices[k])[0], 0.0);
  // Random queries agree with the tetrahedron found.
  Random rng(3);
  for (int q = 0; q < 200; ++q) {
    const double r[3] = {rng.uniform(-0.5, 2.5), rng.uniform(-0.5, 2.5), rng.uniform(-0.5, 2.5)};
    const Location3 l = dt.locate(r[0], r[1], r[2]);
    if (l.kind == LocationKind::in_cell) {
      for (int i = 0; i < 4; ++i) {
        const double* s[4] = {dt.point(l.vertices[0]), dt.point(l.vertices[1]), dt.point(l.vertices[2]),
                              dt.point(l.vertices[3])};
        s[i] = r;
        EXPECT_GT(orient3d(s[0], s[1], s[2], s[3]), 0);
      }
    } else {
      EXPECT_TRUE(l.kind == LocationKind::outside_hull || l.kind == LocationKind::on_facet);
    }
  }
}

TEST(Delaunay3, LocateInDegenerateDimensions) {
  const Delaunay3 plane(std::vector<double>{0, 0, 1, 2, 0, 1, 0, 2, 1, 2, 2, 1});
  EXPECT_EQ(plane.locate(1, 1, 1).kind, LocationKind::on_edge);  // the square's diagonal
  EXPECT_EQ(plane.locate(0.5, 0.1, 1).kind, LocationKind::on_facet);
  EXPECT_EQ(plane.locate(2, 2, 1).kind, LocationKind::on_vertex);
  EXPECT_EQ(plane.locate(1, 1, 2).kind, LocationKind::outside_hull);  // off the plane
  const Location3 beyond = plane.locate(1, -1, 1);
  EXPECT_EQ(beyond.kind, LocationKind::outside_hull);
  EXPECT_EQ(beyond.vertices[0], 0u);  // the hull edge 0 -> 1, counter-clockwise in (x, y)
  EXPECT_EQ(beyond.vertices[1], 1u);
  const Delaunay3 line(std::vector<double>{0, 0, 0, 2, 2, 2});
  EXPECT_EQ(line.locate(1, 1, 1).kind, LocationKind::on_edge);
  EXPECT_EQ(line.locate(3, 3, 3).kind, LocationKind::outside_hull);
  EXPECT_EQ(line.locate(2, 2, 2).kind, LocationKind::on_vertex);
}

TEST(Delaunay3, NearestVerticesAgreeWithBruteForce) {
  for (const auto& set : standard_point_sets_3d(600, 13)) {
    if (set.name.find("1e") != std::string::npos) continue;  // queries need the data's scale
    const Delaunay3 dt(set.xyz);
    Random rng(21);
    double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
    for (std::size_t i = 0; i < set.xyz.size(); ++i) {
      lo[i % 3] = std::min(lo[i % 3], set.xyz[i]);
      hi[i % 3] = std::max(hi[i % 3], set.xyz[i]);
    }
    for (int q = 0; q < 30; ++q) {
      double p[3];
      for (int k = 0; k < 3; ++k) p[k] = q % 3 == 0 ? set.xyz[3 * (q * 17 % 600) + k] : rng.uniform(lo[k] - 1, hi[k] + 1);
      std::vector<std::uint32_t> all;
      for (std::uint32_t v = 0; v < dt.input_size(); ++v)
        if (dt.vertex_of_input()[v] == v) all.push_back(v);
      std::sort(all.begin(), all.end(), [&](std::uint32_t a, std::uint32_t b) {
        const int s = compare_distance3d(p, dt.point(a), dt.point(b));
        return s < 0 || (s == 0 && a < b);
      });
      EXPECT_EQ(dt.nearest_vertex(p[0], p[1], p[2]), all[0]) << set.name;
      const auto k7 = dt.nearest_vertices(p[0], p[1], p[2], 7);
      EXPECT_EQ(k7, std::vector<std::uint32_t>(all.begin(), all.begin() + std::min<std::size_t>(7, all.size())))
          << set.name;
    }
  }
}

}  // namespace
}  // namespace tessera::test
