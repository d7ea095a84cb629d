// The 3D engine over another conflict test (src/delaunay3/conflict.hpp): the builder, the
// parallel passes and the validator run with the power test of weighted points. Checked
// against a brute-force regular triangulation (a cell is one iff every other weighted point
// has positive power distance to its orthogonal sphere, the same perturbed predicate), and
// with equal weights against Delaunay3, cell for cell.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "delaunay3/engine.hpp"
#include "kernel/dynamic_inputs.hpp"
#include "point_sets3.hpp"
#include "random.hpp"
#include "tessera/delaunay3.hpp"
#include "tessera/predicates.hpp"

namespace tessera {
namespace {

using test::canonical_tetrahedra;
using test::Random;
using test::Tetrahedron;

detail::Triangulation3 weighted(const std::vector<double>& xyz, const std::vector<double>& w, unsigned threads = 1) {
  detail::Triangulation3 t;
  detail::track_magnitudes(xyz, t.smallest_magnitude_, t.largest_magnitude_);
  t.weights_ = w;
  detail::build3<PowerTest3>(t, xyz, 0, threads);
  return t;
}

std::vector<Tetrahedron> cells(const detail::Triangulation3& t) { return canonical_tetrahedra(t.tds_.finite_cells()); }

std::string problems(const Validation& v) {
  std::string s;
  for (const auto& p : v.problems) s += p + "\n";
  return s;
}

// The regular triangulation by its definition, for few points in general position of their
// lifted heights (the perturbation): the positively oriented tetrahedra whose orthogonal
// sphere has every other point outside (power test < 0), and the points in none.
struct Regular {
  std::vector<Tetrahedron> cells;
  std::set<std::uint32_t> hidden;
};
Regular brute_force(const std::vector<double>& xyz, const std::vector<double>& w) {
  const auto n = static_cast<std::uint32_t>(w.size());
  auto P = [&](std::uint32_t i) { return &xyz[3 * std::size_t{i}]; };
  Regular r;
  std::vector<std::uint32_t> flat;
  std::vector<std::uint8_t> used(n, 0);
  for (std::uint32_t a = 0; a < n; ++a)
    for (std::uint32_t b = a + 1; b < n; ++b)
      for (std::uint32_t c = b + 1; c < n; ++c)
        for (std::uint32_t d = c + 1; d < n; ++d) {
          std::uint32_t t[4] = {a, b, c, d};
          const int o = orient3d(P(a), P(b), P(c), P(d));
          if (o == 0) continue;
          if (o < 0) std::swap(t[0], t[1]);
          bool empty = true;
          for (std::uint32_t e = 0; e < n && empty; ++e) {
            if (e == a || e == b || e == c || e == d) continue;
            empty = power_test3d_sos(P(t[0]), w[t[0]], P(t[1]), w[t[1]], P(t[2]), w[t[2]], P(t[3]), w[t[3]], P(e),
                                     w[e]) < 0;
          }
          if (!empty) continue;
          flat.insert(flat.end(), t, t + 4);
          for (const std::uint32_t v : t) used[v] = 1;
        }
  r.cells = canonical_tetrahedra(flat);
  for (std::uint32_t i = 0; i < n; ++i)
    if (!used[i]) r.hidden.insert(i);
  return r;
}

TEST(Engine3, PowerTestWithEqualWeightsGivesDelaunay3CellForCell) {
  for (const auto& set : test::standard_point_sets_3d(300, 7)) {
    if (set.dimension < 2) continue;  // (weighted points on a line: not yet)
    SCOPED_TRACE(set.name);
    const std::size_t n = set.xyz.size() / 3;
    Delaunay3Options one;
    one.threads = 1;
    const Delaunay3 dt(set.xyz, one);
    for (const double weight : {0.0, 0.25}) {
      // (Equal weights shift the lifted column by a multiple of the ones column: the same
      // determinant, hence the same perturbed decisions.)
      const std::vector<double> w(n, set.name.find("1e") != std::string::npos ? 0.0 : weight);
      const detail::Triangulation3 t = weighted(set.xyz, w);
      EXPECT_EQ(t.dimension_, dt.dimension());
      EXPECT_TRUE(t.hidden_.empty());
      EXPECT_EQ(cells(t), canonical_tetrahedra(dt.tds().finite_cells()));
      EXPECT_EQ(t.vertex_of_input_, std::vector<std::uint32_t>(dt.vertex_of_input().begin(), dt.vertex_of_input().end()));
      const Validation v = detail::validate3<PowerTest3>(t);
      EXPECT_TRUE(v.ok()) << problems(v);
    }
  }
}

TEST(Engine3, RandomWeightsMatchTheBruteForceRegularTriangulation) {
  Random rng(11);
  for (int trial = 0; trial < 6; ++trial) {
    SCOPED_TRACE(trial);
    const std::size_t n = 28;
    std::vector<double> xyz, w;
    for (std::size_t i = 0; i < n; ++i) {
      for (int k = 0; k < 3; ++k) xyz.push_back(rng.uniform());
      // Large enough weights for many hidden points, negative ones too.
      w.push_back((rng.uniform() - 0.3) * 0.1 * (trial + 1));
    }
    const detail::Triangulation3 t = weighted(xyz, w);
    const Regular r = brute_force(xyz, w);
    EXPECT_EQ(cells(t), r.cells);
    EXPECT_EQ(std::set<std::uint32_t>(t.hidden_.begin(), t.hidden_.end()), r.hidden);
    EXPECT_EQ(t.hidden_.size(), r.hidden.size()) << "a point hidden twice";
    EXPECT_EQ(t.vertex_count_, n - r.hidden.size());
    const Validation v = detail::validate3<PowerTest3>(t);
    EXPECT_TRUE(v.ok()) << problems(v);
    if (trial >= 2) {
      EXPECT_FALSE(r.hidden.empty()) << "the weights should hide some points";
    }
  }
}

TEST(Engine3, DegenerateGridWithFewWeightsMatchesTheBruteForce) {
  // A 3 x 3 x 3 integer grid with weights 0, 1 and 2: cospherical and coplanar everywhere,
  // so the perturbation decides most tests.
  Random rng(5);
  for (int trial = 0; trial < 4; ++trial) {
    std::vector<double> xyz, w;
    for (int i = 0; i < 27; ++i) {
      xyz.insert(xyz.end(), {double(i % 3), double(i / 3 % 3), double(i / 9)});
      w.push_back(double(rng.integer(0, 3)) * 0.5);
    }
    const detail::Triangulation3 t = weighted(xyz, w);
    const Regular r = brute_force(xyz, w);
    EXPECT_EQ(cells(t), r.cells);
    EXPECT_EQ(std::set<std::uint32_t>(t.hidden_.begin(), t.hidden_.end()), r.hidden);
    const Validation v = detail::validate3<PowerTest3>(t);
    EXPECT_TRUE(v.ok()) << problems(v);
  }
}

// Inputs hidden directly or through the vertex they are merged onto.
std::set<std::uint32_t> hidden_inputs(const detail::Triangulation3& t) {
  const std::set<std::uint32_t> h(t.hidden_.begin(), t.hidden_.end());
  std::set<std::uint32_t> out;
  for (std::uint32_t i = 0; i < t.vertex_of_input_.size(); ++i)
    if (h.count(t.vertex_of_input_[i])) out.insert(i);
  return out;
}

TEST(Engine3, EqualPointsMergeOnlyWithEqualWeights) {
  // Point 4 repeats point 0 with its weight, point 5 with a larger one (0 and 4 are
  // hidden), point 6 repeats point 1 with a smaller one (hidden). Whether 4 is merged onto
  // 0 or hidden on its own depends on which comes first: the cells do not.
  const std::vector<double> xyz = {0.2, 0.3, 0.4, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0.2, 0.3, 0.4, 0.2, 0.3, 0.4, 1, 0, 0,
                                   -1, -1, -1};
  const std::vector<double> w = {0.01, 0, 0, 0, 0.01, 0.02, -0.5, 0};
  const detail::Triangulation3 t = weighted(xyz, w);
  const Regular r = brute_force(xyz, w);
  EXPECT_EQ(r.hidden, (std::set<std::uint32_t>{0, 4, 6}));
  EXPECT_EQ(hidden_inputs(t), r.hidden);
  EXPECT_EQ(cells(t), r.cells);
  const Validation v = detail::validate3<PowerTest3>(t);
  EXPECT_TRUE(v.ok()) << problems(v);
}

TEST(Engine3, ParallelPassesWithWeightsGiveTheSequentialCells) {
  // Enough points for the parallel rounds (builder.hpp: kParallelRound), weights that hide
  // about a tenth of them.
  Random rng(3);
  const std::size_t n = 30000;
  std::vector<double> xyz, w;
  for (std::size_t i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k) xyz.push_back(rng.uniform());
    w.push_back(rng.uniform() * 2e-3);
  }
  const detail::Triangulation3 one = weighted(xyz, w, 1);
  const detail::Triangulation3 two = weighted(xyz, w, 2);
  EXPECT_GT(two.parallel_insertions_, n / 2);
  EXPECT_GT(one.hidden_.size(), n / 50);
  EXPECT_EQ(cells(one), cells(two));
  EXPECT_EQ(std::set<std::uint32_t>(one.hidden_.begin(), one.hidden_.end()),
            std::set<std::uint32_t>(two.hidden_.begin(), two.hidden_.end()));
  for (const auto* t : {&one, &two}) {
    const Validation v = detail::validate3<PowerTest3>(*t);
    EXPECT_TRUE(v.ok()) << problems(v);
  }
}

TEST(Engine3, CaffeineAtomsAsBalls) {
  // Real data: 23 atoms, weight = squared van der Waals radius (../shared/data).
  const std::filesystem::path file = std::filesystem::path(TESSERA_SHARED_DATA) / "weighted" / "caffeine.xyzw";
  if (!std::filesystem::exists(file)) GTEST_SKIP() << file << " not found";
  std::ifstream in(file);
  std::vector<double> xyz, w;
  double x, y, z, r2;
  while (in >> x >> y >> z >> r2) {
    xyz.insert(xyz.end(), {x, y, z});
    w.push_back(r2);
  }
  ASSERT_EQ(w.size(), 23u);
  const detail::Triangulation3 t = weighted(xyz, w);
  const Regular r = brute_force(xyz, w);
  EXPECT_EQ(cells(t), r.cells);
  EXPECT_EQ(std::set<std::uint32_t>(t.hidden_.begin(), t.hidden_.end()), r.hidden);
  const Validation v = detail::validate3<PowerTest3>(t);
  EXPECT_TRUE(v.ok()) << problems(v);
}

TEST(Engine3, RemovalWithWeightsGivesTheRegularTriangulationOfTheRest) {
  // Weights that hide nothing (removal brings no hidden point back: not yet), a third of
  // the points removed one by one, hull vertices among them; then the brute force of the
  // rest, in the remaining ids.
  Random rng(19);
  const std::size_t n = 36;
  std::vector<double> xyz, w;
  for (std::size_t i = 0; i < 3 * n; ++i) xyz.push_back(rng.uniform());
  // Balls inside half the distance to the nearest other point are disjoint: each center
  // is in its own power cell, so nothing is hidden.
  for (std::size_t i = 0; i < n; ++i) {
    double nearest = INFINITY;
    for (std::size_t j = 0; j < n; ++j)
      if (j != i)
        nearest = std::min(nearest, std::hypot(xyz[3 * i] - xyz[3 * j], xyz[3 * i + 1] - xyz[3 * j + 1],
                                               xyz[3 * i + 2] - xyz[3 * j + 2]));
    w.push_back(rng.uniform() * 0.24 * nearest * nearest);
  }
  detail::Triangulation3 t = weighted(xyz, w);
  ASSERT_TRUE(t.hidden_.empty());
  std::vector<std::uint32_t> kept;
  for (std::uint32_t v = 0; v < n; ++v) {
    if (v % 3 != 1) {
      kept.push_back(v);
      continue;
    }
    std::uint32_t start = 0;
    while (t.tds_.is_free(start) || t.tds_.index_of(start, v) < 0) ++start;
    IdSet seen;
    std::vector<std::uint32_t> star;
    t.tds_.star(v, start, seen, star);
    t.vertex_of_input_[v] = kNone;
    --t.vertex_count_;
    --t.live_inputs_;
    ASSERT_TRUE(detail::remove_vertex3<PowerTest3>(t, v, star));
    const Validation check = detail::validate3<PowerTest3>(t);
    ASSERT_TRUE(check.ok()) << "after removing " << v << "\n" << problems(check);
  }
  std::vector<double> rest_xyz, rest_w;
  for (const std::uint32_t v : kept) {
    rest_xyz.insert(rest_xyz.end(), {xyz[3 * v], xyz[3 * v + 1], xyz[3 * v + 2]});
    rest_w.push_back(w[v]);
  }
  Regular r = brute_force(rest_xyz, rest_w);
  for (Tetrahedron& c : r.cells)
    for (std::uint32_t& u : c) u = kept[u];
  std::vector<std::uint32_t> flat;
  for (const Tetrahedron& c : r.cells) flat.insert(flat.end(), c.begin(), c.end());
  EXPECT_EQ(cells(t), canonical_tetrahedra(flat));
  // (The weights matter: the Delaunay triangulation of the rest differs.)
  std::vector<std::uint32_t> plain = Delaunay3(rest_xyz).tetrahedra();
  for (std::uint32_t& u : plain) u = kept[u];
  EXPECT_NE(canonical_tetrahedra(plain), canonical_tetrahedra(flat));
}

TEST(Engine3, ValidatorCatchesAWrongHiddenPointAndANonRegularFacet) {
  Random rng(2);
  std::vector<double> xyz, w;
  for (int i = 0; i < 40; ++i) {
    for (int k = 0; k < 3; ++k) xyz.push_back(rng.uniform());
    w.push_back(0.0);
  }
  detail::Triangulation3 t = weighted(xyz, w);
  ASSERT_TRUE(detail::validate3<PowerTest3>(t).ok());
  // A much larger weight for the vertex nearest the center (an interior one) breaks the
  // regularity of its facets.
  std::size_t inner = 0;
  auto far = [&](std::size_t i) {
    double d = 0;
    for (int k = 0; k < 3; ++k) d += (xyz[3 * i + k] - 0.5) * (xyz[3 * i + k] - 0.5);
    return d;
  };
  for (std::size_t i = 1; i < 40; ++i)
    if (far(i) < far(inner)) inner = i;
  detail::Triangulation3 heavier = t;
  heavier.weights_[inner] = 0.2;
  EXPECT_FALSE(detail::validate3<PowerTest3>(heavier).ok());
  // Claiming a vertex hidden is caught.
  detail::Triangulation3 claimed = t;
  claimed.hidden_.push_back(static_cast<std::uint32_t>(inner));
  --claimed.vertex_count_;
  EXPECT_FALSE(detail::validate3<PowerTest3>(claimed).ok());
}

}  // namespace
}  // namespace tessera
