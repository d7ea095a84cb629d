// The optimality measures of quality.hpp, per triangle from its side lengths, area and
// circumcentre, computed relative to the triangle's first corner.
#include "tessera/quality.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>

#include "tessera/delaunay2.hpp"
#include "tessera/error.hpp"
#include "tessera/predicates.hpp"

namespace tessera {
namespace {

struct Triangle {
  double side2[3];  // squared length of the side opposite corner i
  double angle[3];  // at corner i, radians
  double area;
  double circumradius;
  double centroid_to_circumcentre2;
  // Scale-free, or computed before scaling back so that nothing underflows: the harmonic
  // index term, the radius-edge ratio, the inradius, the smallest enclosing radius.
  double harmonic, radius_edge, inradius, enclosing_radius;
};

Triangle measure(const double* q0, const double* q1, const double* q2) {
  // Relative to the first corner and scaled by a power of two to about unit size, so that
  // angles and ratios come out right at 1e+-200 too; lengths and areas are scaled back.
  const double d[2][2] = {{q1[0] - q0[0], q1[1] - q0[1]}, {q2[0] - q0[0], q2[1] - q0[1]}};
  const double extent = std::max({std::abs(d[0][0]), std::abs(d[0][1]), std::abs(d[1][0]), std::abs(d[1][1])});
  const int shift = -std::ilogb(extent);
  const double o[2] = {0.0, 0.0};
  const double s1[2] = {std::ldexp(d[0][0], shift), std::ldexp(d[0][1], shift)};
  const double s2[2] = {std::ldexp(d[1][0], shift), std::ldexp(d[1][1], shift)};
  const double* p[3] = {o, s1, s2};
  Triangle t{};
  for (int i = 0; i < 3; ++i) {
    // The side opposite corner i, from p[i+1] to p[i+2].
    const double ex = p[(i + 2) % 3][0] - p[(i + 1) % 3][0], ey = p[(i + 2) % 3][1] - p[(i + 1) % 3][1];
    t.side2[i] = ex * ex + ey * ey;
    // The angle at corner i, between the sides to the other two corners.
    const double ux = p[(i + 1) % 3][0] - p[i][0], uy = p[(i + 1) % 3][1] - p[i][1];
    const double vx = p[(i + 2) % 3][0] - p[i][0], vy = p[(i + 2) % 3][1] - p[i][1];
    t.angle[i] = std::atan2(std::abs(ux * vy - uy * vx), ux * vx + uy * vy);
  }
  const double ax = s1[0], ay = s1[1], bx = s2[0], by = s2[1];
  const double cross = ax * by - ay * bx;
  t.area = 0.5 * cross;
  const double a2 = ax * ax + ay * ay, b2 = bx * bx + by * by;
  const double cx = (by * a2 - ay * b2) / (2 * cross), cy = (ax * b2 - bx * a2) / (2 * cross);
  t.circumradius = std::hypot(cx, cy);
  const double gx = (ax + bx) / 3 - cx, gy = (ay + by) / 3 - cy;
  t.centroid_to_circumcentre2 = gx * gx + gy * gy;
  const double sum2 = t.side2[0] + t.side2[1] + t.side2[2];
  const double longest2 = std::max({t.side2[0], t.side2[1], t.side2[2]});
  t.harmonic = sum2 / t.area;
  t.radius_edge = t.circumradius / std::sqrt(std::min({t.side2[0], t.side2[1], t.side2[2]}));
  t.inradius = std::ldexp(t.area / (0.5 * (std::sqrt(t.side2[0]) + std::sqrt(t.side2[1]) + std::sqrt(t.side2[2]))), -shift);
  // The smallest enclosing circle: the circumcircle, or for an obtuse triangle the circle on
  // its longest side.
  t.enclosing_radius = std::ldexp(2 * longest2 > sum2 ? 0.5 * std::sqrt(longest2) : t.circumradius, -shift);
  // Back to the data's scale (infinite only where the true value is beyond the doubles).
  for (double& v : t.side2) v = std::ldexp(v, -2 * shift);
  t.area = std::ldexp(t.area, -2 * shift);
  t.circumradius = std::ldexp(t.circumradius, -shift);
  t.centroid_to_circumcentre2 = std::ldexp(t.centroid_to_circumcentre2, -2 * shift);
  return t;
}

template <class F>
void for_each_triangle(std::span<const double> xy, std::span<const std::uint32_t> triangles, F&& f) {
  if (triangles.size() % 3 != 0)
    throw InputError("triangles need three vertex indices each, got " + std::to_string(triangles.size()));
  const std::size_t n = xy.size() / 2;
  for (std::size_t k = 0; k < triangles.size(); k += 3) {
    const std::uint32_t* c = &triangles[k];
    for (int i = 0; i < 3; ++i)
      if (c[i] >= n)
        throw InputError("triangle " + std::to_string(k / 3) + ": vertex " + std::to_string(c[i]) +
                         " is not one of the " + std::to_string(n) + " points");
    const double* a = &xy[2 * std::size_t{c[0]}];
    const double* b = &xy[2 * std::size_t{c[1]}];
    const double* d = &xy[2 * std::size_t{c[2]}];
    if (orient2d(a, b, d) <= 0) throw InputError("triangle " + std::to_string(k / 3) + " is not counter-clockwise");
    f(measure(a, b, d));
  }
}

}  // namespace

TriangulationQuality triangulation_quality(std::span<const double> xy, std::span<const std::uint32_t> triangles) {
  TriangulationQuality q;
  constexpr double kDegrees = 180.0 / std::numbers::pi;
  for_each_triangle(xy, triangles, [&](const Triangle& t) {
    ++q.triangles;
    const double s2 = t.side2[0] + t.side2[1] + t.side2[2];
    const double r = t.circumradius;
    for (const double a : t.angle) q.angles.push_back(a * kDegrees);
    q.circumradii.push_back(r);
    q.radius_edge_ratios.push_back(t.radius_edge);
    q.sum_circumradii += r;
    q.sum_inradii += t.inradius;
    q.harmonic_index += t.harmonic;
    q.rajan += s2 * t.area;
    q.voronoi_functional += t.area * (s2 - 4 * r * r);
    q.d_functional += t.centroid_to_circumcentre2 * t.area;
    q.cra1 += r * t.area;
    q.cra2 += r * r * t.area;
    q.max_enclosing_radius = std::max(q.max_enclosing_radius, t.enclosing_radius);
    q.area += t.area;
  });
  std::sort(q.angles.begin(), q.angles.end());
  std::sort(q.circumradii.begin(), q.circumradii.end());
  std::sort(q.radius_edge_ratios.begin(), q.radius_edge_ratios.end());
  if (!q.angles.empty()) {
    q.min_angle = q.angles.front();
    q.max_angle = q.angles.back();
  }
  return q;
}

TriangulationQuality triangulation_quality(const Delaunay2& dt) {
  return triangulation_quality(dt.points(), dt.triangles());
}

double circumradius_power_sum(std::span<const double> xy, std::span<const std::uint32_t> triangles, double a) {
  double sum = 0.0;
  for_each_triangle(xy, triangles, [&](const Triangle& t) { sum += std::pow(t.circumradius, a); });
  return sum;
}

double cra_functional(std::span<const double> xy, std::span<const std::uint32_t> triangles, double alpha) {
  double sum = 0.0;
  for_each_triangle(xy, triangles, [&](const Triangle& t) { sum += std::pow(t.circumradius, alpha) * t.area; });
  return sum;
}

double roughness(std::span<const double> xy, std::span<const std::uint32_t> triangles, std::span<const double> z) {
  if (z.size() != xy.size() / 2)
    throw InputError("roughness: " + std::to_string(z.size()) + " heights for " + std::to_string(xy.size() / 2) + " points");
  for_each_triangle(xy, triangles, [](const Triangle&) {});  // the same checks as the others
  double sum = 0.0;
  for (std::size_t k = 0; k + 2 < triangles.size(); k += 3) {
    const std::uint32_t* c = &triangles[k];
    const double* p0 = &xy[2 * std::size_t{c[0]}];
    const double* p1 = &xy[2 * std::size_t{c[1]}];
    const double* p2 = &xy[2 * std::size_t{c[2]}];
    const double ax = p1[0] - p0[0], ay = p1[1] - p0[1], bx = p2[0] - p0[0], by = p2[1] - p0[1];
    const double fa = z[c[1]] - z[c[0]], fb = z[c[2]] - z[c[0]];
    const double det = ax * by - ay * bx;
    const double gx = (fa * by - fb * ay) / det, gy = (fb * ax - fa * bx) / det;
    sum += 0.5 * det * (gx * gx + gy * gy);
  }
  return sum;
}

namespace {

// The smallest sphere enclosing points p[0..k) (k <= 4), relative coordinates about unit
// size: the smallest of the spheres through 2, 3 or 4 of them (diametral, equatorial, or
// circumscribed) that holds all of them.
double smallest_enclosing_radius(const std::array<std::array<double, 3>, 4>& p) {
  auto sub = [](const std::array<double, 3>& a, const std::array<double, 3>& b) {
    return std::array<double, 3>{a[0] - b[0], a[1] - b[1], a[2] - b[2]};
  };
  auto dot = [](const std::array<double, 3>& a, const std::array<double, 3>& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; };
  auto cross = [](const std::array<double, 3>& a, const std::array<double, 3>& b) {
    return std::array<double, 3>{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
  };
  double best = INFINITY;
  auto consider = [&](const std::array<double, 3>& centre, double radius) {
    for (const auto& q : p) {
      const auto d = sub(q, centre);
      if (std::sqrt(dot(d, d)) > radius * (1 + 1e-12)) return;
    }
    best = std::min(best, radius);
  };
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j) {
      const std::array<double, 3> m = {(p[i][0] + p[j][0]) / 2, (p[i][1] + p[j][1]) / 2, (p[i][2] + p[j][2]) / 2};
      const auto d = sub(p[i], m);
      consider(m, std::sqrt(dot(d, d)));
    }
  for (int skip = 0; skip < 4; ++skip) {
    // The circumcircle of the other three: a + (|u|^2 (v x n) + |v|^2 (n x u)) / (2 |n|^2), n = u x v.
    int k[3], m = 0;
    for (int i = 0; i < 4; ++i)
      if (i != skip) k[m++] = i;
    const auto u = sub(p[k[1]], p[k[0]]), v = sub(p[k[2]], p[k[0]]);
    const auto n = cross(u, v);
    const double n2 = dot(n, n);
    if (n2 == 0) continue;
    const auto a = cross(v, n), b = cross(n, u);
    const double uu = dot(u, u), vv = dot(v, v);
    const std::array<double, 3> c = {p[k[0]][0] + (uu * a[0] + vv * b[0]) / (2 * n2),
                                     p[k[0]][1] + (uu * a[1] + vv * b[1]) / (2 * n2),
                                     p[k[0]][2] + (uu * a[2] + vv * b[2]) / (2 * n2)};
    const auto r = sub(p[k[0]], c);
    consider(c, std::sqrt(dot(r, r)));
  }
  {
    // The circumsphere: solve 2 [u v w]^T x = (|u|^2, |v|^2, |w|^2) by Cramer's rule.
    const auto u = sub(p[1], p[0]), v = sub(p[2], p[0]), w = sub(p[3], p[0]);
    const double det = dot(u, cross(v, w));
    if (det != 0) {
      const auto vw = cross(v, w), wu = cross(w, u), uv = cross(u, v);
      const double uu = dot(u, u), vv = dot(v, v), ww = dot(w, w);
      const std::array<double, 3> x = {(uu * vw[0] + vv * wu[0] + ww * uv[0]) / (2 * det),
                                       (uu * vw[1] + vv * wu[1] + ww * uv[1]) / (2 * det),
                                       (uu * vw[2] + vv * wu[2] + ww * uv[2]) / (2 * det)};
      consider({p[0][0] + x[0], p[0][1] + x[1], p[0][2] + x[2]}, std::sqrt(dot(x, x)));
    }
  }
  return best;
}

}  // namespace

double max_enclosing_radius(std::span<const double> xyz, std::span<const std::uint32_t> tetrahedra) {
  const std::size_t n = xyz.size() / 3;
  double largest = 0.0;
  for (std::size_t t = 0; t + 3 < tetrahedra.size(); t += 4) {
    for (int i = 0; i < 4; ++i)
      if (tetrahedra[t + i] >= n)
        throw InputError("tetrahedron " + std::to_string(t / 4) + ": vertex " + std::to_string(tetrahedra[t + i]) +
                         " is not one of the " + std::to_string(n) + " points");
    // Relative to the first corner, scaled by a power of two to about unit size.
    const double* o = &xyz[3 * std::size_t{tetrahedra[t]}];
    double extent = 0.0;
    std::array<std::array<double, 3>, 4> p{};
    for (int i = 0; i < 4; ++i)
      for (int k = 0; k < 3; ++k) {
        p[i][k] = xyz[3 * std::size_t{tetrahedra[t + i]} + k] - o[k];
        extent = std::max(extent, std::abs(p[i][k]));
      }
    if (extent == 0) continue;
    const int shift = -std::ilogb(extent);
    for (auto& q : p)
      for (double& x : q) x = std::ldexp(x, shift);
    largest = std::max(largest, std::ldexp(smallest_enclosing_radius(p), -shift));
  }
  return largest;
}

int compare_lexicographic(std::span<const double> a, std::span<const double> b, double tolerance) {
  const std::size_t n = std::min(a.size(), b.size());
  for (std::size_t i = 0; i < n; ++i) {
    const double scale = std::max(std::abs(a[i]), std::abs(b[i]));
    if (std::abs(a[i] - b[i]) <= tolerance * scale) continue;
    return a[i] < b[i] ? -1 : 1;
  }
  return a.size() == b.size() ? 0 : a.size() < b.size() ? -1 : 1;
}

}  // namespace tessera
