// The one determinant engine behind every predicate: a filtered floating-point evaluation
// and an exact evaluation over expansions, of the matrices
//     orientation:  rows  p_i - p_n                          (i < n = number of rows)
//     lifted:       rows  p_i - p_n,  |p_i - p_n|^2 - (w_i - w_n)
// whose determinants equal det[p_i 1] and det[p_i |p_i|^2-w_i 1] (subtract the last row,
// expand along the column of ones; the cross terms 2 p_n . (p_i - p_n) are a combination
// of the other columns). Compiled with -ffp-contract=off (expansion.hpp).
#pragma once

#include <array>
#include <bit>
#include <cmath>
#include <algorithm>
#include <climits>
#include <cstdint>

#include "expansion.hpp"
#include "range_limits.hpp"
#include "tessera/predicates.hpp"

namespace tessera::detail {

// Determinant by Laplace expansion along successive rows: minors[mask] holds the minor on
// the first popcount(mask) rows and the columns in mask. Works for doubles (with a shadow
// absolute value, see Bounded) and for expansions.
template <int N, class T>
T laplace_determinant(const T* m) {
  // Bits per mask from a table: a portable build has no popcount instruction, and the
  // library call cost a third of the weighted 3D build.
  static constexpr auto kBits = [] {
    std::array<std::uint8_t, (1u << N)> bits{};
    for (unsigned mask = 1; mask < (1u << N); ++mask) bits[mask] = static_cast<std::uint8_t>(bits[mask >> 1] + (mask & 1));
    return bits;
  }();
  std::array<T, (1u << N)> minors{};
  for (int j = 0; j < N; ++j) minors[1u << j] = m[j];
  for (int r = 1; r < N; ++r) {
    for (unsigned mask = 0; mask < (1u << N); ++mask) {
      if (kBits[mask] != r + 1) continue;
      T acc{};
      int position = 0;
      for (int j = 0; j < N; ++j) {
        if (!(mask & (1u << j))) continue;
        const T term = m[r * N + j] * minors[mask ^ (1u << j)];
        // Cofactor sign (-1)^(row + position of the column within the minor).
        acc = ((r + position) % 2 == 0) ? acc + term : acc - term;
        ++position;
      }
      minors[mask] = acc;
    }
  }
  return minors[(1u << N) - 1];
}

// A floating-point value with the value of the same computation on absolute values, which
// bounds its rounding error (Higham, Accuracy and Stability, section 3.1: a sum-of-products
// circuit of depth L errs by at most gamma_L times its absolute-value circuit).
struct Bounded {
  double value = 0.0;
  double magnitude = 0.0;
  friend Bounded operator+(Bounded x, Bounded y) { return {x.value + y.value, x.magnitude + y.magnitude}; }
  friend Bounded operator-(Bounded x, Bounded y) { return {x.value - y.value, x.magnitude + y.magnitude}; }
  friend Bounded operator*(Bounded x, Bounded y) { return {x.value * y.value, x.magnitude * y.magnitude}; }
};

// Rounding depth of laplace_determinant<N> on entries of depth `entry_depth`: each row adds
// the entry's depth, one product and N-1 sums at most.
constexpr int determinant_depth(int n, int entry_depth) {
  return n * entry_depth + n * (n + 1) / 2 - 1;
}

// Number of rows of the predicate matrix and rounding depth of its entries.
template <int D, bool Lifted, bool Weighted>
struct PredicateShape {
  static constexpr int rows = Lifted ? D + 1 : D;
  static constexpr int points = rows + 1;
  // difference: 1; lift: difference, square, D-1 sums; weight difference and subtraction: 1.
  static constexpr int entry_depth = Lifted ? D + 1 + (Weighted ? 1 : 0) : 1;
  static constexpr int degree = Lifted ? D + 2 : D;
};

// Sign of the determinant if the floating-point evaluation certifies it, else 2.
template <int D, bool Lifted, bool Weighted>
int filtered_sign(const double* const* p, const double* w) noexcept {
  using Shape = PredicateShape<D, Lifted, Weighted>;
  constexpr int N = Shape::rows;
  const double* last = p[N];
  std::array<Bounded, N * N> m;
  for (int i = 0; i < N; ++i) {
    double lift = 0.0;
    for (int k = 0; k < D; ++k) {
      const double d = p[i][k] - last[k];
      m[i * N + k] = {d, std::abs(d)};
      lift += d * d;
    }
    if constexpr (Lifted) {
      double lift_magnitude = lift;
      if constexpr (Weighted) {
        const double dw = w[i] - w[N];
        lift -= dw;
        lift_magnitude += std::abs(dw);
      }
      m[i * N + D] = {lift, lift_magnitude};
    }
  }
  const Bounded det = laplace_determinant<N>(m.data());
  // 2 L u exceeds gamma_L / (1 - gamma_L), covering the rounding of the magnitude too.
  constexpr double factor =
      2.0 * determinant_depth(N, Shape::entry_depth) * kUnitRoundoff;
  const double bound = factor * det.magnitude + kUnderflowGuard;
  if (det.value > bound || -det.value > bound) return sign_of(det.value);
  return 2;
}

// Power-of-two exponent that moves the largest input of one predicate call to 2^top, where
// products of `degree` differences can neither overflow nor lose bits to underflow within
// the range of range_limits.hpp. Scaling by a power of two is exact there and leaves the
// sign of every homogeneous predicate unchanged.
inline int scaling_exponent(const double* const* p, int points, int dim, const double* w,
                            int degree) noexcept {
  int top = INT32_MIN;
  for (int i = 0; i < points; ++i) {
    for (int k = 0; k < dim; ++k)
      if (p[i][k] != 0.0) top = std::max(top, std::ilogb(p[i][k]));
    // A weight counts as the square of a coordinate.
    if (w && w[i] != 0.0) top = std::max(top, (std::ilogb(w[i]) + 1) / 2 + 1);
  }
  if (top == INT32_MIN) return 0;
  return scaled_top_exponent(degree) - top;
}

// Exact sign of the predicate determinant.
template <int D, bool Lifted, bool Weighted>
int exact_sign(const double* const* p, const double* w) {
  using Shape = PredicateShape<D, Lifted, Weighted>;
  constexpr int N = Shape::rows;
  const int shift = scaling_exponent(p, Shape::points, D, Weighted ? w : nullptr, Shape::degree);
  const auto scaled = [shift](double x) { return std::ldexp(x, shift); };
  std::array<Expansion, N * N> m;
  const double* last = p[N];
  for (int i = 0; i < N; ++i) {
    Expansion lift;
    for (int k = 0; k < D; ++k) {
      Expansion d = Expansion::difference(scaled(p[i][k]), scaled(last[k]));
      if constexpr (Lifted) lift = lift + d * d;
      m[i * N + k] = std::move(d);
    }
    if constexpr (Lifted) {
      if constexpr (Weighted)
        lift = lift + Expansion::difference(std::ldexp(w[N], 2 * shift), std::ldexp(w[i], 2 * shift));
      m[i * N + D] = std::move(lift);
    }
  }
  return laplace_determinant<N>(m.data()).sign();
}

// Filter, then exact.
template <int D, bool Lifted, bool Weighted>
int predicate_sign(const double* const* p, const double* w) {
  const int s = filtered_sign<D, Lifted, Weighted>(p, w);
  return s != 2 ? s : exact_sign<D, Lifted, Weighted>(p, w);
}

// Sign of the orientation of D + 1 points.
template <int D>
int orientation(const double* const* p) {
  if constexpr (D == 2) return orient2d(p[0], p[1], p[2]);
  else if constexpr (D == 3) return orient3d(p[0], p[1], p[2], p[3]);
  else return predicate_sign<D, false, false>(p, nullptr);
}

// Symbolic perturbation of a lifted determinant that is exactly zero: raising point k's
// lift by eps_k adds eps_k times the cofactor of its lifted entry, (-1)^(k+D) times the
// orientation of the other points (rows [p 1]). With eps_k decreasing steeply along
// `order` (most perturbed point first), the first nonzero cofactor in that order decides.
template <int D>
int perturbed_lift_sign(const double* const* p, const std::array<int, D + 2>& order) {
  constexpr int n = D + 2;
  for (const int k : order) {
    std::array<const double*, D + 1> others;
    for (int i = 0, o = 0; i < n; ++i)
      if (i != k) others[o++] = p[i];
    const int s = orientation<D>(others.data());
    if (s != 0) return (k + D) % 2 == 0 ? s : -s;
  }
  return 0;
}

// Points sorted by decreasing priority: insertion sort, n <= 8.
template <int D, class Greater>
std::array<int, D + 2> priority_order(Greater greater) {
  std::array<int, D + 2> order;
  for (int i = 0; i < D + 2; ++i) order[i] = i;
  for (int i = 1; i < D + 2; ++i)
    for (int j = i; j > 0 && greater(order[j], order[j - 1]); --j) std::swap(order[j], order[j - 1]);
  return order;
}

// Priorities given as ids: a larger id is perturbed more.
template <int D>
int perturbed_lift_sign(const double* const* p, const std::uint32_t* ids) {
  return perturbed_lift_sign<D>(p, priority_order<D>([ids](int a, int b) { return ids[a] > ids[b]; }));
}

// Priorities from the points themselves: the lexicographically larger point is perturbed
// more. Depends only on the point set, so duplicates and relabelling change nothing.
template <int D>
int perturbed_lift_sign_lexicographic(const double* const* p) {
  return perturbed_lift_sign<D>(p, priority_order<D>([p](int a, int b) {
    for (int k = 0; k < D; ++k)
      if (p[a][k] != p[b][k]) return p[a][k] > p[b][k];
    return false;
  }));
}

}  // namespace tessera::detail
