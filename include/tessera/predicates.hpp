// Exact geometric predicates: orientation, in-circle / in-sphere and power tests, in 2D, 3D
// and d dimensions (d <= 6), with symbolic perturbation for the in-sphere family.
//
// Every predicate returns the exact sign (-1, 0 or +1) of its determinant for finite
// doubles inside the range that `check_range` (range.hpp) accepts. The fast path evaluates
// the determinant in floating point and trusts its sign when it exceeds a proven error bound
// (Shewchuk's "stage A" bounds, constexpr, no initialisation); otherwise the determinant is
// evaluated exactly with floating-point expansions (src/kernel/expansion.hpp).
//
// Sign conventions (Shewchuk's, as CGAL and Triangle use them):
//   orient2d(a, b, c)        > 0  iff a, b, c turn counter-clockwise.
//   orient3d(a, b, c, d)     > 0  iff d lies below the plane of a, b, c, where a, b, c appear
//                                 counter-clockwise seen from above (the tetrahedron
//                                 a, b, c, d is "positively oriented" in this library).
//   incircle(a, b, c, d)     > 0  iff d is inside the circle through a, b, c, when
//                                 orient2d(a, b, c) > 0.
//   insphere(a, b, c, d, e)  > 0  iff e is inside the sphere through a, b, c, d, when
//                                 orient3d(a, b, c, d) > 0.
// As determinants: orient_d(p_0..p_d) = det[p_i 1] (rows i = 0..d) and
// insphere_d(p_0..p_{d+1}) = det[p_i |p_i|^2 1]. The power tests replace |p|^2 by
// |p|^2 - w (w = r^2, the weighted points of seed 000); with all weights zero they equal the
// in-sphere tests. Seed 000 writes power_test with the rows (1, p, p^2 - r^2): that
// determinant is (-1)^(d+1) times ours.
//
// Symbolic perturbation (the *_sos forms): each point's lifted coordinate |p|^2 - w is
// raised by an infinitesimal eps_i, steeply larger for points of higher priority
// (Edelsbrunner and Muecke's Simulation of Simplicity, applied to the lifting as Devillers
// and Teillaud do). Two priority orders are offered: explicit ids (a larger id is perturbed
// more), or, in the forms without ids, the lexicographic order of the points themselves
// (the larger point in (x, y[, z]) order is perturbed more). The lexicographic forms
// depend on the point set only, so the perturbed Delaunay triangulation of a set is unique
// whatever the labels, the insertion order or the duplicates; the triangulations use them. A zero determinant is then decided by the cofactors of the
// lifted column, taken in decreasing id order: each is an exact orientation of the other
// points. The result is never zero unless all the points lie on one hyperplane (then every
// orientation among them is zero too, a real degeneracy the caller sees through orient).
// It is antisymmetric: swapping two arguments (with their ids) flips the sign.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>

// With AVX2 (-march=native, TESSERA_NATIVE) insphere runs on vector lanes; its arithmetic,
// like every filter's, must not be contracted into fused multiply-adds (-ffp-contract=off).
// TESSERA_SCALAR_PREDICATES keeps the scalar filters (for comparisons).
#if defined(__AVX2__) && !defined(TESSERA_SCALAR_PREDICATES)
#define TESSERA_PREDICATES_AVX2 1
#include <immintrin.h>
#else
#define TESSERA_PREDICATES_AVX2 0
#endif

namespace tessera {

namespace detail {

// Half an ulp of 1.0: the unit roundoff of IEEE double precision.
inline constexpr double kUnitRoundoff = 0x1p-53;
// Error bounds of Shewchuk's paper, section 4.3 (the "A" bounds): the floating-point
// determinant has the exact sign when its magnitude exceeds bound * permanent.
inline constexpr double kOrient2dBound = (3.0 + 16.0 * kUnitRoundoff) * kUnitRoundoff;
inline constexpr double kOrient3dBound = (7.0 + 56.0 * kUnitRoundoff) * kUnitRoundoff;
inline constexpr double kIncircleBound = (10.0 + 96.0 * kUnitRoundoff) * kUnitRoundoff;
inline constexpr double kInsphereBound = (16.0 + 224.0 * kUnitRoundoff) * kUnitRoundoff;
// The in-sphere bound over an upper bound of the permanent (see insphere): 24 products of
// at most 3 m^2 mx my mz, and 2^-40 of slack for the rounding of that bound (a dozen
// operations).
inline constexpr double kInsphereSemiStaticBound = 72.0 * kInsphereBound * (1.0 + 0x1p-40);
// Added to every bound: the bounds above assume no underflow, so a determinant whose
// permanent is this small is always evaluated exactly (after exact rescaling).
inline constexpr double kUnderflowGuard = 0x1p-900;

inline int sign_of(double x) noexcept { return (x > 0.0) - (x < 0.0); }

int orient2d_exact(const double* a, const double* b, const double* c) noexcept;
int orient3d_exact(const double* a, const double* b, const double* c, const double* d) noexcept;
int incircle_exact(const double* a, const double* b, const double* c, const double* d) noexcept;
int insphere_exact(const double* a, const double* b, const double* c, const double* d,
                   const double* e) noexcept;
int incircle_perturbed(const double* a, const double* b, const double* c,
                       const double* d) noexcept;
int insphere_perturbed(const double* a, const double* b, const double* c, const double* d,
                       const double* e) noexcept;
int incircle_perturbed(const double* a, const double* b, const double* c, const double* d,
                       std::uint32_t ia, std::uint32_t ib, std::uint32_t ic,
                       std::uint32_t id) noexcept;
int insphere_perturbed(const double* a, const double* b, const double* c, const double* d,
                       const double* e, std::uint32_t ia, std::uint32_t ib, std::uint32_t ic,
                       std::uint32_t id, std::uint32_t ie) noexcept;

}  // namespace detail

// ---------------------------------------------------------------------------------------
// 2D and 3D. Points are pointers to 2 or 3 consecutive doubles (x, y[, z]).

inline int orient2d(const double* a, const double* b, const double* c) noexcept {
  const double left = (a[0] - c[0]) * (b[1] - c[1]);
  const double right = (a[1] - c[1]) * (b[0] - c[0]);
  const double det = left - right;
  const double bound =
      detail::kOrient2dBound * (std::abs(left) + std::abs(right)) + detail::kUnderflowGuard;
  if (std::abs(det) > bound) [[likely]] return detail::sign_of(det);
  return detail::orient2d_exact(a, b, c);
}

inline int orient3d(const double* a, const double* b, const double* c, const double* d) noexcept {
  const double adx = a[0] - d[0], ady = a[1] - d[1], adz = a[2] - d[2];
  const double bdx = b[0] - d[0], bdy = b[1] - d[1], bdz = b[2] - d[2];
  const double cdx = c[0] - d[0], cdy = c[1] - d[1], cdz = c[2] - d[2];
  const double bdxcdy = bdx * cdy, cdxbdy = cdx * bdy;
  const double cdxady = cdx * ady, adxcdy = adx * cdy;
  const double adxbdy = adx * bdy, bdxady = bdx * ady;
  const double det = adz * (bdxcdy - cdxbdy) + bdz * (cdxady - adxcdy) + cdz * (adxbdy - bdxady);
  const double permanent = (std::abs(bdxcdy) + std::abs(cdxbdy)) * std::abs(adz) +
                           (std::abs(cdxady) + std::abs(adxcdy)) * std::abs(bdz) +
                           (std::abs(adxbdy) + std::abs(bdxady)) * std::abs(cdz);
  const double bound = detail::kOrient3dBound * permanent + detail::kUnderflowGuard;
  if (std::abs(det) > bound) [[likely]] return detail::sign_of(det);
  return detail::orient3d_exact(a, b, c, d);
}

// orient2d of a, b, c projected onto the coordinate plane normal to `axis` (0, 1, 2), its
// other two axes in cyclic order: (y, z), (z, x), (x, y). Then orient3d with a point below
// (along `axis`) has the same sign. Exact.
inline int orient2d_projected(const double* a, const double* b, const double* c, int axis) noexcept {
  const int u = (axis + 1) % 3, w = (axis + 2) % 3;
  const double pa[2] = {a[u], a[w]}, pb[2] = {b[u], b[w]}, pc[2] = {c[u], c[w]};
  return orient2d(pa, pb, pc);
}

inline int incircle(const double* a, const double* b, const double* c, const double* d) noexcept {
  const double adx = a[0] - d[0], ady = a[1] - d[1];
  const double bdx = b[0] - d[0], bdy = b[1] - d[1];
  const double cdx = c[0] - d[0], cdy = c[1] - d[1];
  const double bdxcdy = bdx * cdy, cdxbdy = cdx * bdy;
  const double cdxady = cdx * ady, adxcdy = adx * cdy;
  const double adxbdy = adx * bdy, bdxady = bdx * ady;
  const double alift = adx * adx + ady * ady;
  const double blift = bdx * bdx + bdy * bdy;
  const double clift = cdx * cdx + cdy * cdy;
  const double det =
      alift * (bdxcdy - cdxbdy) + blift * (cdxady - adxcdy) + clift * (adxbdy - bdxady);
  const double permanent = (std::abs(bdxcdy) + std::abs(cdxbdy)) * alift +
                           (std::abs(cdxady) + std::abs(adxcdy)) * blift +
                           (std::abs(adxbdy) + std::abs(bdxady)) * clift;
  const double bound = detail::kIncircleBound * permanent + detail::kUnderflowGuard;
  if (std::abs(det) > bound) [[likely]] return detail::sign_of(det);
  return detail::incircle_exact(a, b, c, d);
}

namespace detail {

// The scalar in-sphere determinant in floating point (Shewchuk's evaluation).
inline double insphere_determinant_scalar(const double* a, const double* b, const double* c, const double* d,
                                          const double* e) noexcept {
  const double aex = a[0] - e[0], aey = a[1] - e[1], aez = a[2] - e[2];
  const double bex = b[0] - e[0], bey = b[1] - e[1], bez = b[2] - e[2];
  const double cex = c[0] - e[0], cey = c[1] - e[1], cez = c[2] - e[2];
  const double dex = d[0] - e[0], dey = d[1] - e[1], dez = d[2] - e[2];
  const double aexbey = aex * bey, bexaey = bex * aey;
  const double bexcey = bex * cey, cexbey = cex * bey;
  const double cexdey = cex * dey, dexcey = dex * cey;
  const double dexaey = dex * aey, aexdey = aex * dey;
  const double aexcey = aex * cey, cexaey = cex * aey;
  const double bexdey = bex * dey, dexbey = dex * bey;
  const double ab = aexbey - bexaey, bc = bexcey - cexbey, cd = cexdey - dexcey;
  const double da = dexaey - aexdey, ac = aexcey - cexaey, bd = bexdey - dexbey;
  const double abc = aez * bc - bez * ac + cez * ab;
  const double bcd = bez * cd - cez * bd + dez * bc;
  const double cda = cez * da + dez * ac + aez * cd;
  const double dab = dez * ab + aez * bd + bez * da;
  const double alift = aex * aex + aey * aey + aez * aez;
  const double blift = bex * bex + bey * bey + bez * bez;
  const double clift = cex * cex + cey * cey + cez * cez;
  const double dlift = dex * dex + dey * dey + dez * dez;
  return (dlift * abc - clift * dab) + (blift * cda - alift * bcd);
}

// The scalar in-sphere filter, the only one without AVX2 (and the reference of the AVX2 one).
inline int insphere_scalar(const double* a, const double* b, const double* c, const double* d,
                           const double* e) noexcept {
  const double det = insphere_determinant_scalar(a, b, c, d, e);
  const double aex = a[0] - e[0], aey = a[1] - e[1], aez = a[2] - e[2];
  const double bex = b[0] - e[0], bey = b[1] - e[1], bez = b[2] - e[2];
  const double cex = c[0] - e[0], cey = c[1] - e[1], cez = c[2] - e[2];
  const double dex = d[0] - e[0], dey = d[1] - e[1], dez = d[2] - e[2];
  // Semi-static filter: the permanent of Shewchuk's bound is a sum of 24 products
  // lift * |z| * |x| * |y|, each at most 3 m^2 mx my mz for the largest coordinate
  // differences mx, my, mz and m = max(mx, my, mz); cheaper than summing the products.
  const double mx = std::max(std::max(std::abs(aex), std::abs(bex)), std::max(std::abs(cex), std::abs(dex)));
  const double my = std::max(std::max(std::abs(aey), std::abs(bey)), std::max(std::abs(cey), std::abs(dey)));
  const double mz = std::max(std::max(std::abs(aez), std::abs(bez)), std::max(std::abs(cez), std::abs(dez)));
  const double m = std::max(std::max(mx, my), mz);
  const double permanent = (m * m) * (mx * my * mz);
  const double bound = kInsphereSemiStaticBound * permanent + kUnderflowGuard;
  // Unlike a permanent, the semi-static bound can stay finite while a product of the
  // determinant overflows: an infinite det is never trusted.
  if (std::abs(det) > bound && std::abs(det) <= 0x1.fffffffffffffp1023) [[likely]]
    return sign_of(det);
  return insphere_exact(a, b, c, d, e);
}

#if TESSERA_PREDICATES_AVX2
// The AVX2 filter's bound over mx my mz times the sum of the four lifts (derivation below).
inline constexpr double kInsphereLiftSumBound = 6.0 * kInsphereBound * (1.0 + 0x1p-40);
// What insphere_avx2_filter returns when the sign is not certain.
inline constexpr int kUncertain = 2;

struct FilterTerms {
  double det, bound;
};

// The in-sphere determinant and an upper bound of its rounding error, on four lanes (a, b,
// c, d).
//
// det is evaluated with the scalar code's operations on the same operands (lane rotations
// pair them up; a - (-b) and (-a) - b are exact), except that the final two sums pair the
// four terms otherwise (no lane crossing). The bound is new, tighter and cheaper on lanes.
// Let u = 2^-53, x the computed differences, X the exact ones: |X| <= |x| / (1 - u).
// Without underflow every operation is rounded once, so det is the sum, over the 72
// monomials T of the expanded expression (a lift term times z x y, in exact differences),
// of +-T times at most 16 factors (1 + delta), one per operation above T (difference 1,
// product 3, 2x2 minor 4, times z 6, 3x3 minor 8; lift 5; lift times minor 14; det 16):
// |det - exact| <= ((1 + u)^16 - 1) sum |T| < (16u + 121u^2) sum |T|. Each of the six
// monomials of a 3x3 minor is at most Mx My Mz (the largest exact differences), so
// sum |T| <= 6 Mx My Mz sum_i Lift_i (the exact lifts). Before the guard, the computed
// bound is at least (1 - u)^16 kInsphereBound (1 + 2^-40) 6 Mx My Mz sum_i Lift_i: 14
// roundings down (mx my mz: 3; lifts: squares 1 + 2, sums 2 + 2; the three products; the
// constant) and 2 in the constant itself; and (16 + 224u) u (1 + 2^-40) (1 - u)^16 >
// 16u + 121u^2. The products of each degree are those of the scalar filter, so
// kUnderflowGuard covers underflow as it does there; an overflow makes det infinite or NaN,
// or the bound infinite: neither is trusted.
inline FilterTerms insphere_avx2_terms(const double* a, const double* b, const double* c,
                                       const double* d, const double* e) noexcept {
  // 16- and 8-byte loads inside each point's three doubles: a 32-byte load from the last
  // point of an array could cross its end.
  const __m128d e_xy = _mm_loadu_pd(e);
  const __m256d exy = _mm256_insertf128_pd(_mm256_castpd128_pd256(e_xy), e_xy, 1);
  const __m256d ac_xy = _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(a)), _mm_loadu_pd(c), 1);
  const __m256d bd_xy = _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(b)), _mm_loadu_pd(d), 1);
  const __m256d ac_d = _mm256_sub_pd(ac_xy, exy);  // aex aey cex cey
  const __m256d bd_d = _mm256_sub_pd(bd_xy, exy);  // bex bey dex dey
  const __m256d x = _mm256_unpacklo_pd(ac_d, bd_d);  // aex bex cex dex
  const __m256d y = _mm256_unpackhi_pd(ac_d, bd_d);
  const __m128d ab_z = _mm_loadh_pd(_mm_load_sd(a + 2), b + 2);
  const __m128d cd_z = _mm_loadh_pd(_mm_load_sd(c + 2), d + 2);
  const __m256d z = _mm256_sub_pd(_mm256_insertf128_pd(_mm256_castpd128_pd256(ab_z), cd_z, 1),
                                  _mm256_broadcast_sd(e + 2));
  // Lane i from lane i + 1, i + 2, i - 1 (mod 4).
  const auto next = [](__m256d v) { return _mm256_permute4x64_pd(v, 0x39); };
  const auto opposite = [](__m256d v) { return _mm256_permute4x64_pd(v, 0x4e); };
  const auto previous = [](__m256d v) { return _mm256_permute4x64_pd(v, 0x93); };
  // ab bc cd da; bc cd da ab (recomputed rather than rotated: shorter latency); ac bd -ac -bd.
  const __m256d xn = next(x), yn = next(y), xo = opposite(x), yo = opposite(y);
  const __m256d minor_next = _mm256_sub_pd(_mm256_mul_pd(x, yn), _mm256_mul_pd(xn, y));
  const __m256d minor_next2 = _mm256_sub_pd(_mm256_mul_pd(xn, yo), _mm256_mul_pd(xo, yn));
  const __m256d minor_opposite = _mm256_sub_pd(_mm256_mul_pd(x, yo), _mm256_mul_pd(xo, y));
  // abc bcd cda dab.
  const __m256d minor3 = _mm256_add_pd(
      _mm256_sub_pd(_mm256_mul_pd(z, minor_next2), _mm256_mul_pd(next(z), minor_opposite)),
      _mm256_mul_pd(opposite(z), minor_next));
  const __m256d lift = _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(x, x), _mm256_mul_pd(y, y)), _mm256_mul_pd(z, z));
  // dlift abc, alift bcd, blift cda, clift dab; det = (t0 + t2) - (t1 + t3).
  const __m256d t = _mm256_mul_pd(previous(lift), minor3);
  const __m128d pairs = _mm_add_pd(_mm256_castpd256_pd128(t), _mm256_extractf128_pd(t, 1));
  const double det = _mm_cvtsd_f64(_mm_sub_sd(pairs, _mm_unpackhi_pd(pairs, pairs)));

  // mx my mz and the sum of the lifts in one vector: maxima of |x|, |y| over a|b and c|d,
  // then of |z| (sums of the lifts) over a|b and c|d, then across.
  const __m256d sign_bit = _mm256_set1_pd(-0.0);
  const __m256d m_xy = _mm256_max_pd(_mm256_andnot_pd(sign_bit, ac_d), _mm256_andnot_pd(sign_bit, bd_d));
  const __m256d z_lift0 = _mm256_unpacklo_pd(_mm256_andnot_pd(sign_bit, z), lift);  // az alift cz clift
  const __m256d z_lift1 = _mm256_unpackhi_pd(_mm256_andnot_pd(sign_bit, z), lift);  // bz blift dz dlift
  const __m256d m_zl = _mm256_blend_pd(_mm256_max_pd(z_lift0, z_lift1), _mm256_add_pd(z_lift0, z_lift1), 0b1010);
  const __m256d half0 = _mm256_permute2f128_pd(m_xy, m_zl, 0x20);
  const __m256d half1 = _mm256_permute2f128_pd(m_xy, m_zl, 0x31);
  const __m256d m = _mm256_blend_pd(_mm256_max_pd(half0, half1), _mm256_add_pd(half0, half1), 0b1000);
  const __m128d products = _mm_mul_pd(_mm256_castpd256_pd128(m), _mm256_extractf128_pd(m, 1));  // mx mz, my lifts
  const double magnitude = _mm_cvtsd_f64(_mm_mul_sd(products, _mm_unpackhi_pd(products, products)));
  return {det, kInsphereLiftSumBound * magnitude + kUnderflowGuard};
}

// The exact sign, or kUncertain.
inline int insphere_avx2_filter(const double* a, const double* b, const double* c, const double* d,
                                const double* e) noexcept {
  const auto [det, bound] = insphere_avx2_terms(a, b, c, d, e);
  // |det| > bound > 0.
  if (std::abs(det) > bound && std::abs(det) <= 0x1.fffffffffffffp1023) [[likely]]
    return det > 0 ? 1 : -1;
  return kUncertain;
}

inline int insphere_avx2(const double* a, const double* b, const double* c, const double* d,
                         const double* e) noexcept {
  const int s = insphere_avx2_filter(a, b, c, d, e);
  if (s != kUncertain) [[likely]] return s;
  return insphere_exact(a, b, c, d, e);
}
#endif

}  // namespace detail

// The in-sphere determinant in plain floating point, as the filter evaluates it. Exact when
// the coordinate differences are integers below 2^9 in magnitude (integer grids of up to
// 512 points a side): every partial result is then an integer below 72 * 511^5 < 2^52, in
// any order of evaluation (see insphere_exact), so its sign, zero included, is the
// predicate's.
inline double insphere_determinant(const double* a, const double* b, const double* c, const double* d,
                                   const double* e) noexcept {
#if TESSERA_PREDICATES_AVX2
  return detail::insphere_avx2_terms(a, b, c, d, e).det;
#else
  return detail::insphere_determinant_scalar(a, b, c, d, e);
#endif
}

inline int insphere(const double* a, const double* b, const double* c, const double* d,
                    const double* e) noexcept {
#if TESSERA_PREDICATES_AVX2
  return detail::insphere_avx2(a, b, c, d, e);
#else
  return detail::insphere_scalar(a, b, c, d, e);
#endif
}

// Power tests with weights w = r^2: the in-circle / in-sphere determinant with |p|^2 - w as
// lifted coordinate. > 0 iff the weighted point d (e) has negative power distance to the
// ball orthogonal to the others ("d is in conflict with triangle a b c").
int power_test2d(const double* a, double wa, const double* b, double wb, const double* c,
                 double wc, const double* d, double wd) noexcept;
int power_test3d(const double* a, double wa, const double* b, double wb, const double* c,
                 double wc, const double* d, double wd, const double* e, double we) noexcept;

// Sign of |p - a|^2 - |p - b|^2: -1 when a is closer to p than b, 0 when equidistant.
int compare_distance2d(const double* p, const double* a, const double* b) noexcept;
int compare_distance3d(const double* p, const double* a, const double* b) noexcept;
// Sign of |a - b|^2 - |c - d|^2: which of two segments is longer.
int compare_lengths2d(const double* a, const double* b, const double* c, const double* d) noexcept;
int compare_lengths3d(const double* a, const double* b, const double* c, const double* d) noexcept;
// Sign of (a - c) . (b - c): +1 when the angle at c is acute, 0 right, -1 obtuse, that is
// when c is outside, on, or inside the circle (sphere) with diameter ab.
int dot_sign2d(const double* a, const double* b, const double* c) noexcept;
int dot_sign3d(const double* a, const double* b, const double* c) noexcept;
// Sign of (b - a) . (d - c).
int dot_sign2d(const double* a, const double* b, const double* c, const double* d) noexcept;

// For the largest empty circle (voronoi2.hpp), exact although they speak of constructions:
// the sign of orient2d(p, q, circumcentre of a, b, c) for a counter-clockwise triangle
// a, b, c; and, on the line from p to q, which of the bisectors of (s, u) and (s, w) it
// crosses first: the sign of t_u - t_w, where p + t_x (q - p) is equidistant from s and x,
// for u and w with (q - p) . (x - s) > 0.
int orient2d_circumcentre(const double* p, const double* q, const double* a, const double* b,
                          const double* c) noexcept;
int compare_bisector_crossings(const double* p, const double* q, const double* s, const double* u,
                               const double* w) noexcept;
// For the largest empty sphere: the sign of orient3d(a, b, c, circumcentre of p, q, r, s);
// 0 also when p, q, r, s are coplanar (no circumcentre).
int orient3d_circumcentre(const double* a, const double* b, const double* c, const double* p, const double* q,
                          const double* r, const double* s) noexcept;
// The same for many planes and one tetrahedron, whose part of the expression is kept.
class CircumcentreSide3 {
public:
  CircumcentreSide3(const double* p, const double* q, const double* r, const double* s) noexcept;
  int operator()(const double* a, const double* b, const double* c) const noexcept;

private:
  const double *p_, *q_, *r_, *s_;
  int d_sign_;
  double d_, d_magnitude_, n_[3], n_magnitude_[3];
};

// Perturbed forms: never zero unless all points are collinear (2D) or coplanar (3D).
// ia, ib, ... are the points' priorities, normally their vertex ids.
inline int incircle_sos(const double* a, const double* b, const double* c, const double* d,
                        std::uint32_t ia, std::uint32_t ib, std::uint32_t ic,
                        std::uint32_t id) noexcept {
  const int s = incircle(a, b, c, d);
  return s != 0 ? s : detail::incircle_perturbed(a, b, c, d, ia, ib, ic, id);
}

inline int insphere_sos(const double* a, const double* b, const double* c, const double* d,
                        const double* e, std::uint32_t ia, std::uint32_t ib, std::uint32_t ic,
                        std::uint32_t id, std::uint32_t ie) noexcept {
  const int s = insphere(a, b, c, d, e);
  return s != 0 ? s : detail::insphere_perturbed(a, b, c, d, e, ia, ib, ic, id, ie);
}

// Lexicographic priorities.
inline int incircle_sos(const double* a, const double* b, const double* c,
                        const double* d) noexcept {
  const int s = incircle(a, b, c, d);
  return s != 0 ? s : detail::incircle_perturbed(a, b, c, d);
}

inline int insphere_sos(const double* a, const double* b, const double* c, const double* d,
                        const double* e) noexcept {
  const int s = insphere(a, b, c, d, e);
  return s != 0 ? s : detail::insphere_perturbed(a, b, c, d, e);
}

int power_test2d_sos(const double* a, double wa, const double* b, double wb, const double* c,
                     double wc, const double* d, double wd) noexcept;
int power_test3d_sos(const double* a, double wa, const double* b, double wb, const double* c,
                     double wc, const double* d, double wd, const double* e, double we) noexcept;

int power_test2d_sos(const double* a, double wa, const double* b, double wb, const double* c,
                     double wc, const double* d, double wd, std::uint32_t ia, std::uint32_t ib,
                     std::uint32_t ic, std::uint32_t id) noexcept;
int power_test3d_sos(const double* a, double wa, const double* b, double wb, const double* c,
                     double wc, const double* d, double wd, const double* e, double we,
                     std::uint32_t ia, std::uint32_t ib, std::uint32_t ic, std::uint32_t id,
                     std::uint32_t ie) noexcept;

// ---------------------------------------------------------------------------------------
// d dimensions, 1 <= d <= 6 (kMaxDimension). Each point is a pointer to d doubles; the
// dimension follows from the number of points. Calls outside that range throw
// std::invalid_argument (a programming error, not an input error).

inline constexpr int kMaxDimension = 6;

// d + 1 points: sign of det[p_i 1].
int orient_d(std::span<const double* const> points);
// d + 2 points: sign of det[p_i |p_i|^2 1].
int insphere_d(std::span<const double* const> points);
// d + 2 points and their weights: sign of det[p_i |p_i|^2-w_i 1].
int power_test_d(std::span<const double* const> points, std::span<const double> weights);
// Perturbed forms, with one priority per point.
int insphere_d_sos(std::span<const double* const> points, std::span<const std::uint32_t> ids);
int power_test_d_sos(std::span<const double* const> points, std::span<const double> weights,
                     std::span<const std::uint32_t> ids);

}  // namespace tessera
