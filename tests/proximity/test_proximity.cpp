// Proximity graphs: the chain NNG ⊆ EMST ⊆ RNG ⊆ GG ⊆ DT (seed 001) on every generator, and
// each graph against its brute-force definition with exact predicates on small inputs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "../delaunay3/point_sets3.hpp"
#include "point_sets.hpp"
#include "tessera/delaunay3.hpp"
#include "tessera/delaunay2.hpp"
#include "tessera/predicates.hpp"
#include "tessera/proximity.hpp"

namespace tessera::test {
namespace {

bool includes(const std::vector<Edge>& big, const std::vector<Edge>& small) {
  return std::includes(big.begin(), big.end(), small.begin(), small.end());
}

std::vector<Edge> sorted(std::vector<Edge> e) {
  std::sort(e.begin(), e.end());
  return e;
}

// The weight of a minimum spanning tree of the vertices v by Prim's algorithm over all pairs
// (lengths in double: ties may give another tree of the same weight).
template <class Length>
double prim_weight(const std::vector<std::uint32_t>& v, Length&& length) {
  std::vector<double> best(v.size(), INFINITY);
  std::vector<bool> done(v.size(), false);
  double weight = 0.0;
  if (!v.empty()) best[0] = 0.0;
  for (std::size_t round = 0; round < v.size(); ++round) {
    std::size_t u = v.size();
    for (std::size_t i = 0; i < v.size(); ++i)
      if (!done[i] && (u == v.size() || best[i] < best[u])) u = i;
    done[u] = true;
    weight += best[u];
    for (std::size_t i = 0; i < v.size(); ++i)
      if (!done[i]) best[i] = std::min(best[i], length(v[u], v[i]));
  }
  return weight;
}

// The vertices of dt (input indices that represent themselves).
std::vector<std::uint32_t> vertices(const Delaunay2& dt) {
  std::vector<std::uint32_t> v;
  for (std::uint32_t i = 0; i < dt.input_size(); ++i)
    if (!dt.removed(i) && dt.vertex_of_input()[i] == i) v.push_back(i);
  return v;
}

TEST(Proximity, ChainOfInclusionsOnEveryGenerator) {
  for (const auto& set : standard_point_sets_2d(400, 41)) {
    const Delaunay2 dt(set.xy);
    const auto dt_edges = delaunay_edges(dt);
    const auto gg = gabriel_graph(dt);
    const auto rng = relative_neighborhood_graph(dt);
    const auto mst = euclidean_mst(dt);
    const auto nng = nearest_neighbor_graph(dt);
    EXPECT_TRUE(std::is_sorted(dt_edges.begin(), dt_edges.end())) << set.name;
    EXPECT_TRUE(includes(dt_edges, gg)) << set.name;
    EXPECT_TRUE(includes(gg, rng)) << set.name;
    EXPECT_TRUE(includes(rng, sorted(mst))) << set.name;
    EXPECT_TRUE(includes(sorted(mst), nng)) << set.name;
    EXPECT_EQ(mst.size() + 1, dt.vertex_count()) << set.name;
    // Euler: e = 3n - 3 - k in dimension 2, n - 1 on a line.
    if (dt.dimension() == 2)
      EXPECT_EQ(dt_edges.size(), 3 * dt.vertex_count() - 3 - dt.hull().size()) << set.name;
    else
      EXPECT_EQ(dt_edges.size(), dt.vertex_count() - 1) << set.name;
  }
}

// Brute force over all triples, with the same exact predicates and the same tie rules.
TEST(Proximity, GraphsMatchTheirDefinitions) {
  for (const auto& set : standard_point_sets_2d(70, 42)) {
    const Delaunay2 dt(set.xy);
    const auto v = vertices(dt);
    auto p = [&](std::uint32_t i) { return &set.xy[2 * std::size_t{i}]; };
    std::vector<Edge> gabriel, rng;
    for (std::size_t i = 0; i < v.size(); ++i)
      for (std::size_t j = i + 1; j < v.size(); ++j) {
        const std::uint32_t a = v[i], b = v[j];
        bool in_gabriel = true, in_rng = true;
        for (const std::uint32_t c : v) {
          if (c == a || c == b) continue;
          if (dot_sign2d(p(a), p(b), p(c)) <= 0) in_gabriel = false;
          if (compare_lengths2d(p(a), p(c), p(a), p(b)) < 0 && compare_lengths2d(p(b), p(c), p(a), p(b)) < 0)
            in_rng = false;
        }
        if (in_gabriel) gabriel.push_back({a, b});
        if (in_rng) rng.push_back({a, b});
      }
    EXPECT_EQ(gabriel_graph(dt), gabriel) << set.name;
    EXPECT_EQ(relative_neighborhood_graph(dt), rng) << set.name;

    // Nearest: the closest other vertex, ties to the smallest id.
    const auto nearest = nearest_neighbors(dt);
    const auto knn = k_nearest_neighbors(dt, 5);
    for (const std::uint32_t a : v) {
      std::vector<std::uint32_t> others;
      for (const std::uint32_t c : v)
        if (c != a) others.push_back(c);
      std::sort(others.begin(), others.end(), [&](std::uint32_t x, std::uint32_t y) {
        const int s = compare_distance2d(p(a), p(x), p(y));
        return s != 0 ? s < 0 : x < y;
      });
      ASSERT_FALSE(others.empty());
      EXPECT_EQ(nearest[a], others[0]) << set.name << " vertex " << a;
      for (std::size_t j = 0; j < 5; ++j)
        EXPECT_EQ(knn[a * 5 + j], j < others.size() ? others[j] : kNone) << set.name << " vertex " << a;
    }

    // Minimum spanning tree weight against Prim over all pairs, to 1e-12 relative.
    const auto mst = euclidean_mst(dt);
    auto length = [&](std::uint32_t a, std::uint32_t b) { return std::hypot(p(a)[0] - p(b)[0], p(a)[1] - p(b)[1]); };
    double tree = 0.0;
    for (const Edge& e : mst) tree += length(e.a, e.b);
    const double prim = prim_weight(v, length);
    EXPECT_NEAR(tree, prim, 1e-12 * std::max(prim, 1e-300)) << set.name;
  }
}

// A square grid: every side has equal length, so the tie rules decide; the tree is still a
// spanning tree of unit edges, and the diagonals are not Gabriel (their opposite corners lie
// on the diametral circle).
TEST(Proximity, GridTies) {
  std::vector<double> xy;
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 20; ++j) {
      xy.push_back(i);
      xy.push_back(j);
    }
  const Delaunay2 dt(xy);
  const auto mst = euclidean_mst(dt);
  ASSERT_EQ(mst.size(), 399u);
  for (const Edge& e : mst) {
    const double dx = xy[2 * e.a] - xy[2 * e.b], dy = xy[2 * e.a + 1] - xy[2 * e.b + 1];
    EXPECT_EQ(dx * dx + dy * dy, 1.0);
  }
  EXPECT_EQ(gabriel_graph(dt).size(), 2u * 20 * 19);
  EXPECT_EQ(relative_neighborhood_graph(dt).size(), 2u * 20 * 19);
  // Ties by the smallest id: point 0's nearest is 1 (above), not 20 (right).
  EXPECT_EQ(nearest_neighbors(dt)[0], 1u);
}

TEST(Proximity, TinyAndDegenerateInputs) {
  const Delaunay2 empty(std::vector<double>{});
  EXPECT_TRUE(euclidean_mst(empty).empty());
  EXPECT_TRUE(gabriel_graph(empty).empty());
  const Delaunay2 one(std::vector<double>{1, 2, 1, 2});
  EXPECT_TRUE(euclidean_mst(one).empty());
  EXPECT_EQ(nearest_neighbors(one)[0], kNone);
  const Delaunay2 line(std::vector<double>{0, 0, 3, 0, 1, 0, 2, 0});
  EXPECT_EQ(delaunay_edges(line), (std::vector<Edge>{{0, 2}, {1, 3}, {2, 3}}));
  EXPECT_EQ(sorted(euclidean_mst(line)), delaunay_edges(line));
  // 2 is as near to 0 as to 3, and 3 as near to 2 as to 1: the smaller ids win.
  EXPECT_EQ(nearest_neighbor_graph(line), (std::vector<Edge>{{0, 2}, {1, 3}}));
}

// In space: the same chain on every 3D generator, and each graph against its definition.
TEST(Proximity3, ChainAndDefinitions) {
  for (const auto& set : standard_point_sets_3d(60, 43)) {
    const Delaunay3 dt(set.xyz);
    auto p = [&](std::uint32_t i) { return &set.xyz[3 * std::size_t{i}]; };
    const auto dt_edges = delaunay_edges(dt);
    const auto gg = gabriel_graph(dt);
    const auto rng = relative_neighborhood_graph(dt);
    const auto mst = euclidean_mst(dt);
    const auto nng = nearest_neighbor_graph(dt);
    EXPECT_TRUE(includes(dt_edges, gg)) << set.name;
    EXPECT_TRUE(includes(gg, rng)) << set.name;
    EXPECT_TRUE(includes(rng, sorted(mst))) << set.name;
    EXPECT_TRUE(includes(sorted(mst), nng)) << set.name;
    EXPECT_EQ(mst.size() + 1, dt.vertex_count()) << set.name;
    std::vector<std::uint32_t> v;
    for (std::uint32_t i = 0; i < dt.input_size(); ++i)
      if (dt.vertex_of_input()[i] == i) v.push_back(i);
    std::vector<Edge> gabriel, lune;
    for (std::size_t i = 0; i < v.size(); ++i)
      for (std::size_t j = i + 1; j < v.size(); ++j) {
        bool in_gabriel = true, in_rng = true;
        for (const std::uint32_t c : v) {
          if (c == v[i] || c == v[j]) continue;
          if (dot_sign3d(p(v[i]), p(v[j]), p(c)) <= 0) in_gabriel = false;
          if (compare_lengths3d(p(v[i]), p(c), p(v[i]), p(v[j])) < 0 &&
              compare_lengths3d(p(v[j]), p(c), p(v[i]), p(v[j])) < 0)
            in_rng = false;
        }
        if (in_gabriel) gabriel.push_back({v[i], v[j]});
        if (in_rng) lune.push_back({v[i], v[j]});
      }
    EXPECT_EQ(gg, gabriel) << set.name;
    EXPECT_EQ(rng, lune) << set.name;
    const auto nearest = nearest_neighbors(dt);
    const auto knn = k_nearest_neighbors(dt, 3);
    for (const std::uint32_t a : v) {
      std::vector<std::uint32_t> others;
      for (const std::uint32_t c : v)
        if (c != a) others.push_back(c);
      if (others.empty()) continue;
      std::sort(others.begin(), others.end(), [&](std::uint32_t x, std::uint32_t y) {
        const int s = compare_distance3d(p(a), p(x), p(y));
        return s != 0 ? s < 0 : x < y;
      });
      EXPECT_EQ(nearest[a], others[0]) << set.name;
      for (std::size_t j = 0; j < 3; ++j) EXPECT_EQ(knn[a * 3 + j], j < others.size() ? others[j] : kNone) << set.name;
    }
    auto length = [&](std::uint32_t a, std::uint32_t b) {
      return std::hypot(p(a)[0] - p(b)[0], p(a)[1] - p(b)[1], p(a)[2] - p(b)[2]);  // no overflow at 1e200
    };
    double tree = 0.0;
    for (const Edge& e : mst) tree += length(e.a, e.b);
    const double prim = prim_weight(v, length);
    EXPECT_NEAR(tree, prim, 1e-12 * std::max(prim, 1e-300)) << set.name;
  }
}

}  // namespace
}  // namespace tessera::test
