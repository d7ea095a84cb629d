// The area and volume of a union of balls from its dual complex (Edelsbrunner 1995): the
// alpha complex at alpha2 is the nerve of the balls clipped to their power cells, and the
// short inclusion-exclusion over its simplices is exact.
//
// In space, sphere i's exposed area is 4 pi R^2 minus the caps its edges cut, plus the
// two-cap lenses of its triangles, minus the three-cap triangles of its tetrahedra; each
// patch of the unit sphere bounded by circle arcs has area 2 pi - (turning at its corners)
// - sum(phi eta) (Gauss-Bonnet; an arc of angle phi on the circle x.u = eta has geodesic
// curvature integral phi eta), and vector area 1/2 sum(eta u x (end - start) + rho^2 phi u)
// (Stokes). The volume is 1/3 of the flux of x through the exposed spheres. Separately,
// ball i's share, its ball inside its power cell, is 1/3 (R A_i + sum_j h_ij a_ij): a_ij
// is the area of the power face ij inside the ball, from the exposed arcs of the circle
// S_i n S_j and the chords of the power edges (2D divergence theorem). The plane is the
// same one dimension down.
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <tuple>
#include <unordered_map>

#include "tessera/alpha.hpp"

namespace tessera {
namespace {

constexpr double kPi = std::numbers::pi;
using V3 = std::array<double, 3>;

V3 operator-(const V3& a, const V3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
V3 operator+(const V3& a, const V3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
V3 operator*(double s, const V3& a) { return {s * a[0], s * a[1], s * a[2]}; }
double dot(const V3& a, const V3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
V3 cross(const V3& a, const V3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double norm(const V3& a) { return std::sqrt(dot(a, a)); }
double clamp1(double x) { return x > 1.0 ? 1.0 : x < -1.0 ? -1.0 : x; }
// acos of a cosine that rounding may push past +-1 (a ratio with a zero denominator
// decides by the sign of its numerator).
double acos_ratio(double num, double den) {
  if (den <= 0.0) return num >= 0.0 ? 0.0 : kPi;
  return std::acos(clamp1(num / den));
}
double wrap(double a) {  // to (-pi, pi]
  a = std::remainder(a, 2 * kPi);
  return a <= -kPi ? a + 2 * kPi : a;
}

// The cap of the unit sphere {x : x.u >= eta} that ball (cj, r2j) cuts from the sphere
// (ci, r2i), rho = sqrt(1 - eta^2), with a frame (e1, e2 = u x e1) of its circle.
struct Cap {
  V3 u, e1, e2;
  double eta, rho;
};

// An orthonormal frame (e1, e2 = u x e1) of the plane orthogonal to the unit vector u.
void frame(const V3& u, V3& e1, V3& e2) {
  const std::size_t k = std::fabs(u[0]) < 0.6 ? 0 : std::fabs(u[1]) < 0.6 ? 1 : 2;
  V3 axis{0, 0, 0};
  axis[k] = 1.0;
  const V3 e = cross(u, axis);
  e1 = (1.0 / norm(e)) * e;
  e2 = cross(u, e1);
}

Cap cap_of(const V3& ci, double r2i, const V3& cj, double r2j) {
  const V3 d = cj - ci;
  const double len = norm(d);
  Cap c;
  c.u = (1.0 / len) * d;
  c.eta = clamp1((len * len + r2i - r2j) / (2.0 * len * std::sqrt(r2i)));
  c.rho = std::sqrt(std::max(0.0, 1.0 - c.eta * c.eta));
  frame(c.u, c.e1, c.e2);
  return c;
}

// The longest piece that the arcs [lo, hi] and [delta - half, delta + half] of a circle
// (angles about the same origin, delta in (-pi, pi]) share; empty when hi <= lo.
std::pair<double, double> shared_arc(double lo, double hi, double delta, double half) {
  double best_lo = 0.0, best_hi = 0.0;
  for (const double shift : {-2 * kPi, 0.0, 2 * kPi}) {
    const double l = std::max(lo, delta + shift - half), h = std::min(hi, delta + shift + half);
    if (h - l > best_hi - best_lo) best_lo = l, best_hi = h;
  }
  return {best_lo, best_hi};
}

struct Patch {
  double area = 0.0;
  V3 vector{0, 0, 0};
};

// The arc of circle a inside cap b: centre angle (in a's frame) and half-width.
std::pair<double, double> arc_inside(const Cap& a, const Cap& b) {
  const double c = dot(a.u, b.u);
  const double s = norm(cross(a.u, b.u));
  const double centre = std::atan2(dot(b.u, a.e2), dot(b.u, a.e1));
  // x = eta_a u_a + rho_a (cos t e1' + sin t e2'), x.u_b >= eta_b <=> cos t >= (eta_b - eta_a c) / (rho_a s).
  return {centre, acos_ratio(b.eta - a.eta * c, a.rho * s)};
}

// The turning at a corner where circles a and b cross (the angle of their inward normals).
double turning(const Cap& a, const Cap& b) { return acos_ratio(dot(a.u, b.u) - a.eta * b.eta, a.rho * b.rho); }

// The patch of the unit sphere inside every cap of `caps` (one to three caps whose
// circles cross pairwise, as the simplices of the complex guarantee).
Patch patch(const Cap* caps, int m) {
  Patch out;
  if (m == 0) {
    out.area = 4 * kPi;
    return out;
  }
  for (int a = 0; a < m; ++a)
    if (caps[a].rho == 0.0 && caps[a].eta > 0.0) return out;  // a point: the balls only touch
  if (m == 1) {
    out.area = 2 * kPi * (1.0 - caps[0].eta);
    out.vector = (kPi * caps[0].rho * caps[0].rho) * caps[0].u;
    return out;
  }
  double sum = 2 * kPi;
  for (int a = 0; a < m; ++a) {
    // The arc of circle a inside the other caps: the intersection of their arcs.
    double lo = -kPi, hi = kPi, base = 0.0;
    bool first = true;
    for (int b = 0; b < m; ++b) {
      if (b == a) continue;
      const auto [centre, half] = arc_inside(caps[a], caps[b]);
      if (half >= kPi) continue;  // circle a lies inside cap b
      if (first) {
        base = centre, lo = -half, hi = half, first = false;
        continue;
      }
      std::tie(lo, hi) = shared_arc(lo, hi, wrap(centre - base), half);
    }
    const Cap& c = caps[a];
    const double phi = hi - lo;
    sum -= phi * c.eta;
    if (phi < 2 * kPi) {
      const auto point = [&](double t) {
        return c.eta * c.u + c.rho * (std::cos(base + t) * c.e1 + std::sin(base + t) * c.e2);
      };
      out.vector = out.vector + 0.5 * (c.eta * cross(c.u, point(hi) - point(lo)));
    }
    out.vector = out.vector + (0.5 * c.rho * c.rho * phi) * c.u;
  }
  // Corners: two caps cross at two, three caps make a triangle of three.
  if (m == 2) sum -= 2 * turning(caps[0], caps[1]);
  else sum -= turning(caps[0], caps[1]) + turning(caps[1], caps[2]) + turning(caps[2], caps[0]);
  out.area = std::max(0.0, sum);
  return out;
}

std::uint64_t edge_key(std::uint32_t a, std::uint32_t b) { return std::uint64_t{std::min(a, b)} << 32 | std::max(a, b); }

// The measure of a circle's points outside the arcs (centre, half-width) given: sorted
// union of intervals.
double uncovered(std::vector<std::pair<double, double>>& arcs) {
  std::vector<std::pair<double, double>> pieces;
  for (const auto& [centre, half] : arcs) {
    if (half >= kPi) return 0.0;
    if (half <= 0.0) continue;
    const double lo = wrap(centre) - half, hi = wrap(centre) + half;
    if (lo < -kPi) pieces.push_back({lo + 2 * kPi, kPi}), pieces.push_back({-kPi, hi});
    else if (hi > kPi) pieces.push_back({lo, kPi}), pieces.push_back({-kPi, hi - 2 * kPi});
    else pieces.push_back({lo, hi});
  }
  std::sort(pieces.begin(), pieces.end());
  double covered = 0.0, end = -kPi;
  for (const auto& [lo, hi] : pieces) {
    if (hi <= end) continue;
    covered += hi - std::max(lo, end);
    end = hi;
  }
  return std::max(0.0, 2 * kPi - covered);
}

}  // namespace

UnionOfBalls AlphaComplex::union_of_balls(double alpha2) const {
  if (std::isnan(alpha2)) throw std::invalid_argument("AlphaComplex::union_of_balls: alpha^2 is NaN");
  UnionOfBalls out;
  const int D = ambient_;
  const std::size_t inputs = points_.size() / static_cast<std::size_t>(std::max(D, 1));
  out.ball_volume.assign(inputs, 0.0);
  out.ball_area.assign(inputs, 0.0);
  if (dimension_ < 0) return out;
  const double a2 = std::ldexp(alpha2, 2 * scale_);
  const auto in = [&](int k, std::size_t i) { return included(static_cast<std::uint32_t>(offsets_[k] + i), alpha2); };
  const auto centre = [&](std::uint32_t id) {
    V3 c{0, 0, 0};
    for (int k = 0; k < D; ++k) c[static_cast<std::size_t>(k)] = points_[static_cast<std::size_t>(D) * id + static_cast<std::size_t>(k)];
    return c;
  };
  const auto r2 = [&](std::uint32_t id) { return (weights_.empty() ? 0.0 : weights_[id]) + a2; };
  // pow_k - pow_i at x (alpha2 cancels): an affine function of x.
  const auto power_gap = [&](std::uint32_t i, std::uint32_t k, const V3& x) {
    const V3 ci = centre(i), ck = centre(k);
    return dot(x - ck, x - ck) - r2(k) - dot(x - ci, x - ci) + r2(i);
  };
  const auto gap_gradient = [&](std::uint32_t i, std::uint32_t k) { return 2.0 * (centre(i) - centre(k)); };
  // The length of the chord foot + t along, |t| <= half, where ball i's power is at most
  // every link vertex's but `skip`'s (the piece of a power edge inside the ball).
  const auto chord = [&](std::uint32_t i, const V3& foot, const V3& along, double half,
                         const std::vector<std::uint32_t>& around, std::uint32_t skip) {
    double lo = -half, top = half;
    for (const std::uint32_t l : around) {
      if (l == skip) continue;
      const double f0 = power_gap(i, l, foot), f1 = dot(gap_gradient(i, l), along);
      if (f1 == 0.0) {
        if (f0 < 0.0) top = lo;
      } else if (f1 > 0.0) {
        lo = std::max(lo, -f0 / f1);
      } else {
        top = std::min(top, -f0 / f1);
      }
    }
    return std::max(0.0, top - lo);
  };

  // Simplices in the complex, and each edge's link (the third vertices of its triangles).
  std::array<std::vector<std::uint32_t>, 4> member;
  for (int k = 0; k <= dimension_; ++k)
    for (std::size_t i = 0; i < counts_[k]; ++i)
      if (in(k, i)) member[static_cast<std::size_t>(k)].push_back(static_cast<std::uint32_t>(i));
  std::unordered_map<std::uint64_t, std::uint32_t> edge_index;
  for (std::size_t x = 0; x < member[1].size(); ++x) {
    const std::uint32_t* e = &vertices_[1][2 * std::size_t{member[1][x]}];
    edge_index.emplace(edge_key(e[0], e[1]), static_cast<std::uint32_t>(x));
  }
  std::vector<std::vector<std::uint32_t>> link(member[1].size());
  if (dimension_ >= 2)
    for (std::size_t t = 0; t < counts_[2]; ++t) {
      const std::uint32_t* v = &vertices_[2][3 * t];
      for (int k = 0; k < 3; ++k) {
        const auto it = edge_index.find(edge_key(v[k], v[(k + 1) % 3]));
        if (it != edge_index.end()) link[it->second].push_back(v[(k + 2) % 3]);
      }
    }

  const double unscale_area = std::ldexp(1.0, -(D - 1) * scale_), unscale_volume = std::ldexp(1.0, -D * scale_);
  if (D == 3) {
    // Exposed area and vector area per sphere, by inclusion-exclusion.
    std::vector<double> area(inputs, 0.0);
    std::vector<V3> vec(inputs, V3{0, 0, 0});
    const auto add = [&](int k, const std::uint32_t* v, double sign) {
      for (int i = 0; i <= k; ++i) {
        const std::uint32_t s = v[i];
        const V3 cs = centre(s);
        const double r2s = r2(s);
        Cap caps[3];
        int m = 0;
        for (int j = 0; j <= k; ++j) {
          if (j == i) continue;
          caps[m] = cap_of(cs, r2s, centre(v[j]), r2(v[j]));
          m += caps[m].eta > -1.0;  // a ball around the whole sphere cuts nothing
        }
        const Patch p = patch(caps, m);
        area[s] += sign * r2s * p.area;
        vec[s] = vec[s] + (sign * r2s) * p.vector;
      }
    };
    for (int k = 0; k <= dimension_; ++k)
      for (const std::uint32_t x : member[static_cast<std::size_t>(k)])
        add(k, &vertices_[static_cast<std::size_t>(k)][static_cast<std::size_t>(k + 1) * x], k % 2 == 0 ? 1.0 : -1.0);
    // Volume: 1/3 of the flux of (x - origin) through the exposed spheres, about the
    // first point (not the far scaled origin: less cancellation).
    const V3 origin = inputs > 0 ? centre(vertices_[0][0]) : V3{0, 0, 0};
    double volume = 0.0;
    for (const std::uint32_t v : member[0]) {
      const std::uint32_t s = vertices_[0][v];
      const double r = std::sqrt(r2(s));
      area[s] = std::max(0.0, area[s]);
      volume += (r * area[s] + dot(centre(s) - origin, vec[s])) / 3.0;
      out.ball_area[s] = area[s] * unscale_area;
      out.area += area[s];
      out.ball_volume[s] = r * area[s] / 3.0;
    }
    out.volume = volume * unscale_volume;
    out.area *= unscale_area;
    // Per ball: the power faces' pieces inside the balls.
    for (std::size_t x = 0; x < member[1].size(); ++x) {
      const std::uint32_t* e = &vertices_[1][2 * std::size_t{member[1][x]}];
      const std::uint32_t i = e[0], j = e[1];
      const V3 ci = centre(i), cj = centre(j);
      const V3 d = cj - ci;
      const double len = norm(d);
      const V3 u = (1.0 / len) * d;
      const double hi = (len * len + r2(i) - r2(j)) / (2.0 * len), hj = len - hi;
      const double rho2 = r2(i) - hi * hi;
      if (rho2 <= 0.0) continue;
      const double rho = std::sqrt(rho2);
      const V3 m = ci + hi * u;
      V3 e1, e2;
      frame(u, e1, e2);
      std::vector<std::pair<double, double>> covered;
      double chords = 0.0;
      const auto& around = link[x];
      for (const std::uint32_t k : around) {
        // g = pow_k - pow_i on the plane: g(m) + G.(y - m), G the in-plane gradient.
        const V3 grad = gap_gradient(i, k);
        const double g0 = power_gap(i, k, m);
        const double g1 = dot(grad, e1), g2 = dot(grad, e2);
        const double glen = std::hypot(g1, g2);
        if (glen == 0.0) continue;
        // Points of the circle inside ball k (g < 0): around the direction -G.
        const double half = kPi - acos_ratio(-g0, rho * glen);
        covered.push_back({std::atan2(-g2, -g1), half});
        // The chord g = 0 inside the disk, clipped to g_l >= 0 for the rest of the link.
        const double dist = g0 / glen;  // from m to the line, positive: m on the face's side
        const double s2 = rho2 - dist * dist;
        if (s2 <= 0.0) continue;
        const V3 foot = m - (g0 / (glen * glen)) * (g1 * e1 + g2 * e2);
        const V3 along = (1.0 / glen) * (-g2 * e1 + g1 * e2);
        chords += dist * chord(i, foot, along, std::sqrt(s2), around, k);
      }
      const double face = 0.5 * (rho * rho * uncovered(covered) + chords);
      out.ball_volume[i] += hi * face / 3.0;
      out.ball_volume[j] += hj * face / 3.0;
    }
    for (double& v : out.ball_volume) v *= unscale_volume;
    return out;
  }

  // The plane: circles, arcs and chords.
  std::vector<double> angle(inputs, 0.0);      // exposed angle per circle
  std::vector<V3> turn(inputs, V3{0, 0, 0});   // integral of the normal over it
  const auto unit_arc = [](double centre_angle, double half) {  // integral of (cos, sin) over the arc
    return V3{2 * std::cos(centre_angle) * std::sin(half), 2 * std::sin(centre_angle) * std::sin(half), 0.0};
  };
  // The arc of circle i inside disk j: centre angle and half-width.
  const auto arc_of = [&](std::uint32_t i, std::uint32_t j) {
    const V3 d = centre(j) - centre(i);
    const double len = norm(d), r = std::sqrt(r2(i));
    const double h = (len * len + r2(i) - r2(j)) / (2.0 * len);
    return std::pair<double, double>{std::atan2(d[1], d[0]), acos_ratio(h, r)};
  };
  for (const std::uint32_t v : member[0]) {
    const std::uint32_t s = vertices_[0][v];
    angle[s] += 2 * kPi;
  }
  for (const std::uint32_t x : member[1]) {
    const std::uint32_t* e = &vertices_[1][2 * std::size_t{x}];
    for (int a = 0; a < 2; ++a) {
      const auto [c, half] = arc_of(e[a], e[1 - a]);
      angle[e[a]] -= 2 * half;
      turn[e[a]] = turn[e[a]] - unit_arc(c, half);
    }
  }
  if (dimension_ == 2)
    for (const std::uint32_t x : member[2]) {
      const std::uint32_t* t = &vertices_[2][3 * std::size_t{x}];
      for (int a = 0; a < 3; ++a) {
        // The arc of circle a inside both other disks.
        const auto [c1, h1] = arc_of(t[a], t[(a + 1) % 3]);
        const auto [c2, h2] = arc_of(t[a], t[(a + 2) % 3]);
        const auto [best_lo, best_hi] = shared_arc(-h1, h1, wrap(c2 - c1), h2);
        if (best_hi <= best_lo) continue;
        angle[t[a]] += best_hi - best_lo;
        turn[t[a]] = turn[t[a]] + unit_arc(c1 + 0.5 * (best_lo + best_hi), 0.5 * (best_hi - best_lo));
      }
    }
  const V3 origin = centre(vertices_[0][0]);
  double area = 0.0;
  for (const std::uint32_t v : member[0]) {
    const std::uint32_t s = vertices_[0][v];
    const double r = std::sqrt(r2(s));
    angle[s] = std::max(0.0, angle[s]);
    area += 0.5 * (r * r * angle[s] + r * dot(centre(s) - origin, turn[s]));
    out.ball_area[s] = r * angle[s] * unscale_area;
    out.area += r * angle[s];
    out.ball_volume[s] = 0.5 * r * r * angle[s];
  }
  out.volume = area * unscale_volume;
  out.area *= unscale_area;
  // Per disk: the chords of the power edges inside it.
  for (std::size_t x = 0; x < member[1].size(); ++x) {
    const std::uint32_t* e = &vertices_[1][2 * std::size_t{member[1][x]}];
    const std::uint32_t i = e[0], j = e[1];
    const V3 ci = centre(i), d = centre(j) - ci;
    const double len = norm(d);
    const V3 u = (1.0 / len) * d;
    const double hi = (len * len + r2(i) - r2(j)) / (2.0 * len), hj = len - hi;
    const double s2 = r2(i) - hi * hi;
    if (s2 <= 0.0) continue;
    const V3 foot = ci + hi * u, along{-u[1], u[0], 0.0};
    const double length = chord(i, foot, along, std::sqrt(s2), link[x], kNone);
    out.ball_volume[i] += 0.5 * hi * length;
    out.ball_volume[j] += 0.5 * hj * length;
  }
  for (double& v : out.ball_volume) v *= unscale_volume;
  return out;
}

}  // namespace tessera
