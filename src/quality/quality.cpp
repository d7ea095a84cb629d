// The optimality measures of quality.hpp, per triangle from its side lengths, area and
// circumcentre, computed relative to the triangle's first corner.
#include "tessera/quality.hpp"

#include <algorithm>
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
};

Triangle measure(const double* p0, const double* p1, const double* p2) {
  const double* p[3] = {p0, p1, p2};
  Triangle t{};
  double e[3][2];  // side opposite corner i: from p[i+1] to p[i+2]
  for (int i = 0; i < 3; ++i) {
    e[i][0] = p[(i + 2) % 3][0] - p[(i + 1) % 3][0];
    e[i][1] = p[(i + 2) % 3][1] - p[(i + 1) % 3][1];
    t.side2[i] = e[i][0] * e[i][0] + e[i][1] * e[i][1];
  }
  for (int i = 0; i < 3; ++i) {
    // At corner i, between the sides to the other two corners.
    const double ux = p[(i + 1) % 3][0] - p[i][0], uy = p[(i + 1) % 3][1] - p[i][1];
    const double vx = p[(i + 2) % 3][0] - p[i][0], vy = p[(i + 2) % 3][1] - p[i][1];
    t.angle[i] = std::atan2(std::abs(ux * vy - uy * vx), ux * vx + uy * vy);
  }
  const double ax = p1[0] - p0[0], ay = p1[1] - p0[1], bx = p2[0] - p0[0], by = p2[1] - p0[1];
  const double cross = ax * by - ay * bx;
  t.area = 0.5 * cross;
  const double a2 = ax * ax + ay * ay, b2 = bx * bx + by * by;
  const double cx = (by * a2 - ay * b2) / (2 * cross), cy = (ax * b2 - bx * a2) / (2 * cross);
  t.circumradius = std::hypot(cx, cy);
  const double gx = (ax + bx) / 3 - cx, gy = (ay + by) / 3 - cy;
  t.centroid_to_circumcentre2 = gx * gx + gy * gy;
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
    const double shortest = std::sqrt(std::min({t.side2[0], t.side2[1], t.side2[2]}));
    q.radius_edge_ratios.push_back(r / shortest);
    q.sum_circumradii += r;
    // Inradius: area / semiperimeter.
    q.sum_inradii += t.area / (0.5 * (std::sqrt(t.side2[0]) + std::sqrt(t.side2[1]) + std::sqrt(t.side2[2])));
    q.harmonic_index += s2 / t.area;
    q.rajan += s2 * t.area;
    q.voronoi_functional += t.area * (s2 - 4 * r * r);
    q.d_functional += t.centroid_to_circumcentre2 * t.area;
    q.cra1 += r * t.area;
    q.cra2 += r * r * t.area;
    // The smallest enclosing circle: the circumcircle, or for an obtuse triangle the circle
    // on its longest side.
    const double longest2 = std::max({t.side2[0], t.side2[1], t.side2[2]});
    const bool obtuse = 2 * longest2 > s2;
    q.max_enclosing_radius = std::max(q.max_enclosing_radius, obtuse ? 0.5 * std::sqrt(longest2) : r);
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
