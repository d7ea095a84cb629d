// The adaptive stage of the lifted predicates (incircle, insphere, power_test2d/3d): what runs
// after the floating-point filter fails and before the full exact evaluation, after Shewchuk,
// "Adaptive Precision Floating-Point Arithmetic and Fast Robust Geometric Predicates" (1997),
// section 4.
//
// The determinant is that of determinant.hpp's lifted matrix: rows p_i - p_n, lift
// |p_i - p_n|^2 - (w_i - w_n), for i < n = D + 1. Every difference is computed as a rounded
// value x and its round-off tail t (two-sum: the exact difference is x + t, |t| <= u |x|).
// Expanding along the lift column, det = sum_i (-1)^(i+D) L_i C_i, with C_i the orientation
// minor of the other rows. The stages, as in the paper:
//   B  the determinant of the rounded differences, with error-free products (double-double,
//      below). The tails change the determinant by at most ((1 + u)^k - 1) P, k its degree and
//      P its permanent (the sum of the absolute values of its monomials, in the rounded
//      differences): B decides when it exceeds that. When every tail is zero, B is the
//      determinant itself up to its own rounding (c u^2 P), and decides every sign above that;
//      and since the determinant is then a multiple of 2^E (E from the lowest set bits of the
//      differences), a B below 2^E minus its error certifies an exact zero (grids).
//   C  B plus the first-order tail terms, in plain floating point: the terms left out are of
//      second order in the tails, so C decides down to c' u^2 P.
//   D  otherwise the caller's exact evaluation (expansions), as before.
// Unlike the paper's stage B, which sums the exact products into a full expansion, B here is
// a double-double evaluation with a proven bound: a dozen operations per product instead of
// expansion merges, and what it cannot decide (exact zeros off any grid, or signs within
// c u^2 P of zero) goes on to the exact evaluation unchanged.
//
// Compiled with -ffp-contract=off (expansion.hpp).
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>

#include "expansion.hpp"
#include "tessera/predicates.hpp"

namespace tessera::detail {

// hi + lo with |lo| <= u |hi| (u = 2^-53, round to nearest), after every operation below.
// The error each operation adds, without underflow, relative to the magnitudes of its
// operands (the absolute values of their exact values, bounded through |hi|):
//   product of two doubles    exact (two-product)
//   sum                       <= 3.01 u^2 (|a| + |b|)  (the sum of the low parts, and that
//                                                       added to the two-sum's tail)
//   times a double            <= 3.01 u^2 |a| |b|
//   product                   <= 8.01 u^2 |a| |b|      (lo * lo dropped, the cross terms
//                                                       rounded three times)
// and the errors already in the operands pass through as in any sum or product of
// magnitudes: a sum's relative error is at most the larger of its operands' plus its own, a
// product's the sum of its operands' plus its own.
struct DoubleDouble {
  double hi = 0.0, lo = 0.0;
};

inline DoubleDouble renormalised(double s, double e) noexcept {
  DoubleDouble r;
  two_sum(s, e, r.hi, r.lo);
  return r;
}

inline DoubleDouble exact_product(double a, double b) noexcept {
  DoubleDouble r;
  two_product(a, b, r.hi, r.lo);
  return r;
}

inline DoubleDouble operator+(DoubleDouble a, DoubleDouble b) noexcept {
  double s, e;
  two_sum(a.hi, b.hi, s, e);
  return renormalised(s, e + (a.lo + b.lo));
}

inline DoubleDouble operator-(DoubleDouble a, DoubleDouble b) noexcept {
  return a + DoubleDouble{-b.hi, -b.lo};
}

inline DoubleDouble operator*(DoubleDouble a, double b) noexcept {
  double p, e;
  two_product(a.hi, b, p, e);
  return renormalised(p, e + a.lo * b);
}

inline DoubleDouble operator*(DoubleDouble a, DoubleDouble b) noexcept {
  double p, e;
  two_product(a.hi, b.hi, p, e);
  return renormalised(p, e + (a.hi * b.lo + a.lo * b.hi));
}

// Which stage decided (for the tests), or kAdaptiveUndecided.
enum class AdaptiveStage { b_inexact, b_exact, b_zero, c, undecided };

struct AdaptiveResult {
  int sign;
  AdaptiveStage stage;
};

// Error bound of B's double-double evaluation over P. By the rules above: incircle 20.1 u^2
// (lifts and minors 3.01 each, their products 14.03, two sums), power_test2d 23.1, insphere
// 35.1 (2x2 minors 3.01, times z 6.02, 3x3 minors 12.04, lifts 6.02, products 26.1, two levels
// of sums), power_test3d 38.1 (an independent review derived 32.1 and 35.1 for the 3D two);
// 64 covers all, with the rounding of P (up to 13 u deep for power_test3d) and of the bounds
// themselves.
inline constexpr double kAdaptiveDoubleDoubleBound = 64.0 * kUnitRoundoff * kUnitRoundoff;
// Stage C over P: B's error (<= 38.1 u^2); the terms of second and higher order in the tails,
// sum_{j >= 2} C(k, j) u^j <= 10.1 u^2 for k <= 5; the first-order terms evaluated on B's
// rounded minors and lifts (<= u k u P = 5 u^2 P); their floating-point evaluation, at most
// 12 roundings deep over a magnitude of at most k u P (<= 61 u^2 P); the rounding of
// fl(det.lo + change) (<= 5 u^2 P). About 119 u^2 in all; 256
// leaves room. The final sum's rounding is bounded separately, relative to C's value.
inline constexpr double kAdaptiveStageCBound = 256.0 * kUnitRoundoff * kUnitRoundoff;
// Added to the adaptive bounds: underflow. Every multiplication may err by 2^-1074 in
// absolute terms (on subnormal results, or in a two-product's tail); the differences are
// kept within [2^-120, 2^120] (weights 2^+-240), so no later factor amplifies such an error
// by more than 2^380, and fewer than 2^9 operations leave it below 2^-685.
inline constexpr double kAdaptiveUnderflowGuard = 0x1p-600;

// The exponent of the lowest set bit of a nonzero finite double: x is a multiple of 2^this.
inline int lowest_bit_exponent(double x) noexcept {
  const std::uint64_t bits = std::bit_cast<std::uint64_t>(x);
  const int biased = static_cast<int>((bits >> 52) & 0x7ff);
  const std::uint64_t mantissa = bits & ((std::uint64_t{1} << 52) - 1);
  if (biased == 0) return -1074 + std::countr_zero(mantissa);
  return biased - 1075 + std::countr_zero(mantissa | (std::uint64_t{1} << 52));
}

inline bool adaptive_range(double x, double limit) noexcept {
  const double m = std::abs(x);
  return m == 0.0 || (m >= 1.0 / limit && m <= limit);
}

// Stages B and C of the lifted determinant of D + 2 points (D = 2, 3), weights w when
// Weighted. sign is 2 when undecided (the caller goes on to the exact evaluation).
template <int D, bool Weighted>
AdaptiveResult adaptive_lifted_sign(const double* const* p, const double* w) noexcept {
  static_assert(D == 2 || D == 3);
  constexpr int N = D + 1;
  constexpr int kDegree = D + 2;
  const double* last = p[N];
  double x[N][D], t[N][D], omega[N] = {}, tau[N] = {};
  bool tails = false, in_range = true;
  int lowest_coordinate = 1 << 20, lowest_weight = 1 << 20;
  for (int i = 0; i < N; ++i) {
    for (int k = 0; k < D; ++k) {
      two_sum(p[i][k], -last[k], x[i][k], t[i][k]);
      tails |= t[i][k] != 0.0;
      in_range &= adaptive_range(x[i][k], 0x1p120);
      if (x[i][k] != 0.0) lowest_coordinate = std::min(lowest_coordinate, lowest_bit_exponent(x[i][k]));
    }
    if constexpr (Weighted) {
      two_sum(w[i], -w[N], omega[i], tau[i]);
      tails |= tau[i] != 0.0;
      in_range &= adaptive_range(omega[i], 0x1p240);
      if (omega[i] != 0.0) lowest_weight = std::min(lowest_weight, lowest_bit_exponent(omega[i]));
    }
  }
  if (!in_range) return {2, AdaptiveStage::undecided};

  // Orientation minors C_i of the rows other than i, their magnitudes, and (for stage C)
  // their first-order change under the tails, dC_i.
  DoubleDouble minor[N];
  double minor_magnitude[N], minor_change[N];
  // 2x2 minors of the x, y columns: rows j < k.
  auto xy_minor = [&](int j, int k) { return exact_product(x[j][0], x[k][1]) - exact_product(x[k][0], x[j][1]); };
  auto xy_magnitude = [&](int j, int k) { return std::abs(x[j][0] * x[k][1]) + std::abs(x[k][0] * x[j][1]); };
  auto xy_change = [&](int j, int k) {
    return ((t[j][0] * x[k][1] + x[j][0] * t[k][1]) - (t[k][0] * x[j][1] + x[k][0] * t[j][1]));
  };
  if constexpr (D == 2) {
    constexpr int kOthers[3][2] = {{1, 2}, {0, 2}, {0, 1}};
    for (int i = 0; i < N; ++i) {
      const int j = kOthers[i][0], k = kOthers[i][1];
      minor[i] = xy_minor(j, k);
      minor_magnitude[i] = xy_magnitude(j, k);
      minor_change[i] = xy_change(j, k);
    }
  } else {
    // 2x2 minors of each pair of the four rows, then C_i = z_j m_kl - z_k m_jl + z_l m_jk
    // over the other rows j < k < l (expansion along the z column).
    DoubleDouble m[4][4];
    double mm[4][4], dm[4][4];
    for (int j = 0; j < 4; ++j)
      for (int k = j + 1; k < 4; ++k) {
        m[j][k] = xy_minor(j, k);
        mm[j][k] = xy_magnitude(j, k);
        dm[j][k] = xy_change(j, k);
      }
    constexpr int kOthers[4][3] = {{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}};
    for (int i = 0; i < N; ++i) {
      const int j = kOthers[i][0], k = kOthers[i][1], l = kOthers[i][2];
      minor[i] = (m[k][l] * x[j][2] - m[j][l] * x[k][2]) + m[j][k] * x[l][2];
      minor_magnitude[i] = (mm[k][l] * std::abs(x[j][2]) + mm[j][l] * std::abs(x[k][2])) + mm[j][k] * std::abs(x[l][2]);
      minor_change[i] = ((t[j][2] * m[k][l].hi + x[j][2] * dm[k][l]) - (t[k][2] * m[j][l].hi + x[k][2] * dm[j][l])) +
                        (t[l][2] * m[j][k].hi + x[l][2] * dm[j][k]);
    }
  }

  // Lifts, their magnitudes and first-order changes; the terms (-1)^(i+D) L_i C_i.
  DoubleDouble term[N];
  double magnitude = 0.0, change = 0.0;
  for (int i = 0; i < N; ++i) {
    DoubleDouble lift = exact_product(x[i][0], x[i][0]) + exact_product(x[i][1], x[i][1]);
    double lift_magnitude = x[i][0] * x[i][0] + x[i][1] * x[i][1];
    double lift_change = x[i][0] * t[i][0] + x[i][1] * t[i][1];
    if constexpr (D == 3) {
      lift = lift + exact_product(x[i][2], x[i][2]);
      lift_magnitude += x[i][2] * x[i][2];
      lift_change += x[i][2] * t[i][2];
    }
    lift_change *= 2.0;
    if constexpr (Weighted) {
      lift = lift - DoubleDouble{omega[i], 0.0};
      lift_magnitude += std::abs(omega[i]);
      lift_change -= tau[i];
    }
    const bool negative = (i + D) % 2 != 0;
    const DoubleDouble product = lift * minor[i];
    term[i] = negative ? DoubleDouble{-product.hi, -product.lo} : product;
    magnitude += lift_magnitude * minor_magnitude[i];
    const double product_change = lift_change * minor[i].hi + lift.hi * minor_change[i];
    change += negative ? -product_change : product_change;
  }
  DoubleDouble det;
  if constexpr (D == 2)
    det = (term[0] + term[1]) + term[2];
  else
    det = (term[0] + term[1]) + (term[2] + term[3]);

  const double dd_error = kAdaptiveDoubleDoubleBound * magnitude + kAdaptiveUnderflowGuard;
  if (!tails) {
    // Stage B on exact differences: det.hi + det.lo is the determinant within dd_error.
    if (std::abs(det.hi) > dd_error) return {sign_of(det.hi), AdaptiveStage::b_exact};
    if (magnitude == 0.0) return {0, AdaptiveStage::b_zero};
    // The determinant is a multiple of 2^E: C_i of 2^(D lowest_coordinate), L_i of
    // 2^min(2 lowest_coordinate, lowest_weight). Within the range guard, -860 <= E <= 600.
    const int e = D * lowest_coordinate + std::min(2 * lowest_coordinate, lowest_weight);
    if (std::abs(det.hi) * (1.0 + 4.0 * kUnitRoundoff) + dd_error < std::ldexp(1.0, e))
      return {0, AdaptiveStage::b_zero};
    return {2, AdaptiveStage::undecided};
  }
  // Stage B with rounded differences: the tails move the determinant by at most
  // ((1 + u)^k - 1) P <= (k u + k^2 u^2) P; with B's own error and slack, the bound below.
  const double stage_b = (kDegree + (kDegree * kDegree + 128.0) * kUnitRoundoff) * kUnitRoundoff * magnitude +
                         kAdaptiveUnderflowGuard;
  if (std::abs(det.hi) > stage_b) return {sign_of(det.hi), AdaptiveStage::b_inexact};
  // Stage C.
  const double corrected = det.hi + (det.lo + change);
  const double stage_c =
      kAdaptiveStageCBound * magnitude + 2.0 * kUnitRoundoff * std::abs(corrected) + kAdaptiveUnderflowGuard;
  if (std::abs(corrected) > stage_c) return {sign_of(corrected), AdaptiveStage::c};
  return {2, AdaptiveStage::undecided};
}

}  // namespace tessera::detail
