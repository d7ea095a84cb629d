// Exact fallbacks of the 2D and 3D predicates, their symbolic perturbations, and the 2D/3D
// power tests. All go through the determinant engine of determinant.hpp; the lifted ones try
// the adaptive stages of adaptive.hpp first.
#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>

#include "adaptive.hpp"
#include "determinant.hpp"
#include "tessera/predicates.hpp"

namespace tessera {
namespace detail {
namespace {

// Whether every coordinate difference of a predicate is exact (no round-off: always so
// on integer grids, and by Sterbenz's lemma for close points): then the determinant is a
// polynomial in the computed differences, and the stages below work on those alone.
template <std::size_t N>
bool exact_differences(const double* const* minuend, const double* subtrahend, int dim) noexcept {
  bool exact = true;
  for (std::size_t i = 0; i < N; ++i) {
    double sum, tail;
    two_sum(minuend[i / dim][i % dim], -subtrahend[i % dim], sum, tail);
    exact &= tail == 0.0;
  }
  return exact;
}

// The fixed-size fast path on exact differences: the determinant evaluated exactly on
// small stack arrays (Shewchuk's "stage B" with zero tails). Products of up to five
// differences stay clear of overflow and of underflow (every component a multiple of
// 2^(5 (-150 - 52)), above 2^-1074) when the nonzero differences lie in [2^-150, 2^150];
// otherwise the general path rescales first.
template <std::size_t N>
bool moderate(const std::array<double, N>& diff) noexcept {
  for (const double x : diff) {
    const double mag = std::abs(x);
    if (mag != 0.0 && (mag < 0x1p-150 || mag > 0x1p150)) return false;
  }
  return true;
}

// The binary exponent of a nonzero finite x (std::ilogb without the library call for
// normal numbers).
inline int exponent_of(double x) noexcept {
  const int biased = static_cast<int>((std::bit_cast<std::uint64_t>(x) >> 52) & 0x7ff);
  return biased != 0 ? biased - 1023 : std::ilogb(x);
}

// Integer grids (pixels, survey coordinates, lattices, and their images under a scaling by
// a power of two) make many predicates exactly zero, where the filter cannot decide. When
// the differences are exact and, multiplied by one power of two 2^s, all integers below
// 2^bits in magnitude, every product and sum of the plain floating-point evaluation of the
// determinant on the scaled differences is an integer below 2^53 for the `bits` each
// predicate states: that evaluation is exact, whatever the order of operations, and its
// sign is the determinant's (the determinant is homogeneous: scaling by 2^s changes no
// sign). On success `scaled` holds the differences times 2^s.
//
// 2^s is chosen to bring the largest difference into [2^(bits-1), 2^bits); a scaled
// value is then an integer iff it equals its truncation, which the conversion to a 64-bit
// integer computes (|value| < 2^bits <= 2^25: no overflow). The product x 2^s is exact
// unless it is subnormal or zero; neither is a nonzero integer, so both fail the test.
template <std::size_t N>
bool scaled_small_integers(const std::array<double, N>& diff, int bits,
                           std::array<double, N>& scaled) noexcept {
  double largest = 0.0;
  for (const double x : diff) largest = std::max(largest, std::abs(x));
  if (largest == 0.0) {
    scaled = diff;
    return true;
  }
  const int s = bits - 1 - exponent_of(largest);
  if (s < -1000 || s > 1000) return false;  // 2^s a normal double
  const double factor = std::bit_cast<double>(static_cast<std::uint64_t>(1023 + s) << 52);
  bool integral = true;
  for (std::size_t i = 0; i < N; ++i) {
    const double x = diff[i] * factor;
    integral &= static_cast<double>(static_cast<std::int64_t>(x)) == x && (x == 0.0) == (diff[i] == 0.0);
    scaled[i] = x;
  }
  return integral;
}

inline int last_sign(const double* e, int n) noexcept { return n == 0 ? 0 : (e[n - 1] > 0 ? 1 : -1); }

// x*y - z*w exactly: at most 4 components.
inline int cross(double x, double y, double z, double w, double* h) noexcept {
  double p[2], q[2];
  two_product(x, y, p[1], p[0]);
  two_product(z, w, q[1], q[0]);
  q[0] = -q[0];
  q[1] = -q[1];
  int pn = 0, qn = 0;
  double pp[2], qq[2];
  for (double v : p)
    if (v != 0.0) pp[pn++] = v;
  for (double v : q)
    if (v != 0.0) qq[qn++] = v;
  return expansion_sum(pp, pn, qq, qn, h);
}

// e * (x^2 + y^2 [+ z^2]) exactly, for e of at most 24 components.
inline int times_lift(const double* e, int n, const double* coords, int dim, double* h) noexcept {
  double t8[48], t16[192], acc[3][96];
  int len[3] = {0, 0, 0};
  for (int k = 0; k < dim; ++k) {
    const int a = scale_expansion(e, n, coords[k], t8);
    len[k] = scale_expansion(t8, a, coords[k], acc[k]);
  }
  const int l01 = expansion_sum(acc[0], len[0], acc[1], len[1], t16);
  if (dim == 2) {
    std::copy(t16, t16 + l01, h);
    return l01;
  }
  return expansion_sum(t16, l01, acc[2], len[2], h);
}

}  // namespace

int orient2d_exact(const double* a, const double* b, const double* c) noexcept {
  const std::array<double, 4> d = {a[0] - c[0], a[1] - c[1], b[0] - c[0], b[1] - c[1]};
  const double* minuend[] = {a, b};
  if (exact_differences<4>(minuend, c, 2)) {
    // |terms| <= 2^50: exact.
    std::array<double, 4> z;
    if (scaled_small_integers(d, 25, z)) return sign_of(z[0] * z[3] - z[1] * z[2]);
    if (moderate(d)) {
      double h[4];
      const int n = cross(d[0], d[3], d[1], d[2], h);
      return last_sign(h, n);
    }
  }
  const double* p[] = {a, b, c};
  return exact_sign<2, false, false>(p, nullptr);
}

int orient3d_exact(const double* a, const double* b, const double* c, const double* d) noexcept {
  const std::array<double, 9> q = {a[0] - d[0], a[1] - d[1], a[2] - d[2], b[0] - d[0], b[1] - d[1],
                                   b[2] - d[2], c[0] - d[0], c[1] - d[1], c[2] - d[2]};
  const double* minuend[] = {a, b, c};
  if (exact_differences<9>(minuend, d, 3)) {
    // Differences below 2^16: 2x2 minors below 2^33, three products below 2^49 each: exact.
    std::array<double, 9> z;
    if (scaled_small_integers(q, 16, z))
      return sign_of(z[2] * (z[3] * z[7] - z[6] * z[4]) + z[5] * (z[6] * z[1] - z[0] * z[7]) +
                     z[8] * (z[0] * z[4] - z[3] * z[1]));
    if (moderate(q)) {
      // adz (bdx cdy - cdx bdy) + bdz (cdx ady - adx cdy) + cdz (adx bdy - bdx ady)
      double bc[4], ca[4], ab[4], t1[8], t2[8], t3[8], t12[16], det[24];
      const int nbc = cross(q[3], q[7], q[6], q[4], bc);
      const int nca = cross(q[6], q[1], q[0], q[7], ca);
      const int nab = cross(q[0], q[4], q[3], q[1], ab);
      const int n1 = scale_expansion(bc, nbc, q[2], t1);
      const int n2 = scale_expansion(ca, nca, q[5], t2);
      const int n3 = scale_expansion(ab, nab, q[8], t3);
      const int n12 = expansion_sum(t1, n1, t2, n2, t12);
      return last_sign(det, expansion_sum(t12, n12, t3, n3, det));
    }
  }
  const double* p[] = {a, b, c, d};
  return exact_sign<3, false, false>(p, nullptr);
}

int incircle_exact(const double* a, const double* b, const double* c, const double* d) noexcept {
  const std::array<double, 6> q = {a[0] - d[0], a[1] - d[1], b[0] - d[0],
                                   b[1] - d[1], c[0] - d[0], c[1] - d[1]};
  const double* minuend[] = {a, b, c};
  const bool exact = exact_differences<6>(minuend, d, 2);
  std::array<double, 6> z;
  if (exact && scaled_small_integers(q, 12, z)) {
    // Differences below 2^12: lifts and 2x2 minors below 2^25 each, three products below
    // 2^50 each: exact.
    const double alift = z[0] * z[0] + z[1] * z[1], blift = z[2] * z[2] + z[3] * z[3];
    const double clift = z[4] * z[4] + z[5] * z[5];
    return sign_of(alift * (z[2] * z[5] - z[4] * z[3]) + blift * (z[4] * z[1] - z[0] * z[5]) +
                   clift * (z[0] * z[3] - z[2] * z[1]));
  }
  const double* p[] = {a, b, c, d};
  if (const AdaptiveResult r = adaptive_lifted_sign<2, false>(p, nullptr); r.sign != 2) return r.sign;
  if (exact && moderate(q)) {
    // alift (bdx cdy - cdx bdy) + blift (cdx ady - adx cdy) + clift (adx bdy - bdx ady)
    double bc[4], ca[4], ab[4], ta[32], tb[32], tc[32], tab[64], det[96];
    const int nbc = cross(q[2], q[5], q[4], q[3], bc);
    const int nca = cross(q[4], q[1], q[0], q[5], ca);
    const int nab = cross(q[0], q[3], q[2], q[1], ab);
    const int na = times_lift(bc, nbc, &q[0], 2, ta);
    const int nb = times_lift(ca, nca, &q[2], 2, tb);
    const int nc = times_lift(ab, nab, &q[4], 2, tc);
    const int nab2 = expansion_sum(ta, na, tb, nb, tab);
    return last_sign(det, expansion_sum(tab, nab2, tc, nc, det));
  }
  return exact_sign<2, true, false>(p, nullptr);
}

int insphere_exact(const double* a, const double* b, const double* c, const double* d,
                   const double* e) noexcept {
  const std::array<double, 12> q = {a[0] - e[0], a[1] - e[1], a[2] - e[2], b[0] - e[0],
                                    b[1] - e[1], b[2] - e[2], c[0] - e[0], c[1] - e[1],
                                    c[2] - e[2], d[0] - e[0], d[1] - e[1], d[2] - e[2]};
  const double* minuend[] = {a, b, c, d};
  const bool exact = exact_differences<12>(minuend, e, 3);
  std::array<double, 12> z;
  if (exact && scaled_small_integers(q, 9, z)) {
    // Differences of at most M = 2^9 - 1: products of two below M^2, 2x2 minors below
    // 2 M^2, 3x3 minors below 6 M^3, lifts below 3 M^2, and the four terms of the sum below
    // 18 M^5 each: |every partial result| <= 72 M^5 < 2^51.2, all integers: exact.
    const double *pa = &z[0], *pb = &z[3], *pc = &z[6], *pd = &z[9];
    const double ab = pa[0] * pb[1] - pb[0] * pa[1], bc = pb[0] * pc[1] - pc[0] * pb[1];
    const double cd = pc[0] * pd[1] - pd[0] * pc[1], da = pd[0] * pa[1] - pa[0] * pd[1];
    const double ac = pa[0] * pc[1] - pc[0] * pa[1], bd = pb[0] * pd[1] - pd[0] * pb[1];
    const double abc = pa[2] * bc - pb[2] * ac + pc[2] * ab;
    const double bcd = pb[2] * cd - pc[2] * bd + pd[2] * bc;
    const double cda = pc[2] * da + pd[2] * ac + pa[2] * cd;
    const double dab = pd[2] * ab + pa[2] * bd + pb[2] * da;
    const double alift = pa[0] * pa[0] + pa[1] * pa[1] + pa[2] * pa[2];
    const double blift = pb[0] * pb[0] + pb[1] * pb[1] + pb[2] * pb[2];
    const double clift = pc[0] * pc[0] + pc[1] * pc[1] + pc[2] * pc[2];
    const double dlift = pd[0] * pd[0] + pd[1] * pd[1] + pd[2] * pd[2];
    return sign_of((dlift * abc - clift * dab) + (blift * cda - alift * bcd));
  }
  const double* p[] = {a, b, c, d, e};
  if (const AdaptiveResult r = adaptive_lifted_sign<3, false>(p, nullptr); r.sign != 2) return r.sign;
  if (exact && moderate(q)) {
    const double *pa = &q[0], *pb = &q[3], *pc = &q[6], *pd = &q[9];
    // 2x2 minors of the x, y columns, then the 3x3 minors with z (as in insphere's filter).
    double ab[4], bc[4], cd[4], da[4], ac[4], bd[4];
    const int nab = cross(pa[0], pb[1], pb[0], pa[1], ab);
    const int nbc = cross(pb[0], pc[1], pc[0], pb[1], bc);
    const int ncd = cross(pc[0], pd[1], pd[0], pc[1], cd);
    const int nda = cross(pd[0], pa[1], pa[0], pd[1], da);
    const int nac = cross(pa[0], pc[1], pc[0], pa[1], ac);
    const int nbd = cross(pb[0], pd[1], pd[0], pb[1], bd);
    // x1 * m1 + x2 * m2 + x3 * m3 (signs folded into the scale factors).
    auto minor3 = [](double x1, const double* m1, int n1, double x2, const double* m2, int n2,
                     double x3, const double* m3, int n3, double* h) {
      double t1[8], t2[8], t3[8], t12[16];
      const int l1 = scale_expansion(m1, n1, x1, t1);
      const int l2 = scale_expansion(m2, n2, x2, t2);
      const int l3 = scale_expansion(m3, n3, x3, t3);
      const int l12 = expansion_sum(t1, l1, t2, l2, t12);
      return expansion_sum(t12, l12, t3, l3, h);
    };
    double abc[24], bcd[24], cda[24], dab[24];
    const int nabc = minor3(pa[2], bc, nbc, -pb[2], ac, nac, pc[2], ab, nab, abc);
    const int nbcd = minor3(pb[2], cd, ncd, -pc[2], bd, nbd, pd[2], bc, nbc, bcd);
    const int ncda = minor3(pc[2], da, nda, pd[2], ac, nac, pa[2], cd, ncd, cda);
    const int ndab = minor3(pd[2], ab, nab, pa[2], bd, nbd, pb[2], da, nda, dab);
    // (dlift abc - clift dab) + (blift cda - alift bcd)
    double t[4][288], s1[576], s2[576], det[1152];
    const int l0 = times_lift(abc, nabc, pd, 3, t[0]);
    const int l1 = times_lift(dab, ndab, pc, 3, t[1]);
    const int l2 = times_lift(cda, ncda, pb, 3, t[2]);
    const int l3 = times_lift(bcd, nbcd, pa, 3, t[3]);
    for (int i = 0; i < l1; ++i) t[1][i] = -t[1][i];
    for (int i = 0; i < l3; ++i) t[3][i] = -t[3][i];
    const int m1 = expansion_sum(t[0], l0, t[1], l1, s1);
    const int m2 = expansion_sum(t[2], l2, t[3], l3, s2);
    return last_sign(det, expansion_sum(s1, m1, s2, m2, det));
  }
  return exact_sign<3, true, false>(p, nullptr);
}

int incircle_perturbed(const double* a, const double* b, const double* c, const double* d,
                       std::uint32_t ia, std::uint32_t ib, std::uint32_t ic,
                       std::uint32_t id) noexcept {
  const double* p[] = {a, b, c, d};
  const std::uint32_t ids[] = {ia, ib, ic, id};
  return perturbed_lift_sign<2>(p, ids);
}

int insphere_perturbed(const double* a, const double* b, const double* c, const double* d,
                       const double* e, std::uint32_t ia, std::uint32_t ib, std::uint32_t ic,
                       std::uint32_t id, std::uint32_t ie) noexcept {
  const double* p[] = {a, b, c, d, e};
  const std::uint32_t ids[] = {ia, ib, ic, id, ie};
  return perturbed_lift_sign<3>(p, ids);
}

int incircle_perturbed(const double* a, const double* b, const double* c,
                       const double* d) noexcept {
  const double* p[] = {a, b, c, d};
  return perturbed_lift_sign_lexicographic<2>(p);
}

int insphere_perturbed(const double* a, const double* b, const double* c, const double* d,
                       const double* e) noexcept {
  const double* p[] = {a, b, c, d, e};
  return perturbed_lift_sign_lexicographic<3>(p);
}

}  // namespace detail

namespace {

// The power test's floating-point filter: Shewchuk's in-sphere evaluation with the lifted
// coordinate |x - e|^2 - (w - we), and the same evaluation on absolute values as the bound
// of its rounding error (the circuit's depth is 9: 2 L u as in determinant.hpp, rounded up).
// Returns the sign, or 2 when the bound does not certify it.
int power_test3d_filter(const double* a, double wa, const double* b, double wb, const double* c, double wc,
                        const double* d, double wd, const double* e, double we) noexcept {
  const double aex = a[0] - e[0], aey = a[1] - e[1], aez = a[2] - e[2];
  const double bex = b[0] - e[0], bey = b[1] - e[1], bez = b[2] - e[2];
  const double cex = c[0] - e[0], cey = c[1] - e[1], cez = c[2] - e[2];
  const double dex = d[0] - e[0], dey = d[1] - e[1], dez = d[2] - e[2];
  const double aexbey = aex * bey, bexaey = bex * aey, bexcey = bex * cey, cexbey = cex * bey;
  const double cexdey = cex * dey, dexcey = dex * cey, dexaey = dex * aey, aexdey = aex * dey;
  const double aexcey = aex * cey, cexaey = cex * aey, bexdey = bex * dey, dexbey = dex * bey;
  const double ab = aexbey - bexaey, bc = bexcey - cexbey, cd = cexdey - dexcey;
  const double da = dexaey - aexdey, ac = aexcey - cexaey, bd = bexdey - dexbey;
  const double abc = aez * bc - bez * ac + cez * ab;
  const double bcd = bez * cd - cez * bd + dez * bc;
  const double cda = cez * da + dez * ac + aez * cd;
  const double dab = dez * ab + aez * bd + bez * da;
  const double asq = aex * aex + aey * aey + aez * aez, bsq = bex * bex + bey * bey + bez * bez;
  const double csq = cex * cex + cey * cey + cez * cez, dsq = dex * dex + dey * dey + dez * dez;
  const double aw = wa - we, bw = wb - we, cw = wc - we, dw = wd - we;
  const double det = ((dsq - dw) * abc - (csq - cw) * dab) + ((bsq - bw) * cda - (asq - aw) * bcd);
  // The same circuit on absolute values.
  const double ab_ = std::abs(aexbey) + std::abs(bexaey), bc_ = std::abs(bexcey) + std::abs(cexbey);
  const double cd_ = std::abs(cexdey) + std::abs(dexcey), da_ = std::abs(dexaey) + std::abs(aexdey);
  const double ac_ = std::abs(aexcey) + std::abs(cexaey), bd_ = std::abs(bexdey) + std::abs(dexbey);
  const double abc_ = std::abs(aez) * bc_ + std::abs(bez) * ac_ + std::abs(cez) * ab_;
  const double bcd_ = std::abs(bez) * cd_ + std::abs(cez) * bd_ + std::abs(dez) * bc_;
  const double cda_ = std::abs(cez) * da_ + std::abs(dez) * ac_ + std::abs(aez) * cd_;
  const double dab_ = std::abs(dez) * ab_ + std::abs(aez) * bd_ + std::abs(bez) * da_;
  const double permanent = (dsq + std::abs(dw)) * abc_ + (csq + std::abs(cw)) * dab_ + (bsq + std::abs(bw)) * cda_ +
                           (asq + std::abs(aw)) * bcd_;
  const double bound = 20.0 * detail::kUnitRoundoff * permanent + detail::kUnderflowGuard;
  // (An infinite or NaN det, or permanent, is never trusted.)
  if (std::abs(det) > bound && permanent <= 0x1.fffffffffffffp1023) return detail::sign_of(det);
  return 2;
}

// The same in the plane (in-circle with lifted |x - d|^2 - (w - wd); depth 7, rounded up).
int power_test2d_filter(const double* a, double wa, const double* b, double wb, const double* c, double wc,
                        const double* d, double wd) noexcept {
  const double adx = a[0] - d[0], ady = a[1] - d[1], bdx = b[0] - d[0], bdy = b[1] - d[1];
  const double cdx = c[0] - d[0], cdy = c[1] - d[1];
  const double bdxcdy = bdx * cdy, cdxbdy = cdx * bdy, cdxady = cdx * ady, adxcdy = adx * cdy;
  const double adxbdy = adx * bdy, bdxady = bdx * ady;
  const double alift = adx * adx + ady * ady - (wa - wd), blift = bdx * bdx + bdy * bdy - (wb - wd);
  const double clift = cdx * cdx + cdy * cdy - (wc - wd);
  const double det = alift * (bdxcdy - cdxbdy) + blift * (cdxady - adxcdy) + clift * (adxbdy - bdxady);
  const double permanent = (adx * adx + ady * ady + std::abs(wa - wd)) * (std::abs(bdxcdy) + std::abs(cdxbdy)) +
                           (bdx * bdx + bdy * bdy + std::abs(wb - wd)) * (std::abs(cdxady) + std::abs(adxcdy)) +
                           (cdx * cdx + cdy * cdy + std::abs(wc - wd)) * (std::abs(adxbdy) + std::abs(bdxady));
  const double bound = 16.0 * detail::kUnitRoundoff * permanent + detail::kUnderflowGuard;
  if (std::abs(det) > bound && permanent <= 0x1.fffffffffffffp1023) return detail::sign_of(det);
  return 2;
}

}  // namespace

int power_test2d(const double* a, double wa, const double* b, double wb, const double* c,
                 double wc, const double* d, double wd) noexcept {
  if (const int s = power_test2d_filter(a, wa, b, wb, c, wc, d, wd); s != 2) return s;
  const double* p[] = {a, b, c, d};
  const double w[] = {wa, wb, wc, wd};
  if (const detail::AdaptiveResult r = detail::adaptive_lifted_sign<2, true>(p, w); r.sign != 2) return r.sign;
  return detail::exact_sign<2, true, true>(p, w);
}

int power_test3d(const double* a, double wa, const double* b, double wb, const double* c,
                 double wc, const double* d, double wd, const double* e, double we) noexcept {
  if (const int s = power_test3d_filter(a, wa, b, wb, c, wc, d, wd, e, we); s != 2) return s;
  const double* p[] = {a, b, c, d, e};
  const double w[] = {wa, wb, wc, wd, we};
  if (const detail::AdaptiveResult r = detail::adaptive_lifted_sign<3, true>(p, w); r.sign != 2) return r.sign;
  return detail::exact_sign<3, true, true>(p, w);
}

int power_test2d_sos(const double* a, double wa, const double* b, double wb, const double* c,
                     double wc, const double* d, double wd, std::uint32_t ia, std::uint32_t ib,
                     std::uint32_t ic, std::uint32_t id) noexcept {
  const int s = power_test2d(a, wa, b, wb, c, wc, d, wd);
  return s != 0 ? s : detail::incircle_perturbed(a, b, c, d, ia, ib, ic, id);
}

int power_test3d_sos(const double* a, double wa, const double* b, double wb, const double* c,
                     double wc, const double* d, double wd, const double* e, double we,
                     std::uint32_t ia, std::uint32_t ib, std::uint32_t ic, std::uint32_t id,
                     std::uint32_t ie) noexcept {
  const int s = power_test3d(a, wa, b, wb, c, wc, d, wd, e, we);
  return s != 0 ? s : detail::insphere_perturbed(a, b, c, d, e, ia, ib, ic, id, ie);
}

}  // namespace tessera

namespace tessera {

int power_test2d_sos(const double* a, double wa, const double* b, double wb, const double* c,
                     double wc, const double* d, double wd) noexcept {
  const int s = power_test2d(a, wa, b, wb, c, wc, d, wd);
  return s != 0 ? s : detail::incircle_perturbed(a, b, c, d);
}

int power_test3d_sos(const double* a, double wa, const double* b, double wb, const double* c,
                     double wc, const double* d, double wd, const double* e, double we) noexcept {
  const int s = power_test3d(a, wa, b, wb, c, wc, d, wd, e, we);
  return s != 0 ? s : detail::insphere_perturbed(a, b, c, d, e);
}

}  // namespace tessera

namespace tessera {
namespace {

// |a - b|^2 - |c - d|^2 in D <= 3 dimensions: a filter (rounding depth at most 5:
// difference, square, two sums, difference; 2 L u as in determinant.hpp), then expansions
// after the exact rescaling.
template <int D>
int compare_lengths(const double* a, const double* b, const double* c, const double* d) noexcept {
  double ab = 0.0, cd = 0.0;
  for (int k = 0; k < D; ++k) {
    const double x = a[k] - b[k], y = c[k] - d[k];
    ab += x * x;
    cd += y * y;
  }
  const double diff = ab - cd;
  const double bound = 10.0 * detail::kUnitRoundoff * (ab + cd) + detail::kUnderflowGuard;
  if (std::abs(diff) > bound) return detail::sign_of(diff);
  const double* pts[] = {a, b, c, d};
  const int shift = detail::scaling_exponent(pts, 4, D, nullptr, 2);
  detail::Expansion sum;
  for (int k = 0; k < D; ++k) {
    const detail::Expansion x = detail::Expansion::difference(std::ldexp(a[k], shift), std::ldexp(b[k], shift));
    const detail::Expansion y = detail::Expansion::difference(std::ldexp(c[k], shift), std::ldexp(d[k], shift));
    sum = sum + x * x - y * y;
  }
  return sum.sign();
}

// (|p - a|^2 - wa) - (|p - b|^2 - wb), filtered as compare_lengths; the weights scale as
// squared coordinates.
template <int D>
int compare_power(const double* p, const double* a, double wa, const double* b, double wb) noexcept {
  double pa = 0.0, pb = 0.0;
  for (int k = 0; k < D; ++k) {
    const double x = p[k] - a[k], y = p[k] - b[k];
    pa += x * x;
    pb += y * y;
  }
  const double diff = (pa - wa) - (pb - wb);
  const double bound = 12.0 * detail::kUnitRoundoff * (pa + pb + std::abs(wa) + std::abs(wb)) + detail::kUnderflowGuard;
  if (std::abs(diff) > bound) return detail::sign_of(diff);
  const double* pts[] = {p, a, b};
  const double w[] = {0.0, wa, wb};
  const int shift = detail::scaling_exponent(pts, 3, D, w, 2);
  detail::Expansion sum = detail::Expansion::difference(std::ldexp(wb, 2 * shift), std::ldexp(wa, 2 * shift));
  for (int k = 0; k < D; ++k) {
    const double pk = std::ldexp(p[k], shift);
    const detail::Expansion x = detail::Expansion::difference(pk, std::ldexp(a[k], shift));
    const detail::Expansion y = detail::Expansion::difference(pk, std::ldexp(b[k], shift));
    sum = sum + x * x - y * y;
  }
  return sum.sign();
}

// (a - c) . (b - c) in D <= 3 dimensions, filtered the same way (depth at most 4).
template <int D>
int dot_sign(const double* a, const double* b, const double* c) noexcept {
  double dot = 0.0, magnitude = 0.0;
  for (int k = 0; k < D; ++k) {
    const double term = (a[k] - c[k]) * (b[k] - c[k]);
    dot += term;
    magnitude += std::abs(term);
  }
  const double bound = 10.0 * detail::kUnitRoundoff * magnitude + detail::kUnderflowGuard;
  if (std::abs(dot) > bound) return detail::sign_of(dot);
  const double* pts[] = {a, b, c};
  const int shift = detail::scaling_exponent(pts, 3, D, nullptr, 2);
  detail::Expansion sum;
  for (int k = 0; k < D; ++k) {
    const double ck = std::ldexp(c[k], shift);
    sum = sum + detail::Expansion::difference(std::ldexp(a[k], shift), ck) *
                    detail::Expansion::difference(std::ldexp(b[k], shift), ck);
  }
  return sum.sign();
}

// The circumcenter predicates of the largest empty circle, written over the coordinates
// relative to one point. A filter with a generous rounding bound (the expressions have
// rounding depth at most 7: 2 L u with L = 10), then expansions after the exact rescaling.
using detail::Expansion;

// Sign of orient2d(p, q, circumcenter(a, b, c)) times orient2d(a, b, c): with b, c, p, q
// relative to a and D = 2 (b x c), N = (c.y |b|^2 - b.y |c|^2, b.x |c|^2 - c.x |b|^2), the
// circumcenter is a + N / D and the sign is that of (q - p) x (N - D p).
template <class Number, class Scaled>
Number circumcenter_side(const double* p, const double* q, const double* a, const double* b, const double* c,
                         Scaled&& diff) {
  const Number bx = diff(b[0], a[0]), by = diff(b[1], a[1]), cx = diff(c[0], a[0]), cy = diff(c[1], a[1]);
  const Number px = diff(p[0], a[0]), py = diff(p[1], a[1]);
  const Number ux = diff(q[0], p[0]), uy = diff(q[1], p[1]);
  const Number b2 = bx * bx + by * by, c2 = cx * cx + cy * cy;
  const Number d = (bx * cy - by * cx) * 2.0;
  const Number nx = cy * b2 - by * c2, ny = bx * c2 - cx * b2;
  return ux * (ny - d * py) - uy * (nx - d * px);
}

}  // namespace

int orient2d_circumcenter(const double* p, const double* q, const double* a, const double* b,
                          const double* c) noexcept {
  // Magnitudes for the filter: the same expression over absolute values.
  const auto plain = [](double x, double y) { return x - y; };
  const double value = circumcenter_side<double>(p, q, a, b, c, plain);
  const auto absolute = [](double x, double y) { return std::abs(x - y); };
  const double bx = absolute(b[0], a[0]), by = absolute(b[1], a[1]), cx = absolute(c[0], a[0]), cy = absolute(c[1], a[1]);
  const double px = absolute(p[0], a[0]), py = absolute(p[1], a[1]), ux = absolute(q[0], p[0]), uy = absolute(q[1], p[1]);
  const double b2 = bx * bx + by * by, c2 = cx * cx + cy * cy, d = 2 * (bx * cy + by * cx);
  const double magnitude = ux * (bx * c2 + cx * b2 + d * py) + uy * (cy * b2 + by * c2 + d * px);
  const double bound = 20.0 * detail::kUnitRoundoff * magnitude + detail::kUnderflowGuard;
  if (std::abs(value) > bound) return detail::sign_of(value);
  const double* pts[] = {p, q, a, b, c};
  const int shift = detail::scaling_exponent(pts, 5, 2, nullptr, 4);
  const auto exact = [shift](double x, double y) { return Expansion::difference(std::ldexp(x, shift), std::ldexp(y, shift)); };
  return circumcenter_side<Expansion>(p, q, a, b, c, exact).sign();
}

int compare_bisector_crossings(const double* p, const double* q, const double* s, const double* u,
                               const double* w) noexcept {
  // t_x = N_x / (2 D_x), N_x = |x - p|^2 - |s - p|^2, D_x = (q - p) . (x - s), D_u, D_w > 0:
  // sign(t_u - t_w) = sign(N_u D_w - N_w D_u).
  auto expression = [&](auto&& diff) {
    const auto sx = diff(s[0], p[0]), sy = diff(s[1], p[1]);
    const auto qx = diff(q[0], p[0]), qy = diff(q[1], p[1]);
    const auto ux = diff(u[0], p[0]), uy = diff(u[1], p[1]), wx = diff(w[0], p[0]), wy = diff(w[1], p[1]);
    const auto s2 = sx * sx + sy * sy;
    const auto nu = ux * ux + uy * uy - s2, nw = wx * wx + wy * wy - s2;
    const auto du = qx * (ux - sx) + qy * (uy - sy), dw = qx * (wx - sx) + qy * (wy - sy);
    return nu * dw - nw * du;
  };
  const double value = expression([](double x, double y) { return x - y; });
  const double magnitude = [&] {
    const auto a = [](double x, double y) { return std::abs(x - y); };
    const double sx = a(s[0], p[0]), sy = a(s[1], p[1]), qx = a(q[0], p[0]), qy = a(q[1], p[1]);
    const double ux = a(u[0], p[0]), uy = a(u[1], p[1]), wx = a(w[0], p[0]), wy = a(w[1], p[1]);
    const double s2 = sx * sx + sy * sy;
    const double nu = ux * ux + uy * uy + s2, nw = wx * wx + wy * wy + s2;
    const double du = qx * (ux + sx) + qy * (uy + sy), dw = qx * (wx + sx) + qy * (wy + sy);
    return nu * dw + nw * du;
  }();
  const double bound = 20.0 * detail::kUnitRoundoff * magnitude + detail::kUnderflowGuard;
  if (std::abs(value) > bound) return detail::sign_of(value);
  const double* pts[] = {p, q, s, u, w};
  const int shift = detail::scaling_exponent(pts, 5, 2, nullptr, 4);  // N D: degree 4
  return expression([shift](double x, double y) { return Expansion::difference(std::ldexp(x, shift), std::ldexp(y, shift)); })
      .sign();
}

int crust_edge_sign(const double* p, const double* q, const double* r, const double* s) noexcept {
  auto expression = [&](auto&& diff) {
    const auto qx = diff(q[0], p[0]), qy = diff(q[1], p[1]);
    const auto rx = diff(r[0], p[0]), ry = diff(r[1], p[1]), sx = diff(s[0], p[0]), sy = diff(s[1], p[1]);
    const auto dot_r = rx * (rx - qx) + ry * (ry - qy), dot_s = sx * (sx - qx) + sy * (sy - qy);
    const auto orient_r = qx * ry - qy * rx, orient_s = qx * sy - qy * sx;
    return dot_r * dot_s + orient_r * orient_s;
  };
  const double value = expression([](double x, double y) { return x - y; });
  const double magnitude = [&] {
    const auto a = [](double x, double y) { return std::abs(x - y); };
    const double qx = a(q[0], p[0]), qy = a(q[1], p[1]), rx = a(r[0], p[0]), ry = a(r[1], p[1]);
    const double sx = a(s[0], p[0]), sy = a(s[1], p[1]);
    const double dot_r = rx * (rx + qx) + ry * (ry + qy), dot_s = sx * (sx + qx) + sy * (sy + qy);
    return dot_r * dot_s + (qx * ry + qy * rx) * (qx * sy + qy * sx);
  }();
  const double bound = 32.0 * detail::kUnitRoundoff * magnitude + detail::kUnderflowGuard;
  if (std::abs(value) > bound) return detail::sign_of(value);
  const double* pts[] = {p, q, r, s};
  const int shift = detail::scaling_exponent(pts, 4, 2, nullptr, 4);
  return expression([shift](double x, double y) { return Expansion::difference(std::ldexp(x, shift), std::ldexp(y, shift)); })
      .sign();
}

namespace {

// 2 D (n . (a - p)) - n . N, where the circumcenter of p, q, r, s is p + N / (2 D) with
// D = (q - p) . ((r - p) x (s - p)) and n = (b - a) x (c - a): orient3d(a, b, c, center) is
// n . (a - center) = this / (2 D).
template <class Number, class Diff>
Number sphere_center_side(const double* a, const double* b, const double* c, const double* p, const double* q,
                          const double* r, const double* s, Diff&& diff) {
  const Number qx = diff(q[0], p[0]), qy = diff(q[1], p[1]), qz = diff(q[2], p[2]);
  const Number rx = diff(r[0], p[0]), ry = diff(r[1], p[1]), rz = diff(r[2], p[2]);
  const Number sx = diff(s[0], p[0]), sy = diff(s[1], p[1]), sz = diff(s[2], p[2]);
  const Number q2 = qx * qx + qy * qy + qz * qz, r2 = rx * rx + ry * ry + rz * rz, s2 = sx * sx + sy * sy + sz * sz;
  const Number rs_x = ry * sz - rz * sy, rs_y = rz * sx - rx * sz, rs_z = rx * sy - ry * sx;
  const Number sq_x = sy * qz - sz * qy, sq_y = sz * qx - sx * qz, sq_z = sx * qy - sy * qx;
  const Number qr_x = qy * rz - qz * ry, qr_y = qz * rx - qx * rz, qr_z = qx * ry - qy * rx;
  const Number d = qx * rs_x + qy * rs_y + qz * rs_z;
  const Number nx = q2 * rs_x + r2 * sq_x + s2 * qr_x, ny = q2 * rs_y + r2 * sq_y + s2 * qr_y,
               nz = q2 * rs_z + r2 * sq_z + s2 * qr_z;
  const Number ux = diff(b[0], a[0]), uy = diff(b[1], a[1]), uz = diff(b[2], a[2]);
  const Number vx = diff(c[0], a[0]), vy = diff(c[1], a[1]), vz = diff(c[2], a[2]);
  const Number mx = uy * vz - uz * vy, my = uz * vx - ux * vz, mz = ux * vy - uy * vx;
  const Number ax = diff(a[0], p[0]), ay = diff(a[1], p[1]), az = diff(a[2], p[2]);
  return d * (mx * ax + my * ay + mz * az) * 2.0 - (mx * nx + my * ny + mz * nz);
}

}  // namespace

CircumcenterSide3::CircumcenterSide3(const double* p, const double* q, const double* r, const double* s) noexcept
    : p_(p), q_(q), r_(r), s_(s), d_sign_(-orient3d(p, q, r, s)) {
  // The tetrahedron's part of sphere_center_side in double, and over magnitudes (every
  // subtraction an addition), which bounds its rounding together with the plane's part.
  const auto tetrahedron = [&](auto&& diff, auto&& minus) {
    const double qx = diff(q[0], p[0]), qy = diff(q[1], p[1]), qz = diff(q[2], p[2]);
    const double rx = diff(r[0], p[0]), ry = diff(r[1], p[1]), rz = diff(r[2], p[2]);
    const double sx = diff(s[0], p[0]), sy = diff(s[1], p[1]), sz = diff(s[2], p[2]);
    const double q2 = qx * qx + qy * qy + qz * qz, r2 = rx * rx + ry * ry + rz * rz, s2 = sx * sx + sy * sy + sz * sz;
    const double rs_x = minus(ry * sz, rz * sy), rs_y = minus(rz * sx, rx * sz), rs_z = minus(rx * sy, ry * sx);
    const double sq_x = minus(sy * qz, sz * qy), sq_y = minus(sz * qx, sx * qz), sq_z = minus(sx * qy, sy * qx);
    const double qr_x = minus(qy * rz, qz * ry), qr_y = minus(qz * rx, qx * rz), qr_z = minus(qx * ry, qy * rx);
    return std::array<double, 4>{qx * rs_x + qy * rs_y + qz * rs_z, q2 * rs_x + r2 * sq_x + s2 * qr_x,
                                 q2 * rs_y + r2 * sq_y + s2 * qr_y, q2 * rs_z + r2 * sq_z + s2 * qr_z};
  };
  const auto value = tetrahedron([](double x, double y) { return x - y; }, [](double x, double y) { return x - y; });
  const auto magnitude =
      tetrahedron([](double x, double y) { return std::abs(x - y); }, [](double x, double y) { return x + y; });
  d_ = value[0];
  d_magnitude_ = magnitude[0];
  for (int k = 0; k < 3; ++k) n_[k] = value[k + 1], n_magnitude_[k] = magnitude[k + 1];
}

int CircumcenterSide3::operator()(const double* a, const double* b, const double* c) const noexcept {
  if (d_sign_ == 0) return 0;
  const double* p = p_;
  const double ux = b[0] - a[0], uy = b[1] - a[1], uz = b[2] - a[2];
  const double vx = c[0] - a[0], vy = c[1] - a[1], vz = c[2] - a[2];
  const double mx = uy * vz - uz * vy, my = uz * vx - ux * vz, mz = ux * vy - uy * vx;
  const double ax = a[0] - p[0], ay = a[1] - p[1], az = a[2] - p[2];
  const double value = d_ * (mx * ax + my * ay + mz * az) * 2.0 - (mx * n_[0] + my * n_[1] + mz * n_[2]);
  const double aux = std::abs(ux), auy = std::abs(uy), auz = std::abs(uz);
  const double avx = std::abs(vx), avy = std::abs(vy), avz = std::abs(vz);
  const double amx = auy * avz + auz * avy, amy = auz * avx + aux * avz, amz = aux * avy + auy * avx;
  const double magnitude = d_magnitude_ * (amx * std::abs(ax) + amy * std::abs(ay) + amz * std::abs(az)) * 2.0 +
                           (amx * n_magnitude_[0] + amy * n_magnitude_[1] + amz * n_magnitude_[2]);
  const double bound = 64.0 * detail::kUnitRoundoff * magnitude + detail::kUnderflowGuard;
  if (std::abs(value) > bound) return detail::sign_of(value) * d_sign_;
  const double* pts[] = {a, b, c, p_, q_, r_, s_};
  const int shift = detail::scaling_exponent(pts, 7, 3, nullptr, 6);
  const auto exact = [shift](double x, double y) { return Expansion::difference(std::ldexp(x, shift), std::ldexp(y, shift)); };
  return sphere_center_side<Expansion>(a, b, c, p_, q_, r_, s_, exact).sign() * d_sign_;
}

int orient3d_circumcenter(const double* a, const double* b, const double* c, const double* p, const double* q,
                          const double* r, const double* s) noexcept {
  return CircumcenterSide3(p, q, r, s)(a, b, c);
}

int dot_sign2d(const double* a, const double* b, const double* c, const double* d) noexcept {
  // (b - a) . (d - c)
  const double value = (b[0] - a[0]) * (d[0] - c[0]) + (b[1] - a[1]) * (d[1] - c[1]);
  const double magnitude = std::abs((b[0] - a[0]) * (d[0] - c[0])) + std::abs((b[1] - a[1]) * (d[1] - c[1]));
  const double bound = 10.0 * detail::kUnitRoundoff * magnitude + detail::kUnderflowGuard;
  if (std::abs(value) > bound) return detail::sign_of(value);
  const double* pts[] = {a, b, c, d};
  const int shift = detail::scaling_exponent(pts, 4, 2, nullptr, 2);
  auto e = [shift](double x, double y) { return Expansion::difference(std::ldexp(x, shift), std::ldexp(y, shift)); };
  return (e(b[0], a[0]) * e(d[0], c[0]) + e(b[1], a[1]) * e(d[1], c[1])).sign();
}

int compare_distance2d(const double* p, const double* a, const double* b) noexcept {
  return compare_lengths<2>(p, a, p, b);
}

int compare_distance3d(const double* p, const double* a, const double* b) noexcept {
  return compare_lengths<3>(p, a, p, b);
}

int compare_power_distance2d(const double* p, const double* a, double wa, const double* b, double wb) noexcept {
  return compare_power<2>(p, a, wa, b, wb);
}

int compare_power_distance3d(const double* p, const double* a, double wa, const double* b, double wb) noexcept {
  return compare_power<3>(p, a, wa, b, wb);
}

int compare_lengths2d(const double* a, const double* b, const double* c, const double* d) noexcept {
  return compare_lengths<2>(a, b, c, d);
}

int compare_lengths3d(const double* a, const double* b, const double* c, const double* d) noexcept {
  return compare_lengths<3>(a, b, c, d);
}

int dot_sign2d(const double* a, const double* b, const double* c) noexcept { return dot_sign<2>(a, b, c); }

int dot_sign3d(const double* a, const double* b, const double* c) noexcept { return dot_sign<3>(a, b, c); }

}  // namespace tessera
