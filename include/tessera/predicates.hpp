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

#include <cstdint>
#include <span>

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
//
// Defined in the library, compiled with its flags (a caller's -march or -ffp-contract cannot
// change a sign); the library's own sources inline the same code (src/kernel/filters.hpp).

}  // namespace tessera

#if defined(TESSERA_INLINE_PREDICATES)
#include "kernel/filters.hpp"
#else
namespace tessera {
int orient2d(const double* a, const double* b, const double* c) noexcept;
int orient3d(const double* a, const double* b, const double* c, const double* d) noexcept;
// orient2d of a, b, c projected onto the coordinate plane normal to `axis` (0, 1, 2), its
// other two axes in cyclic order: (y, z), (z, x), (x, y). Then orient3d with a point below
// (along `axis`) has the same sign. Exact.
int orient2d_projected(const double* a, const double* b, const double* c, int axis) noexcept;
int incircle(const double* a, const double* b, const double* c, const double* d) noexcept;
// The in-sphere determinant in plain floating point, as the filter evaluates it. Exact when
// the coordinate differences are integers below 2^9 in magnitude (integer grids of up to
// 512 points a side): every partial result is then an integer below 72 * 511^5 < 2^52, in
// any order of evaluation (see insphere_exact), so its sign, zero included, is the
// predicate's.
double insphere_determinant(const double* a, const double* b, const double* c, const double* d,
                            const double* e) noexcept;
int insphere(const double* a, const double* b, const double* c, const double* d, const double* e) noexcept;

// Perturbed forms: never zero unless all points are collinear (2D) or coplanar (3D).
// ia, ib, ... are the points' priorities, normally their vertex ids.
int incircle_sos(const double* a, const double* b, const double* c, const double* d, std::uint32_t ia,
                 std::uint32_t ib, std::uint32_t ic, std::uint32_t id) noexcept;
int insphere_sos(const double* a, const double* b, const double* c, const double* d, const double* e,
                 std::uint32_t ia, std::uint32_t ib, std::uint32_t ic, std::uint32_t id, std::uint32_t ie) noexcept;
// Lexicographic priorities.
int incircle_sos(const double* a, const double* b, const double* c, const double* d) noexcept;
int insphere_sos(const double* a, const double* b, const double* c, const double* d, const double* e) noexcept;
}  // namespace tessera
#endif

namespace tessera {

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
// Sign of (|p - a|^2 - wa) - (|p - b|^2 - wb): which weighted point has the smaller power
// distance to p (-1: a), exactly.
int compare_power_distance2d(const double* p, const double* a, double wa, const double* b, double wb) noexcept;
int compare_power_distance3d(const double* p, const double* a, double wa, const double* b, double wb) noexcept;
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
// the sign of orient2d(p, q, circumcenter of a, b, c) for a counter-clockwise triangle
// a, b, c; and, on the line from p to q, which of the bisectors of (s, u) and (s, w) it
// crosses first: the sign of t_u - t_w, where p + t_x (q - p) is equidistant from s and x,
// for u and w with (q - p) . (x - s) > 0.
int orient2d_circumcenter(const double* p, const double* q, const double* a, const double* b,
                          const double* c) noexcept;
int compare_bisector_crossings(const double* p, const double* q, const double* s, const double* u,
                               const double* w) noexcept;
// For the crust of a curve sample (reconstruct.hpp): for an edge pq of a Delaunay
// triangulation with triangles pqr on its left and qps on its right, the sign of
// ((r - p).(r - q)) ((s - p).(s - q)) + orient2d(p, q, r) orient2d(p, q, s), that is of
// cot(angle at r) cot(angle at s) - 1 times a positive number: >= 0 exactly when a circle
// through p and q holds neither a sample nor either Voronoi vertex u, v (the circumcentres
// of pqr and qps) inside (Gold and Snoeyink's one-step crust test).
int crust_edge_sign(const double* p, const double* q, const double* r, const double* s) noexcept;
// For the largest empty sphere: the sign of orient3d(a, b, c, circumcenter of p, q, r, s);
// 0 also when p, q, r, s are coplanar (no circumcenter).
int orient3d_circumcenter(const double* a, const double* b, const double* c, const double* p, const double* q,
                          const double* r, const double* s) noexcept;
// The same for many planes and one tetrahedron, whose part of the expression is kept.
class CircumcenterSide3 {
public:
  CircumcenterSide3(const double* p, const double* q, const double* r, const double* s) noexcept;
  int operator()(const double* a, const double* b, const double* c) const noexcept;

private:
  const double *p_, *q_, *r_, *s_;
  int d_sign_;
  double d_, d_magnitude_, n_[3], n_magnitude_[3];
};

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
