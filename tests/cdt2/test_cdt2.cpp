// Cdt2 on hand-made and generated planar straight-line graphs, every result checked by the
// library's exact validator (constrained Delaunay property, constraints present, Euler).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "random.hpp"
#include "tessera/cdt2.hpp"
#include "tessera/error.hpp"

namespace tessera::test {
namespace {

void expect_valid(const Cdt2& cdt, const std::string& what) {
  const Validation v = validate(cdt);
  EXPECT_TRUE(v.ok()) << what << ": " << (v.problems.empty() ? "" : v.problems.front())
                      << (v.problems.size() > 1 ? " (and more)" : "");
}

double area_of(const Cdt2& cdt) {
  const auto t = cdt.triangles();
  const auto p = cdt.points();
  double sum = 0;
  for (std::size_t k = 0; k < t.size(); k += 3) {
    const double* a = &p[2 * t[k]];
    const double* b = &p[2 * t[k + 1]];
    const double* c = &p[2 * t[k + 2]];
    sum += 0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]));
  }
  return sum;
}

// A closed polygon's segments over points first..first+count-1.
void add_ring(std::vector<std::uint32_t>& segments, std::uint32_t first, std::uint32_t count) {
  for (std::uint32_t k = 0; k < count; ++k) {
    segments.push_back(first + k);
    segments.push_back(first + (k + 1) % count);
  }
}

void add_square(std::vector<double>& xy, std::vector<std::uint32_t>& segments, double x0, double y0, double side) {
  const std::uint32_t first = static_cast<std::uint32_t>(xy.size() / 2);
  xy.insert(xy.end(), {x0, y0, x0 + side, y0, x0 + side, y0 + side, x0, y0 + side});
  add_ring(segments, first, 4);
}

TEST(Cdt2, SquareWithDiagonalAndInteriorPoints) {
  std::vector<double> xy;
  std::vector<std::uint32_t> seg;
  add_square(xy, seg, 0, 0, 1);
  Random rng(3);
  for (int i = 0; i < 200; ++i) {
    xy.push_back(rng.uniform());
    xy.push_back(rng.uniform());
  }
  seg.insert(seg.end(), {0, 2});
  const Cdt2 cdt(xy, seg);
  expect_valid(cdt, "diagonal");
  EXPECT_NEAR(area_of(cdt), 1.0, 1e-12);
}

TEST(Cdt2, RandomNonCrossingConstraints) {
  // Edges of a Delaunay triangulation never cross: constrain a random subset of those of
  // another point set's triangulation (so they cross the first set's Delaunay edges).
  Random rng(11);
  std::vector<double> xy;
  for (int i = 0; i < 3000; ++i) {
    xy.push_back(rng.uniform());
    xy.push_back(rng.uniform());
  }
  std::vector<double> sub(xy.begin(), xy.begin() + 400);
  const Delaunay2 dt(sub);
  const auto t = dt.triangles();
  std::vector<std::uint32_t> seg;
  for (std::size_t k = 0; k < t.size(); k += 3)
    if (rng.uniform() < 0.3) seg.insert(seg.end(), {t[k], t[k + 1]});
  const Cdt2 cdt(xy, seg);
  expect_valid(cdt, "random constraints");
  EXPECT_TRUE(cdt.report().crossings.empty());
}

TEST(Cdt2, ManyCrossingConstraintsAreSplit) {
  Random rng(5);
  std::vector<double> xy;
  std::vector<std::uint32_t> seg;
  for (std::uint32_t i = 0; i < 120; ++i) {
    xy.push_back(rng.uniform());
    xy.push_back(rng.uniform());
  }
  for (std::uint32_t i = 0; i + 1 < 120; i += 2) seg.insert(seg.end(), {i, i + 1});
  const Cdt2 cdt(xy, seg);
  expect_valid(cdt, "crossings");
  EXPECT_GT(cdt.report().crossings.size(), 50u);
  // A grid of horizontal and vertical segments: every crossing exactly representable.
  std::vector<double> g;
  std::vector<std::uint32_t> gs;
  for (int k = 0; k < 10; ++k) {
    const std::uint32_t f = static_cast<std::uint32_t>(g.size() / 2);
    g.insert(g.end(), {0.0, k + 0.5, 10.0, k + 0.5, k + 0.5, 0.0, k + 0.5, 10.0});
    gs.insert(gs.end(), {f, f + 1, f + 2, f + 3});
  }
  const Cdt2 grid(g, gs);
  expect_valid(grid, "grid");
  EXPECT_EQ(grid.report().crossings.size(), 100u);
}

TEST(Cdt2, CrossingRejectedWhenAsked) {
  const std::vector<double> xy = {0, 0, 1, 1, 0, 1, 1, 0};
  const std::vector<std::uint32_t> seg = {0, 1, 2, 3};
  try {
    const Cdt2 cdt(xy, seg, {}, Cdt2Options{false});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("segments 1 and 0 cross"), std::string::npos) << e.what();
  }
}

TEST(Cdt2, VerticesOnSegmentsAndOverlaps) {
  // Points exactly on a segment split it; collinear overlapping segments merge.
  std::vector<double> xy = {0, 0, 4, 0, 1, 0, 2, 0, 3, 0, 2, 2, 2, -2, 6, 0};
  std::vector<std::uint32_t> seg = {0, 1, 2, 7, 1, 0, 5, 6, 3, 3};
  const Cdt2 cdt(xy, seg);
  expect_valid(cdt, "collinear");
  const auto& r = cdt.report();
  ASSERT_EQ(r.degenerate_segments.size(), 1u);
  EXPECT_EQ(r.degenerate_segments[0], 4u);
  bool duplicate = false, overlap = false;
  for (const auto& m : r.merged_segments) {
    if (m.segment == 2 && m.onto == 0 && m.whole) duplicate = true;
    if (m.segment == 1 && m.onto == 0 && !m.whole) overlap = true;
  }
  EXPECT_TRUE(duplicate);
  EXPECT_TRUE(overlap);
  // Segment 3 (vertical through (2, 0)) crosses at a vertex: no new vertex.
  EXPECT_EQ(cdt.point_count(), xy.size() / 2);
}

TEST(Cdt2, NearCollinearOverlappingSegments) {
  std::vector<double> xy = {0, 0, 1, 1e-17, 0.5, -1e-17, 1.5, 1e-16, 0.25, 3e-17, 0.0, 1.0};
  std::vector<std::uint32_t> seg = {0, 1, 2, 3, 4, 1, 0, 3, 5, 2};
  const Cdt2 cdt(xy, seg);
  expect_valid(cdt, "near collinear");
}

TEST(Cdt2, RepeatedVertexAndTinyAngles) {
  // A polygon listing one vertex twice (as two equal points), and segments meeting at 0.01 degrees.
  std::vector<double> xy = {0, 0, 2, 0, 2, 2, 1, 1, 1, 1, 0, 2};
  std::vector<std::uint32_t> seg;
  add_ring(seg, 0, 6);
  const Cdt2 poly(xy, seg);
  expect_valid(poly, "repeated vertex");
  EXPECT_EQ(poly.vertex_of_input()[4], 3u);
  std::vector<double> fan = {0, 0};
  std::vector<std::uint32_t> fs;
  for (int k = 0; k < 20; ++k) {
    const double a = k * 0.01 * std::numbers::pi / 180;
    fan.push_back(std::cos(a));
    fan.push_back(std::sin(a));
    fs.insert(fs.end(), {0u, static_cast<std::uint32_t>(k + 1)});
  }
  const Cdt2 thin(fan, fs);
  expect_valid(thin, "0.01 degree fan");
}

TEST(Cdt2, HolesBySeedsAndEvenOdd) {
  std::vector<double> xy;
  std::vector<std::uint32_t> seg;
  add_square(xy, seg, 0, 0, 10);
  add_square(xy, seg, 2, 2, 6);   // hole
  add_square(xy, seg, 4, 4, 2);   // island in the hole
  xy.insert(xy.end(), {-5, -5, 15, 15});  // points outside: the hull is larger
  Cdt2 cdt(xy, seg);
  expect_valid(cdt, "nested");
  EXPECT_NEAR(area_of(cdt), 200.0, 1e-9);  // the hull
  cdt.set_domain({DomainRule::enclosed, {}, {}});
  EXPECT_NEAR(area_of(cdt), 100.0, 1e-9);
  cdt.set_domain({DomainRule::enclosed, {3, 3}, {}});
  EXPECT_NEAR(area_of(cdt), 100.0 - 36.0 + 4.0, 1e-9);  // the seed's flood stops at the island
  cdt.set_domain({DomainRule::even_odd, {}, {}});
  EXPECT_NEAR(area_of(cdt), 100.0 - 36.0 + 4.0, 1e-9);
  expect_valid(cdt, "even-odd");
  cdt.set_domain({DomainRule::even_odd, {}, {Region2{1, 1, 7.0, 0.5}, Region2{5, 5, 9.0, -1}}});
  const auto attributes = cdt.triangle_attributes();
  double a7 = 0, a9 = 0;
  const auto t = cdt.triangles();
  for (std::size_t k = 0; k < attributes.size(); ++k) {
    (attributes[k] == 7.0 ? a7 : a9) += 1;
    EXPECT_TRUE(attributes[k] == 7.0 || attributes[k] == 9.0);
  }
  EXPECT_GT(a7, 0);
  EXPECT_GT(a9, 0);
  EXPECT_THROW(cdt.set_domain({DomainRule::enclosed, {100, 100}, {}}), InputError);
}

TEST(Cdt2, SteinerInsertionKeepsConstraints) {
  std::vector<double> xy;
  std::vector<std::uint32_t> seg;
  add_square(xy, seg, 0, 0, 1);
  Cdt2 cdt(xy, seg);
  cdt.set_domain({DomainRule::enclosed, {}, {}});
  Random rng(9);
  for (int i = 0; i < 300; ++i) cdt.insert(rng.uniform(), rng.uniform());
  const std::uint32_t v = cdt.insert(0.5, 0.0);  // on a constrained edge: splits it
  EXPECT_EQ(cdt.raw_vertex_segments()[v], 0u);
  cdt.insert(2.0, 0.5);  // outside: the hull grows, the domain does not
  expect_valid(cdt, "steiner");
  EXPECT_NEAR(area_of(cdt), 1.0, 1e-12);
}

TEST(Cdt2, DegenerateInputs) {
  const Cdt2 empty(std::vector<double>{}, std::vector<std::uint32_t>{});
  EXPECT_TRUE(validate(empty).ok());
  Cdt2 line(std::vector<double>{0, 0, 1, 1, 2, 2}, std::vector<std::uint32_t>{0, 2, 1, 2});
  EXPECT_EQ(line.dimension(), 1);
  EXPECT_TRUE(validate(line).ok());
  line.insert(0, 1);  // leaves the line: rebuilt with triangles and the constraints
  EXPECT_EQ(line.dimension(), 2);
  expect_valid(line, "was collinear");
  EXPECT_THROW(Cdt2(std::vector<double>{0, 0, 1, 1}, std::vector<std::uint32_t>{0, 2}), InputError);
  EXPECT_THROW(Cdt2(std::vector<double>{0, 0, NAN, 1}, std::vector<std::uint32_t>{}), InputError);
}

TEST(Cdt2, SpiralAndComb) {
  // A spiral polyline and a comb with teeth at small angles, inside a box.
  std::vector<double> xy;
  std::vector<std::uint32_t> seg;
  add_square(xy, seg, -20, -20, 40);
  const std::uint32_t first = static_cast<std::uint32_t>(xy.size() / 2);
  for (int k = 0; k < 400; ++k) {
    const double a = 0.1 * k, r = 0.04 * k + 0.1;
    xy.push_back(r * std::cos(a));
    xy.push_back(r * std::sin(a));
    if (k > 0) seg.insert(seg.end(), {first + k - 1, first + k});
  }
  const std::uint32_t comb = static_cast<std::uint32_t>(xy.size() / 2);
  xy.insert(xy.end(), {-19, -19, 19, -19});
  seg.insert(seg.end(), {comb, comb + 1});
  for (int k = 0; k < 30; ++k) {
    const std::uint32_t v = static_cast<std::uint32_t>(xy.size() / 2);
    const double x = -18 + k;
    xy.insert(xy.end(), {x, -19, x + 0.3, -17.0});
    seg.insert(seg.end(), {v, v + 1});
  }
  Cdt2 cdt(xy, seg);
  expect_valid(cdt, "spiral");
  cdt.set_domain({DomainRule::enclosed, {}, {}});
  EXPECT_NEAR(area_of(cdt), 1600.0, 1e-9);
}

}  // namespace
}  // namespace tessera::test
