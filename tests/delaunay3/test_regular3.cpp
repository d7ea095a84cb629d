// Regular3, the public weighted triangulation: every result is validated exactly and
// compared with a fresh build of the live weighted points (the regular triangulation is
// unique under the perturbation), which test_engine3 checks against the definition.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <iterator>
#include <map>
#include <set>
#include <tuple>

#include "point_sets3.hpp"
#include "random.hpp"
#include "tessera/predicates.hpp"
#include "tessera/error.hpp"
#include "tessera/regular3.hpp"

namespace tessera {
namespace {

using test::canonical_tetrahedra;
using test::Random;
using test::Tetrahedron;

std::string problems(const Validation& v) {
  std::string s;
  for (const auto& p : v.problems) s += p + "\n";
  return s;
}

// The live inputs by their weighted point: equal weighted points name one representative,
// the smallest id (a fresh build merges them onto it).
struct Canonical {
  std::vector<std::uint32_t> rep;  // per input
  explicit Canonical(const Regular3& rt) : rep(rt.input_size(), kNone) {
    std::map<std::tuple<double, double, double, double>, std::uint32_t> first;
    for (std::uint32_t i = 0; i < rt.input_size(); ++i) {
      if (rt.removed(i)) continue;
      const double* p = rt.point(i);
      rep[i] = first.try_emplace({p[0], p[1], p[2], rt.weight(i)}, i).first->second;
    }
  }
  std::vector<Tetrahedron> cells(const std::vector<std::uint32_t>& tets) const {
    std::vector<std::uint32_t> mapped(tets.size());
    std::transform(tets.begin(), tets.end(), mapped.begin(), [&](std::uint32_t v) { return rep[v]; });
    return canonical_tetrahedra(mapped);
  }
  std::set<std::uint32_t> hidden(const std::vector<std::uint32_t>& ids) const {
    std::set<std::uint32_t> out;
    for (const std::uint32_t h : ids) out.insert(rep[h]);
    return out;
  }
};

// rt against a fresh build of its live weighted points (ids mapped back).
void expect_as_fresh_build(const Regular3& rt) {
  std::vector<std::uint32_t> live;
  std::vector<double> xyz, w;
  for (std::uint32_t i = 0; i < rt.input_size(); ++i)
    if (!rt.removed(i)) {
      live.push_back(i);
      xyz.insert(xyz.end(), rt.point(i), rt.point(i) + 3);
      w.push_back(rt.weight(i));
    }
  const Regular3 fresh(xyz, w, {.threads = 1});
  std::vector<std::uint32_t> tets = fresh.tetrahedra(), hidden = fresh.hidden();
  for (auto& v : tets) v = live[v];
  for (auto& v : hidden) v = live[v];
  const Canonical canonical(rt);
  EXPECT_EQ(canonical.cells(rt.tetrahedra()), canonical.cells(tets));
  EXPECT_EQ(canonical.hidden(rt.hidden()), canonical.hidden(hidden));
  EXPECT_EQ(rt.dimension(), fresh.dimension());
}

struct Weighted {
  std::vector<double> xyz, w;
};

Weighted random_weighted(std::size_t n, double max_weight, std::uint64_t seed) {
  Random rng(seed);
  Weighted s;
  for (std::size_t i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k) s.xyz.push_back(rng.uniform());
    s.w.push_back(rng.uniform(0, max_weight));
  }
  return s;
}

TEST(Regular3, EqualWeightsGiveDelaunay3CellForCell) {
  for (const auto& set : test::standard_point_sets_3d(600, 5)) {
    if (set.dimension < 2) continue;  // (weighted points on a line: not supported)
    SCOPED_TRACE(set.name);
    double largest = 0;
    for (const double x : set.xyz) largest = std::max(largest, std::abs(x));
    const double square = 0.25 * largest * largest;  // (0 for tiny sets, and for huge ones:)
    const std::vector<double> w(set.xyz.size() / 3, std::isfinite(square) ? square : 0.0);
    const Regular3 rt(set.xyz, w);
    const Delaunay3 dt(set.xyz);
    ASSERT_TRUE(validate(rt).ok()) << problems(validate(rt));
    EXPECT_EQ(rt.hidden_count(), 0u);
    EXPECT_EQ(canonical_tetrahedra(rt.tetrahedra()), canonical_tetrahedra(dt.tetrahedra()));
    EXPECT_EQ(std::vector<std::uint32_t>(rt.vertex_of_input().begin(), rt.vertex_of_input().end()),
              std::vector<std::uint32_t>(dt.vertex_of_input().begin(), dt.vertex_of_input().end()));
  }
}

TEST(Regular3, HiddenPointsAreListedAndTheirHidersHideThem) {
  const Weighted s = random_weighted(3000, 4e-3, 7);
  const Regular3 rt(s.xyz, s.w);
  ASSERT_TRUE(validate(rt).ok()) << problems(validate(rt));
  const std::vector<std::uint32_t> hidden = rt.hidden();
  ASSERT_GT(hidden.size(), 50u);
  EXPECT_EQ(rt.vertex_count() + hidden.size(), rt.input_size());
  for (const std::uint32_t h : hidden) {
    EXPECT_TRUE(rt.is_hidden(h));
    const Location3 at = rt.hider_of(h);
    ASSERT_EQ(at.kind, LocationKind::in_cell);
    const std::uint32_t* c = at.vertices;
    EXPECT_LT(power_test3d_sos(rt.point(c[0]), rt.weight(c[0]), rt.point(c[1]), rt.weight(c[1]), rt.point(c[2]),
                               rt.weight(c[2]), rt.point(c[3]), rt.weight(c[3]), rt.point(h), rt.weight(h)),
              0);
  }
  EXPECT_THROW(rt.hider_of(rt.tetrahedra()[0]), InputError);
}

TEST(Regular3, AnyThreadCountGivesTheSameCells) {
  const Weighted s = random_weighted(40000, 1e-3, 11);
  const Regular3 one(s.xyz, s.w, {.threads = 1});
  const Regular3 two(s.xyz, s.w, {.threads = 2});
  ASSERT_TRUE(validate(two).ok()) << problems(validate(two));
  EXPECT_GT(one.hidden_count(), 0u);
  EXPECT_EQ(one.hidden(), two.hidden());
  EXPECT_EQ(canonical_tetrahedra(one.tetrahedra()), canonical_tetrahedra(two.tetrahedra()));
}

TEST(Regular3, RemovalBringsBackWhatOnlyItHid) {
  // A chain: each point hides the next, smaller one; a heavy ball hides a cluster.
  Weighted s = random_weighted(400, 1e-4, 3);
  const std::uint32_t big = static_cast<std::uint32_t>(s.w.size());
  s.xyz.insert(s.xyz.end(), {0.5, 0.5, 0.5});
  s.w.push_back(0.04);  // radius 0.2
  Random rng(9);
  for (int i = 0; i < 30; ++i) {
    for (int k = 0; k < 3; ++k) s.xyz.push_back(0.5 + rng.uniform(-0.05, 0.05));
    s.w.push_back(1e-4);
  }
  Regular3 rt(s.xyz, s.w);
  ASSERT_TRUE(validate(rt).ok()) << problems(validate(rt));
  for (std::uint32_t i = big + 1; i < rt.input_size(); ++i) EXPECT_TRUE(rt.is_hidden(i)) << i;
  // A hidden point can be removed: nothing else changes.
  rt.remove(big + 1);
  EXPECT_TRUE(rt.removed(big + 1));
  EXPECT_FALSE(rt.is_hidden(big + 1));
  ASSERT_TRUE(validate(rt).ok()) << problems(validate(rt));
  rt.remove(big);
  ASSERT_TRUE(validate(rt).ok()) << problems(validate(rt));
  EXPECT_TRUE(rt.last_hidden().empty());
  std::size_t back = 0;
  for (std::uint32_t i = big + 2; i < rt.input_size(); ++i) back += !rt.is_hidden(i);
  EXPECT_GT(back, 10u);
  expect_as_fresh_build(rt);
  // The heavy ball put back hides them again.
  const std::uint32_t again = rt.insert(0.5, 0.5, 0.5, 0.04);
  ASSERT_TRUE(validate(rt).ok()) << problems(validate(rt));
  EXPECT_GE(rt.last_hidden().size(), back);
  for (const std::uint32_t h : rt.last_hidden()) EXPECT_TRUE(rt.is_hidden(h));
  EXPECT_FALSE(rt.is_hidden(again));
  expect_as_fresh_build(rt);
}

TEST(Regular3, InsertReportsWhatItHid) {
  const Weighted s = random_weighted(500, 1e-4, 21);
  Regular3 rt(s.xyz, s.w);
  const std::uint32_t small = rt.insert(0.3, 0.3, 0.3, -1.0);  // a negative weight: hidden at once
  EXPECT_EQ(std::vector<std::uint32_t>(rt.last_hidden().begin(), rt.last_hidden().end()),
            std::vector<std::uint32_t>{small});
  EXPECT_TRUE(rt.is_hidden(small));
  // A heavy ball: last_hidden is what became hidden, exactly.
  const std::vector<std::uint32_t> before = rt.hidden();
  rt.insert(0.6, 0.6, 0.6, 0.05);
  const std::vector<std::uint32_t> after = rt.hidden();
  std::vector<std::uint32_t> became;
  std::set_difference(after.begin(), after.end(), before.begin(), before.end(), std::back_inserter(became));
  EXPECT_GT(became.size(), 3u);
  EXPECT_EQ(std::vector<std::uint32_t>(rt.last_hidden().begin(), rt.last_hidden().end()), became);
  ASSERT_TRUE(validate(rt).ok()) << problems(validate(rt));
  expect_as_fresh_build(rt);
}

TEST(Regular3, DuplicatesTheHeavierWinsEqualOnesMerge) {
  std::vector<double> xyz = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 1, /* 5: */ 0.3, 0.3, 0.3, /* 6: */ 0.3, 0.3, 0.3,
                             /* 7: */ 0.3, 0.3, 0.3};
  std::vector<double> w = {0, 0, 0, 0, 0, 0.01, 0.02, 0.01};
  const Regular3 rt(xyz, w);
  ASSERT_TRUE(validate(rt).ok()) << problems(validate(rt));
  EXPECT_TRUE(rt.is_hidden(5));
  EXPECT_TRUE(rt.is_hidden(7));
  EXPECT_FALSE(rt.is_hidden(6));
  const Location3 at = rt.hider_of(5);
  EXPECT_EQ(at.kind, LocationKind::on_vertex);
  EXPECT_EQ(at.vertices[0], 6u);
  expect_as_fresh_build(rt);
}

TEST(Regular3, NearestPowerVertexIsTheBruteForceOne) {
  const Weighted s = random_weighted(2000, 2e-3, 13);
  const Regular3 rt(s.xyz, s.w);
  Random rng(17);
  for (int q = 0; q < 300; ++q) {
    const double p[3] = {rng.uniform(-0.2, 1.2), rng.uniform(-0.2, 1.2), rng.uniform(-0.2, 1.2)};
    std::uint32_t best = kNone;
    for (std::uint32_t v = 0; v < rt.input_size(); ++v) {
      if (rt.is_hidden(v)) continue;
      if (best == kNone) best = v;
      const int c = compare_power_distance3d(p, rt.point(v), rt.weight(v), rt.point(best), rt.weight(best));
      if (c < 0 || (c == 0 && v < best)) best = v;
    }
    EXPECT_EQ(rt.nearest_power_vertex(p[0], p[1], p[2]), best);
  }
}

// Random inserts, removals, moves and weight changes, each result validated, compared with
// a fresh build at intervals.
void fuzz(std::size_t start, std::size_t operations, std::size_t compare_every, std::uint64_t seed) {
  const Weighted s = random_weighted(start, 3e-3, seed);
  Regular3 rt(s.xyz, s.w);
  Random rng(seed + 1);
  std::vector<std::uint32_t> live(start);
  for (std::uint32_t i = 0; i < start; ++i) live[i] = i;
  for (std::size_t op = 1; op <= operations; ++op) {
    const int kind = rng.integer(0, 3);
    if (kind == 0 || live.size() < 20) {
      // Some inserts land on a grid (exact ties), some repeat a point.
      double p[3];
      for (double& x : p) x = rng.integer(0, 1) ? rng.integer(0, 8) / 8.0 : rng.uniform();
      live.push_back(rt.insert(p[0], p[1], p[2], rng.uniform(-1e-3, 4e-3)));
    } else {
      const std::size_t k = static_cast<std::size_t>(rng.integer(0, static_cast<int>(live.size()) - 1));
      const std::uint32_t id = live[k];
      if (rt.removed(id)) {  // (merged onto a vertex removed with it)
        live[k] = live.back();
        live.pop_back();
        continue;
      }
      if (kind == 1) {
        rt.remove(id);
        live[k] = live.back();
        live.pop_back();
      } else if (kind == 2) {
        rt.set_weight(id, rng.uniform(-1e-3, 6e-3));
      } else {
        rt.move(id, rng.uniform(), rng.uniform(), rng.uniform());
      }
    }
    if (op % 50 == 0) {
      const Validation v = validate(rt);
      ASSERT_TRUE(v.ok()) << "after operation " << op << "\n" << problems(v);
    }
    if (op % compare_every == 0) {
      SCOPED_TRACE("after operation " + std::to_string(op));
      expect_as_fresh_build(rt);
      if (::testing::Test::HasFailure()) return;
    }
  }
}

// The size, 10^5 operations compared every thousand, with TESSERA_LONG_FUZZ set
// (`ctest -L long`); a shorter run by default.
TEST(Regular3, FuzzAgainstFreshBuilds) {
  if (std::getenv("TESSERA_LONG_FUZZ") != nullptr) fuzz(1500, 100000, 1000, 31);
  else fuzz(1500, 3000, 500, 31);
}

TEST(Regular3, ExtremeMagnitudesWithMatchingWeights) {
  for (const double scale : {1e-150, 1e150}) {
    SCOPED_TRACE(scale);
    Weighted s = random_weighted(800, 2e-3, 41);
    Weighted scaled = s;
    for (double& x : scaled.xyz) x *= scale;
    for (double& w : scaled.w) w *= scale * scale;
    const Regular3 a(s.xyz, s.w), b(scaled.xyz, scaled.w);
    ASSERT_TRUE(validate(b).ok()) << problems(validate(b));
    EXPECT_EQ(a.hidden(), b.hidden());
    EXPECT_EQ(canonical_tetrahedra(a.tetrahedra()), canonical_tetrahedra(b.tetrahedra()));
  }
}

TEST(Regular3, HidingChainComesBackOneByOne) {
  // Ten nested balls, each inside the one before (0.01 apart, radii 0.02 smaller), among a
  // grid of light points: all but the first are hidden, and removing the largest each time
  // brings back exactly the next, as a fresh build of the rest does.
  Weighted s;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j)
      for (int k = 0; k < 5; ++k) {
        s.xyz.insert(s.xyz.end(), {0.25 * i, 0.25 * j, 0.25 * k});
        s.w.push_back(0.0);
      }
  const auto first = static_cast<std::uint32_t>(s.w.size());
  for (int c = 0; c < 10; ++c) {
    s.xyz.insert(s.xyz.end(), {0.5 + 0.01 * c, 0.5, 0.5});
    const double r = 0.3 - 0.02 * c;
    s.w.push_back(r * r);
  }
  Regular3 rt(s.xyz, s.w);
  for (std::uint32_t c = 0; c < 10; ++c) {
    SCOPED_TRACE(c);
    ASSERT_TRUE(validate(rt).ok()) << problems(validate(rt));
    expect_as_fresh_build(rt);
    EXPECT_FALSE(rt.is_hidden(first + c));
    for (std::uint32_t later = c + 1; later < 10; ++later) EXPECT_TRUE(rt.is_hidden(first + later)) << later;
    rt.remove(first + c);
    if (c + 1 < 10) {
      EXPECT_FALSE(rt.is_hidden(first + c + 1));
    }
  }
  expect_as_fresh_build(rt);
}

TEST(Regular3, EveryPowerTestDegenerate) {
  // Weights that put every lifted point |p|^2 - w on one plane: every power test is 0, and
  // the perturbation alone decides. The result is valid, the same for any thread count and
  // insertion order, and dynamic changes keep it the fresh build's.
  Random rng(51);
  Weighted s;
  for (int i = 0; i < 400; ++i) {
    for (int k = 0; k < 3; ++k) s.xyz.push_back(rng.uniform());
    const double* p = &s.xyz[s.xyz.size() - 3];
    // |p|^2 - w = 0.3 x - 0.2 y + 0.1 z + 0.05: affine, so every lifted point is on one plane.
    s.w.push_back(p[0] * p[0] + p[1] * p[1] + p[2] * p[2] - (0.3 * p[0] - 0.2 * p[1] + 0.1 * p[2] + 0.05));
  }
  const Regular3 one(s.xyz, s.w, {.threads = 1});
  ASSERT_TRUE(validate(one).ok()) << problems(validate(one));
  const Regular3 other(s.xyz, s.w, {.seed = 7, .threads = 2});
  EXPECT_EQ(canonical_tetrahedra(one.tetrahedra()), canonical_tetrahedra(other.tetrahedra()));
  EXPECT_EQ(one.hidden(), other.hidden());
  Regular3 rt(s.xyz, s.w);
  for (std::uint32_t id = 0; id < 40; id += 3) rt.remove(id);
  ASSERT_TRUE(validate(rt).ok()) << problems(validate(rt));
  expect_as_fresh_build(rt);
  // The same on an integer grid, where the points are degenerate too.
  Weighted g;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      for (int k = 0; k < 6; ++k) {
        g.xyz.insert(g.xyz.end(), {double(i), double(j), double(k)});
        g.w.push_back(i * i + j * j + k * k - (i + 2.0 * j - k));
      }
  const Regular3 grid(g.xyz, g.w);
  ASSERT_TRUE(validate(grid).ok()) << problems(validate(grid));
}

TEST(Regular3, BadInput) {
  const std::vector<double> xyz = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
  EXPECT_THROW(Regular3(xyz, std::vector<double>{0, 0, 0}), InputError);
  EXPECT_THROW(Regular3(xyz, std::vector<double>{0, 0, NAN, 0}), InputError);
  EXPECT_THROW(Regular3(xyz, std::vector<double>{0, 0, INFINITY, 0}), InputError);
  Regular3 rt(xyz, std::vector<double>{0, 0, 0, 0});
  EXPECT_THROW(rt.insert(0.2, 0.2, 0.2, NAN), InputError);
  EXPECT_THROW(rt.insert(0.2, 0.2, 0.2, 1e300), InputError);  // its square root is far beyond the points
  EXPECT_THROW(rt.set_weight(9, 1.0), InputError);
  EXPECT_EQ(rt.input_size(), 4u);
  EXPECT_TRUE(validate(rt).ok());
}

}  // namespace
}  // namespace tessera
