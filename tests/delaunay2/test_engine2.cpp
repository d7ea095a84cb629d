// The 2D engine over another conflict test (src/delaunay2/conflict.hpp): the builder and
// the validator run with the power test of weighted points. Checked against a brute-force
// regular triangulation (a triangle is one iff every other weighted point has positive
// power distance to its orthogonal circle, the same perturbed predicate), and with equal
// weights against Delaunay2, triangle for triangle.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "delaunay2/engine.hpp"
#include "kernel/dynamic_inputs.hpp"
#include "point_sets.hpp"
#include "random.hpp"
#include "tessera/delaunay2.hpp"
#include "tessera/predicates.hpp"
#include "tessera/spatial_sort.hpp"
#include "triangle_sets.hpp"

namespace tessera {
namespace {

using test::Random;
using test::Triangle;

detail::Triangulation2 weighted(const std::vector<double>& xy, const std::vector<double>& w) {
  detail::Triangulation2 t;
  t.points_ = xy;
  detail::track_magnitudes(xy, t.smallest_magnitude_, t.largest_magnitude_);
  t.weights_ = w;
  t.live_inputs_ = w.size();
  detail::build2<PowerTest2>(t, brio_order_2d(xy, 0));
  return t;
}

std::vector<Triangle> triangles(const detail::Triangulation2& t) { return test::canonical(t.tds_.finite_triangles()); }

std::string problems(const Validation& v) {
  std::string s;
  for (const auto& p : v.problems) s += p + "\n";
  return s;
}

struct Regular {
  std::vector<Triangle> triangles;
  std::set<std::uint32_t> hidden;
};
Regular brute_force(const std::vector<double>& xy, const std::vector<double>& w) {
  const auto n = static_cast<std::uint32_t>(w.size());
  auto P = [&](std::uint32_t i) { return &xy[2 * std::size_t{i}]; };
  std::vector<std::uint32_t> flat;
  std::vector<std::uint8_t> used(n, 0);
  for (std::uint32_t a = 0; a < n; ++a)
    for (std::uint32_t b = a + 1; b < n; ++b)
      for (std::uint32_t c = b + 1; c < n; ++c) {
        std::uint32_t t[3] = {a, b, c};
        const int o = orient2d(P(a), P(b), P(c));
        if (o == 0) continue;
        if (o < 0) std::swap(t[0], t[1]);
        bool empty = true;
        for (std::uint32_t e = 0; e < n && empty; ++e)
          if (e != a && e != b && e != c)
            empty = power_test2d_sos(P(t[0]), w[t[0]], P(t[1]), w[t[1]], P(t[2]), w[t[2]], P(e), w[e]) < 0;
        if (!empty) continue;
        flat.insert(flat.end(), t, t + 3);
        for (const std::uint32_t v : t) used[v] = 1;
      }
  Regular r{test::canonical(flat), {}};
  for (std::uint32_t i = 0; i < n; ++i)
    if (!used[i]) r.hidden.insert(i);
  return r;
}

// Inputs hidden directly or through the vertex they are merged onto.
std::set<std::uint32_t> hidden_inputs(const detail::Triangulation2& t) {
  const std::set<std::uint32_t> h(t.hidden_.begin(), t.hidden_.end());
  std::set<std::uint32_t> out;
  for (std::uint32_t i = 0; i < t.vertex_of_input_.size(); ++i)
    if (h.count(t.vertex_of_input_[i])) out.insert(i);
  return out;
}

TEST(Engine2, PowerTestWithEqualWeightsGivesDelaunay2TriangleForTriangle) {
  for (const auto& set : test::standard_point_sets_2d(400, 9)) {
    if (set.collinear) continue;  // (weighted points on a line: not yet)
    SCOPED_TRACE(set.name);
    const Delaunay2 dt(set.xy);
    if (dt.dimension() < 2) continue;
    const std::size_t n = set.xy.size() / 2;
    for (const double weight : {0.0, 0.25}) {
      const std::vector<double> w(n, set.name.find("1e") != std::string::npos ? 0.0 : weight);
      const detail::Triangulation2 t = weighted(set.xy, w);
      EXPECT_TRUE(t.hidden_.empty());
      EXPECT_EQ(triangles(t), test::canonical(dt));
      EXPECT_EQ(t.vertex_of_input_, std::vector<std::uint32_t>(dt.vertex_of_input().begin(), dt.vertex_of_input().end()));
      const Validation v = detail::validate2<PowerTest2>(t);
      EXPECT_TRUE(v.ok()) << problems(v);
    }
  }
}

TEST(Engine2, RandomWeightsMatchTheBruteForceRegularTriangulation) {
  Random rng(21);
  for (int trial = 0; trial < 8; ++trial) {
    SCOPED_TRACE(trial);
    const std::size_t n = 40;
    std::vector<double> xy, w;
    for (std::size_t i = 0; i < n; ++i) {
      xy.push_back(rng.uniform());
      xy.push_back(rng.uniform());
      w.push_back((rng.uniform() - 0.3) * 0.02 * (trial + 1));
    }
    const detail::Triangulation2 t = weighted(xy, w);
    const Regular r = brute_force(xy, w);
    EXPECT_EQ(triangles(t), r.triangles);
    EXPECT_EQ(std::set<std::uint32_t>(t.hidden_.begin(), t.hidden_.end()), r.hidden);
    EXPECT_EQ(t.hidden_.size(), r.hidden.size()) << "a point hidden twice";
    EXPECT_EQ(t.vertex_count_, n - r.hidden.size());
    const Validation v = detail::validate2<PowerTest2>(t);
    EXPECT_TRUE(v.ok()) << problems(v);
    if (trial >= 2) {
      EXPECT_FALSE(r.hidden.empty()) << "the weights should hide some points";
    }
  }
}

TEST(Engine2, DegenerateGridWithFewWeightsMatchesTheBruteForce) {
  // A 5 x 5 integer grid with weights 0, 0.5 and 1: cocircular and collinear everywhere,
  // hull points on the hull's lines among the hidden candidates.
  Random rng(4);
  for (int trial = 0; trial < 6; ++trial) {
    std::vector<double> xy, w;
    for (int i = 0; i < 25; ++i) {
      xy.insert(xy.end(), {double(i % 5), double(i / 5)});
      w.push_back(double(rng.integer(0, 3)) * 0.5);
    }
    const detail::Triangulation2 t = weighted(xy, w);
    const Regular r = brute_force(xy, w);
    EXPECT_EQ(triangles(t), r.triangles);
    EXPECT_EQ(std::set<std::uint32_t>(t.hidden_.begin(), t.hidden_.end()), r.hidden);
    const Validation v = detail::validate2<PowerTest2>(t);
    EXPECT_TRUE(v.ok()) << problems(v);
  }
}

TEST(Engine2, EqualPointsMergeOnlyWithEqualWeights) {
  // Point 4 repeats point 0 with its weight, point 5 with a larger one (0 and 4 hidden),
  // point 6 repeats point 1 with a smaller one (hidden).
  const std::vector<double> xy = {0.4, 0.3, 0, 0, 1, 0, 0, 1, 0.4, 0.3, 0.4, 0.3, 0, 0, 1, 1};
  const std::vector<double> w = {0.01, 0, 0, 0, 0.01, 0.02, -0.5, 0};
  const detail::Triangulation2 t = weighted(xy, w);
  const Regular r = brute_force(xy, w);
  EXPECT_EQ(r.hidden, (std::set<std::uint32_t>{0, 4, 6}));
  EXPECT_EQ(hidden_inputs(t), r.hidden);
  EXPECT_EQ(triangles(t), r.triangles);
  const Validation v = detail::validate2<PowerTest2>(t);
  EXPECT_TRUE(v.ok()) << problems(v);
}

TEST(Engine2, ManyWeightedPointsValidate) {
  // Beyond the brute force's reach: the exact validator (local regularity and every hidden
  // point checked) on 50000 points with a tenth or so hidden.
  Random rng(8);
  std::vector<double> xy, w;
  for (int i = 0; i < 50000; ++i) {
    xy.push_back(rng.uniform());
    xy.push_back(rng.uniform());
    w.push_back(rng.uniform() * 4e-5);
  }
  const detail::Triangulation2 t = weighted(xy, w);
  EXPECT_GT(t.hidden_.size(), 1000u);
  const Validation v = detail::validate2<PowerTest2>(t);
  EXPECT_TRUE(v.ok()) << problems(v);
}

TEST(Engine2, ParallelWeightedBuildIsTheSequentialOne) {
  Random rng(6);
  std::vector<double> xy, w;
  for (int i = 0; i < 40000; ++i) {
    xy.push_back(rng.uniform());
    xy.push_back(rng.uniform());
    w.push_back(rng.uniform() * 3e-5);
  }
  const detail::Triangulation2 one = weighted(xy, w);
  detail::Triangulation2 two;
  two.points_ = xy;
  detail::track_magnitudes(xy, two.smallest_magnitude_, two.largest_magnitude_);
  two.weights_ = w;
  detail::build2<PowerTest2>(two, brio_order_2d(xy, 0), 2);
  EXPECT_GT(two.parallel_insertions_, 10000u);
  EXPECT_GT(one.hidden_.size(), 400u);
  EXPECT_EQ(triangles(two), triangles(one));
  EXPECT_EQ(std::set<std::uint32_t>(two.hidden_.begin(), two.hidden_.end()),
            std::set<std::uint32_t>(one.hidden_.begin(), one.hidden_.end()));
  EXPECT_EQ(two.vertex_count_, one.vertex_count_);
  const Validation v = detail::validate2<PowerTest2>(two);
  EXPECT_TRUE(v.ok()) << problems(v);
}

TEST(Engine2, FinWeightedPoints) {
  // Real data: 206 weighted points of a fin (../shared/data; first line: the count).
  const std::filesystem::path file = std::filesystem::path(TESSERA_SHARED_DATA) / "weighted" / "fin_weighted.xyw";
  if (!std::filesystem::exists(file)) GTEST_SKIP() << file << " not found";
  std::ifstream in(file);
  std::size_t count = 0;
  in >> count;
  std::vector<double> xy, w;
  double x, y, r2;
  while (in >> x >> y >> r2) {
    xy.insert(xy.end(), {x, y});
    w.push_back(r2);
  }
  ASSERT_EQ(w.size(), count);
  const detail::Triangulation2 t = weighted(xy, w);
  const Regular r = brute_force(xy, w);
  EXPECT_EQ(triangles(t), r.triangles);
  EXPECT_EQ(hidden_inputs(t), r.hidden);
  const Validation v = detail::validate2<PowerTest2>(t);
  EXPECT_TRUE(v.ok()) << problems(v);
}

TEST(Engine2, RemovalWithWeightsGivesTheRegularTriangulationOfTheRest) {
  // Weights that hide nothing (removal brings no hidden point back: not yet), a third of
  // the points removed one by one, hull vertices among them; then the brute force of the
  // rest, in the remaining ids.
  Random rng(17);
  const std::size_t n = 90;
  std::vector<double> xy, w;
  for (std::size_t i = 0; i < n; ++i) {
    xy.push_back(rng.uniform());
    xy.push_back(rng.uniform());
  }
  // Balls inside half the distance to the nearest other point are disjoint: each center
  // is in its own power cell, so nothing is hidden.
  for (std::size_t i = 0; i < n; ++i) {
    double nearest = INFINITY;
    for (std::size_t j = 0; j < n; ++j)
      if (j != i) nearest = std::min(nearest, std::hypot(xy[2 * i] - xy[2 * j], xy[2 * i + 1] - xy[2 * j + 1]));
    w.push_back(rng.uniform() * 0.24 * nearest * nearest);
  }
  detail::Triangulation2 t = weighted(xy, w);
  ASSERT_TRUE(t.hidden_.empty());
  t.vertex_cell_.assign(n, kNone);
  for (std::uint32_t s = 0; s < t.tds_.slot_count(); ++s)
    if (!t.tds_.is_free(s))
      for (int i = 0; i < 3; ++i)
        if (t.tds_.vertex(s, i) != kInfinite) t.vertex_cell_[t.tds_.vertex(s, i)] = s;
  std::vector<std::uint32_t> kept;
  for (std::uint32_t v = 0; v < n; ++v) {
    if (v % 3 != 1) {
      kept.push_back(v);
      continue;
    }
    t.in_cavity_.resize(t.tds_.slot_count(), 0);
    t.vertex_of_input_[v] = kNone;
    --t.vertex_count_;
    --t.live_inputs_;
    detail::remove_vertex2<PowerTest2>(t, v);
    const Validation check = detail::validate2<PowerTest2>(t);
    ASSERT_TRUE(check.ok()) << "after removing " << v << "\n" << problems(check);
  }
  std::vector<double> rest_xy, rest_w;
  for (const std::uint32_t v : kept) {
    rest_xy.insert(rest_xy.end(), {xy[2 * v], xy[2 * v + 1]});
    rest_w.push_back(w[v]);
  }
  Regular r = brute_force(rest_xy, rest_w);
  for (Triangle& tri : r.triangles)
    for (std::uint32_t& u : tri) u = kept[u];
  std::sort(r.triangles.begin(), r.triangles.end());
  EXPECT_EQ(triangles(t), r.triangles);
  // (The weights matter: the Delaunay triangulation of the rest differs.)
  std::vector<Triangle> plain = test::canonical(Delaunay2(rest_xy));
  for (Triangle& tri : plain)
    for (std::uint32_t& u : tri) u = kept[u];
  for (Triangle& tri : plain) std::rotate(tri.begin(), std::min_element(tri.begin(), tri.end()), tri.end());
  std::sort(plain.begin(), plain.end());
  EXPECT_NE(plain, r.triangles);
}

TEST(Engine2, ValidatorCatchesAWrongWeightAndAFalseHiddenClaim) {
  Random rng(2);
  std::vector<double> xy, w;
  for (int i = 0; i < 60; ++i) {
    xy.push_back(rng.uniform());
    xy.push_back(rng.uniform());
    w.push_back(0.0);
  }
  const detail::Triangulation2 t = weighted(xy, w);
  ASSERT_TRUE(detail::validate2<PowerTest2>(t).ok());
  std::size_t inner = 0;
  auto far = [&](std::size_t i) { return std::hypot(xy[2 * i] - 0.5, xy[2 * i + 1] - 0.5); };
  for (std::size_t i = 1; i < 60; ++i)
    if (far(i) < far(inner)) inner = i;
  detail::Triangulation2 heavier = t;
  heavier.weights_[inner] = 0.2;
  EXPECT_FALSE(detail::validate2<PowerTest2>(heavier).ok());
  detail::Triangulation2 claimed = t;
  claimed.hidden_.push_back(static_cast<std::uint32_t>(inner));
  --claimed.vertex_count_;
  EXPECT_FALSE(detail::validate2<PowerTest2>(claimed).ok());
}

}  // namespace
}  // namespace tessera
