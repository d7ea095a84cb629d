// The smallest sphere orthogonal to m = 1..4 weighted points in D = 2 or 3 dimensions: the
// exact polynomials (ortho_frame, attach_polynomial, over Expansion) and the filter's
// better-conditioned form of the same (approx_sphere, approx_attach, over Approx: a double
// with a proven bound on its error).
//
// With p the first point, u_j = p_j - p, G the Gram matrix u_i . u_j, A_j = u_j.u_j + w_p - w_j
// and mu = adj(G) A, the centre is p + sum_j mu_j u_j / (2 det G) and the squared radius is
//   rho = (A . mu - 4 w_p det G) / (4 det G)          (degree 2m over 2(m - 1)).
// A point y with weight w_y is inside that sphere (power distance < 0, the simplex attached)
// iff, with x = y - p,
//   P(y) = det G (x.x + w_p - w_y) - sum_j mu_j (u_j . x) < 0      (degree 2m).
// m = 1 gives rho = -w_p and P(y) = |y - p|^2 + w_p - w_y. For a top simplex, adj(G) of its
// Gram matrix gives its circumsphere (the orthogonal sphere of all its vertices).
#pragma once

#include <cmath>
#include <cstdint>
#include <type_traits>

#include "kernel/expansion.hpp"

namespace tessera::detail {

// A double and a bound on its distance to the exact value. Each operation adds its own
// rounding error, computed exactly (two-sum, and the fused multiply-add for a product), so
// results that are exact in doubles (integer grids) carry no error at all; the bound's own
// arithmetic rounds, hence the growth by 1 + 2^-50, and below 2^-960 the error terms may
// underflow, hence the guard.
struct Approx {
  double v = 0.0, e = 0.0;
};
inline constexpr double kApproxGrow = 1.0 + 0x1p-50, kApproxTiny = 0x1p-1020, kApproxSmall = 0x1p-960;
inline double approx_error(double bound, double rounding, double v) noexcept {
  double e = bound + std::abs(rounding);
  if (bound != 0.0) e *= kApproxGrow;
  if (std::abs(v) < kApproxSmall && (e != 0.0 || v != 0.0)) e += kApproxTiny;
  return e;
}
inline Approx operator+(Approx a, Approx b) noexcept {
  const double v = a.v + b.v;
  const double bv = v - a.v, av = v - bv;
  const double rounding = (a.v - av) + (b.v - bv);
  return {v, approx_error(a.e + b.e, rounding, v)};
}
inline Approx operator-(Approx a) noexcept { return {-a.v, a.e}; }
inline Approx operator-(Approx a, Approx b) noexcept { return a + (-b); }
inline Approx operator*(Approx a, Approx b) noexcept {
  const double v = a.v * b.v;
  const double rounding = std::fma(a.v, b.v, -v);
  const double bound = (a.e == 0.0 && b.e == 0.0) ? 0.0 : std::abs(a.v) * b.e + std::abs(b.v) * a.e + a.e * b.e;
  return {v, approx_error(bound, rounding, v)};
}
// The sign if the bound decides it, else 2.
inline int certain_sign(Approx a) noexcept {
  if (!(a.e < std::abs(a.v))) return a.v == 0.0 && a.e == 0.0 ? 0 : 2;  // also NaN and overflow
  return a.v > 0.0 ? 1 : -1;
}

template <class T>
T difference_of(double a, double b);
template <>
inline Approx difference_of<Approx>(double a, double b) {
  return Approx{a, 0.0} - Approx{b, 0.0};
}
template <>
inline Expansion difference_of<Expansion>(double a, double b) {
  return Expansion::difference(a, b);
}
template <class T>
T constant_of(double a) {
  if constexpr (std::is_same_v<T, Approx>) return Approx{a, 0.0};
  else return Expansion(a);
}

// The frame of a simplex: the quantities above.
template <class T, int D>
struct OrthoFrame {
  int m = 0;
  const double* p = nullptr;
  double wp = 0.0;
  T u[3][D];
  T det, mu[3];
  // rho = num / den, den > 0 for a non-degenerate simplex.
  T num, den;
};

// pts[0..m-1] with weights w (nullptr: all zero).
template <class T, int D>
void ortho_frame(const double* const* pts, const double* w, int m, OrthoFrame<T, D>& f) {
  f.m = m;
  f.p = pts[0];
  f.wp = w ? w[0] : 0.0;
  const int n = m - 1;
  T A[3];
  for (int j = 0; j < n; ++j) {
    for (int k = 0; k < D; ++k) f.u[j][k] = difference_of<T>(pts[j + 1][k], f.p[k]);
    T len = f.u[j][0] * f.u[j][0];
    for (int k = 1; k < D; ++k) len = len + f.u[j][k] * f.u[j][k];
    A[j] = w ? len + difference_of<T>(w[0], w[j + 1]) : len;
  }
  T g[3][3];
  for (int i = 0; i < n; ++i)
    for (int j = i; j < n; ++j) {
      T s = f.u[i][0] * f.u[j][0];
      for (int k = 1; k < D; ++k) s = s + f.u[i][k] * f.u[j][k];
      g[i][j] = s;
      g[j][i] = g[i][j];
    }
  if (n == 0) {
    f.det = constant_of<T>(1.0);
  } else if (n == 1) {
    f.det = g[0][0];
    f.mu[0] = A[0];
  } else if (n == 2) {
    f.det = g[0][0] * g[1][1] - g[0][1] * g[0][1];
    f.mu[0] = g[1][1] * A[0] - g[0][1] * A[1];
    f.mu[1] = g[0][0] * A[1] - g[0][1] * A[0];
  } else {
    const T c00 = g[1][1] * g[2][2] - g[1][2] * g[1][2];
    const T c01 = g[0][2] * g[1][2] - g[0][1] * g[2][2];
    const T c02 = g[0][1] * g[1][2] - g[0][2] * g[1][1];
    const T c11 = g[0][0] * g[2][2] - g[0][2] * g[0][2];
    const T c12 = g[0][1] * g[0][2] - g[0][0] * g[1][2];
    const T c22 = g[0][0] * g[1][1] - g[0][1] * g[0][1];
    f.det = g[0][0] * c00 + g[0][1] * c01 + g[0][2] * c02;
    f.mu[0] = c00 * A[0] + c01 * A[1] + c02 * A[2];
    f.mu[1] = c01 * A[0] + c11 * A[1] + c12 * A[2];
    f.mu[2] = c02 * A[0] + c12 * A[1] + c22 * A[2];
  }
  const T four = constant_of<T>(4.0);
  if (n == 0) {
    f.num = constant_of<T>(-f.wp);
    f.den = constant_of<T>(1.0);
    return;
  }
  T am = A[0] * f.mu[0];
  for (int j = 1; j < n; ++j) am = am + A[j] * f.mu[j];
  f.num = f.wp != 0.0 ? am - four * constant_of<T>(f.wp) * f.det : am;
  f.den = four * f.det;
}

// P(y) of the frame's simplex (see above); wy the weight of y.
template <class T, int D>
T attach_polynomial(const OrthoFrame<T, D>& f, const double* y, double wy) {
  T x[D];
  for (int k = 0; k < D; ++k) x[k] = difference_of<T>(y[k], f.p[k]);
  T xx = x[0] * x[0];
  for (int k = 1; k < D; ++k) xx = xx + x[k] * x[k];
  if (f.wp != 0.0 || wy != 0.0) xx = xx + difference_of<T>(f.wp, wy);
  const int n = f.m - 1;
  if (n == 0) return xx;
  T result = f.det * xx;
  for (int j = 0; j < n; ++j) {
    T ux = f.u[j][0] * x[0];
    for (int k = 1; k < D; ++k) ux = ux + f.u[j][k] * x[k];
    result = result - f.mu[j] * ux;
  }
  return result;
}

// The filter's own form of the same sphere, better conditioned (cross products instead of
// Gram determinants, whose cancellation squares the condition): V = 2 det (c - p), with det
// = |u|^2 (m = 2), |u x v|^2 (m = 3 in space), the orientation determinant (top simplices),
// and rho = num / den = (V.V - 4 det^2 w_p) / (4 det^2) (m = 2: (A^2 - 4 L w_p) / 4L). For
// m <= 3 in space and m <= 2 in the plane, P(y) = det (x.x + w_p - w_y) - V.x (the
// polynomial above, written another way).
template <int D>
struct ApproxSphere {
  const double* p = nullptr;
  double wp = 0.0;
  int m = 0;
  Approx det, V[D], num, den;
};

template <int D>
void approx_sphere(const double* const* pts, const double* w, int m, ApproxSphere<D>& s) {
  s.m = m;
  s.p = pts[0];
  s.wp = w ? w[0] : 0.0;
  Approx u[3][D], A[3];
  for (int j = 0; j + 1 < m; ++j) {
    Approx len;
    for (int k = 0; k < D; ++k) {
      u[j][k] = difference_of<Approx>(pts[j + 1][k], s.p[k]);
      len = len + u[j][k] * u[j][k];
    }
    A[j] = w ? len + difference_of<Approx>(w[0], w[j + 1]) : len;
  }
  const Approx wp{s.wp, 0.0};
  const auto cross = [](const Approx* a, const Approx* b, Approx* out) {
    out[0] = a[1] * b[2] - a[2] * b[1];
    out[1] = a[2] * b[0] - a[0] * b[2];
    out[2] = a[0] * b[1] - a[1] * b[0];
  };
  if (m == 1) {
    s.det = Approx{1.0, 0.0};
    for (int k = 0; k < D; ++k) s.V[k] = Approx{};
    s.num = -wp;
    s.den = Approx{1.0, 0.0};
    return;
  }
  if (m == 2) {
    Approx L;
    for (int k = 0; k < D; ++k) L = L + u[0][k] * u[0][k];
    s.det = L;
    for (int k = 0; k < D; ++k) s.V[k] = A[0] * u[0][k];
    s.num = s.wp != 0.0 ? A[0] * A[0] - Approx{4.0, 0.0} * L * wp : A[0] * A[0];
    s.den = Approx{4.0, 0.0} * L;
    return;
  }
  if constexpr (D == 3) {
    if (m == 3) {
      Approx n[3], vn[3], nu[3];
      cross(u[0], u[1], n);
      cross(u[1], n, vn);
      cross(n, u[0], nu);
      s.det = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
      for (int k = 0; k < 3; ++k) s.V[k] = A[0] * vn[k] + A[1] * nu[k];
    } else {
      Approx vt[3], tu[3], uv[3];
      cross(u[1], u[2], vt);
      cross(u[2], u[0], tu);
      cross(u[0], u[1], uv);
      s.det = u[0][0] * vt[0] + u[0][1] * vt[1] + u[0][2] * vt[2];
      for (int k = 0; k < 3; ++k) s.V[k] = A[0] * vt[k] + A[1] * tu[k] + A[2] * uv[k];
    }
  } else {
    s.det = u[0][0] * u[1][1] - u[0][1] * u[1][0];
    s.V[0] = A[0] * u[1][1] - A[1] * u[0][1];
    s.V[1] = A[1] * u[0][0] - A[0] * u[1][0];
  }
  Approx vv;
  for (int k = 0; k < D; ++k) vv = vv + s.V[k] * s.V[k];
  const Approx det2 = s.det * s.det;
  s.num = s.wp != 0.0 ? vv - Approx{4.0, 0.0} * det2 * wp : vv;
  s.den = Approx{4.0, 0.0} * det2;
}

template <int D>
Approx approx_attach(const ApproxSphere<D>& s, const double* y, double wy) {
  Approx xx, vx;
  for (int k = 0; k < D; ++k) {
    const Approx x = difference_of<Approx>(y[k], s.p[k]);
    xx = xx + x * x;
    vx = vx + s.V[k] * x;
  }
  if (s.wp != 0.0 || wy != 0.0) xx = xx + difference_of<Approx>(s.wp, wy);
  return s.det * xx - vx;
}

}  // namespace tessera::detail
