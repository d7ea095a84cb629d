// The alpha complex against an independent exact oracle (GMP rationals): every simplex's
// smallest orthogonal sphere solved by Gaussian elimination, attachment by the power of the
// opposite vertices, the values by GUDHI's top-down rule over faces enumerated here from the
// top simplices. Then the filtration must list the values in exact order with faces first,
// report doubles never below them, and the persistence must agree with the Euler
// characteristic at every value of the spectrum.
#include <gmpxx.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "random.hpp"
#include "tessera/alpha.hpp"
#include "tessera/delaunay2.hpp"
#include "tessera/delaunay3.hpp"
#include "tessera/error.hpp"
#include "tessera/regular2.hpp"
#include "tessera/regular3.hpp"

namespace tessera::test {
namespace {

using Key = std::vector<std::uint32_t>;

struct Oracle {
  int dim = 0;  // ambient
  std::span<const double> points, weights;
  mpq_class coordinate(std::uint32_t v, int k) const { return mpq_class(points[dim * v + k]); }
  mpq_class weight(std::uint32_t v) const { return weights.empty() ? mpq_class(0) : mpq_class(weights[v]); }

  // The centre (in coordinates) and squared radius of the smallest sphere orthogonal to s.
  std::pair<std::vector<mpq_class>, mpq_class> sphere(const Key& s) const {
    const int n = static_cast<int>(s.size()) - 1;
    // 2 (c - p) . (p_j - p) = |p_j - p|^2 + w_p - w_j, c = p + sum_i l_i (p_i - p).
    std::vector<std::vector<mpq_class>> u(n, std::vector<mpq_class>(dim));
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < dim; ++k) u[j][k] = coordinate(s[j + 1], k) - coordinate(s[0], k);
    std::vector<std::vector<mpq_class>> m(n, std::vector<mpq_class>(n + 1));
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        mpq_class dot = 0;
        for (int k = 0; k < dim; ++k) dot += u[i][k] * u[j][k];
        m[i][j] = 2 * dot;
      }
      mpq_class len = 0;
      for (int k = 0; k < dim; ++k) len += u[i][k] * u[i][k];
      m[i][n] = len + weight(s[0]) - weight(s[i + 1]);
    }
    for (int c = 0; c < n; ++c) {
      int pivot = c;
      while (m[pivot][c] == 0) ++pivot;
      std::swap(m[pivot], m[c]);
      for (int r = 0; r < n; ++r) {
        if (r == c || m[r][c] == 0) continue;
        const mpq_class f = m[r][c] / m[c][c];
        for (int j = c; j <= n; ++j) m[r][j] -= f * m[c][j];
      }
    }
    std::vector<mpq_class> centre(dim);
    for (int k = 0; k < dim; ++k) {
      centre[k] = coordinate(s[0], k);
      for (int j = 0; j < n; ++j) centre[k] += m[j][n] / m[j][j] * u[j][k];
    }
    mpq_class r2 = -weight(s[0]);
    for (int k = 0; k < dim; ++k) r2 += (centre[k] - coordinate(s[0], k)) * (centre[k] - coordinate(s[0], k));
    return {centre, r2};
  }
  bool inside(const Key& s, std::uint32_t y) const {
    const auto [c, r2] = sphere(s);
    mpq_class power = -weight(y) - r2;
    for (int k = 0; k < dim; ++k) power += (coordinate(y, k) - c[k]) * (coordinate(y, k) - c[k]);
    return power < 0;
  }
};

// The complex's simplices by dimension, as sorted keys, with the oracle's values and flags.
struct Expected {
  std::vector<std::map<Key, mpq_class>> value;
  std::vector<std::map<Key, bool>> attached;
};

Expected oracle_values(const AlphaComplex& ac, const Oracle& oracle) {
  const int top = ac.dimension();
  Expected out;
  out.value.resize(top + 1);
  out.attached.resize(top + 1);
  // Faces from the top simplices, and the cofacets of each with their opposite vertex.
  std::vector<std::map<Key, std::vector<std::pair<Key, std::uint32_t>>>> cofacets(top + 1);
  const auto tops = ac.simplices(top);
  for (std::size_t t = 0; t < ac.count(top); ++t) {
    Key s(tops.begin() + (top + 1) * t, tops.begin() + (top + 1) * (t + 1));
    std::sort(s.begin(), s.end());
    cofacets[top][s];
  }
  for (int k = top; k > 0; --k)
    for (const auto& [s, unused] : cofacets[k])
      for (std::size_t i = 0; i < s.size(); ++i) {
        Key f = s;
        f.erase(f.begin() + static_cast<std::ptrdiff_t>(i));
        cofacets[k - 1][f].push_back({s, s[i]});
      }
  for (int k = top; k >= 0; --k)
    for (const auto& [s, up] : cofacets[k]) {
      bool attached = false;
      for (const auto& [c, y] : up) attached = attached || oracle.inside(s, y);
      mpq_class v = oracle.sphere(s).second;
      if (attached) {
        v = out.value[k + 1].at(up[0].first);
        for (const auto& [c, y] : up) v = std::min(v, out.value[k + 1].at(c));
      }
      out.value[k][s] = v;
      out.attached[k][s] = attached;
    }
  return out;
}

// Checks ac against the oracle.
void expect_exact(const AlphaComplex& ac, std::span<const double> points, std::span<const double> weights) {
  const Oracle oracle{ac.ambient_dimension(), points, weights};
  const Expected expected = oracle_values(ac, oracle);
  const int top = ac.dimension();
  std::vector<mpq_class> value(ac.size());
  for (int k = 0; k <= top; ++k) {
    ASSERT_EQ(ac.count(k), expected.value[k].size()) << "dimension " << k;
    const auto s = ac.simplices(k);
    for (std::uint32_t i = 0; i < ac.count(k); ++i) {
      Key key(s.begin() + (k + 1) * i, s.begin() + (k + 1) * (i + 1));
      std::sort(key.begin(), key.end());
      ASSERT_TRUE(expected.value[k].count(key)) << "unexpected simplex of dimension " << k;
      value[ac.offset(k) + i] = expected.value[k].at(key);
      if (k < top) {
        EXPECT_EQ(ac.attached(k, i), expected.attached[k].at(key)) << "dimension " << k << " simplex " << i;
      }
      // Reported: never below the exact value, and close to it.
      const double reported = ac.values(k)[i];
      EXPECT_GE(mpq_class(reported), value[ac.offset(k) + i]);
      const double exact = value[ac.offset(k) + i].get_d();
      EXPECT_NEAR(reported, exact, 1e-12 * std::max(1.0, std::abs(exact)));
    }
  }
  // The filtration: exact order, ties by dimension then index; compare() agrees.
  const auto order = ac.filtration();
  ASSERT_EQ(order.size(), ac.size());
  for (std::size_t i = 0; i + 1 < order.size(); ++i) {
    const mpq_class& a = value[order[i]];
    const mpq_class& b = value[order[i + 1]];
    ASSERT_LE(a, b) << "filtration position " << i;
    const int sign = ac.compare(order[i], order[i + 1]);
    EXPECT_EQ(sign, a < b ? -1 : 0);
    if (a == b) {
      EXPECT_LT(order[i], order[i + 1]);
      EXPECT_EQ(ac.values(ac.simplex_of(order[i])[0])[ac.simplex_of(order[i])[1]],
                ac.values(ac.simplex_of(order[i + 1])[0])[ac.simplex_of(order[i + 1])[1]]);
    }
  }
  // Persistence: at every value of the spectrum, b0 - b1 + b2 is the Euler characteristic.
  for (const double alpha2 : ac.spectrum()) {
    long euler = 0;
    for (int k = 0; k <= top; ++k)
      for (std::uint32_t i = 0; i < ac.count(k); ++i)
        if (ac.compare(static_cast<std::uint32_t>(ac.offset(k) + i), alpha2) <= 0) euler += k % 2 == 0 ? 1 : -1;
    const auto b = ac.betti(alpha2);
    EXPECT_EQ(euler, long(b[0]) - long(b[1]) + long(b[2])) << "alpha^2 " << alpha2;
  }
  // The whole complex is the triangulation: contractible.
  const auto b = ac.betti(std::numeric_limits<double>::max());
  EXPECT_EQ(b[0], 1u);
  EXPECT_EQ(b[1], 0u);
  EXPECT_EQ(b[2], 0u);
}

std::vector<double> random_points(int n, int dim, std::uint64_t seed) {
  Random rng(seed);
  std::vector<double> p(static_cast<std::size_t>(n) * dim);
  for (double& x : p) x = rng.uniform();
  return p;
}

std::vector<double> grid(int side, int dim) {
  std::vector<double> p;
  const int n = dim == 2 ? side * side : side * side * side;
  for (int i = 0; i < n; ++i) {
    p.push_back(i % side);
    p.push_back(i / side % side);
    if (dim == 3) p.push_back(i / side / side);
  }
  return p;
}

TEST(AlphaComplex, Random3d) {
  const auto p = random_points(150, 3, 1);
  const Delaunay3 dt(p);
  const AlphaComplex ac(dt);
  EXPECT_EQ(ac.dimension(), 3);
  expect_exact(ac, p, {});
}

TEST(AlphaComplex, Grid3dHasManyTies) {
  const auto p = grid(4, 3);
  const AlphaComplex ac{Delaunay3(p)};
  expect_exact(ac, p, {});
  // Unit cubes: the tetrahedra all have circumradius^2 3/4.
  EXPECT_EQ(ac.spectrum(AlphaMode::regularized), std::vector<double>{0.75});
}

TEST(AlphaComplex, Weighted3d) {
  const auto p = random_points(120, 3, 2);
  Random rng(3);
  std::vector<double> w(120);
  for (double& x : w) x = rng.uniform(-0.01, 0.02);
  const Regular3 rt(p, w);
  const AlphaComplex ac(rt);
  EXPECT_TRUE(ac.weighted());
  expect_exact(ac, p, w);
}

TEST(AlphaComplex, Coplanar3dIsPlanar) {
  auto q = random_points(80, 2, 4);
  std::vector<double> p;
  for (std::size_t i = 0; i < q.size(); i += 2) p.insert(p.end(), {q[i], q[i + 1], q[i]});  // exactly on the plane x = z
  const AlphaComplex ac{Delaunay3(p)};
  EXPECT_EQ(ac.dimension(), 2);
  EXPECT_EQ(ac.ambient_dimension(), 3);
  expect_exact(ac, p, {});
}

TEST(AlphaComplex, Random2dAndGrid) {
  for (const auto& p : {random_points(300, 2, 5), grid(7, 2)}) {
    const AlphaComplex ac{Delaunay2(p)};
    EXPECT_EQ(ac.dimension(), 2);
    expect_exact(ac, p, {});
  }
}

TEST(AlphaComplex, Weighted2d) {
  const auto p = random_points(200, 2, 6);
  Random rng(7);
  std::vector<double> w(200);
  for (double& x : w) x = rng.uniform(-0.002, 0.004);
  const AlphaComplex ac{Regular2(p, w)};
  expect_exact(ac, p, w);
}

TEST(AlphaComplex, CollinearAndSinglePoint) {
  const std::vector<double> line = {0, 0, 3, 3, 1, 1, 7, 7};
  const AlphaComplex ac{Delaunay2(line)};
  EXPECT_EQ(ac.dimension(), 1);
  expect_exact(ac, line, {});
  // Edges of lengths sqrt(2), 2 sqrt(2), 4 sqrt(2): values 1/2, 2, 8.
  EXPECT_EQ(ac.spectrum(AlphaMode::regularized), (std::vector<double>{0.5, 2.0, 8.0}));
  const std::vector<double> one = {1, 2, 3};
  const AlphaComplex single{Delaunay3(one)};
  EXPECT_EQ(single.dimension(), 0);
  EXPECT_EQ(single.count(0), 1u);
  EXPECT_TRUE(AlphaComplex{Delaunay3(std::vector<double>{})}.filtration().empty());
}

TEST(AlphaComplex, HugeAndTinyMagnitudes) {
  for (const double scale : {0x1p-500, 0x1p500}) {
    auto p = random_points(100, 3, 8);
    for (double& x : p) x *= scale;
    const AlphaComplex ac{Delaunay3(p)};
    expect_exact(ac, p, {});
  }
}

TEST(AlphaComplex, ObtuseTriangleEdgeIsAttached) {
  // The long edge of an obtuse triangle has the third vertex inside its diametral circle.
  const std::vector<double> p = {0, 0, 4, 0, 1, 0.5};
  const AlphaComplex ac{Delaunay2(p)};
  ASSERT_EQ(ac.count(1), 3u);
  int attached = 0;
  for (std::uint32_t e = 0; e < 3; ++e) attached += ac.attached(1, e);
  EXPECT_EQ(attached, 1);
  // Every edge and the triangle enter together at the circumradius^2 of the triangle, or
  // before: the spectrum in GENERAL mode has 0 (the vertices), the two short edges' and the
  // triangle's values.
  EXPECT_EQ(ac.spectrum().size(), 4u);
  EXPECT_EQ(ac.solid_components(ac.spectrum().back()), 1u);
  EXPECT_EQ(ac.solid_components(0.1), 0u);
}

TEST(AlphaComplex, ValuesOutOfRangeAreRejected) {
  const std::vector<double> p = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 1e-40, 1, 1};
  EXPECT_THROW(AlphaComplex{Delaunay3(p)}, InputError);
}

}  // namespace
}  // namespace tessera::test
