// The alpha filtration: the simplices of a triangulation with their critical values, found
// top-down (a top simplex's value is its circumsphere's; a lower one is Gabriel unless a
// cofacet's opposite vertex is inside its smallest orthogonal sphere, and then takes the
// smallest value among its cofacets: GUDHI's and CGAL's rule, see alpha.hpp), then sorted
// with exact comparisons.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

#include "kernel/determinant.hpp"
#include "kernel/range_limits.hpp"
#include "shape/alpha_geometry.hpp"
#include "shape/alpha_internal.hpp"
#include "tessera/alpha.hpp"
#include "tessera/delaunay2.hpp"
#include "tessera/delaunay3.hpp"
#include "tessera/error.hpp"
#include "tessera/regular2.hpp"
#include "tessera/regular3.hpp"

namespace tessera {
namespace {

using detail::Approx;
using detail::Expansion;
using detail::OrthoFrame;

constexpr double kInf = std::numeric_limits<double>::infinity();

// Points and weights for an exact evaluation: copies scaled by 2^shift (weights by
// 2^(2 shift)), the shift chosen for a polynomial of `degree` in them (determinant.hpp), so
// that no expansion overflows or loses bits.
template <int D, int N>
struct ScaledPoints {
  double store[N][D], w[N];
  const double* p[N];
  int shift = 0;
  ScaledPoints(const double* const* in, const double* win, int n, bool weights, int degree) {
    shift = detail::scaling_exponent(in, n, D, weights ? win : nullptr, degree);
    for (int i = 0; i < n; ++i) {
      for (int k = 0; k < D; ++k) store[i][k] = std::ldexp(in[i][k], shift);
      p[i] = store[i];
      w[i] = std::ldexp(win[i], 2 * shift);
    }
  }
};

// The exact sign of rho(a) - rho(b), or of rho(a) - c if b.m == 0 (c scaled).
template <int D>
int exact_difference(const detail::AlphaSimplex& a, const detail::AlphaSimplex& b, bool weighted, double c) {
  const double* all[8];
  double wall[8];
  const int n = a.m + (b.m == 0 ? 1 : b.m);
  for (int i = 0; i < a.m; ++i) all[i] = a.p[i], wall[i] = a.w[i];
  if (b.m == 0) {
    all[a.m] = a.p[0];  // c counts as a weight
    wall[a.m] = c;
  } else {
    for (int i = 0; i < b.m; ++i) all[a.m + i] = b.p[i], wall[a.m + i] = b.w[i];
  }
  const ScaledPoints<D, 8> s(all, wall, n, weighted || b.m == 0, b.m == 0 ? 2 * a.m : 2 * (a.m + b.m - 1));
  OrthoFrame<Expansion, D> fa;
  detail::ortho_frame<Expansion, D>(s.p, weighted ? s.w : nullptr, a.m, fa);
  if (b.m == 0) return (fa.num - fa.den * Expansion(s.w[a.m])).sign();
  OrthoFrame<Expansion, D> fb;
  detail::ortho_frame<Expansion, D>(s.p + a.m, weighted ? s.w + a.m : nullptr, b.m, fb);
  return (fa.num * fb.den - fb.num * fa.den).sign();
}

// The exact sign of P(y) for the simplex a.
template <int D>
int exact_attach(const detail::AlphaSimplex& a, const double* y, double wy, bool weighted) {
  const double* all[5];
  double wall[5];
  for (int i = 0; i < a.m; ++i) all[i] = a.p[i], wall[i] = a.w[i];
  all[a.m] = y;
  wall[a.m] = wy;
  const ScaledPoints<D, 5> s(all, wall, a.m + 1, weighted, 2 * a.m);
  OrthoFrame<Expansion, D> f;
  detail::ortho_frame<Expansion, D>(s.p, weighted ? s.w : nullptr, a.m, f);
  return detail::attach_polynomial<Expansion, D>(f, s.p[a.m], weighted ? s.w[a.m] : 0.0).sign();
}

// x rounded down or up, given that fl(x) = q and x - q has the sign of r (0: exact).
double round_down(double q, double r) { return r < 0.0 ? std::nextafter(q, -kInf) : q; }
double round_up(double q, double r) { return r > 0.0 ? std::nextafter(q, kInf) : q; }

// A lower and an upper bound of n / d for n, d > 0 (n of any sign).
double quotient_down(double n, double d) {
  const double q = n / d;
  return round_down(q, -std::fma(q, d, -n));
}
double quotient_up(double n, double d) {
  const double q = n / d;
  return round_up(q, -std::fma(q, d, -n));
}

// An interval holding num / den (den > 0), or false if the bounds cannot tell den's sign.
// Directed rounding by hand: every step is checked for exactness and moved a unit otherwise.
bool quotient_interval(Approx num, Approx den, double& lo, double& hi) {
  if (!std::isfinite(num.v) || !std::isfinite(num.e) || !std::isfinite(den.v) || !std::isfinite(den.e)) return false;
  const auto down = [](double v, double e) { return e == 0.0 ? v : std::nextafter(v - e, -kInf); };
  const auto up = [](double v, double e) { return e == 0.0 ? v : std::nextafter(v + e, kInf); };
  const double dl = down(den.v, den.e), dh = up(den.v, den.e);
  if (!(dl > 0.0) || !std::isfinite(dh)) return false;
  const double nl = down(num.v, num.e), nh = up(num.v, num.e);
  lo = nl >= 0.0 ? quotient_down(nl, dh) : quotient_down(nl, dl);
  hi = nh >= 0.0 ? quotient_up(nh, dl) : quotient_up(nh, dh);
  // Below the normal range the remainders are not exact.
  if (std::abs(lo) < 0x1p-960) lo -= 0x1p-1020;
  if (std::abs(hi) < 0x1p-960) hi += 0x1p-1020;
  return true;
}

}  // namespace

// ---- Values, exactly.

detail::AlphaSimplex AlphaComplex::simplex_points(std::uint32_t global) const {
  const auto [k, index] = simplex_of(global);
  detail::AlphaSimplex s;
  s.m = static_cast<int>(k) + 1;
  const std::uint32_t* ids = vertices_[k].data() + std::size_t{k + 1} * index;
  for (int i = 0; i < s.m; ++i) {
    s.ids[i] = ids[i];
    s.p[i] = points_.data() + std::size_t(ambient_) * ids[i];
    s.w[i] = weights_.empty() ? 0.0 : weights_[ids[i]];
  }
  return s;
}

std::array<std::uint32_t, 2> AlphaComplex::simplex_of(std::uint32_t global) const {
  std::uint32_t k = 0;
  while (k < 3 && global >= offsets_[k + 1]) ++k;
  return {k, static_cast<std::uint32_t>(global - offsets_[k])};
}

int AlphaComplex::compare(std::uint32_t a, std::uint32_t b) const {
  const std::uint32_t sa = source_[a], sb = source_[b];
  if (sa == sb) return 0;
  if (upper_[sa] < lower_[sb]) return -1;
  if (upper_[sb] < lower_[sa]) return 1;
  const detail::AlphaSimplex pa = simplex_points(sa), pb = simplex_points(sb);
  return ambient_ == 2 ? exact_difference<2>(pa, pb, weighted(), 0.0)
                       : exact_difference<3>(pa, pb, weighted(), 0.0);
}

int AlphaComplex::compare(std::uint32_t a, double alpha2) const {
  if (std::isnan(alpha2)) throw std::invalid_argument("alpha^2 is NaN");
  const std::uint32_t s = source_[a];
  double c = std::ldexp(alpha2, 2 * scale_);
  // No critical value is within the subnormal range after scaling (the spread limit).
  if (c == 0.0 && alpha2 != 0.0) c = std::copysign(std::numeric_limits<double>::denorm_min(), alpha2);
  if (std::isinf(c)) return c > 0 ? -1 : 1;
  if (upper_[s] < c) return -1;
  if (c < lower_[s]) return 1;
  const detail::AlphaSimplex p = simplex_points(s), none;
  return ambient_ == 2 ? exact_difference<2>(p, none, weighted(), c) : exact_difference<3>(p, none, weighted(), c);
}

bool AlphaComplex::included(std::uint32_t global, double alpha2) const { return compare(global, alpha2) <= 0; }

// ---- The builder.

template <int K, int D>
struct AlphaBuilder {
  AlphaComplex& ac;
  const bool weighted;
  // The top simplices (K + 1 input ids each) and their neighbours (local, kNone: hull).
  std::vector<std::uint32_t> tops, neighbors;

  // The sphere of the simplex last asked about, for the attachment tests of its cofacets.
  std::uint32_t sphere_of = kNone;
  detail::ApproxSphere<D> sphere;

  bool less(std::uint32_t a, std::uint32_t b) const {
    const std::uint32_t sa = ac.source_[a], sb = ac.source_[b];
    if (sa == sb) return false;
    if (ac.upper_[sa] < ac.lower_[sb]) return true;
    if (ac.upper_[sb] < ac.lower_[sa]) return false;
    return ac.compare(a, b) < 0;
  }
  const detail::ApproxSphere<D>& sphere_for(std::uint32_t global) {
    if (sphere_of != global) {
      const detail::AlphaSimplex s = ac.simplex_points(global);
      detail::approx_sphere<D>(s.p, weighted ? s.w : nullptr, s.m, sphere);
      sphere_of = global;
    }
    return sphere;
  }

  // The interval of the value of simplex `global` (its own sphere), exact when the filter
  // is loose.
  void evaluate(std::uint32_t global) {
    const detail::AlphaSimplex s = ac.simplex_points(global);
    if (s.m == 1) {
      const double v = 0.0 - s.w[0];  // +0 without a weight
      ac.lower_[global] = ac.upper_[global] = v;
      return;
    }
    const detail::ApproxSphere<D>& f = sphere_for(global);
    double lo, hi;
    if (quotient_interval(f.num, f.den, lo, hi) && hi - lo <= 0x1p-40 * std::max(std::abs(lo), std::abs(hi))) {
      ac.lower_[global] = lo;
      ac.upper_[global] = hi;
      return;
    }
    // Exact: the quotient of the expansions' estimates, each within a few units in the last
    // place of the exact numerator and denominator.
    const ScaledPoints<D, 4> scaled(s.p, s.w, s.m, weighted, 2 * s.m);
    OrthoFrame<Expansion, D> e;
    detail::ortho_frame<Expansion, D>(scaled.p, weighted ? scaled.w : nullptr, s.m, e);
    const double v = std::ldexp(e.num.estimate() / e.den.estimate(), -2 * scaled.shift);
    ac.lower_[global] = v - std::abs(v) * 0x1p-46 - 0x1p-1020;
    ac.upper_[global] = v + std::abs(v) * 0x1p-46 + 0x1p-1020;
  }

  // Whether the vertex y is strictly inside the smallest orthogonal sphere of `global`.
  bool attaches(std::uint32_t global, std::uint32_t y) {
    const double* py = ac.points_.data() + std::size_t{D} * y;
    const double wy = weighted ? ac.weights_[y] : 0.0;
    const int sign = detail::certain_sign(detail::approx_attach<D>(sphere_for(global), py, wy));
    if (sign != 2) return sign < 0;
    return exact_attach<D>(ac.simplex_points(global), py, wy, weighted) < 0;
  }

  // Folds cofacet c (opposite vertex y, kNone on the hull side) into simplex g's aggregates.
  void fold(std::uint32_t g, std::uint32_t c, std::uint32_t y, bool test) {
    std::uint8_t& flags = ac.flags_[g];
    if (c == kNone) {
      flags |= detail::kAlphaHull;
      return;
    }
    if ((ac.flags_[c] & detail::kAlphaHull) != 0) flags |= detail::kAlphaHull;
    if (test && (flags & detail::kAlphaAttached) == 0 && attaches(g, y)) flags |= detail::kAlphaAttached;
    if (ac.mid_[g] == kNone || less(c, ac.mid_[g])) ac.mid_[g] = c;
    const std::uint32_t ct = ac.mid_top_[c];
    if (ac.mid_top_[g] == kNone || less(ct, ac.mid_top_[g])) ac.mid_top_[g] = ct;
    const std::uint32_t cm = ac.max_[c];
    if (cm != kNone && (ac.max_[g] == kNone || less(ac.max_[g], cm))) ac.max_[g] = cm;
  }
  // After every cofacet is folded.
  void settle(std::uint32_t g) {
    if ((ac.flags_[g] & detail::kAlphaHull) != 0) ac.max_[g] = kNone;
    if ((ac.flags_[g] & detail::kAlphaAttached) != 0) {
      ac.source_[g] = ac.source_[ac.mid_[g]];
    } else {
      ac.source_[g] = g;
      evaluate(g);
    }
  }

  void run() {
    const std::size_t n_tops = tops.size() / (K + 1);
    // Facets of the tops (K >= 2: from the adjacency), as (owner << 2 | index).
    std::vector<std::uint32_t> facet_vertices, facet_side;
    if constexpr (K >= 2) {
      for (std::uint32_t t = 0; t < n_tops; ++t)
        for (std::uint32_t i = 0; i <= K; ++i) {
          const std::uint32_t n = neighbors[(K + 1) * t + i];
          if (n != kNone && n < t) continue;
          const std::uint32_t* v = &tops[(K + 1) * std::size_t{t}];
          if constexpr (K == 3) {
            for (int k = 0; k < 3; ++k) facet_vertices.push_back(v[Tds3::kFacetVertex[i][k]]);
          } else {
            facet_vertices.push_back(v[next3(i)]);
            facet_vertices.push_back(v[prev3(i)]);
          }
          facet_side.push_back(t << 2 | i);
        }
    }
    // The vertices: every id in a top simplex, numbered in the order the top simplices
    // meet them (the triangulation's order, coherent in space: the arrays below are read
    // by neighbourhood).
    const std::size_t inputs = ac.points_.size() / D;
    std::vector<std::uint32_t> local(inputs, kNone);
    for (const std::uint32_t v : tops)
      if (local[v] == kNone) {
        local[v] = static_cast<std::uint32_t>(ac.vertices_[0].size());
        ac.vertices_[0].push_back(v);
      }
    const std::size_t nv = ac.vertices_[0].size();
    // Edges of a 3D complex: from its facets, grouped by the vertex of smaller index, then
    // the other's.
    std::vector<std::uint32_t> edge_vertices, edge_first, edge_facets;
    if constexpr (K == 3) {
      const std::size_t n_facets = facet_side.size();
      std::vector<std::uint32_t> start(nv + 1, 0);
      auto each_edge = [&](auto&& f) {
        for (std::uint32_t t = 0; t < n_facets; ++t) {
          const std::uint32_t* v = &facet_vertices[3 * std::size_t{t}];
          for (int k = 0; k < 3; ++k) {
            const std::uint32_t a = local[v[k]], b = local[v[k == 2 ? 0 : k + 1]];
            f(std::min(a, b), std::max(a, b), t);
          }
        }
      };
      each_edge([&](std::uint32_t a, std::uint32_t, std::uint32_t) { ++start[a + 1]; });
      std::partial_sum(start.begin(), start.end(), start.begin());
      std::vector<std::uint64_t> records(start.back());
      {
        std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
        each_edge([&](std::uint32_t a, std::uint32_t b, std::uint32_t t) {
          records[fill[a]++] = std::uint64_t{b} << 32 | t;
        });
      }
      edge_facets.reserve(records.size());
      for (std::size_t a = 0; a < nv; ++a) {
        const auto first = records.begin() + start[a], last = records.begin() + start[a + 1];
        std::sort(first, last);
        for (auto r = first; r != last; ++r) {
          const std::uint32_t b = static_cast<std::uint32_t>(*r >> 32);
          if (r == first || (*(r - 1) >> 32) != b) {
            edge_vertices.push_back(ac.vertices_[0][a]);
            edge_vertices.push_back(ac.vertices_[0][b]);
            edge_first.push_back(static_cast<std::uint32_t>(edge_facets.size()));
          }
          edge_facets.push_back(static_cast<std::uint32_t>(*r));
        }
      }
      edge_first.push_back(static_cast<std::uint32_t>(edge_facets.size()));
    }
    if constexpr (K == 3) {
      ac.vertices_[1] = std::move(edge_vertices);
      ac.vertices_[2] = std::move(facet_vertices);
    } else if constexpr (K == 2) {
      ac.vertices_[1] = std::move(facet_vertices);
    }
    if constexpr (K >= 1) ac.vertices_[K] = tops;
    for (int k = 0; k <= K; ++k) ac.counts_[k] = ac.vertices_[k].size() / (k + 1);
    ac.offsets_[0] = 0;
    for (int k = 0; k < 4; ++k) ac.offsets_[k + 1] = ac.offsets_[k] + (k <= K ? ac.counts_[k] : 0);
    const std::size_t total = ac.offsets_[K + 1];
    ac.source_.assign(total, kNone);
    ac.mid_.assign(total, kNone);
    ac.mid_top_.assign(total, kNone);
    ac.max_.assign(total, kNone);
    ac.flags_.assign(total, 0);
    ac.lower_.assign(total, 0.0);
    ac.upper_.assign(total, 0.0);
    const std::uint32_t top0 = static_cast<std::uint32_t>(ac.offsets_[K]);

    // Top simplices: their own circumsphere.
    for (std::uint32_t t = 0; t < n_tops; ++t) {
      const std::uint32_t g = top0 + t;
      ac.source_[g] = ac.mid_[g] = ac.mid_top_[g] = ac.max_[g] = g;
      evaluate(g);
    }
    if constexpr (K == 0) {
      ac.finish();
      return;
    }
    // Facets: their two top simplices.
    auto other_vertex = [&](std::uint32_t t, const std::uint32_t* facet, int facet_size) {
      const std::uint32_t* v = &tops[(K + 1) * std::size_t{t}];
      for (int i = 0; i <= K; ++i)
        if (std::find(facet, facet + facet_size, v[i]) == facet + facet_size) return v[i];
      return kNone;
    };
    if constexpr (K >= 2) {
      const std::uint32_t f0 = static_cast<std::uint32_t>(ac.offsets_[K - 1]);
      for (std::uint32_t f = 0; f < facet_side.size(); ++f) {
        const std::uint32_t g = f0 + f, t = facet_side[f] >> 2, i = facet_side[f] & 3;
        const std::uint32_t n = neighbors[(K + 1) * t + i];
        const std::uint32_t* fv = &ac.vertices_[K - 1][std::size_t{K} * f];
        fold(g, top0 + t, tops[(K + 1) * std::size_t{t} + i], true);
        fold(g, n == kNone ? kNone : top0 + n, n == kNone ? kNone : other_vertex(n, fv, K), true);
        settle(g);
      }
      ac.facet_side_ = std::move(facet_side);
    }
    // Edges of a 3D complex: their facets.
    if constexpr (K == 3) {
      const std::uint32_t e0 = static_cast<std::uint32_t>(ac.offsets_[1]);
      const std::uint32_t f0 = static_cast<std::uint32_t>(ac.offsets_[2]);
      for (std::uint32_t e = 0; e + 1 < edge_first.size(); ++e) {
        const std::uint32_t* ev = &ac.vertices_[1][2 * std::size_t{e}];
        for (std::uint32_t r = edge_first[e]; r < edge_first[e + 1]; ++r) {
          const std::uint32_t f = edge_facets[r];
          const std::uint32_t* fv = &ac.vertices_[2][3 * std::size_t{f}];
          std::uint32_t y = fv[0];
          for (int k = 0; k < 3; ++k)
            if (fv[k] != ev[0] && fv[k] != ev[1]) y = fv[k];
          fold(e0 + e, f0 + f, y, true);
        }
        settle(e0 + e);
      }
    }
    // Vertices: their edges (a chain's two ends are on its hull).
    const std::uint32_t e0 = static_cast<std::uint32_t>(ac.offsets_[1]);
    for (std::uint32_t e = 0; e < ac.counts_[1]; ++e) {
      const std::uint32_t a = ac.vertices_[1][2 * std::size_t{e}], b = ac.vertices_[1][2 * std::size_t{e} + 1];
      fold(local[a], e0 + e, b, weighted);
      fold(local[b], e0 + e, a, weighted);
    }
    if constexpr (K == 1) {
      for (std::uint32_t t = 0; t < n_tops; ++t)
        for (std::uint32_t i = 0; i < 2; ++i)
          if (neighbors[2 * t + i] == kNone) ac.flags_[local[tops[2 * t + 1 - i]]] |= detail::kAlphaHull;
    }
    for (std::uint32_t v = 0; v < ac.counts_[0]; ++v) settle(v);
    ac.neighbors_ = std::move(neighbors);
    ac.finish();
  }
};

// ---- The filtration order and what is read from it.

void AlphaComplex::finish() {
  const std::size_t total = offsets_[dimension_ + 1];
  // Sort by an approximation, then sort exactly each run whose intervals overlap.
  {
    std::vector<std::pair<double, std::uint32_t>> keys(total);
    for (std::uint32_t g = 0; g < total; ++g) {
      const std::uint32_t s = source_[g];
      keys[g] = {lower_[s] + (upper_[s] - lower_[s]) / 2, g};
    }
    std::sort(keys.begin(), keys.end());
    filtration_.resize(total);
    for (std::size_t i = 0; i < total; ++i) filtration_[i] = keys[i].second;
  }
  std::vector<double> suffix_low(total + 1, kInf);
  for (std::size_t i = total; i-- > 0;) suffix_low[i] = std::min(suffix_low[i + 1], lower_[source_[filtration_[i]]]);
  const auto exact_less = [this](std::uint32_t a, std::uint32_t b) {
    const int c = compare(a, b);
    return c != 0 ? c < 0 : a < b;
  };
  double high = -kInf;
  std::size_t begin = 0;
  for (std::size_t i = 0; i < total; ++i) {
    high = std::max(high, upper_[source_[filtration_[i]]]);
    if (high < suffix_low[i + 1]) {  // a run ends at i
      if (i > begin) {
        const auto first = filtration_.begin() + static_cast<std::ptrdiff_t>(begin);
        const auto last = filtration_.begin() + static_cast<std::ptrdiff_t>(i + 1);
        // Ties are common (grids, cospherical points): check for one value before sorting.
        const std::uint32_t pivot = *first;
        const bool all_equal = std::all_of(first + 1, last, [&](std::uint32_t g) { return compare(g, pivot) == 0; });
        if (all_equal) std::sort(first, last);
        else std::sort(first, last, exact_less);
      }
      begin = i + 1;
      high = -kInf;
    }
  }
  // Reported values: the largest upper bound of each run of equal values, never decreasing.
  reported_.assign(total, 0.0);
  double previous = -kInf;
  for (std::size_t i = 0; i < total;) {
    std::size_t j = i + 1;
    double run = upper_[source_[filtration_[i]]];
    while (j < total && compare(filtration_[j], filtration_[i]) == 0) run = std::max(run, upper_[source_[filtration_[j++]]]);
    double r = std::ldexp(run, -2 * scale_);
    // ldexp rounds only in the subnormal range: step up so that r stays an upper bound.
    if (std::ldexp(r, 2 * scale_) < run) r = std::nextafter(r, kInf);
    r = std::max(r, previous);
    for (std::size_t k = i; k < j; ++k) reported_[filtration_[k]] = r;
    previous = r;
    i = j;
  }
  // Solid components as the top simplices enter.
  const std::uint32_t top0 = static_cast<std::uint32_t>(offsets_[dimension_]);
  std::vector<std::uint32_t> parent(counts_[dimension_], kNone);
  const auto find = [&](std::uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  std::uint32_t components = 0;
  top_order_.clear();
  components_.clear();
  for (const std::uint32_t g : filtration_) {
    if (g < top0) continue;
    const std::uint32_t t = g - top0;
    parent[t] = t;
    ++components;
    if (!neighbors_.empty())
      for (int i = 0; i <= dimension_; ++i) {
        const std::uint32_t n = neighbors_[std::size_t(dimension_ + 1) * t + i];
        if (n == kNone || parent[n] == kNone) continue;
        const std::uint32_t a = find(t), b = find(n);
        if (a != b) parent[a] = b, --components;
      }
    top_order_.push_back(t);
    components_.push_back(components);
  }
}

namespace {

// The range check of the alpha values: a comparison of two top simplices' values is a
// polynomial of degree 4 K + 2 (14 in space).
void check_alpha_range(std::span<const double> points, std::span<const double> weights, int k) {
  const int degree = 4 * k + 2;
  const int limit = detail::max_spread_exponent(degree) - 2;
  int low = INT32_MAX, high = INT32_MIN;
  for (const double x : points)
    if (x != 0.0) low = std::min(low, std::ilogb(x)), high = std::max(high, std::ilogb(x));
  for (const double w : weights)
    if (w != 0.0) low = std::min(low, std::ilogb(w) / 2), high = std::max(high, std::ilogb(w) / 2);
  if (high != INT32_MIN && high - low > limit)
    throw InputError("alpha complex: the nonzero magnitudes of the coordinates (and square roots of weights) span 2^" +
                     std::to_string(high - low) + "; the exact alpha values allow at most 2^" +
                     std::to_string(limit) + " in dimension " + std::to_string(k));
}

// The power of two that brings the largest magnitude near 1.
int global_scale(std::span<const double> points, std::span<const double> weights) {
  int top = INT32_MIN;
  for (const double x : points)
    if (x != 0.0) top = std::max(top, std::ilogb(x));
  for (const double w : weights)
    if (w != 0.0) top = std::max(top, (std::ilogb(w) + 1) / 2 + 1);
  return top == INT32_MIN ? 0 : -top;
}

}  // namespace

void detail::alpha_prepare(AlphaComplex& ac, std::span<const double> points, std::span<const double> weights, int D,
                           int K) {
  check_alpha_range(points, weights, K);
  ac.scale_ = global_scale(points, weights);
  ac.ambient_ = D;
  ac.dimension_ = K;
  ac.points_.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) ac.points_[i] = std::ldexp(points[i], ac.scale_);
  ac.weights_.resize(weights.size());
  for (std::size_t i = 0; i < weights.size(); ++i) ac.weights_[i] = std::ldexp(weights[i], 2 * ac.scale_);
}

template <int K, int D>
void detail::alpha_build(AlphaComplex& ac, std::vector<std::uint32_t>&& tops, std::vector<std::uint32_t>&& neighbors) {
  AlphaBuilder<K, D> builder{ac, ac.weighted(), std::move(tops), std::move(neighbors), kNone, {}};
  builder.run();
}

namespace {

// A chain of vertices along a line as the tops of a 1-complex (edge j: chain[j], chain[j+1];
// across its facet 0, the vertex chain[j+1], is edge j + 1).
void chain_tops(std::span<const std::uint32_t> chain, std::vector<std::uint32_t>& tops,
                std::vector<std::uint32_t>& neighbors) {
  const std::size_t n = chain.size() - 1;
  for (std::size_t j = 0; j < n; ++j) {
    tops.push_back(chain[j]);
    tops.push_back(chain[j + 1]);
    neighbors.push_back(j + 1 < n ? static_cast<std::uint32_t>(j + 1) : kNone);
    neighbors.push_back(j > 0 ? static_cast<std::uint32_t>(j - 1) : kNone);
  }
}

template <int D>
void build_low(AlphaComplex& ac, std::span<const std::uint32_t> chain, std::span<const double> points,
               std::span<const double> weights) {
  std::vector<std::uint32_t> tops, neighbors;
  if (chain.size() == 1) {
    detail::alpha_prepare(ac, points, weights, D, 0);
    tops.push_back(chain[0]);
    detail::alpha_build<0, D>(ac, std::move(tops), std::move(neighbors));
  } else {
    detail::alpha_prepare(ac, points, weights, D, 1);
    chain_tops(chain, tops, neighbors);
    detail::alpha_build<1, D>(ac, std::move(tops), std::move(neighbors));
  }
}

void from_delaunay2(AlphaComplex& ac, const Delaunay2& dt, std::span<const double> weights) {
  if (dt.dimension() < 0) return;
  if (dt.dimension() < 2) {
    const std::vector<std::uint32_t> chain = dt.hull();
    build_low<2>(ac, chain, dt.points(), weights);
    return;
  }
  const Tds2& tds = dt.tds();
  std::vector<std::uint32_t> local(tds.slot_count(), kNone), tops, neighbors;
  std::uint32_t n = 0;
  for (std::uint32_t t = 0; t < tds.slot_count(); ++t)
    if (tds.is_finite(t)) local[t] = n++;
  tops.reserve(3 * std::size_t{n});
  neighbors.reserve(3 * std::size_t{n});
  for (std::uint32_t t = 0; t < tds.slot_count(); ++t) {
    if (local[t] == kNone) continue;
    for (std::uint32_t i = 0; i < 3; ++i) {
      tops.push_back(tds.vertex(t, i));
      neighbors.push_back(local[tds.neighbor(t, i)]);
    }
  }
  detail::alpha_prepare(ac, dt.points(), weights, 2, 2);
  detail::alpha_build<2, 2>(ac, std::move(tops), std::move(neighbors));
}

void from_delaunay3(AlphaComplex& ac, const Delaunay3& dt, std::span<const double> weights) {
  if (dt.dimension() < 0) return;
  if (dt.dimension() < 2) {
    build_low<3>(ac, dt.chain(), dt.points(), weights);
    return;
  }
  const Tds3& tds = dt.tds();
  std::vector<std::uint32_t> local(tds.slot_count(), kNone), tops, neighbors;
  std::uint32_t n = 0;
  for (std::uint32_t t = 0; t < tds.slot_count(); ++t)
    if (tds.is_finite(t)) local[t] = n++;
  const int k = dt.dimension();
  tops.reserve(std::size_t(k + 1) * n);
  neighbors.reserve(std::size_t(k + 1) * n);
  for (std::uint32_t t = 0; t < tds.slot_count(); ++t) {
    if (local[t] == kNone) continue;
    if (k == 3) {
      for (std::uint32_t i = 0; i < 4; ++i) {
        tops.push_back(tds.vertex(t, i));
        neighbors.push_back(local[tds.neighbor(t, i)]);
      }
    } else {
      // A cone on a planar triangle: the triangle across its k-th edge is the cone across
      // facet corners[k].
      const auto corners = dt.planar_corners(t);
      for (const std::uint32_t c : corners) tops.push_back(tds.vertex(t, c));
      for (const std::uint32_t c : corners) neighbors.push_back(local[tds.neighbor(t, c)]);
    }
  }
  detail::alpha_prepare(ac, dt.points(), weights, 3, k);
  if (k == 3) detail::alpha_build<3, 3>(ac, std::move(tops), std::move(neighbors));
  else detail::alpha_build<2, 3>(ac, std::move(tops), std::move(neighbors));
}

}  // namespace

AlphaComplex::AlphaComplex(const Delaunay2& dt) { from_delaunay2(*this, dt, {}); }
AlphaComplex::AlphaComplex(const Delaunay3& dt) { from_delaunay3(*this, dt, {}); }
AlphaComplex::AlphaComplex(const Regular2& rt) { from_delaunay2(*this, detail::engine_of(rt), rt.weights()); }
AlphaComplex::AlphaComplex(const Regular3& rt) { from_delaunay3(*this, detail::engine_of(rt), rt.weights()); }

// ---- Plain accessors.

std::span<const std::uint32_t> AlphaComplex::simplices(int k) const noexcept {
  if (k < 0 || k > dimension_) return {};
  return vertices_[k];
}

std::span<const double> AlphaComplex::values(int k) const noexcept {
  if (k < 0 || k > dimension_) return {};
  return std::span<const double>(reported_).subspan(offsets_[k], counts_[k]);
}

bool AlphaComplex::attached(int k, std::uint32_t index) const {
  return (flags_.at(offsets_.at(k) + index) & detail::kAlphaAttached) != 0;
}

bool AlphaComplex::on_hull(int k, std::uint32_t index) const {
  return (flags_.at(offsets_.at(k) + index) & detail::kAlphaHull) != 0;
}

}  // namespace tessera
