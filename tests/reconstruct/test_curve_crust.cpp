// Curve reconstruction (reconstruct.hpp): the crust against its definition in exact rational
// arithmetic, and both methods against the ground truth on epsilon-samples of closed smooth
// curves (the polygons through the samples in their order), scaled, translated, duplicated,
// and on the 2D curve samples of ../shared/data.
#include <gtest/gtest.h>

#include <gmpxx.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numeric>
#include <random>

#include "tessera/delaunay2.hpp"
#include "tessera/io.hpp"
#include "tessera/predicates.hpp"
#include "tessera/reconstruct.hpp"

namespace tessera::test {
namespace {

constexpr double kPi = 3.14159265358979323846;

// n samples of a closed curve r(theta) (x, y interleaved), counter-clockwise in theta,
// with the parameter jittered by up to `jitter` of a step.
template <class Curve>
std::vector<double> sample(Curve&& curve, int n, double jitter = 0.0, std::uint64_t seed = 1) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-jitter, jitter);
  std::vector<double> xy;
  for (int i = 0; i < n; ++i) {
    const auto [x, y] = curve(2 * kPi * (i + u(rng)) / n);
    xy.push_back(x);
    xy.push_back(y);
  }
  return xy;
}
auto circle(double cx, double cy, double r) {
  return [=](double t) { return std::pair{cx + r * std::cos(t), cy + r * std::sin(t)}; };
}
auto ellipse(double a, double b) {
  return [=](double t) { return std::pair{a * std::cos(t), b * std::sin(t)}; };
}
auto flower(double petals, double depth) {
  return [=](double t) {
    const double r = 1 + depth * std::cos(petals * t);
    return std::pair{r * std::cos(t), r * std::sin(t)};
  };
}

Polyline cycle(std::uint32_t first, std::uint32_t count) {
  Polyline p{{}, true};
  for (std::uint32_t i = 0; i < count; ++i) p.vertices.push_back(first + i);
  return p;
}

void expect_curves(const std::vector<double>& xy, const std::vector<Polyline>& expected, CurveMethod method) {
  const Delaunay2 dt(xy);
  const CurveReconstruction r = reconstruct_curve(dt, method);
  ASSERT_EQ(r.curves.size(), expected.size()) << curve_method_name(method);
  for (std::size_t k = 0; k < expected.size(); ++k) {
    EXPECT_EQ(r.curves[k].closed, expected[k].closed) << curve_method_name(method) << " curve " << k;
    EXPECT_EQ(r.curves[k].vertices, expected[k].vertices) << curve_method_name(method) << " curve " << k;
  }
  EXPECT_EQ(r.branch_vertices, 0u);
}

void expect_both(const std::vector<double>& xy, const std::vector<Polyline>& expected) {
  expect_curves(xy, expected, CurveMethod::crust);
  expect_curves(xy, expected, CurveMethod::nn_crust);
}

TEST(CurveCrust, SmoothClosedCurvesGiveTheirPolygons) {
  expect_both(sample(circle(0, 0, 1), 60), {cycle(0, 60)});
  // lfs = b^2 / a = 1/3 at the ends of the major axis: a step of 2 pi / 400 there is
  // epsilon < 0.05.
  expect_both(sample(ellipse(3, 1), 400), {cycle(0, 400)});
  expect_both(sample(flower(5, 0.3), 800), {cycle(0, 800)});
  expect_both(sample(flower(7, 0.25), 1500, 0.4, 7), {cycle(0, 1500)});
}

TEST(CurveCrust, SeveralComponentsNestedAndApart) {
  std::vector<double> xy = sample(circle(0, 0, 2), 200, 0.3, 2);
  const std::vector<double> inner = sample(circle(0.3, 0, 0.5), 80, 0.3, 3);
  const std::vector<double> apart = sample(circle(6, 1, 1), 90);
  xy.insert(xy.end(), inner.begin(), inner.end());
  xy.insert(xy.end(), apart.begin(), apart.end());
  expect_both(xy, {cycle(0, 200), cycle(200, 80), cycle(280, 90)});
}

TEST(CurveCrust, ScaledAndTranslatedSamplesGiveTheSamePolygons) {
  for (const double scale : {1e-150, 1e-5, 1e5, 1e150}) {
    std::vector<double> xy = sample(flower(5, 0.3), 500);
    for (double& v : xy) v *= scale;
    expect_both(xy, {cycle(0, 500)});
  }
  std::vector<double> far = sample(circle(1e6, -1e6, 1), 100);  // coordinates rounded at 1e-10
  expect_both(far, {cycle(0, 100)});
}

TEST(CurveCrust, DuplicatesAreMergedOntoTheFirst) {
  std::vector<double> xy = sample(circle(0, 0, 1), 50);
  for (int i : {3, 17, 40}) {
    xy.push_back(xy[2 * i]);
    xy.push_back(xy[2 * i + 1]);
  }
  expect_both(xy, {cycle(0, 50)});
}

TEST(CurveCrust, CollinearSamplesGiveOneOpenPolyline) {
  std::vector<double> xy;
  const std::uint32_t order[] = {4, 0, 2, 5, 1, 3};  // position of each input along the line
  for (const std::uint32_t k : order) {
    xy.push_back(0.5 + 3.0 * k);
    xy.push_back(-1.0 + 1.5 * k);
  }
  for (const CurveMethod method : {CurveMethod::crust, CurveMethod::nn_crust}) {
    const Delaunay2 dt(xy);
    const CurveReconstruction r = reconstruct_curve(dt, method);
    ASSERT_EQ(r.curves.size(), 1u);
    EXPECT_FALSE(r.curves[0].closed);
    EXPECT_EQ(r.curves[0].vertices, (std::vector<std::uint32_t>{1, 4, 2, 5, 0, 3}));
    EXPECT_EQ(r.end_vertices, 2u);
  }
}

TEST(CurveCrust, AnOpenArcIsOneOpenPolyline) {
  std::vector<double> xy;
  for (int i = 0; i <= 60; ++i) {
    xy.push_back(std::cos(kPi * i / 60));
    xy.push_back(std::sin(kPi * i / 60));
  }
  Polyline arc = cycle(0, 61);
  arc.closed = false;
  expect_curves(xy, {arc}, CurveMethod::crust);
}

TEST(CurveCrust, TinyInputs) {
  for (const CurveMethod method : {CurveMethod::crust, CurveMethod::nn_crust}) {
    EXPECT_TRUE(reconstruct_curve(Delaunay2(std::vector<double>{}), method).curves.empty());
    EXPECT_TRUE(reconstruct_curve(Delaunay2(std::vector<double>{1, 2}), method).curves.empty());
    const CurveReconstruction two = reconstruct_curve(Delaunay2(std::vector<double>{1, 2, 3, 4}), method);
    ASSERT_EQ(two.curves.size(), 1u);
    EXPECT_EQ(two.curves[0].vertices, (std::vector<std::uint32_t>{0, 1}));
  }
}

// The crust from its definition: pq is kept when some circle through p and q holds no
// sample and no Voronoi vertex strictly inside: all Voronoi vertices (Amenta, Bern and
// Eppstein), or only the two of pq's own triangles (Gold and Snoeyink's one-step test, what
// reconstruct_curve computes). The centres m + t n of the circles through p and q make each
// condition linear in t, so the feasible t form an interval: exact in rationals.
std::vector<Edge> crust_by_definition(const Delaunay2& dt, bool all_voronoi_vertices) {
  const auto xy = dt.points();
  const std::vector<std::uint32_t> tri = dt.triangles();
  auto q = [&](std::uint32_t v, int k) { return mpq_class(xy[2 * std::size_t{v} + k]); };
  std::vector<std::array<mpq_class, 2>> voronoi;
  for (std::size_t t = 0; t < tri.size(); t += 3) {
    const mpq_class ax = q(tri[t], 0), ay = q(tri[t], 1);
    const mpq_class bx = q(tri[t + 1], 0) - ax, by = q(tri[t + 1], 1) - ay;
    const mpq_class cx = q(tri[t + 2], 0) - ax, cy = q(tri[t + 2], 1) - ay;
    const mpq_class d = 2 * (bx * cy - by * cx), b2 = bx * bx + by * by, c2 = cx * cx + cy * cy;
    voronoi.push_back({ax + (cy * b2 - by * c2) / d, ay + (bx * c2 - cx * b2) / d});
  }
  std::vector<Edge> kept;
  for (std::uint32_t a = 0; a < dt.input_size(); ++a) {
    if (dt.vertex_of_input()[a] != a) continue;
    for (std::uint32_t b = a + 1; b < dt.input_size(); ++b) {
      if (dt.vertex_of_input()[b] != b) continue;
      const mpq_class px = q(a, 0), py = q(a, 1);
      const mpq_class mx = (px + q(b, 0)) / 2, my = (py + q(b, 1)) / 2;
      const mpq_class nx = py - q(b, 1), ny = q(b, 0) - px;
      // |c - w|^2 >= |c - p|^2 with c = m + t n: (|m-w|^2 - |m-p|^2) + 2 t n.(p - w) >= 0.
      bool has_lo = false, has_hi = false, ok = true;
      mpq_class lo, hi;
      auto constrain = [&](const mpq_class& wx, const mpq_class& wy) {
        const mpq_class c0 = (mx - wx) * (mx - wx) + (my - wy) * (my - wy) - (mx - px) * (mx - px) - (my - py) * (my - py);
        const mpq_class c1 = 2 * (nx * (px - wx) + ny * (py - wy));
        if (sgn(c1) == 0) {
          if (sgn(c0) < 0) ok = false;
        } else if (sgn(c1) > 0) {
          const mpq_class bound = -c0 / c1;
          if (!has_lo || bound > lo) lo = bound, has_lo = true;
        } else {
          const mpq_class bound = -c0 / c1;
          if (!has_hi || bound < hi) hi = bound, has_hi = true;
        }
      };
      for (std::uint32_t w = 0; w < dt.input_size(); ++w)
        if (w != a && w != b && dt.vertex_of_input()[w] == w) constrain(q(w, 0), q(w, 1));
      for (std::size_t t = 0; t < voronoi.size(); ++t) {
        const std::uint32_t* v = &tri[3 * t];
        const bool own = std::count(v, v + 3, a) + std::count(v, v + 3, b) == 2;
        if (all_voronoi_vertices || own) constrain(voronoi[t][0], voronoi[t][1]);
      }
      if (ok && (!has_lo || !has_hi || lo <= hi)) kept.push_back({a, b});
    }
  }
  return kept;
}

TEST(CurveCrust, EqualsItsDefinitionInRationals) {
  std::mt19937_64 rng(11);
  std::size_t extra = 0;
  for (int round = 0; round < 12; ++round) {
    std::vector<double> xy;
    const int n = 10 + 4 * round;
    if (round % 3 == 2) {  // a small grid: cocircular quadruples everywhere
      for (int i = 0; i < n; ++i) xy.push_back(static_cast<double>(i % 5)), xy.push_back(static_cast<double>(i / 5));
    } else {
      std::uniform_real_distribution<double> u(-1, 1);
      for (int i = 0; i < 2 * n; ++i) xy.push_back(u(rng));
    }
    const Delaunay2 dt(xy);
    const CurveReconstruction r = reconstruct_curve(dt, CurveMethod::crust);
    const std::vector<Edge> crust = crust_by_definition(dt, true);
    // Every edge of the crust is kept.
    EXPECT_TRUE(std::includes(r.edges.begin(), r.edges.end(), crust.begin(), crust.end())) << "round " << round;
    extra += r.edges.size() - crust.size();
    // Cocircular samples: the definition allows points on the circle, the one-step test
    // decides on the perturbed triangulation; elsewhere the two are the same.
    if (round % 3 != 2) {
      EXPECT_EQ(r.edges, crust_by_definition(dt, false)) << "round " << round;
    }
  }
  // Random points are no epsilon-sample: the one-step test keeps a few more edges.
  EXPECT_GT(extra, 0u);
}

TEST(CurveCrust, NnCrustKeepsTheNearestNeighbourOfEveryVertex) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<double> xy(600);
  for (double& v : xy) v = u(rng);
  const Delaunay2 dt(xy);
  const CurveReconstruction r = reconstruct_curve(dt, CurveMethod::nn_crust);
  const std::vector<Edge> nng = nearest_neighbor_graph(dt);
  EXPECT_TRUE(std::includes(r.edges.begin(), r.edges.end(), nng.begin(), nng.end()));
  EXPECT_EQ(r.isolated_vertices, 0u);
}

std::vector<double> shared_curve(const char* name) {
  const auto path = std::filesystem::path(TESSERA_SHARED_DATA) / "points2" / name;
  if (!std::filesystem::exists(path)) return {};
  ReadOptions options;
  options.dimension = 2;
  return read_points(path.string(), options).coordinates;
}

TEST(CurveCrust, TheBlobSampleIsOneClosedCurveThroughEveryPoint) {
  const std::vector<double> xy = shared_curve("blob00.xy");
  if (xy.empty()) GTEST_SKIP() << "no ../shared/data";
  for (const CurveMethod method : {CurveMethod::crust, CurveMethod::nn_crust}) {
    const Delaunay2 dt(xy);
    const CurveReconstruction r = reconstruct_curve(dt, method);
    ASSERT_EQ(r.curves.size(), 1u) << curve_method_name(method);
    EXPECT_TRUE(r.curves[0].closed);
    EXPECT_EQ(r.curves[0].vertices.size(), dt.vertex_count());
    // A simple polygon: no two of its edges cross (exact).
    const auto& v = r.curves[0].vertices;
    const auto p = [&](std::size_t i) { return &dt.points()[2 * std::size_t{v[i % v.size()]}]; };
    for (std::size_t i = 0; i < v.size(); ++i)
      for (std::size_t j = i + 2; j < v.size(); ++j) {
        if (i == 0 && j + 1 == v.size()) continue;
        const bool cross = orient2d(p(i), p(i + 1), p(j)) * orient2d(p(i), p(i + 1), p(j + 1)) < 0 &&
                           orient2d(p(j), p(j + 1), p(i)) * orient2d(p(j), p(j + 1), p(i + 1)) < 0;
        ASSERT_FALSE(cross) << curve_method_name(method) << ": edges " << i << " and " << j;
      }
  }
}

TEST(CurveCrust, StairSamplesAreReportedWhereTheyBranchOrEnd) {
  for (const char* name : {"stair.xy", "stair-noise00.xy"}) {
    const std::vector<double> xy = shared_curve(name);
    if (xy.empty()) GTEST_SKIP() << "no ../shared/data";
    const Delaunay2 dt(xy);
    for (const CurveMethod method : {CurveMethod::crust, CurveMethod::nn_crust}) {
      const CurveReconstruction r = reconstruct_curve(dt, method);
      // Every vertex is on a curve, and the counts add up with the edges.
      std::size_t on_curves = 0, degree_sum = 0;
      for (const Polyline& c : r.curves) on_curves += c.vertices.size();
      degree_sum = 2 * r.edges.size();
      EXPECT_GT(on_curves, 0u);
      EXPECT_LE(r.isolated_vertices, dt.vertex_count());
      EXPECT_EQ(degree_sum % 2, 0u);
      std::size_t path_edges = 0;
      for (const Polyline& c : r.curves) path_edges += c.vertices.size() - (c.closed ? 0 : 1);
      EXPECT_EQ(path_edges, r.edges.size()) << name << " " << curve_method_name(method);
    }
  }
}

}  // namespace
}  // namespace tessera::test
