// The filters of the exact predicates, inline: what the library's own code calls (its hot
// loops inline them). Consumers of the installed library call the same code out of line
// (tessera/predicates.hpp declares it; kernel/exported_predicates.cpp defines it), so that
// the filters are always compiled with the library's flags: no fused multiply-add (their
// error bounds assume every operation rounded once: -ffp-contract=off, or ISO C++'s default)
// and one instruction set.
//
// The in-sphere filter has an AVX2 form (a, b, c, d on four lanes, a tighter bound). A build
// for AVX2 inlines it; a portable build compiles it for AVX2 alone (a target attribute) and
// calls it where the processor has AVX2 (kAvx2, asked once). TESSERA_SCALAR_PREDICATES keeps
// the scalar filters (for comparisons).
//
// The definitions live in the inline namespace tessera::filters: tessera::orient2d names
// them in the library, and the out-of-line functions of predicates.hpp are other symbols, so
// no program sees two definitions of one function.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

#if (defined(__x86_64__) || defined(__i386__)) && defined(__GNUC__) && !defined(TESSERA_SCALAR_PREDICATES)
#define TESSERA_PREDICATES_AVX2 1
#include <immintrin.h>
#if defined(__AVX2__)
#define TESSERA_AVX2
#else
#define TESSERA_AVX2 __attribute__((target("avx2")))
#endif
#else
#define TESSERA_PREDICATES_AVX2 0
#endif

#include "tessera/predicates.hpp"

namespace tessera {
inline namespace filters {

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
  const double bound = detail::kInsphereSemiStaticBound * permanent + detail::kUnderflowGuard;
  // Unlike a permanent, the semi-static bound can stay finite while a product of the
  // determinant overflows: an infinite det is never trusted.
  if (std::abs(det) > bound && std::abs(det) <= 0x1.fffffffffffffp1023) [[likely]]
    return detail::sign_of(det);
  return detail::insphere_exact(a, b, c, d, e);
}

#if TESSERA_PREDICATES_AVX2
// Whether this processor runs the AVX2 filter: always in a build for AVX2 (-march=native on
// such a machine), else asked once, at start-up (before that, and for code that runs
// before it, false: the scalar filter, which gives the same signs).
#if defined(__AVX2__)
inline constexpr bool kAvx2 = true;
#else
inline const bool kAvx2 = [] {
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2") != 0;
}();
#endif

// The AVX2 filter's bound over mx my mz times the sum of the four lifts (derivation below).
inline constexpr double kInsphereLiftSumBound = 6.0 * detail::kInsphereBound * (1.0 + 0x1p-40);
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
// bound is at least (1 - u)^16 detail::kInsphereBound (1 + 2^-40) 6 Mx My Mz sum_i Lift_i: 14
// roundings down (mx my mz: 3; lifts: squares 1 + 2, sums 2 + 2; the three products; the
// constant) and 2 in the constant itself; and (16 + 224u) u (1 + 2^-40) (1 - u)^16 >
// 16u + 121u^2. The products of each degree are those of the scalar filter, so
// detail::kUnderflowGuard covers underflow as it does there; an overflow makes det infinite or NaN,
// or the bound infinite: neither is trusted.
TESSERA_AVX2 inline FilterTerms insphere_avx2_terms(const double* a, const double* b, const double* c,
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
  // Lane i from lane i + 1, i + 2, i - 1 (mod 4). (Macros: a lambda would not carry the
  // target attribute.)
#define TESSERA_NEXT(v) _mm256_permute4x64_pd(v, 0x39)
#define TESSERA_OPPOSITE(v) _mm256_permute4x64_pd(v, 0x4e)
#define TESSERA_PREVIOUS(v) _mm256_permute4x64_pd(v, 0x93)
  // ab bc cd da; bc cd da ab (recomputed rather than rotated: shorter latency); ac bd -ac -bd.
  const __m256d xn = TESSERA_NEXT(x), yn = TESSERA_NEXT(y), xo = TESSERA_OPPOSITE(x), yo = TESSERA_OPPOSITE(y);
  const __m256d minor_next = _mm256_sub_pd(_mm256_mul_pd(x, yn), _mm256_mul_pd(xn, y));
  const __m256d minor_next2 = _mm256_sub_pd(_mm256_mul_pd(xn, yo), _mm256_mul_pd(xo, yn));
  const __m256d minor_opposite = _mm256_sub_pd(_mm256_mul_pd(x, yo), _mm256_mul_pd(xo, y));
  // abc bcd cda dab.
  const __m256d minor3 = _mm256_add_pd(
      _mm256_sub_pd(_mm256_mul_pd(z, minor_next2), _mm256_mul_pd(TESSERA_NEXT(z), minor_opposite)),
      _mm256_mul_pd(TESSERA_OPPOSITE(z), minor_next));
  const __m256d lift = _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(x, x), _mm256_mul_pd(y, y)), _mm256_mul_pd(z, z));
  // dlift abc, alift bcd, blift cda, clift dab; det = (t0 + t2) - (t1 + t3).
  const __m256d t = _mm256_mul_pd(TESSERA_PREVIOUS(lift), minor3);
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
  return {det, kInsphereLiftSumBound * magnitude + detail::kUnderflowGuard};
#undef TESSERA_NEXT
#undef TESSERA_OPPOSITE
#undef TESSERA_PREVIOUS
}

// The exact sign, or kUncertain.
TESSERA_AVX2 inline int insphere_avx2_filter(const double* a, const double* b, const double* c, const double* d,
                                const double* e) noexcept {
  const auto [det, bound] = insphere_avx2_terms(a, b, c, d, e);
  // |det| > bound > 0.
  if (std::abs(det) > bound && std::abs(det) <= 0x1.fffffffffffffp1023) [[likely]]
    return det > 0 ? 1 : -1;
  return kUncertain;
}

TESSERA_AVX2 inline int insphere_avx2(const double* a, const double* b, const double* c, const double* d,
                         const double* e) noexcept {
  const int s = insphere_avx2_filter(a, b, c, d, e);
  if (s != kUncertain) [[likely]] return s;
  return detail::insphere_exact(a, b, c, d, e);
}
#endif

// The in-sphere determinant in plain floating point, as the filter evaluates it. Exact when
// the coordinate differences are integers below 2^9 in magnitude (integer grids of up to
// 512 points a side): every partial result is then an integer below 72 * 511^5 < 2^52, in
// any order of evaluation (see detail::insphere_exact), so its sign, zero included, is the
// predicate's.
inline double insphere_determinant(const double* a, const double* b, const double* c, const double* d,
                                   const double* e) noexcept {
#if TESSERA_PREDICATES_AVX2
  if (kAvx2) return insphere_avx2_terms(a, b, c, d, e).det;
#endif
  return insphere_determinant_scalar(a, b, c, d, e);
}

inline int insphere(const double* a, const double* b, const double* c, const double* d,
                    const double* e) noexcept {
#if TESSERA_PREDICATES_AVX2
  if (kAvx2) return insphere_avx2(a, b, c, d, e);
#endif
  return insphere_scalar(a, b, c, d, e);
}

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

}  // namespace filters
}  // namespace tessera
