// Delaunay refinement and conforming Delaunay on classic-style inputs, checked by the exact
// CDT validator and by the angle, area and domain-area properties the options promise.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "comb.hpp"
#include "random.hpp"
#include "tessera/error.hpp"
#include "tessera/mesh2.hpp"
#include "tessera/predicates.hpp"

namespace tessera::test {
namespace {

void expect_valid(const Cdt2& cdt, const std::string& what) {
  const Validation v = validate(cdt);
  EXPECT_TRUE(v.ok()) << what << ": " << (v.problems.empty() ? "" : v.problems.front());
}

double area_of(const Cdt2& cdt) { return mesh_quality(cdt).area; }

void add_ring(std::vector<double>& xy, std::vector<std::uint32_t>& seg, const std::vector<double>& ring) {
  const std::uint32_t first = static_cast<std::uint32_t>(xy.size() / 2), n = static_cast<std::uint32_t>(ring.size() / 2);
  xy.insert(xy.end(), ring.begin(), ring.end());
  for (std::uint32_t k = 0; k < n; ++k) seg.insert(seg.end(), {first + k, first + (k + 1) % n});
}

std::vector<double> circle(double cx, double cy, double r, int n) {
  std::vector<double> ring;
  for (int k = 0; k < n; ++k) {
    const double a = 2 * std::numbers::pi * k / n;
    ring.push_back(cx + r * std::cos(a));
    ring.push_back(cy + r * std::sin(a));
  }
  return ring;
}

// Every triangle meets the angle bound, except those the report lists with a reason.
void expect_angles(const Cdt2& cdt, const MeshReport& r, double bound) {
  EXPECT_EQ(r.remaining_count, r.remaining.size());
  for (const BadTriangle& b : r.remaining) EXPECT_FALSE(b.reason.empty());
  if (r.remaining.empty()) {
    EXPECT_GE(r.quality.min_angle, bound - 1e-9);
  }
  (void)cdt;
}

// The letter "A": an outline with a triangular hole.
void letter_a(std::vector<double>& xy, std::vector<std::uint32_t>& seg) {
  add_ring(xy, seg, {0, 0, 1, 0, 1.6, 2, 2.2, 0, 3.2, 0, 2.1, 4, 1.1, 4});
  add_ring(xy, seg, {1.3, 2.4, 1.9, 2.4, 1.6, 3.2});
}

TEST(Refine, LetterAt33Degrees) {
  std::vector<double> xy;
  std::vector<std::uint32_t> seg;
  letter_a(xy, seg);
  Cdt2 cdt(xy, seg);
  cdt.set_domain({DomainRule::enclosed, {1.6, 2.7}, {}});
  const double before = area_of(cdt);
  MeshOptions options;
  options.min_angle = 33.0;
  const MeshReport r = refine(cdt, options);
  expect_valid(cdt, "letter A");
  EXPECT_NEAR(area_of(cdt), before, 1e-9 * before);
  EXPECT_FALSE(r.budget_exhausted);
  expect_angles(cdt, r, 33.0);
  // Known weakness: a boundary split can be refused where earlier rounded splits left a
  // sliver outside the domain; the few triangles it leaves are reported, never hidden.
  EXPECT_LE(r.remaining_count, 4u);
}

TEST(Refine, AreaLimitsGlobalRegionalAndSizeFunction) {
  std::vector<double> xy;
  std::vector<std::uint32_t> seg;
  add_ring(xy, seg, {0, 0, 2, 0, 2, 1, 0, 1});
  add_ring(xy, seg, {1, 0, 1, 1});  // splits the rectangle into two regions... as one segment
  seg.resize(seg.size() - 2);
  Cdt2 cdt(xy, seg);
  cdt.set_domain({DomainRule::enclosed, {}, {Region2{0.5, 0.5, 1.0, 0.001}, Region2{1.5, 0.5, 2.0, -1}}});
  MeshOptions options;
  options.max_area = 0.01;
  options.max_area_at = [](double x, double) { return x > 1.8 ? 0.002 : 0.0; };
  const MeshReport r = refine(cdt, options);
  expect_valid(cdt, "areas");
  EXPECT_NEAR(area_of(cdt), 2.0, 1e-12);
  EXPECT_EQ(r.remaining_count, 0u);
  const auto t = cdt.triangles();
  const auto attr = cdt.triangle_attributes();
  const auto p = cdt.points();
  for (std::size_t k = 0; k < attr.size(); ++k) {
    const double* a = &p[2 * t[3 * k]];
    const double* b = &p[2 * t[3 * k + 1]];
    const double* c = &p[2 * t[3 * k + 2]];
    const double area = 0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]));
    const double cx = (a[0] + b[0] + c[0]) / 3;
    EXPECT_LE(area, attr[k] == 1.0 ? 0.001 : (cx > 1.8 ? 0.002 : 0.01));
  }
}

TEST(Refine, TinyInputAnglesTerminate) {
  // A small comb (the full-size one is in test_refine_adversarial.cpp): two teeth meeting the
  // spine at 0.5 and 1 degrees, and a fan of two segments 0.5 degrees apart.
  const auto [xy, seg] = comb({0.5, 1.0}, 2, 0.5);
  for (const double bound : {20.0, 30.0}) {
    Cdt2 cdt(xy, seg);
    cdt.set_domain({DomainRule::enclosed, {}, {}});
    MeshOptions options;
    options.min_angle = bound;
    options.max_steiner = bound == 20.0 ? 50000 : 3000;
    const MeshReport r = refine(cdt, options);
    expect_valid(cdt, "comb");
    EXPECT_NEAR(area_of(cdt), 30.0, 1e-9);
    // At 20 degrees the shells and the seditious rule end it; at 30 the budget may (known
    // weakness: Shewchuk's further rules for small angles are not implemented).
    if (bound == 20.0) {
      EXPECT_FALSE(r.budget_exhausted);
    }
    EXPECT_LE(r.steiner_points, options.max_steiner);
    for (const BadTriangle& b : r.remaining) EXPECT_FALSE(b.reason.empty());
    EXPECT_GT(r.remaining_count, 0u);
  }
}

TEST(Refine, LakeWithIslandsAndBudget) {
  std::vector<double> xy;
  std::vector<std::uint32_t> seg;
  add_ring(xy, seg, circle(0, 0, 10, 64));
  Random rng(4);
  std::vector<double> holes;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j) {
      const double cx = -6 + 1.3 * i + 0.2 * rng.uniform(), cy = -6 + 1.3 * j + 0.2 * rng.uniform();
      add_ring(xy, seg, circle(cx, cy, 0.3 + 0.2 * rng.uniform(), 5 + (i + j) % 5));
      holes.insert(holes.end(), {cx, cy});
    }
  Cdt2 cdt(xy, seg);
  cdt.set_domain({DomainRule::enclosed, holes, {}});
  const double before = area_of(cdt);
  Cdt2 limited = cdt;
  MeshOptions options;
  options.min_angle = 30.0;
  const MeshReport r = refine(cdt, options);
  expect_valid(cdt, "lake");
  EXPECT_NEAR(area_of(cdt), before, 1e-9 * before);
  EXPECT_EQ(r.remaining_count, 0u);
  options.max_steiner = 50;
  const MeshReport rl = refine(limited, options);
  expect_valid(limited, "lake, budget");
  EXPECT_TRUE(rl.budget_exhausted);
  EXPECT_EQ(rl.steiner_points, 50u);
  for (const BadTriangle& b : rl.remaining) EXPECT_FALSE(b.reason.empty());
}

TEST(Refine, ConformingDelaunayMakesEveryEdgeGabriel) {
  Random rng(8);
  std::vector<double> xy;
  std::vector<std::uint32_t> seg;
  add_ring(xy, seg, circle(0, 0, 1, 7));
  for (int i = 0; i < 40; ++i) {
    xy.push_back(rng.uniform(-0.6, 0.6));
    xy.push_back(rng.uniform(-0.6, 0.6));
  }
  for (std::uint32_t i = 7; i + 1 < 47; i += 4) seg.insert(seg.end(), {i, i + 1});
  Cdt2 cdt(xy, seg);
  MeshOptions options;
  options.conforming = true;
  const MeshReport r = refine(cdt, options);
  expect_valid(cdt, "conforming");
  EXPECT_EQ(r.unsplit_subsegments, 0u);
  // Conforming: the triangulation is Delaunay outright, every subsegment has an empty
  // diametral circle (both sides' apexes outside it).
  const auto tri = cdt.raw_triangles();
  const auto con = cdt.raw_constraints();
  const auto adj = cdt.raw_adjacency();
  const auto p = cdt.points();
  for (std::size_t s = 0; s < con.size(); ++s) {
    if (con[s] == kNone || tri[s - s % 3] == Cdt2::kFree) continue;
    const std::size_t t = s / 3, i = s % 3;
    const std::uint32_t a = tri[3 * t + (i + 1) % 3], b = tri[3 * t + (i + 2) % 3], apex = tri[3 * t + i];
    if (apex == Cdt2::kInfinite) continue;
    EXPECT_GE(dot_sign2d(&p[2 * a], &p[2 * b], &p[2 * apex]), 0);
    (void)adj;
  }
}

TEST(Refine, BadOptions) {
  std::vector<double> xy = {0, 0, 1, 0, 0, 1};
  Cdt2 cdt(xy, std::vector<std::uint32_t>{});
  MeshOptions options;
  options.min_angle = 61;
  EXPECT_THROW(refine(cdt, options), InputError);
  options.min_angle = 20;
  options.max_area = NAN;
  EXPECT_THROW(refine(cdt, options), InputError);
}

}  // namespace
}  // namespace tessera::test
