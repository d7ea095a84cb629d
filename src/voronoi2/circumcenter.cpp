// Circumcenters of the Delaunay triangles: the Voronoi vertices.
#include "circumcenter.hpp"

#include "../kernel/expansion.hpp"
#include "kernel/huge_pages.hpp"
#include "tessera/predicates.hpp"

namespace tessera::detail {
namespace {

// Plain doubles are trusted while the relative error they may carry (the rounded coordinate
// differences, then the cancellation in the orientation determinant) stays below about
// 2^-53 * 2^16, far inside what any caller can see; flatter triangles take the exact path.
// (two_sum below has no product: floating-point contraction cannot touch it.)
constexpr double kFlatTriangle = 0x1p-16;

// Differences between 2^-300 and 2^300 keep the cubic terms of the formula inside the
// double range; others are rescaled by a power of two (exact).
constexpr double kSmallDifference = 0x1p-300;
constexpr double kLargeDifference = 0x1p300;

// The formula with every operation exact (expansions), rounded once at the end: the
// circumcenter relative to a is (cy |b'|^2 - by |c'|^2, bx |c'|^2 - cx |b'|^2) / (2 det),
// for b' = b - a, c' = c - a and det = bx cy - by cx. Scaled by 2^-e to stay in range.
// Weighted (w non-null: wa, wb, wc), the power center: |b'|^2 + wa - wb in place of |b'|^2.
void circumcenter_exact(const double* a, const double* b, const double* c, const double* w, int e,
                        double* center) {
  const double s = std::ldexp(1.0, -e);
  const Expansion bx = Expansion::difference(b[0], a[0]) * s;
  const Expansion by = Expansion::difference(b[1], a[1]) * s;
  const Expansion cx = Expansion::difference(c[0], a[0]) * s;
  const Expansion cy = Expansion::difference(c[1], a[1]) * s;
  Expansion b2 = bx * bx + by * by;
  Expansion c2 = cx * cx + cy * cy;
  if (w != nullptr) {
    b2 = b2 + Expansion::difference(w[0], w[1]) * s * s;
    c2 = c2 + Expansion::difference(w[0], w[2]) * s * s;
  }
  const double det = (bx * cy - by * cx).estimate();
  const double ux = (cy * b2 - by * c2).estimate() / (2.0 * det);
  const double uy = (bx * c2 - cx * b2).estimate() / (2.0 * det);
  center[0] = a[0] + std::ldexp(ux, e);
  center[1] = a[1] + std::ldexp(uy, e);
}

// How many triangles ahead the loop over triangles fetches their points.
constexpr std::uint32_t kLookAhead = 16;
// A vertex id to prefetch: the sentinels of infinite and free slots become vertex 0.
constexpr std::uint32_t prefetchable(std::uint32_t v) noexcept { return v < kFree ? v : 0; }

std::uint32_t find_root(std::vector<std::uint32_t>& parent, std::uint32_t t) {
  while (parent[t] != t) {
    parent[t] = parent[parent[t]];
    t = parent[t];
  }
  return t;
}

}  // namespace

void circumcenter(const double* a, const double* b, const double* c, double* center) noexcept {
  power_center(a, b, c, nullptr, center);
}

void power_center(const double* a, const double* b, const double* c, const double* w, double* center) noexcept {
  double bx, by, cx, cy, ebx, eby, ecx, ecy;
  two_sum(b[0], -a[0], bx, ebx);
  two_sum(b[1], -a[1], by, eby);
  two_sum(c[0], -a[0], cx, ecx);
  two_sum(c[1], -a[1], cy, ecy);
  const double m = std::max(std::max(std::abs(bx), std::abs(by)), std::max(std::abs(cx), std::abs(cy)));
  // Rounded differences (none for close points, by Sterbenz's lemma, nor on grids) err
  // relative to the coordinates, not to the differences: count the ratio in.
  double spread = 1.0;
  if (ebx != 0.0 || eby != 0.0 || ecx != 0.0 || ecy != 0.0)
    spread = std::max(1.0, std::max({std::abs(a[0]), std::abs(a[1]), std::abs(b[0]), std::abs(b[1]),
                                     std::abs(c[0]), std::abs(c[1])}) / m);
  int e = 0;
  if (!(m >= kSmallDifference && m <= kLargeDifference)) {
    e = std::ilogb(m);
    bx = std::ldexp(bx, -e);
    by = std::ldexp(by, -e);
    cx = std::ldexp(cx, -e);
    cy = std::ldexp(cy, -e);
  }
  const double left = bx * cy, right = by * cx;
  const double det = left - right;
  if (!(std::abs(det) > kFlatTriangle * spread * (std::abs(left) + std::abs(right)))) {
    try {
      circumcenter_exact(a, b, c, w, e, center);
      return;
    } catch (...) {
      // Only an allocation failure of a long expansion: keep the double result below.
    }
  }
  double b2 = bx * bx + by * by, c2 = cx * cx + cy * cy;
  if (w != nullptr) {
    const double s2 = e == 0 ? 1.0 : std::ldexp(1.0, -2 * e);
    b2 += (w[0] - w[1]) * s2;
    c2 += (w[0] - w[2]) * s2;
  }
  const double half_inverse = 0.5 / det;
  const double ux = (cy * b2 - by * c2) * half_inverse;
  const double uy = (bx * c2 - cx * b2) * half_inverse;
  center[0] = a[0] + (e == 0 ? ux : std::ldexp(ux, e));
  center[1] = a[1] + (e == 0 ? uy : std::ldexp(uy, e));
}

std::unique_ptr<double[]> slot_circumcenters(const Delaunay2& dt, std::span<const double> weights) {
  const auto points = dt.points();
  const Tds2& tds = dt.tds();
  const auto tri = tds.raw_triangles();
  const std::size_t slots = tds.slot_count();
  auto centers = std::make_unique_for_overwrite<double[]>(2 * slots);
  advise_huge_pages(centers.get(), 2 * slots * sizeof(double));
  auto point = [&](std::uint32_t v) { return points.data() + 2 * std::size_t{v}; };
  const bool weighted = !weights.empty();
  // Triangles joined across an edge whose four points are exactly cocircular have the same
  // circumcircle; union-find (root = smallest slot, which is also the first in
  // dt.triangles() order) gives the group one computed value, so that the zero-length
  // Voronoi edges between them are exactly zero.
  std::vector<std::uint32_t> parent;
  for (std::uint32_t t = 0; t < slots; ++t) {
    // The vertices of a triangle are input ids, random in memory: fetch those of the
    // triangles a few steps ahead (and the neighbours' fourth points a little later), or
    // every point is a cache miss waited for in turn.
    if (t + kLookAhead < slots && tri[3 * (std::size_t{t} + kLookAhead)] != kFree) {
      for (std::size_t i = 0; i < 3; ++i) {
        prefetch(point(prefetchable(tri[3 * (std::size_t{t} + kLookAhead) + i])));
        prefetch(tds.vertices(tds.neighbor(t + kLookAhead, static_cast<std::uint32_t>(i))));
      }
    }
    if (t + kLookAhead / 2 < slots && tri[3 * (std::size_t{t} + kLookAhead / 2)] != kFree) {
      for (std::size_t i = 0; i < 3; ++i) {
        const HalfEdge h = tds.twin({t + kLookAhead / 2, static_cast<std::uint32_t>(i)});
        prefetch(point(prefetchable(tds.vertex(h.cell(), h.index()))));
      }
    }
    if (!tds.is_finite(t)) continue;
    const std::uint32_t* v = &tri[3 * std::size_t{t}];
    const double* a = point(v[0]);
    const double* b = point(v[1]);
    const double* c = point(v[2]);
    if (weighted) {
      const double w[3] = {weights[v[0]], weights[v[1]], weights[v[2]]};
      power_center(a, b, c, w, &centers[2 * std::size_t{t}]);
    } else {
      circumcenter(a, b, c, &centers[2 * std::size_t{t}]);
    }
    for (std::uint32_t i = 0; i < 3; ++i) {
      const HalfEdge h = tds.twin({t, i});
      const std::uint32_t u = h.cell();
      if (u < t || !tds.is_finite(u)) continue;
      // The twin is the same edge: u's vertex opposite it is the fourth point.
      const std::uint32_t d = tds.vertex(u, h.index());
      const int side = weighted ? power_test2d(a, weights[v[0]], b, weights[v[1]], c, weights[v[2]], point(d), weights[d])
                                : incircle(a, b, c, point(d));
      if (side != 0) continue;
      if (parent.empty()) {
        parent.resize(slots);
        for (std::uint32_t k = 0; k < slots; ++k) parent[k] = k;
      }
      const std::uint32_t rt = find_root(parent, t), ru = find_root(parent, u);
      parent[std::max(rt, ru)] = std::min(rt, ru);
    }
  }
  if (!parent.empty()) {
    for (std::uint32_t t = 0; t < slots; ++t) {
      if (!tds.is_finite(t)) continue;
      const std::uint32_t r = find_root(parent, t);
      if (r == t) continue;
      centers[2 * std::size_t{t}] = centers[2 * std::size_t{r}];
      centers[2 * std::size_t{t} + 1] = centers[2 * std::size_t{r} + 1];
    }
  }
  return centers;
}

}  // namespace tessera::detail
