// The 2D and 3D predicates against exact rational arithmetic (GMP), on every family of
// tests/support/predicate_cases.hpp. The long run (long_predicates.cpp) does 10^6 cases.
#include <gtest/gtest.h>

#include <algorithm>

#include "kernel/adaptive.hpp"
#include "predicate_cases.hpp"

namespace tessera::test {
namespace {

struct Param {
  Kind kind;
  int d;
  Family family;
};

class PredicateAgreement : public ::testing::TestWithParam<Param> {};

TEST_P(PredicateAgreement, MatchesGmp) {
  const Param p = GetParam();
  const Agreement a = check_agreement(p.kind, p.d, p.family, 3000, 1);
  EXPECT_EQ(a.mismatches, 0u) << a.first_mismatch;
  EXPECT_EQ(a.cases, 3000u);
  // Degenerate families must really produce exact zeros, or they test nothing.
  if (p.family == Family::degenerate) {
    EXPECT_EQ(a.zeros, a.cases);
  }
  if (p.family == Family::tiny_grid) {
    EXPECT_GT(a.zeros, 0u);
  }
}

std::vector<Param> params() {
  std::vector<Param> out;
  for (int d : {2, 3})
    for (Kind k : {Kind::orient, Kind::insphere, Kind::power})
      for (Family f : all_families()) out.push_back({k, d, f});
  return out;
}

INSTANTIATE_TEST_SUITE_P(Kernel, PredicateAgreement, ::testing::ValuesIn(params()),
                         [](const auto& tp) {
                           return std::string(kind_name(tp.param.kind)) + "_" +
                                  std::to_string(tp.param.d) + "d_" +
                                  family_name(tp.param.family);
                         });

// Hand-checked values, so the sign conventions are pinned down independently of the oracle.
TEST(Predicates, Conventions) {
  const double a[] = {0, 0}, b[] = {1, 0}, c[] = {0, 1}, inside[] = {0.25, 0.25},
               outside[] = {2, 2}, on[] = {1, 1};
  EXPECT_EQ(orient2d(a, b, c), 1);   // counter-clockwise
  EXPECT_EQ(orient2d(a, c, b), -1);
  EXPECT_EQ(incircle(a, b, c, inside), 1);
  EXPECT_EQ(incircle(a, b, c, outside), -1);
  EXPECT_EQ(incircle(a, b, c, on), 0);
  const double p[] = {0, 0, 0}, q[] = {1, 0, 0}, r[] = {0, 1, 0}, below[] = {0, 0, -1};
  EXPECT_EQ(orient3d(p, q, r, below), 1);  // d below the ccw plane a b c
  const double in3[] = {0.1, 0.1, -0.1}, out3[] = {5, 5, 5};
  EXPECT_EQ(insphere(p, q, r, below, in3), 1);
  EXPECT_EQ(insphere(p, q, r, below, out3), -1);
  // Power test with zero weights is the in-circle test; a big weight on d means conflict.
  EXPECT_EQ(power_test2d(a, 0, b, 0, c, 0, outside, 0), -1);
  EXPECT_EQ(power_test2d(a, 0, b, 0, c, 0, outside, 100), 1);
}

// Shewchuk's classic failure of the naive orient2d: points near (0.5, 0.5) on a 2^-53 grid.
TEST(Predicates, NearCollinearGridIsExact) {
  const double b[] = {12, 12}, c[] = {24, 24};
  int disagreements = 0;
  for (int i = 0; i < 256; ++i)
    for (int j = 0; j < 256; ++j) {
      const double a[] = {0.5 + i * 0x1p-53, 0.5 + j * 0x1p-53};
      const double* pts[] = {a, b, c};
      disagreements += orient2d(a, b, c) != oracle_orient(pts, 2);
    }
  EXPECT_EQ(disagreements, 0);
}

// Nonzero results where a double evaluation of the determinant gives exactly 0 or the
// wrong sign: a cocircular quadruple moved by one ulp.
TEST(Predicates, OneUlpOffCocircular) {
  const double a[] = {3, 4}, b[] = {-4, 3}, c[] = {-3, -4};
  for (int ulps : {-2, -1, 1, 2}) {
    const double d[] = {move_ulps(4.0, ulps), -3};
    const double* pts[] = {a, b, c, d};
    EXPECT_EQ(incircle(a, b, c, d), oracle_lifted(pts, 2)) << ulps;
    EXPECT_NE(incircle(a, b, c, d), 0);
  }
}

// Regression: a product of the determinant overflowed while the semi-static bound stayed
// finite, and the filter trusted an infinite determinant.
TEST(Predicates, InsphereNearOverflowIsExact) {
  const double a[] = {0x1.189257dc5b3d6p+204, -0x1.afd14ef7dddf6p+204, -0x1.43ba9a394946ap+204};
  const double b[] = {-0x1.233e4e759765ap+204, -0x1.792deaf8970a0p+204, -0x1.14346f67fedeep+204};
  const double c[] = {0x1.d0f399b98b6c0p+204, -0x1.5ac730799f452p+204, -0x1.10740f7cb3efcp+204};
  const double d[] = {0x1.590c39a63426dp+204, 0x1.098ec709cd0acp+204, 0x1.71319aaafcdb6p+204};
  const double e[] = {0, 0, 0};
  const double* pts[] = {a, b, c, d, e};
  EXPECT_EQ(insphere(a, b, c, d, e), oracle_lifted(pts, 3));
  // Points around 2^(1024/k) for each degree k, where products start to overflow.
  Random rng(12);
  for (int t = 0; t < 20000; ++t) {
    const int exponent = t % 4 == 0 ? 204 : t % 4 == 1 ? 255 : t % 4 == 2 ? 340 : 511;
    double q[5][3];
    for (auto& point : q)
      for (double& x : point) x = std::ldexp(rng.uniform(-1.0, 1.0), exponent);
    const double* p[] = {q[0], q[1], q[2], q[3], q[4]};
    ASSERT_EQ(insphere(q[0], q[1], q[2], q[3], q[4]), oracle_lifted(p, 3)) << t;
    ASSERT_EQ(incircle(q[0], q[1], q[2], q[3]), oracle_lifted(std::span(p, 4), 2)) << t;
    ASSERT_EQ(orient3d(q[0], q[1], q[2], q[3]), oracle_orient(std::span(p, 4), 3)) << t;
    ASSERT_EQ(orient2d(q[0], q[1], q[2]), oracle_orient(std::span(p, 3), 2)) << t;
  }
}

// Mixed magnitudes at the edge of the documented spread: 1 next to 2^-400 in 2D.
TEST(Predicates, MixedMagnitudesWithinTheSpread) {
  Random rng(13);
  for (int t = 0; t < 5000; ++t) {
    double q[4][2];
    for (auto& point : q)
      for (double& x : point) x = rng.integer(0, 1) ? rng.uniform(-1.0, 1.0) : std::ldexp(rng.uniform(-1.0, 1.0), -400);
    const double* p[] = {q[0], q[1], q[2], q[3]};
    ASSERT_EQ(incircle(q[0], q[1], q[2], q[3]), oracle_lifted(p, 2)) << t;
    ASSERT_EQ(orient2d(q[0], q[1], q[2]), oracle_orient(std::span(p, 3), 2)) << t;
  }
}

// The exact fallbacks' integer stage (src/kernel/predicates.cpp): differences that are,
// after one power-of-two scaling, integers below 2^bits (orient2d 25, incircle 12,
// orient3d 16, insphere 9) are evaluated in plain floating point. Around each boundary
// (largest difference 2^bits - 1, 2^bits, 2^bits + 1, odd or even so that the scaling does
// or does not leave integers), with extreme differences (every partial result near its
// bound), exact zeros (coplanar, cospherical), and the whole case scaled by powers of two
// (2^+-600, where the scaling itself must be exact) and by 1e+-200 (inexact: other stages),
// every predicate and the lexicographic perturbed forms agree with GMP.
TEST(Predicates, IntegerStageBoundaries) {
  Random rng(14);
  // Lexicographic priorities as ids, ties to the earlier argument (predicate_cases.hpp).
  auto lex_ids = [](std::span<const double* const> p, int d) {
    std::vector<std::uint32_t> ids(p.size(), 0);
    auto less = [&](std::size_t i, std::size_t j) {
      return std::lexicographical_compare(p[i], p[i] + d, p[j], p[j] + d);
    };
    auto equal = [&](std::size_t i, std::size_t j) { return std::equal(p[i], p[i] + d, p[j]); };
    for (std::size_t i = 0; i < p.size(); ++i)
      for (std::size_t j = 0; j < p.size(); ++j)
        if (less(j, i) || (j > i && equal(i, j))) ++ids[i];
    return ids;
  };
  const double scales[] = {1.0, 0x1p600, 0x1p-600, 1e200, 1e-200, 0.5, 3.0};
  int checked = 0, zeros = 0;
  for (int bits : {9, 12, 16, 25}) {
    for (int t = 0; t < 6000; ++t) {
      const long limit = (1l << bits) + (t % 3) - 1;  // 2^bits - 1, 2^bits, 2^bits + 1
      const double scale = scales[(t / 3) % 7];
      // Offsets from the last point: extremes +-limit (or +-limit/2, +-limit/4: even
      // differences that scale down to integers) most of the time.
      double q[5][3];
      const double base[3] = {static_cast<double>(rng.integer(-1000, 1000)), t % 2 ? 0x1p40 : 0.0,
                              static_cast<double>(rng.integer(-5, 5))};
      const int shape = rng.integer(0, 3);
      for (int i = 0; i < 5; ++i)
        for (int k = 0; k < 3; ++k) {
          long o = 0;
          switch (rng.integer(0, 4)) {
            case 0: o = limit; break;
            case 1: o = -limit; break;
            case 2: o = limit / 2 * (rng.integer(0, 1) ? 1 : -1); break;
            case 3: o = rng.integer(-1000, 1000) % (limit + 1); break;
            default: o = 0; break;
          }
          q[i][k] = i == 4 ? base[k] : base[k] + static_cast<double>(o);
        }
      if (shape == 1) {
        // Coplanar (z = base) and, in 2D, collinear along x: exact zeros of the orientations.
        for (int i = 0; i < 5; ++i) q[i][2] = base[2];
        q[2][1] = q[0][1];
        q[3][1] = q[0][1];
        q[4][1] = q[0][1];
      } else if (shape >= 2) {
        // On a sphere about the last point's base: distinct signed permutations of one
        // (a, b, c) with |a|, |b|, |c| up to limit / 2, so that differences reach the limit
        // and the partial results are large while the determinant is zero; shape 3 then
        // moves one coordinate by 1 (a small nonzero determinant among large terms).
        const long h = limit / 2;
        const long v[3] = {h - rng.integer(0, 1), h - rng.integer(0, 3), rng.integer(1, static_cast<int>(std::min(h, 1000l)))};
        int made = 0;
        for (int perm = 0; perm < 48 && made < 5; ++perm) {
          if (rng.integer(0, 2) != 0 && perm < 40) continue;
          static constexpr int kPerm[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
          const int* pm = kPerm[perm % 6];
          const int signs = perm / 6;
          double cand[3];
          for (int k = 0; k < 3; ++k)
            cand[k] = base[k] + static_cast<double>((signs >> k) & 1 ? -v[pm[k]] : v[pm[k]]);
          bool fresh = true;
          for (int i = 0; i < made; ++i) fresh &= !std::equal(cand, cand + 3, q[i]);
          if (!fresh) continue;
          std::copy(cand, cand + 3, q[made++]);
        }
        if (made == 5) {
          // The sphere's center is base: shift so that the last point is the subtrahend and
          // keep the others as they are (still cospherical).
          if (shape == 3) q[4][rng.integer(0, 2)] += rng.integer(0, 1) ? 1 : -1;
        }
      }
      for (auto& point : q)
        for (double& x : point) x *= scale;
      const double* p[] = {q[0], q[1], q[2], q[3], q[4]};
      std::vector<double> flat;
      for (const auto& point : q) flat.insert(flat.end(), point, point + 3);
      if (find_range_issue(flat, 3)) continue;  // 2^40 next to 1 times 1e-200: past the spread
      // 2D on (x, y), in the same points.
      double r2[5][2];
      for (int i = 0; i < 5; ++i) {
        r2[i][0] = q[i][0];
        r2[i][1] = q[i][1];
      }
      const double* p2[] = {r2[0], r2[1], r2[2], r2[3], r2[4]};
      ASSERT_EQ(orient2d(r2[0], r2[1], r2[2]), oracle_orient(std::span(p2, 3), 2)) << bits << " " << t;
      ASSERT_EQ(orient3d(q[0], q[1], q[2], q[3]), oracle_orient(std::span(p, 4), 3)) << bits << " " << t;
      const int circle = oracle_lifted(std::span(p2, 4), 2);
      ASSERT_EQ(incircle(r2[0], r2[1], r2[2], r2[3]), circle) << bits << " " << t;
      const int sphere = oracle_lifted(p, 3);
      ASSERT_EQ(insphere(q[0], q[1], q[2], q[3], q[4]), sphere) << bits << " " << t;
      zeros += sphere == 0;
      const int circle_sos = circle != 0 ? circle : oracle_lifted_perturbed(std::span(p2, 4), 2, {}, lex_ids(std::span(p2, 4), 2));
      ASSERT_EQ(incircle_sos(r2[0], r2[1], r2[2], r2[3]), circle_sos) << bits << " " << t;
      const int sphere_sos = sphere != 0 ? sphere : oracle_lifted_perturbed(p, 3, {}, lex_ids(p, 3));
      ASSERT_EQ(insphere_sos(q[0], q[1], q[2], q[3], q[4]), sphere_sos) << bits << " " << t;
      ++checked;
    }
  }
  EXPECT_GT(checked, 20000);
  EXPECT_GT(zeros, 1000);
}

// The largest partial results of the insphere integer stage: every difference +-(2^9 - 1)
// (so 72 M^5 is approached), against GMP, at unit scale and scaled by 2^+-600.
TEST(Predicates, InsphereIntegerStageExtremes) {
  const double m = 511;
  int checked = 0;
  for (unsigned pattern = 0; pattern < (1u << 12); pattern += 7) {
    for (const double scale : {1.0, 0x1p600, 0x1p-600}) {
      double q[5][3] = {};
      for (int i = 0; i < 4; ++i)
        for (int k = 0; k < 3; ++k)
          q[i][k] = ((pattern >> (3 * i + k)) & 1 ? 1 : -1) * (m - ((pattern + 5 * i + k) % 3)) * scale;
      const double* p[] = {q[0], q[1], q[2], q[3], q[4]};
      ASSERT_EQ(insphere(q[0], q[1], q[2], q[3], q[4]), oracle_lifted(p, 3)) << pattern;
      ASSERT_EQ(orient3d(q[0], q[1], q[2], q[3]), oracle_orient(std::span(p, 4), 3)) << pattern;
      ++checked;
    }
  }
  EXPECT_GT(checked, 1500);
}

// The AVX2 in-sphere filter (predicates.hpp, -march=native builds) on its own: whenever it
// decides, its sign is GMP's. Families: uniform (where it decides nearly always, so a lane or
// sign mistake shows), cospherical lattice points moved by 2^j ulps (j = 0..20: from exact
// zeros and 1-ulp cases the filter must leave alone up to cases it decides, across its
// bound), 2^-k grids (exact zeros), points rounded onto a sphere, and magnitudes near
// 1e-150 and 1e+150 (products underflow or overflow: never decided) and 1e+-60.
TEST(Predicates, InsphereAvx2FilterIsExact) {
#if !TESSERA_PREDICATES_AVX2
  GTEST_SKIP() << "built without the AVX2 filter (TESSERA_SCALAR_PREDICATES, or not x86)";
#else
  if (!filters::kAvx2) GTEST_SKIP() << "this processor has no AVX2";
  Random rng(15);
  const auto& sphere = lattice_sphere(3);
  struct Count {
    int cases = 0, decided = 0, zeros = 0;
  };
  Count counts[8];  // the seven families, and the cases scaled to 1e+-150
  for (int t = 0; t < 70000; ++t) {
    const int family = t % 7;
    double q[5][3], scale = 1.0;
    switch (family) {
      case 0:  // uniform
        for (auto& point : q)
          for (double& x : point) x = rng.uniform(-1.0, 1.0);
        break;
      case 1:
      case 2: {  // lattice sphere about an integer center, scaled by 2^-4, one point moved
        int center[3];
        for (int& x : center) x = rng.integer(-50, 50);
        for (int i = 0; i < 5;) {
          const auto& v = sphere[rng.next() % sphere.size()];
          for (int k = 0; k < 3; ++k) q[i][k] = std::ldexp(center[k] + v[k], -4);
          bool fresh = true;
          for (int j = 0; j < i; ++j) fresh &= !std::equal(q[i], q[i] + 3, q[j]);
          i += fresh;
        }
        // Family 1: 1 ulp or none; family 2: 2^j ulps, j = 0..20.
        const int i = rng.integer(0, 4), k = rng.integer(0, 2);
        if (q[i][k] != 0) {
          const double ulp = std::nextafter(std::abs(q[i][k]), INFINITY) - std::abs(q[i][k]);
          const int sign = rng.integer(0, 1) ? 1 : -1;
          q[i][k] += family == 1 ? sign * rng.integer(0, 1) * ulp : sign * std::ldexp(ulp, rng.integer(0, 20));
        }
        break;
      }
      case 3: {  // the grid 2^-bits
        static constexpr int kBits[] = {1, 2, 3, 5, 10, 20, 26};
        const int bits = kBits[rng.integer(0, 6)];
        for (auto& point : q)
          for (double& x : point) x = std::ldexp(rng.integer(0, (1 << bits) - 1), -bits);
        break;
      }
      case 4: {  // rounded onto a sphere
        const double center[3] = {rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0)};
        const double radius = rng.uniform(0.01, 1.0);
        for (auto& point : q) {
          double v[3] = {rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0)};
          const double norm = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
          for (int k = 0; k < 3; ++k) point[k] = center[k] + radius * v[k] / norm;
        }
        break;
      }
      default: {  // uniform or 2^-48 off the lattice sphere, scaled to 1e-150, 1e+150, 1e-60, 1e+60
        static constexpr double kScales[] = {1e-150, 1e150, 1e-60, 1e60};
        scale = kScales[rng.integer(0, 3)];
        const bool near = family == 6;
        for (int i = 0; i < 5; ++i) {
          const auto& v = sphere[(static_cast<std::size_t>(t) + 7 * i) % sphere.size()];
          for (int k = 0; k < 3; ++k) q[i][k] = near ? v[k] + (i == 0 && k == 0 ? 0x1p-48 : 0.0) : rng.uniform(-1.0, 1.0);
        }
        for (auto& point : q)
          for (double& x : point) x *= scale;
        break;
      }
    }
    std::vector<double> flat;
    for (const auto& point : q) flat.insert(flat.end(), point, point + 3);
    ASSERT_FALSE(find_range_issue(flat, 3).has_value()) << t;
    const double* p[] = {q[0], q[1], q[2], q[3], q[4]};
    const int expected = oracle_lifted(p, 3);
    const int filtered = filters::insphere_avx2_filter(q[0], q[1], q[2], q[3], q[4]);
    Count& count = counts[std::abs(scale) > 1e100 || std::abs(scale) < 1e-100 ? 7 : family];
    ++count.cases;
    count.zeros += expected == 0;
    if (filtered != filters::kUncertain) {
      ++count.decided;
      ASSERT_EQ(filtered, expected) << "family " << family << " case " << t;
    }
    ASSERT_EQ(filters::insphere_avx2(q[0], q[1], q[2], q[3], q[4]), expected) << "family " << family << " case " << t;
    ASSERT_EQ(insphere(q[0], q[1], q[2], q[3], q[4]), expected) << "family " << family << " case " << t;
    ASSERT_EQ(filters::insphere_scalar(q[0], q[1], q[2], q[3], q[4]), expected) << "family " << family << " case " << t;
  }
  // Each family tests what it is meant to: the filter decides nearly all uniform cases, both
  // ways on the ulp sweep, never a 1-ulp or exactly cospherical case.
  EXPECT_GT(counts[0].decided, counts[0].cases * 999 / 1000);
  EXPECT_EQ(counts[1].decided, 0);
  EXPECT_GT(counts[1].zeros, counts[1].cases / 3);
  EXPECT_GT(counts[2].decided, counts[2].cases / 10);
  EXPECT_LT(counts[2].decided, counts[2].cases * 9 / 10);
  EXPECT_GT(counts[3].zeros, counts[3].cases / 20);
  EXPECT_GT(counts[3].decided, counts[3].cases / 4);
  EXPECT_GT(counts[5].decided, counts[5].cases / 3);  // uniform at 1e+-60
  // At 1e+-150 the products underflow (the guard) or overflow: left to the exact stage.
  EXPECT_GT(counts[7].cases, 4000);
  EXPECT_EQ(counts[7].decided, 0);
#endif
}

// The AVX2 determinant and bound are the arithmetic they stand for, bit for bit: the scalar
// filter's operations (the last two sums paired as on lanes) and the bound's formula, written
// here in scalar code, on random points of random magnitudes, some differences zero. A
// lane, blend or sign mistake shows here even where it would not change a sign, and so does
// a contraction into fused multiply-adds.
TEST(Predicates, InsphereAvx2TermsAreTheScalarArithmetic) {
#if !TESSERA_PREDICATES_AVX2
  GTEST_SKIP() << "built without the AVX2 filter (TESSERA_SCALAR_PREDICATES, or not x86)";
#else
  if (!filters::kAvx2) GTEST_SKIP() << "this processor has no AVX2";
  Random rng(17);
  for (int t = 0; t < 200000; ++t) {
    const int exponent = rng.integer(-100, 100);
    double q[5][3];
    for (auto& point : q)
      for (double& x : point) x = std::ldexp(rng.uniform(-1.0, 1.0), exponent + rng.integer(-3, 3));
    if (t % 5 == 0) q[rng.integer(0, 3)][rng.integer(0, 2)] = q[4][rng.integer(0, 2)];
    const double *a = q[0], *b = q[1], *c = q[2], *d = q[3], *e = q[4];
    const double aex = a[0] - e[0], aey = a[1] - e[1], aez = a[2] - e[2];
    const double bex = b[0] - e[0], bey = b[1] - e[1], bez = b[2] - e[2];
    const double cex = c[0] - e[0], cey = c[1] - e[1], cez = c[2] - e[2];
    const double dex = d[0] - e[0], dey = d[1] - e[1], dez = d[2] - e[2];
    const double ab = aex * bey - bex * aey, bc = bex * cey - cex * bey, cd = cex * dey - dex * cey;
    const double da = dex * aey - aex * dey, ac = aex * cey - cex * aey, bd = bex * dey - dex * bey;
    const double abc = aez * bc - bez * ac + cez * ab;
    const double bcd = bez * cd - cez * bd + dez * bc;
    const double cda = cez * da + dez * ac + aez * cd;
    const double dab = dez * ab + aez * bd + bez * da;
    const double alift = aex * aex + aey * aey + aez * aez;
    const double blift = bex * bex + bey * bey + bez * bez;
    const double clift = cex * cex + cey * cey + cez * cez;
    const double dlift = dex * dex + dey * dey + dez * dez;
    const double det = (dlift * abc + blift * cda) - (alift * bcd + clift * dab);
    const double mx = std::max({std::abs(aex), std::abs(bex), std::abs(cex), std::abs(dex)});
    const double my = std::max({std::abs(aey), std::abs(bey), std::abs(cey), std::abs(dey)});
    const double mz = std::max({std::abs(aez), std::abs(bez), std::abs(cez), std::abs(dez)});
    const double lifts = (alift + blift) + (clift + dlift);
    const double bound = filters::kInsphereLiftSumBound * ((mx * mz) * (my * lifts)) + detail::kUnderflowGuard;
    const auto terms = filters::insphere_avx2_terms(a, b, c, d, e);
    ASSERT_EQ(terms.det, det) << t;
    ASSERT_EQ(terms.bound, bound) << t;
  }
#endif
}

// The AVX2 and scalar in-sphere tests agree on 10^6 cases: uniform, flat, and rounded onto a
// sphere (the exact stage), permuted so that each point visits each lane.
TEST(Predicates, InsphereAvx2MatchesScalar) {
#if !TESSERA_PREDICATES_AVX2
  GTEST_SKIP() << "built without the AVX2 filter (TESSERA_SCALAR_PREDICATES, or not x86)";
#else
  if (!filters::kAvx2) GTEST_SKIP() << "this processor has no AVX2";
  Random rng(16);
  const auto& sphere = lattice_sphere(3);
  int disagreements = 0, zeros = 0;
  for (int t = 0; t < 1000000; ++t) {
    double q[5][3];
    for (auto& point : q)
      for (double& x : point) x = rng.uniform(-1.0, 1.0);
    if (t % 10 == 1)
      for (auto& point : q) point[2] = std::ldexp(point[2], -30);  // nearly coplanar
    if (t % 10 == 2)
      for (auto& point : q) {
        const double norm = std::sqrt(point[0] * point[0] + point[1] * point[1] + point[2] * point[2]);
        for (double& x : point) x /= norm;
      }
    if (t % 100 == 3)  // exactly cospherical, on the 2^-2 grid
      for (int i = 0; i < 5; ++i)
        for (int k = 0; k < 3; ++k) q[i][k] = 0.25 * sphere[(static_cast<std::size_t>(t) / 100 + 5 * i) % sphere.size()][k];
    const int r = t % 5;  // rotate the arguments
    const double* p[5] = {q[r], q[(r + 1) % 5], q[(r + 2) % 5], q[(r + 3) % 5], q[(r + 4) % 5]};
    const int vector = filters::insphere_avx2(p[0], p[1], p[2], p[3], p[4]);
    const int scalar = filters::insphere_scalar(p[0], p[1], p[2], p[3], p[4]);
    disagreements += vector != scalar;
    zeros += scalar == 0;
  }
  EXPECT_EQ(disagreements, 0);
  EXPECT_GT(zeros, 1000);
#endif
}

TEST(Predicates, CompareDistanceIsExact) {
  Random rng(9);
  int checked = 0;
  for (int t = 0; t < 20000; ++t) {
    // Near-equidistant: b is a reflected through a line through p, nudged by ulps; or
    // integer points (exact ties), at tiny, unit and huge scales.
    const double scale = t % 3 == 0 ? 0x1p-900 : t % 3 == 1 ? 1.0 : 0x1p900;
    double p[3], a[3], b[3];
    for (int k = 0; k < 3; ++k) {
      p[k] = rng.integer(-3, 3) * scale;
      a[k] = rng.integer(-3, 3) * scale;
      const double mirror = 2 * p[k] - a[k];  // ulps of 0 would leave the documented range
      b[k] = t % 2 && mirror != 0 ? move_ulps(mirror, rng.integer(-2, 2)) : mirror;
    }
    for (int d : {2, 3}) {
      mpq_class da = 0, db = 0;
      for (int k = 0; k < d; ++k) {
        da += (mpq_class(p[k]) - mpq_class(a[k])) * (mpq_class(p[k]) - mpq_class(a[k]));
        db += (mpq_class(p[k]) - mpq_class(b[k])) * (mpq_class(p[k]) - mpq_class(b[k]));
      }
      const int expected = sgn(da - db);
      const int got = d == 2 ? compare_distance2d(p, a, b) : compare_distance3d(p, a, b);
      ASSERT_EQ(got, expected) << t;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 40000);
}

// Segment lengths and the diametral-circle test, near ties at three scales, against GMP.
TEST(Predicates, CompareLengthsAndDotSignAreExact) {
  Random rng(10);
  int checked = 0;
  for (int t = 0; t < 20000; ++t) {
    const double scale = t % 3 == 0 ? 0x1p-900 : t % 3 == 1 ? 1.0 : 0x1p900;
    double a[3], b[3], c[3], d[3];
    for (int k = 0; k < 3; ++k) {
      a[k] = rng.integer(-4, 4) * scale;
      b[k] = rng.integer(-4, 4) * scale;
      c[k] = rng.integer(-4, 4) * scale;
    }
    for (int k = 0; k < 3; ++k) {
      // d: c moved by a permutation of a - b (an exact tie), sometimes nudged by ulps.
      d[k] = c[k] + (a[(k + t) % 3] - b[(k + t) % 3]);
      if (t % 2 && d[k] != 0) d[k] = move_ulps(d[k], rng.integer(-2, 2));
    }
    if (t % 4 == 1)
      for (double& x : c)
        if (x != 0) x = move_ulps(x, rng.integer(-1, 1));
    for (int dim : {2, 3}) {
      mpq_class ab = 0, cd = 0, dot = 0;
      for (int k = 0; k < dim; ++k) {
        ab += (mpq_class(a[k]) - mpq_class(b[k])) * (mpq_class(a[k]) - mpq_class(b[k]));
        cd += (mpq_class(c[k]) - mpq_class(d[k])) * (mpq_class(c[k]) - mpq_class(d[k]));
        dot += (mpq_class(a[k]) - mpq_class(c[k])) * (mpq_class(b[k]) - mpq_class(c[k]));
      }
      ASSERT_EQ(dim == 2 ? compare_lengths2d(a, b, c, d) : compare_lengths3d(a, b, c, d), sgn(ab - cd)) << t;
      ASSERT_EQ(dim == 2 ? dot_sign2d(a, b, c) : dot_sign3d(a, b, c), sgn(dot)) << t;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 40000);
  // The diametral circle of (0,0)-(2,0): (1,1) on it, (1,0.5) inside, (1,2) outside.
  const double p0[] = {0, 0}, p1[] = {2, 0}, on[] = {1, 1}, in[] = {1, 0.5}, out[] = {1, 2};
  EXPECT_EQ(dot_sign2d(p0, p1, on), 0);
  EXPECT_EQ(dot_sign2d(p0, p1, in), -1);
  EXPECT_EQ(dot_sign2d(p0, p1, out), 1);
}

// The largest empty circle's predicates against GMP: the side of a circumcenter, and the
// order of bisector crossings, on small integer points (many exact zeros) at three scales.
TEST(Predicates, CircumcenterSideAndBisectorCrossingsAreExact) {
  Random rng(11);
  int checked = 0, zeros = 0;
  for (int t = 0; t < 20000; ++t) {
    const double scale = t % 3 == 0 ? 0x1p-300 : t % 3 == 1 ? 1.0 : 0x1p300;
    double pt[5][2];
    for (auto& q : pt)
      for (double& x : q) x = rng.integer(-3, 3) * scale;
    if (t % 2)
      for (auto& q : pt)
        for (double& x : q)
          if (x != 0) x = move_ulps(x, rng.integer(-1, 1));
    const double *p = pt[0], *q = pt[1], *a = pt[2], *b = pt[3], *c = pt[4];
    // mpq_class results, not gmpxx expression templates (those would outlive their operands).
    auto r = [](double x) { return mpq_class(x); };
    // (b - a) . (d - c) with d = pt[4].
    const mpq_class dot = (r(b[0]) - r(a[0])) * (r(c[0]) - r(q[0])) + (r(b[1]) - r(a[1])) * (r(c[1]) - r(q[1]));
    ASSERT_EQ(dot_sign2d(a, b, q, c), sgn(dot)) << t;
    const mpq_class area = (r(b[0]) - r(a[0])) * (r(c[1]) - r(a[1])) - (r(b[1]) - r(a[1])) * (r(c[0]) - r(a[0]));
    if (sgn(area) > 0) {
      // The circumcenter, exactly.
      const mpq_class bx = r(b[0]) - r(a[0]), by = r(b[1]) - r(a[1]), cx = r(c[0]) - r(a[0]), cy = r(c[1]) - r(a[1]);
      const mpq_class d = 2 * (bx * cy - by * cx);
      const mpq_class ox = r(a[0]) + (cy * (bx * bx + by * by) - by * (cx * cx + cy * cy)) / d;
      const mpq_class oy = r(a[1]) + (bx * (cx * cx + cy * cy) - cx * (bx * bx + by * by)) / d;
      const int expected = sgn((r(q[0]) - r(p[0])) * (oy - r(p[1])) - (r(q[1]) - r(p[1])) * (ox - r(p[0])));
      ASSERT_EQ(orient2d_circumcenter(p, q, a, b, c), expected) << t;
      zeros += expected == 0;
      ++checked;
    }
    // Crossings of the bisectors of (s, u) and (s, w) with the line p q: s = a, u = b, w = c.
    auto forward = [&](const double* x) -> mpq_class { return (r(q[0]) - r(p[0])) * (r(x[0]) - r(a[0])) + (r(q[1]) - r(p[1])) * (r(x[1]) - r(a[1])); };
    if (sgn(forward(b)) > 0 && sgn(forward(c)) > 0) {
      auto n = [&](const double* x) -> mpq_class {
        return (r(x[0]) - r(p[0])) * (r(x[0]) - r(p[0])) + (r(x[1]) - r(p[1])) * (r(x[1]) - r(p[1])) -
               (r(a[0]) - r(p[0])) * (r(a[0]) - r(p[0])) - (r(a[1]) - r(p[1])) * (r(a[1]) - r(p[1]));
      };
      const int expected = sgn(n(b) / forward(b) - n(c) / forward(c));
      ASSERT_EQ(compare_bisector_crossings(p, q, a, b, c), expected) << t;
      ++checked;
    }
  }
  EXPECT_GT(checked, 8000);
  EXPECT_GT(zeros, 100);
}

// The largest empty sphere's predicate against GMP: the side of a tetrahedron's
// circumcenter relative to a plane, on small integer points (many zeros) at three scales.
TEST(Predicates, SphereCenterSideIsExact) {
  Random rng(12);
  int checked = 0, zeros = 0;
  auto r = [](double x) { return mpq_class(x); };
  for (int t = 0; t < 20000; ++t) {
    const double scale = t % 3 == 0 ? 0x1p-300 : t % 3 == 1 ? 1.0 : 0x1p300;
    double pt[7][3];
    for (auto& q : pt)
      for (double& x : q) x = rng.integer(-2, 2) * scale;
    if (t % 2)
      for (auto& q : pt)
        for (double& x : q)
          if (x != 0) x = move_ulps(x, rng.integer(-1, 1));
    const double *a = pt[0], *b = pt[1], *c = pt[2], *p = pt[3], *q = pt[4], *rr = pt[5], *s = pt[6];
    mpq_class u[3][3];  // q - p, r - p, s - p
    for (int k = 0; k < 3; ++k) {
      u[0][k] = r(q[k]) - r(p[k]);
      u[1][k] = r(rr[k]) - r(p[k]);
      u[2][k] = r(s[k]) - r(p[k]);
    }
    auto cross = [](const mpq_class* x, const mpq_class* y, int k) -> mpq_class {
      return x[(k + 1) % 3] * y[(k + 2) % 3] - x[(k + 2) % 3] * y[(k + 1) % 3];
    };
    mpq_class d = 0;
    for (int k = 0; k < 3; ++k) d += u[0][k] * cross(u[1], u[2], k);
    if (sgn(d) == 0) {
      ASSERT_EQ(orient3d_circumcenter(a, b, c, p, q, rr, s), 0) << t;
      continue;
    }
    mpq_class len[3];
    for (int i = 0; i < 3; ++i) len[i] = u[i][0] * u[i][0] + u[i][1] * u[i][1] + u[i][2] * u[i][2];
    mpq_class center[3];
    for (int k = 0; k < 3; ++k) {
      const mpq_class n = len[0] * cross(u[1], u[2], k) + len[1] * cross(u[2], u[0], k) + len[2] * cross(u[0], u[1], k);
      center[k] = r(p[k]) + n / (2 * d);
    }
    // orient3d(a, b, c, center) = det[a - center; b - center; c - center].
    mpq_class m[3][3];
    for (int k = 0; k < 3; ++k) {
      m[0][k] = r(a[k]) - center[k];
      m[1][k] = r(b[k]) - center[k];
      m[2][k] = r(c[k]) - center[k];
    }
    mpq_class det = 0;
    for (int k = 0; k < 3; ++k) det += m[0][k] * cross(m[1], m[2], k);
    const int expected = sgn(det);
    ASSERT_EQ(orient3d_circumcenter(a, b, c, p, q, rr, s), expected) << t;
    zeros += expected == 0;
    ++checked;
  }
  EXPECT_GT(checked, 5000);
  EXPECT_GT(zeros, 100);
}

// ---------------------------------------------------------------------------------------
// The adaptive stages (src/kernel/adaptive.hpp), called directly and through the predicates,
// on families aimed at each stage. Whenever a stage decides, its sign is GMP's; the
// predicate always is; and each family reaches the stage it is meant for.

// Integer points on the circle x^2 + y^2 = 5525^2 (180 of them) or the sphere
// x^2 + y^2 + z^2 = 325^2: differences up to 2^14 (2^10), past the predicates' integer
// stages (12 and 9 bits), so the adaptive stage is what sees them.
const std::vector<std::array<long, 3>>& big_lattice(int d) {
  static std::vector<std::array<long, 3>> cache[4];
  auto& out = cache[d];
  if (out.empty()) {
    const long r = d == 2 ? 5525 : 325;
    auto isqrt = [](long m) -> long {
      if (m < 0) return -1;
      const long s = std::lround(std::sqrt(static_cast<double>(m)));
      for (long c = std::max(0l, s - 1); c <= s + 1; ++c)
        if (c * c == m) return c;
      return -1;
    };
    for (long x = -r; x <= r; ++x)
      for (long y = d == 2 ? 0 : -r; y <= (d == 2 ? 0 : r); ++y) {
        const long rest = r * r - x * x - (d == 2 ? 0 : y * y);
        const long z = isqrt(rest);
        if (z < 0) continue;
        for (const long sz : {z, -z}) {
          out.push_back(d == 2 ? std::array<long, 3>{x, sz, 0} : std::array<long, 3>{x, y, sz});
          if (z == 0) break;
        }
      }
  }
  return out;
}

enum class Target { b_zero, b_exact, b_inexact, c, d };
const char* target_name(Target t) {
  switch (t) {
    case Target::b_zero: return "b_zero";
    case Target::b_exact: return "b_exact";
    case Target::b_inexact: return "b_inexact";
    case Target::c: return "c";
    case Target::d: return "d";
  }
  return "?";
}

struct StageCounts {
  int cases = 0, zeros = 0, by_stage[5] = {};
};

// One case of D + 2 points (weights when weighted, else all zero): the adaptive stage and the
// predicate against GMP. Returns false (with a failure recorded) on a disagreement.
template <int D>
bool check_adaptive_case(double (*q)[3], const double* w, bool weighted, StageCounts& counts, const std::string& what) {
  const double* p[D + 2];
  for (int i = 0; i < D + 2; ++i) p[i] = q[i];
  const int expected = weighted ? oracle_lifted(std::span<const double* const>(p, D + 2), D, std::span(w, D + 2))
                                : oracle_lifted(std::span<const double* const>(p, D + 2), D);
  const detail::AdaptiveResult r = weighted ? detail::adaptive_lifted_sign<D, true>(p, w)
                                            : detail::adaptive_lifted_sign<D, false>(p, nullptr);
  int full;
  if constexpr (D == 2)
    full = weighted ? power_test2d(p[0], w[0], p[1], w[1], p[2], w[2], p[3], w[3]) : incircle(p[0], p[1], p[2], p[3]);
  else
    full = weighted ? power_test3d(p[0], w[0], p[1], w[1], p[2], w[2], p[3], w[3], p[4], w[4])
                    : insphere(p[0], p[1], p[2], p[3], p[4]);
  ++counts.cases;
  counts.zeros += expected == 0;
  int stage = 4;
  switch (r.stage) {
    case detail::AdaptiveStage::b_zero: stage = 0; break;
    case detail::AdaptiveStage::b_exact: stage = 1; break;
    case detail::AdaptiveStage::b_inexact: stage = 2; break;
    case detail::AdaptiveStage::c: stage = 3; break;
    case detail::AdaptiveStage::undecided: stage = 4; break;
  }
  ++counts.by_stage[stage];
  EXPECT_EQ(r.sign == 2, r.stage == detail::AdaptiveStage::undecided) << what;
  if (r.sign != 2) {
    EXPECT_EQ(r.sign, expected) << what << " stage " << stage;
  }
  EXPECT_EQ(full, expected) << what;
  return (r.sign == 2 || r.sign == expected) && full == expected;
}

// Families, for incircle / insphere (weighted = false) and the power tests (true):
//   0 cospherical: lattice points (or, weighted, any integer points with the weights that make
//     them orthogonal to one circle: w = |p|^2 - (alpha . p + beta)), scaled by 2^-12 about a
//     dyadic center: exact differences, an exact zero: B certifies it (b_zero).
//   1 the same with one coordinate or weight moved by 1 to 3 ulps: a tiny nonzero determinant;
//     B decides where the differences stay exact (b_exact), C most of the others.
//   2 the same moved about the origin by a non-dyadic vector and scaled by 1/sqrt(2) (rounded,
//     so that differences across binades have tails),
//     then one coordinate moved by 2^j ulps, j = 0..16: B with rounded differences decides
//     the larger moves (b_inexact), C the small ones (c).
//   3 relative to the last point at the origin, whose coordinates (or weight) are then set to
//     +-2^-k, k = 60..140: tails far below the differences, a determinant at or below
//     u^2 P: C decides some, the rest goes on to the exact evaluation (d).
// Each case is also checked scaled by 2^+-300 (differences past the adaptive range: d), by
// 1e+-30 (rounded: tails everywhere) and by 0.75.
template <int D>
StageCounts run_adaptive_family(int family, bool weighted, int count, Random& rng) {
  StageCounts counts;
  const auto& lattice = big_lattice(D);
  for (int t = 0; t < count; ++t) {
    double q[D + 2][3] = {}, w[D + 2] = {};
    const double center[3] = {rng.integer(-64, 64) * 0x1p-6, rng.integer(-64, 64) * 0x1p-6, rng.integer(-64, 64) * 0x1p-6};
    const int alpha[3] = {rng.integer(-3, 3), rng.integer(-3, 3), rng.integer(-3, 3)};
    const int beta = rng.integer(-9, 9);
    long v[D + 2][3];
    for (int i = 0; i < D + 2; ++i) {
      bool fresh = false;
      while (!fresh) {
        if (weighted) {
          for (int k = 0; k < D; ++k) v[i][k] = rng.integer(-4000, 4000);
        } else {
          const auto& l = lattice[rng.next() % lattice.size()];
          for (int k = 0; k < D; ++k) v[i][k] = l[k];
        }
        fresh = true;
        for (int j = 0; j < i; ++j) fresh &= !std::equal(v[i], v[i] + D, v[j]);
      }
    }
    if (family == 3)  // the last point at the origin
      for (int i = 0; i < D + 2; ++i)
        for (int k = 0; k < D; ++k)
          if (i != D + 1) v[i][k] -= v[D + 1][k];
    if (family == 3)
      for (int k = 0; k < D; ++k) v[D + 1][k] = 0;
    for (int i = 0; i < D + 2; ++i) {
      long lift = 0, affine = beta;
      for (int k = 0; k < D; ++k) {
        q[i][k] = family == 3 ? std::ldexp(static_cast<double>(v[i][k]), -12)
                              : center[k] + std::ldexp(static_cast<double>(v[i][k]), -12);
        lift += v[i][k] * v[i][k];
        affine += alpha[k] * v[i][k] * 4096;
      }
      // |p|^2 - w = alpha . p + beta about the center, in units of 2^-24 (exact).
      if (weighted) w[i] = std::ldexp(static_cast<double>(lift - affine), -24);
    }
    if (family == 1) {
      const int i = rng.integer(0, D + 1), k = rng.integer(0, weighted ? D : D - 1);
      const int ulps = rng.integer(1, 3) * (rng.integer(0, 1) ? 1 : -1);
      double& x = k == D ? w[i] : q[i][k];
      if (x != 0) x = move_ulps(x, ulps);
    } else if (family == 2) {
      // About the origin, so that the points span several binades and their differences
      // round.
      const double shift[3] = {rng.uniform(-0.05, 0.05), rng.uniform(-0.05, 0.05), rng.uniform(-0.05, 0.05)};
      for (int i = 0; i < D + 2; ++i)
        for (int k = 0; k < D; ++k) q[i][k] = (q[i][k] + shift[k] - center[k]) * 0.7071067811865476;
      // Weights orthogonal to one circle again, rounded: |p|^2 - alpha . p - beta.
      if (weighted)
        for (int i = 0; i < D + 2; ++i) {
          double lift = 0.0;
          for (int k = 0; k < D; ++k) lift += q[i][k] * (q[i][k] - alpha[k]);
          w[i] = lift - beta * 0x1p-24;
        }
      const int i = rng.integer(0, D + 1), k = rng.integer(0, D - 1);
      const double ulp = std::nextafter(std::abs(q[i][k]), INFINITY) - std::abs(q[i][k]);
      q[i][k] += (rng.integer(0, 1) ? 1 : -1) * std::ldexp(ulp, rng.integer(0, 16));
    } else if (family == 3) {
      const int k = rng.integer(0, weighted ? D : D - 1);
      const double tiny = (rng.integer(0, 1) ? 1 : -1) * std::ldexp(1.0, -rng.integer(60, 140));
      if (k == D) w[D + 1] += tiny;
      else q[D + 1][k] = tiny;
    }
    const std::string what = "family " + std::to_string(family) + " case " + std::to_string(t);
    if (!check_adaptive_case<D>(q, w, weighted, counts, what)) break;
    // Rescaled copies (not counted: they test agreement, not stage coverage).
    StageCounts ignored;
    for (const double scale : {0x1p300, 0x1p-300, 1e30, 1e-30, 0.75}) {
      double sq[D + 2][3] = {}, sw[D + 2] = {};
      for (int i = 0; i < D + 2; ++i) {
        for (int k = 0; k < D; ++k) sq[i][k] = q[i][k] * scale;
        sw[i] = w[i] * scale * scale;
      }
      std::vector<double> flat, weights(sw, sw + D + 2);
      for (const auto& point : sq) flat.insert(flat.end(), point, point + D);
      if (find_range_issue(flat, D, weighted ? std::span<const double>(weights) : std::span<const double>()))
        continue;
      if (!check_adaptive_case<D>(sq, sw, weighted, ignored, what + " scaled")) return counts;
    }
  }
  return counts;
}

class AdaptiveStages : public ::testing::TestWithParam<std::tuple<int, bool>> {};

TEST_P(AdaptiveStages, AgreeWithGmpAndReachTheirStage) {
  const auto [dimension, weighted] = GetParam();
  Random rng(static_cast<std::uint64_t>(31 + 2 * dimension + weighted));
  for (int family = 0; family < 4; ++family) {
    const int count = 1500;
    const StageCounts c = dimension == 2 ? run_adaptive_family<2>(family, weighted, count, rng)
                                         : run_adaptive_family<3>(family, weighted, count, rng);
    ASSERT_EQ(c.cases, count) << "family " << family;
    const int* s = c.by_stage;
    std::ostringstream stages;
    for (int i = 0; i < 5; ++i) stages << target_name(static_cast<Target>(i)) << "=" << s[i] << " ";
    const std::string summary = stages.str() + "zeros=" + std::to_string(c.zeros);
    RecordProperty("family" + std::to_string(family), summary);
    SCOPED_TRACE("family " + std::to_string(family) + ": " + summary);
    switch (family) {
      case 0:  // every case an exact zero, certified by B
        EXPECT_EQ(c.zeros, count);
        EXPECT_EQ(s[0], count);
        break;
      case 1:  // nonzero; B decides those whose differences stayed exact, C nearly all others
        EXPECT_LT(c.zeros, count / 20);
        EXPECT_GT(s[1], count / 2);
        EXPECT_GT(s[1] + s[3], count * 95 / 100);
        break;
      case 2:  // tails: B decides the larger moves, C the smaller
        EXPECT_GT(s[2], count / 10);
        EXPECT_GT(s[3], count / 10);
        break;
      case 3:  // tiny tails: C for some, the exact evaluation for others
        EXPECT_GT(s[3], count / 20);
        EXPECT_GT(s[4], count / 5);
        break;
    }
  }
}

std::string adaptive_case_name(const ::testing::TestParamInfo<std::tuple<int, bool>>& info) {
  static const char* const kNames[2][2] = {{"incircle", "power_test2d"}, {"insphere", "power_test3d"}};
  return kNames[std::get<0>(info.param) - 2][std::get<1>(info.param)];
}

INSTANTIATE_TEST_SUITE_P(Kernel, AdaptiveStages, ::testing::Combine(::testing::Values(2, 3), ::testing::Bool()),
                         adaptive_case_name);

// The zero certificate needs the granularity of the differences: exactly cocircular lattice
// points whose differences have low bits far below the largest (coordinates near 2^20 on the
// grid 2^-30): B must not call a nonzero determinant zero, and certifies the zeros.
TEST(Predicates, AdaptiveZeroCertificateAtFineGranularity) {
  Random rng(37);
  const auto& lattice = big_lattice(2);
  int zeros = 0, certified = 0;
  for (int t = 0; t < 4000; ++t) {
    double q[4][3] = {};
    const double center[2] = {0x1p20 + rng.integer(0, 1 << 20) * 0x1p-30, rng.integer(0, 1 << 20) * 0x1p-30};
    for (int i = 0; i < 4; ++i) {
      const auto& l = lattice[(static_cast<std::size_t>(t) * 7 + 13 * i) % lattice.size()];
      for (int k = 0; k < 2; ++k) q[i][k] = center[k] + std::ldexp(static_cast<double>(l[k]), -30 + (t % 4 == 0));
    }
    // One coordinate moved by its lowest bit (2^-30) or not: zero or the smallest nonzero.
    if (t % 2) q[t % 4][t % 3 == 0] += 0x1p-30;
    const double* p[] = {q[0], q[1], q[2], q[3]};
    const int expected = oracle_lifted(std::span<const double* const>(p, 4), 2);
    const detail::AdaptiveResult r = detail::adaptive_lifted_sign<2, false>(p, nullptr);
    if (r.sign != 2) {
      ASSERT_EQ(r.sign, expected) << t;
    }
    ASSERT_EQ(incircle(q[0], q[1], q[2], q[3]), expected) << t;
    zeros += expected == 0;
    certified += r.stage == detail::AdaptiveStage::b_zero;
  }
  EXPECT_GT(zeros, 1000);
  EXPECT_EQ(certified, zeros);
}

// The zero certificate at its boundary: power_test2d cases whose determinant is k 2^E for
// k = 0, +-1, +-2, +-3 (2^E the granularity) while the permanent is about 2^(100 + E), so
// that B's own error bound is near 2^E and a nonzero determinant reaches the certificate.
// Rows relative to the origin: r0 = (2^s, 2^s + 1), r1 = (2^s - 1, 2^s) (their minor is 1),
// weights making the lifts of r0, r1 zero and that of r2 equal to k.
TEST(Predicates, AdaptiveZeroCertificateAtItsBoundary) {
  Random rng(38);
  int reached = 0, checked = 0;
  for (int t = 0; t < 20000; ++t) {
    const int s = rng.integer(22, 26);
    const double big = std::ldexp(1.0, s);
    const double scale = std::ldexp(1.0, rng.integer(-60, 60));
    double q[4][2] = {{big, big + 1}, {big - 1, big}, {static_cast<double>(rng.integer(-(1 << 20), 1 << 20)) * 64,
                                                       static_cast<double>(rng.integer(-(1 << 20), 1 << 20)) * 64},
                      {0, 0}};
    const int k = rng.integer(-3, 3);
    double w[4] = {q[0][0] * q[0][0] + q[0][1] * q[0][1], q[1][0] * q[1][0] + q[1][1] * q[1][1],
                   q[2][0] * q[2][0] + q[2][1] * q[2][1] - k, 0.0};
    for (int i = 0; i < 4; ++i) {
      for (double& x : q[i]) x *= scale;
      w[i] *= scale * scale;
    }
    const double* p[] = {q[0], q[1], q[2], q[3]};
    const int expected = oracle_lifted(std::span<const double* const>(p, 4), 2, std::span<const double>(w, 4));
    const detail::AdaptiveResult r = detail::adaptive_lifted_sign<2, true>(p, w);
    if (r.sign != 2) {
      ASSERT_EQ(r.sign, expected) << t;
    }
    ASSERT_EQ(power_test2d(p[0], w[0], p[1], w[1], p[2], w[2], p[3], w[3]), expected) << t;
    reached += r.stage == detail::AdaptiveStage::undecided || r.stage == detail::AdaptiveStage::b_zero;
    ++checked;
  }
  EXPECT_EQ(checked, 20000);
  EXPECT_GT(reached, 1000);  // cases where B's bound is not below the determinant
}

// Exact zeros whose differences round (tails), which neither the lattice families nor the
// zero certificate reach: B with tails and C must leave them undecided, and the ulp moves
// next to them (determinants down to far below u P) must get GMP's sign.
//   symmetric: signed permutations of (a, b[, c]) lie on one sphere about the origin; with
//     a, b, c across many binades their differences round. Scaled by 2^k (to the adaptive
//     range's edges), or by an odd or arbitrary factor (the rounding keeps the symmetry).
//   weighted: each point has coordinates +-a, +-b and one free coordinate y, weight y^2
//     (exact: y of at most 26 bits), so every lift |p|^2 - w is the same: weights and
//     coordinates with tails.
//   flat: collinear (2D) or coplanar (3D) points with tails, arbitrary weights.
// One coordinate or weight is then moved by 1 to 3 ulps in most cases, the smallest coordinate
// often (a move of order u (b/a)^2 P), and each case is checked again with two points swapped.
template <int D>
StageCounts run_tail_zero_family(int family, int count, Random& rng) {
  StageCounts counts;
  auto mantissa = [&](int exponent, int bits) {
    const std::uint64_t m = (rng.next() >> (64 - bits)) | (std::uint64_t{1} << (bits - 1));
    return std::ldexp(static_cast<double>(m), exponent - (bits - 1));
  };
  auto sign = [&] { return rng.integer(0, 1) ? 1.0 : -1.0; };
  const bool weighted = family != 0 && (family == 1 || rng.integer(0, 1));
  for (int t = 0; t < count; ++t) {
    double q[D + 2][3] = {}, w[D + 2] = {};
    const int e = rng.integer(-100, 100);
    if (family == 0) {
      double v[3] = {mantissa(e, 53), 0, 0};
      for (int k = 1; k < D; ++k) v[k] = mantissa(e - rng.integer(0, 100), rng.integer(0, 2) ? 53 : rng.integer(1, 53));
      for (int i = 0; i < D + 2; ++i) {
        int order[3] = {0, 1, 2};
        for (int k = D - 1; k > 0; --k) std::swap(order[k], order[rng.integer(0, k)]);
        for (int k = 0; k < D; ++k) q[i][k] = sign() * v[order[k]];
      }
      const int scaling = rng.integer(0, 3);
      const double factor = scaling == 0   ? std::ldexp(1.0, rng.integer(-1, 1) * rng.integer(110, 125) - e)
                            : scaling == 1 ? static_cast<double>(2 * rng.integer(1, 500) + 1)
                            : scaling == 2 ? mantissa(rng.integer(-8, 8), 53)
                                           : 1.0;
      for (auto& point : q)
        for (int k = 0; k < D; ++k) point[k] *= factor;
    } else if (family == 1) {
      const double a = mantissa(e, 53), b = mantissa(e - rng.integer(0, 60), 53);
      for (int i = 0; i < D + 2; ++i) {
        const double y = sign() * mantissa(e - rng.integer(-20, 80), rng.integer(1, 26));
        const double fixed[2] = {sign() * a, sign() * b};
        const int free = rng.integer(0, D - 1);
        for (int k = 0, f = 0; k < D; ++k) q[i][k] = k == free ? y : fixed[f++];
        w[i] = y * y;
      }
    } else {
      const double m = (2 * rng.integer(0, 20) + 1) * std::ldexp(1.0, rng.integer(-5, 5)) * sign();
      const int flat = rng.integer(1, D - 1);  // the coordinate that is m times the first
      for (int i = 0; i < D + 2; ++i) {
        const double x = sign() * mantissa(e - rng.integer(0, 90), rng.integer(10, 47));
        for (int k = 1; k < D; ++k) q[i][k] = sign() * mantissa(e - rng.integer(0, 90), 53);
        q[i][0] = x;
        q[i][flat] = m * x;
        if (weighted) w[i] = sign() * mantissa(2 * e - rng.integer(-30, 150), 53);
      }
    }
    if (rng.integer(0, 3) != 0) {
      const int i = rng.integer(0, D + 1), k = rng.integer(0, weighted ? D : D - 1);
      double& x = k == D ? w[i] : q[i][k];
      if (x != 0) x = move_ulps(x, rng.integer(1, 3) * (rng.integer(0, 1) ? 1 : -1));
    }
    std::vector<double> flat_coordinates, weights(w, w + D + 2);
    for (const auto& point : q) flat_coordinates.insert(flat_coordinates.end(), point, point + D);
    if (find_range_issue(flat_coordinates, D, weighted ? std::span<const double>(weights) : std::span<const double>()))
      continue;
    const std::string what = "tail family " + std::to_string(family) + " case " + std::to_string(t);
    if (!check_adaptive_case<D>(q, w, weighted, counts, what)) break;
    const int i = rng.integer(0, D + 1), j = (i + rng.integer(1, D + 1)) % (D + 2);
    std::swap(q[i], q[j]);
    std::swap(w[i], w[j]);
    StageCounts ignored;
    if (!check_adaptive_case<D>(q, w, weighted, ignored, what + " swapped")) break;
  }
  return counts;
}

class AdaptiveTailZeros : public ::testing::TestWithParam<int> {};

TEST_P(AdaptiveTailZeros, AgreeWithGmp) {
  const int dimension = GetParam();
  Random rng(static_cast<std::uint64_t>(41 + dimension));
  for (int family = 0; family < 3; ++family) {
    const int count = 2000;
    const StageCounts c = dimension == 2 ? run_tail_zero_family<2>(family, count, rng)
                                         : run_tail_zero_family<3>(family, count, rng);
    const int* s = c.by_stage;
    const std::string summary = "b_zero=" + std::to_string(s[0]) + " b_exact=" + std::to_string(s[1]) +
                                " b_inexact=" + std::to_string(s[2]) + " c=" + std::to_string(s[3]) +
                                " d=" + std::to_string(s[4]) + " zeros=" + std::to_string(c.zeros) +
                                " cases=" + std::to_string(c.cases);
    RecordProperty("family" + std::to_string(family), summary);
    SCOPED_TRACE("family " + std::to_string(family) + ": " + summary);
    EXPECT_GT(c.cases, count * 9 / 10);
    EXPECT_GT(c.zeros, c.cases / 5);  // the unmoved cases (and moves of zero coordinates)
    EXPECT_GT(s[3], c.cases / 20);    // C decides some moves
    EXPECT_GT(s[4], c.cases / 5);     // the zeros go on to the exact evaluation
  }
}

std::string tail_zero_case_name(const ::testing::TestParamInfo<int>& info) {
  return info.param == 2 ? "incircle_power_test2d" : "insphere_power_test3d";
}

INSTANTIATE_TEST_SUITE_P(Kernel, AdaptiveTailZeros, ::testing::Values(2, 3), tail_zero_case_name);

}  // namespace
}  // namespace tessera::test

namespace tessera {
namespace {

// compare_power_distance: exact ties at any scale, and the sign of a one-ulp change of a
// weight, which no floating-point evaluation of the sums sees.
TEST(ComparePowerDistance, TiesAndOneUlpAtEveryScale) {
  for (const int e : {-500, -200, 0, 200, 500}) {
    const double s = std::ldexp(1.0, e), s2 = std::ldexp(1.0, 2 * e);
    const double p3[3] = {0, 0, 0}, a3[3] = {s, 0, 0}, b3[3] = {0, 2 * s, 0};
    EXPECT_EQ(compare_power_distance3d(p3, a3, 0.0, b3, 3 * s2), 0) << e;
    EXPECT_EQ(compare_power_distance3d(p3, a3, 0.0, b3, std::nextafter(3 * s2, 0.0)), -1) << e;
    EXPECT_EQ(compare_power_distance3d(p3, b3, 3 * s2, a3, 0.0), 0) << e;
    // p off the axes, every value exact in binary: |p - a|^2 = s^2, |p - b|^2 = 4 s^2.
    const double p2[2] = {0.25 * s, 0.5 * s}, a2[2] = {1.25 * s, 0.5 * s}, b2[2] = {0.25 * s, 2.5 * s};
    EXPECT_EQ(compare_power_distance2d(p2, a2, 0.25 * s2, b2, 3.25 * s2), 0) << e;
    EXPECT_EQ(compare_power_distance2d(p2, b2, 3.25 * s2, a2, std::nextafter(0.25 * s2, INFINITY)), 1) << e;
    EXPECT_EQ(compare_power_distance2d(p2, a2, std::nextafter(0.25 * s2, INFINITY), b2, 3.25 * s2), -1) << e;
  }
}

}  // namespace
}  // namespace tessera
