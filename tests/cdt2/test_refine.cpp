// Delaunay refinement and conforming Delaunay on classic-style inputs, checked by the exact
// CDT validator and by the angle, area and domain-area properties the options promise.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <stdexcept>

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

struct Named {
  std::string name;
  std::vector<double> xy;
  std::vector<std::uint32_t> seg;
  Domain2 domain{DomainRule::enclosed, {}, {}};
};

// Ordinary inputs: no input angle below 33.4 degrees.
std::vector<Named> ordinary_inputs() {
  std::vector<Named> all;
  Named a{"letter A", {}, {}, {DomainRule::enclosed, {1.6, 2.7}, {}}};
  letter_a(a.xy, a.seg);  // 33.4 degrees between the legs
  all.push_back(a);
  Named spiral{"spiral", {}, {}, {}};
  add_ring(spiral.xy, spiral.seg, {-20, -20, 20, -20, 20, 20, -20, 20});
  const auto first = static_cast<std::uint32_t>(spiral.xy.size() / 2);
  for (std::uint32_t k = 0; k < 400; ++k) {  // an open polyline: both ends dangle
    const double angle = 0.1 * k, r = 0.04 * k + 0.1;
    spiral.xy.insert(spiral.xy.end(), {r * std::cos(angle), r * std::sin(angle)});
    if (k > 0) spiral.seg.insert(spiral.seg.end(), {first + k - 1, first + k});
  }
  all.push_back(spiral);
  Named lake{"lake", {}, {}, {}};
  add_ring(lake.xy, lake.seg, circle(0, 0, 10, 64));
  Random rng(4);
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j) {
      const double cx = -6 + 1.3 * i + 0.2 * rng.uniform(), cy = -6 + 1.3 * j + 0.2 * rng.uniform();
      add_ring(lake.xy, lake.seg, circle(cx, cy, 0.3 + 0.2 * rng.uniform(), 5 + (i + j) % 5));
      lake.domain.holes.insert(lake.domain.holes.end(), {cx, cy});
    }
  all.push_back(lake);
  Named holes{"polygon with holes", {}, {}, {}};
  add_ring(holes.xy, holes.seg, {0, 0, 7.3, 0, 10, 4.1, 8.2, 9.7, 1.3, 8.8, -1.7, 4.4});
  add_ring(holes.xy, holes.seg, {1.1, 1.3, 2.9, 1.1, 2.7, 2.9, 1.2, 2.6});
  add_ring(holes.xy, holes.seg, {5.5, 1.5, 7.1, 2.2, 5.9, 3.3});
  add_ring(holes.xy, holes.seg, circle(4.3, 6.1, 1.7, 7));
  add_ring(holes.xy, holes.seg, circle(7.6, 6.3, 0.9, 11));
  holes.domain.holes = {2, 2, 6.1, 2.3, 4.3, 6.1, 7.6, 6.3};
  all.push_back(holes);
  return all;
}

TEST(Refine, OrdinaryInputsReach33DegreesAnd34Terminates) {
  // The letter A used to keep 2 bad triangles at 33 degrees: split points rounded off their
  // boundary segment left slivers outside the domain too thin to take the next split point
  // there; the subsegment is now re-routed through a point inside the triangle beside it.
  for (const Named& input : ordinary_inputs())
    for (const double bound : {33.0, 34.0}) {
      const std::string what = input.name + " at " + std::to_string(bound);
      Cdt2 cdt(input.xy, input.seg);
      cdt.set_domain(input.domain);
      const double before = area_of(cdt);
      MeshOptions options;
      options.min_angle = bound;
      options.max_steiner = 100000;  // a failure to terminate shows as the budget, not a hang
      const MeshReport r = refine(cdt, options);
      expect_valid(cdt, what);
      EXPECT_NEAR(area_of(cdt), before, 1e-9 * before) << what;
      EXPECT_FALSE(r.budget_exhausted) << what;
      EXPECT_EQ(r.remaining_count, 0u) << what << ": " << (r.remaining.empty() ? "" : r.remaining.front().reason);
      EXPECT_GE(r.quality.min_angle, bound - 1e-9) << what;
      expect_angles(cdt, r, bound);
    }
}

// The test inputs with the square with a circular hole: the measurement harness below and
// the high-angle tests.
std::vector<Named> measured_inputs() {
  std::vector<Named> all = ordinary_inputs();
  Named square{"square with hole", {}, {}, {DomainRule::enclosed, {0.5, 0.5}, {}}};
  add_ring(square.xy, square.seg, {0, 0, 1, 0, 1, 1, 0, 1});
  add_ring(square.xy, square.seg, circle(0.5, 0.5, 0.25, 200));
  all.push_back(square);
  return all;
}

// Every input at every bound ends by itself (the budgets are far above what is used) with a
// valid mesh; the printed counts are the table of docs/cpp.md
// (test_refine --gtest_filter='*EveryBoundEndsByItself*'; TESSERA_COUNT_BOUNDS="20.7 33"
// picks the bounds).
TEST(Refine, EveryBoundEndsByItself) {
  std::vector<double> bounds = {20.7, 30.0, 33.0, 34.0, 35.0, 40.0, 45.0, 60.0};
  if (const char* chosen = std::getenv("TESSERA_COUNT_BOUNDS")) {
    bounds.clear();
    for (char* end = nullptr;; chosen = end) {
      const double b = std::strtod(chosen, &end);
      if (end == chosen) break;
      bounds.push_back(b);
    }
  }
  for (const Named& input : measured_inputs())
    for (const double bound : bounds) {
      Cdt2 cdt(input.xy, input.seg);
      cdt.set_domain(input.domain);
      MeshOptions options;
      options.min_angle = bound;
      options.max_steiner = 300000;
      const MeshReport r = refine(cdt, options);
      EXPECT_FALSE(r.budget_exhausted) << input.name << " at " << bound;
      EXPECT_TRUE(validate(cdt).ok()) << input.name << " at " << bound;
      std::printf("%-20s %5.1f triangles %8zu steiner %8zu remaining %6zu budget %d min %.2f\n", input.name.c_str(),
                  bound, r.quality.triangles, r.steiner_points, r.remaining_count, r.budget_exhausted ? 1 : 0,
                  r.quality.min_angle);
    }
  // The combs of TinyInputAnglesTerminate (small) and test_refine_adversarial (full), with
  // their budgets there.
  for (const bool full : {false, true}) {
    const auto [xy, seg] = full ? comb({0.01, 0.2, 0.4, 0.6, 0.8, 1.0}, 4, 0.01) : comb({0.5, 1.0}, 2, 0.5);
    for (const double bound : bounds) {
      Cdt2 cdt(xy, seg);
      cdt.set_domain({DomainRule::enclosed, {}, {}});
      MeshOptions options;
      options.min_angle = bound;
      options.max_steiner = full ? 200000 : 50000;
      const MeshReport r = refine(cdt, options);
      EXPECT_FALSE(r.budget_exhausted) << (full ? "full" : "small") << " comb at " << bound;
      EXPECT_TRUE(validate(cdt).ok()) << (full ? "full" : "small") << " comb at " << bound;
      std::printf("%-20s %5.1f triangles %8zu steiner %8zu remaining %6zu budget %d min %.2f\n",
                  full ? "comb (full)" : "comb (small)", bound, r.quality.triangles, r.steiner_points,
                  r.remaining_count, r.budget_exhausted ? 1 : 0, r.quality.min_angle);
    }
  }
}

TEST(Refine, BoundsBeyondTheGuaranteeTerminateWithReasons) {
  // Above 34 degrees refinement used to run until the Steiner budget (23 GB for the letter A
  // at 40 with none). Now, with no budget: it ends, with at most a few times the vertices the
  // 34 degree mesh has, the mesh valid, no angle below the 34 degree mesh's smallest, and
  // every triangle under the bound listed with a reason.
  for (const Named& input : measured_inputs()) {
    std::size_t at34 = 0;
    double min34 = 0;
    for (const double bound : {34.0, 40.0, 45.0, 60.0}) {
      const std::string what = input.name + " at " + std::to_string(bound);
      Cdt2 cdt(input.xy, input.seg);
      cdt.set_domain(input.domain);
      const double before = area_of(cdt);
      MeshOptions options;
      options.min_angle = bound;
      const MeshReport r = refine(cdt, options);
      expect_valid(cdt, what);
      EXPECT_NEAR(area_of(cdt), before, 1e-9 * before) << what;
      EXPECT_FALSE(r.budget_exhausted) << what;
      if (bound == 34.0) {
        at34 = cdt.point_count();
        min34 = r.quality.min_angle;
        continue;
      }
      EXPECT_LT(cdt.point_count(), 3 * at34) << what;
      EXPECT_GE(r.quality.min_angle, std::min(min34, 34.0) - 1e-9) << what;
      // Every triangle below the bound is counted, and listed with a reason while the list
      // (1000) holds them.
      const bool all_listed = r.remaining_count == r.remaining.size();
      if (!all_listed) {
        EXPECT_EQ(r.remaining.size(), 1000u) << what;
      }
      std::size_t listed_bad = 0, below = 0;
      const auto tri = cdt.triangles();
      const auto p = cdt.points();
      std::vector<std::array<std::uint32_t, 3>> listed;
      for (const BadTriangle& b : r.remaining) {
        EXPECT_FALSE(b.reason.empty()) << what;
        EXPECT_EQ(b.reason.find("budget"), std::string::npos) << what << ": " << b.reason;
        std::array<std::uint32_t, 3> v = {b.vertices[0], b.vertices[1], b.vertices[2]};
        std::sort(v.begin(), v.end());
        listed.push_back(v);
      }
      std::sort(listed.begin(), listed.end());
      for (std::size_t t = 0; t < tri.size(); t += 3) {
        std::array<std::uint32_t, 3> v = {tri[t], tri[t + 1], tri[t + 2]};
        const double* a = &p[2 * std::size_t{v[0]}];
        const double* b = &p[2 * std::size_t{v[1]}];
        const double* c = &p[2 * std::size_t{v[2]}];
        auto angle = [](const double* o, const double* x, const double* y) {
          const double ux = x[0] - o[0], uy = x[1] - o[1], wx = y[0] - o[0], wy = y[1] - o[1];
          return std::atan2(std::abs(ux * wy - uy * wx), ux * wx + uy * wy) * 180 / std::numbers::pi;
        };
        const double smallest = std::min({angle(a, b, c), angle(b, c, a), angle(c, a, b)});
        std::sort(v.begin(), v.end());
        if (smallest < bound - 1e-6) ++below;
        if (std::binary_search(listed.begin(), listed.end(), v)) {
          ++listed_bad;
        } else if (all_listed) {
          EXPECT_GE(smallest, bound - 1e-6) << what << ": triangle " << v[0] << " " << v[1] << " " << v[2];
        }
      }
      EXPECT_EQ(listed_bad, r.remaining.size()) << what;
      EXPECT_LE(below, r.remaining_count) << what;
      if (bound == 60.0) {
        EXPECT_GT(r.remaining_count, 0u) << what;
      }
    }
  }
}

TEST(Refine, SmallFeaturesFirstKeepTheMeshSmall) {
  // The square with a circular hole of 200 segments at 33 degrees: the shortest-edge-first
  // queue with off-centers makes about 1/5 of the triangles a FIFO queue of circumcenters made.
  std::vector<double> xy;
  std::vector<std::uint32_t> seg;
  add_ring(xy, seg, {0, 0, 1, 0, 1, 1, 0, 1});
  add_ring(xy, seg, circle(0.5, 0.5, 0.25, 200));
  Cdt2 cdt(xy, seg);
  cdt.set_domain({DomainRule::enclosed, {0.5, 0.5}, {}});
  MeshOptions options;
  options.min_angle = 33.0;
  const MeshReport r = refine(cdt, options);
  expect_valid(cdt, "square with a hole");
  EXPECT_EQ(r.remaining_count, 0u);
  EXPECT_GE(r.quality.min_angle, 33.0 - 1e-9);
  // Lower bound: the 200 hole edges and 4 corners need triangles of their size at least.
  EXPECT_GT(r.quality.triangles, 400u);
  EXPECT_LT(r.quality.triangles, 4000u);
}

// The constrained edges of the domain's boundary, and all of them, as sorted vertex pairs.
std::vector<std::pair<std::uint32_t, std::uint32_t>> constrained_pairs(const Cdt2& cdt, bool boundary_only) {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> out;
  const auto tri = cdt.tds().raw_triangles();
  const auto con = cdt.raw_constraints();
  const auto adj = cdt.tds().raw_adjacency();
  const auto reg = cdt.raw_regions();
  for (std::size_t s = 0; s < con.size(); ++s) {
    if (con[s] == kNone || tri[s - s % 3] == kFree) continue;
    const std::size_t t = s / 3, i = s % 3;
    const std::uint32_t a = tri[3 * t + (i + 1) % 3], b = tri[3 * t + (i + 2) % 3];
    if (a > b) continue;
    if (boundary_only && (reg[t] >= 0) == (reg[adj[s] >> 2] >= 0)) continue;
    out.emplace_back(a, b);
  }
  std::sort(out.begin(), out.end());
  return out;
}

TEST(Refine, NoSteinerPointsOnBoundaryOrOnAnySegment) {
  // Triangle's -Y and -YY: a square with a square hole and an interior segment.
  std::vector<double> xy;
  std::vector<std::uint32_t> seg;
  add_ring(xy, seg, {0, 0, 4, 0, 4, 4, 0, 4});
  add_ring(xy, seg, {1.5, 1.5, 2.5, 1.5, 2.5, 2.5, 1.5, 2.5});
  add_ring(xy, seg, {0.3, 3.0, 3.7, 3.5});  // an interior segment (its ring's closing edge repeats it)
  seg.resize(seg.size() - 2);
  for (const auto splits : {MeshOptions::SegmentSplits::all, MeshOptions::SegmentSplits::interior_only,
                            MeshOptions::SegmentSplits::none}) {
    Cdt2 cdt(xy, seg);
    cdt.set_domain({DomainRule::enclosed, {2, 2}, {}});
    const auto boundary_before = constrained_pairs(cdt, true);
    const auto all_before = constrained_pairs(cdt, false);
    MeshOptions options;
    options.min_angle = 30.0;
    options.max_area = 0.05;
    options.segment_splits = splits;
    const MeshReport r = refine(cdt, options);
    expect_valid(cdt, "kept segments");
    EXPECT_NEAR(area_of(cdt), 15.0, 1e-9);
    EXPECT_FALSE(r.budget_exhausted);
    EXPECT_GT(r.steiner_points, 0u);
    const auto boundary_after = constrained_pairs(cdt, true);
    const auto all_after = constrained_pairs(cdt, false);
    if (splits == MeshOptions::SegmentSplits::all) {
      EXPECT_GT(boundary_after.size(), boundary_before.size());
    } else {
      EXPECT_EQ(boundary_after, boundary_before);  // not one boundary edge split
    }
    if (splits == MeshOptions::SegmentSplits::none) {
      EXPECT_EQ(all_after, all_before);
    } else {
      EXPECT_GT(all_after.size(), all_before.size());  // the interior segment is split
    }
    // No Steiner point lies on a kept segment; what stays bad says why.
    const auto on = cdt.raw_vertex_segments();
    for (std::size_t v = xy.size() / 2; v < cdt.point_count(); ++v) {
      if (splits == MeshOptions::SegmentSplits::none) {
        EXPECT_EQ(on[v], kNone);
      }
      if (splits == MeshOptions::SegmentSplits::interior_only) {
        EXPECT_TRUE(on[v] == kNone || on[v] == 8u) << v;  // segment 8: the interior one
      }
    }
    for (const BadTriangle& b : r.remaining) EXPECT_FALSE(b.reason.empty());
  }
}

TEST(Refine, KeptBoundaryLeavesTrianglesReportedWithTheReason) {
  // A long thin rectangle with -YY: the triangles along its long sides cannot be improved
  // without points on them; each is reported, naming the subsegment in the way.
  std::vector<double> xy;
  std::vector<std::uint32_t> seg;
  add_ring(xy, seg, {0, 0, 10, 0, 10, 1, 0, 1});
  Cdt2 cdt(xy, seg);
  cdt.set_domain({DomainRule::enclosed, {}, {}});
  MeshOptions options;
  options.min_angle = 30.0;
  options.segment_splits = MeshOptions::SegmentSplits::none;
  const MeshReport r = refine(cdt, options);
  expect_valid(cdt, "thin rectangle");
  EXPECT_FALSE(r.budget_exhausted);
  EXPECT_EQ(cdt.constrained_edges().size(), 8u);  // the 4 sides, whole
  ASSERT_GT(r.remaining_count, 0u);
  for (const BadTriangle& b : r.remaining) EXPECT_NE(b.reason.find("may not be split"), std::string::npos) << b.reason;
}

TEST(Refine, VertexAttributesAreInterpolatedLinearly) {
  // Two attributes per input point: a linear function (reproduced exactly by linear
  // interpolation, so every Steiner point must carry its value there) and arbitrary values
  // (the input points keep them bit for bit; Steiner points get convex combinations).
  std::vector<double> xy;
  std::vector<std::uint32_t> seg;
  letter_a(xy, seg);
  xy.insert(xy.end(), {2.0, 0.5, 1.0, 3.9});  // and two crossing segments: crossing vertices
  seg.insert(seg.end(), {10, 11, 0, 4});
  const std::size_t n = xy.size() / 2;
  auto linear = [](const double* p) { return 2 * p[0] - 3 * p[1] + 1; };
  std::vector<double> attributes;
  Random rng(12);
  double lo = INFINITY, hi = -INFINITY;
  for (std::size_t v = 0; v < n; ++v) {
    const double arbitrary = rng.uniform(-5, 5);
    lo = std::min(lo, arbitrary);
    hi = std::max(hi, arbitrary);
    attributes.insert(attributes.end(), {linear(&xy[2 * v]), arbitrary});
  }
  Cdt2 cdt(xy, seg);
  ASSERT_FALSE(cdt.report().crossings.empty());
  cdt.set_vertex_attributes(2, attributes);
  cdt.set_domain({DomainRule::enclosed, {1.6, 2.7}, {}});
  MeshOptions options;
  options.min_angle = 30.0;
  options.max_area = 0.05;
  const MeshReport r = refine(cdt, options);
  expect_valid(cdt, "attributes");
  ASSERT_GT(r.steiner_points, 20u);
  ASSERT_EQ(cdt.attribute_count(), 2u);
  const auto a = cdt.vertex_attributes();
  const auto p = cdt.points();
  ASSERT_EQ(a.size(), 2 * cdt.point_count());
  for (std::size_t v = 0; v < n; ++v) {
    EXPECT_EQ(a[2 * v], attributes[2 * v]);
    EXPECT_EQ(a[2 * v + 1], attributes[2 * v + 1]);
  }
  for (std::size_t v = n; v < cdt.point_count(); ++v) {
    EXPECT_NEAR(a[2 * v], linear(&p[2 * v]), 1e-12) << v;
    EXPECT_GE(a[2 * v + 1], lo - 1e-12) << v;
    EXPECT_LE(a[2 * v + 1], hi + 1e-12) << v;
  }
  EXPECT_THROW(cdt.set_vertex_attributes(2, std::vector<double>(3, 0.0)), InputError);
  std::vector<double> bad = attributes;
  bad[5] = NAN;
  Cdt2 fresh(xy, seg);
  EXPECT_THROW(fresh.set_vertex_attributes(2, bad), InputError);
  EXPECT_THROW(cdt.set_vertex_attributes(2, attributes), std::logic_error);  // Steiner points already in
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
  for (const double bound : {20.0, 30.0, 45.0}) {
    Cdt2 cdt(xy, seg);
    cdt.set_domain({DomainRule::enclosed, {}, {}});
    MeshOptions options;
    options.min_angle = bound;
    if (bound != 45.0) options.max_steiner = bound == 20.0 ? 50000 : 3000;
    const MeshReport r = refine(cdt, options);
    expect_valid(cdt, "comb");
    EXPECT_NEAR(area_of(cdt), 30.0, 1e-9);
    // At 20 degrees the shells and the seditious rule end it; at 30 the budget may (known
    // weakness: Shewchuk's further rules for small angles are not implemented).
    if (bound != 30.0) {
      EXPECT_FALSE(r.budget_exhausted);  // 45: no budget, the refinement floor ends it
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
  const auto tri = cdt.tds().raw_triangles();
  const auto con = cdt.raw_constraints();
  const auto adj = cdt.tds().raw_adjacency();
  const auto p = cdt.points();
  for (std::size_t s = 0; s < con.size(); ++s) {
    if (con[s] == kNone || tri[s - s % 3] == kFree) continue;
    const std::size_t t = s / 3, i = s % 3;
    const std::uint32_t a = tri[3 * t + (i + 1) % 3], b = tri[3 * t + (i + 2) % 3], apex = tri[3 * t + i];
    if (apex == kInfinite) continue;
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
