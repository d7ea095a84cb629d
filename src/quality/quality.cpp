// The optimality measures of quality.hpp, per triangle from its side lengths, area and
// circumcenter, computed relative to the triangle's first corner.
#include "tessera/quality.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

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
  double centroid_to_circumcenter2;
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
  t.centroid_to_circumcenter2 = gx * gx + gy * gy;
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
  t.centroid_to_circumcenter2 = std::ldexp(t.centroid_to_circumcenter2, -2 * shift);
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
    q.d_functional += t.centroid_to_circumcenter2 * t.area;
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

// The smallest ball enclosing k <= 13 points in d dimensions (relative coordinates of about
// unit size, point i at p[d*i ..]): the smallest of the balls through some of them, centerd
// in their affine hull, that holds all of them. That ball is the circumscribed ball of its
// support (the points on its boundary, whose hull holds its center), so trying every subset
// finds it; subsets that are affinely dependent have no such ball and are skipped.
class EnclosingBall {
public:
  EnclosingBall(int dimension, int points) : d_(dimension), k_(points) {}

  double radius(const double* p) {
    double best = INFINITY;
    for (unsigned subset = 1; subset < (1u << k_); ++subset) {
      if ((subset & (subset - 1)) == 0) continue;  // one point
      members_.clear();
      for (int i = 0; i < k_; ++i)
        if (subset >> i & 1) members_.push_back(i);
      if (!circumcenter(p)) continue;
      double r2 = 0;
      for (int k = 0; k < d_; ++k) r2 += (center_[k] - p[d_ * members_[0] + k]) * (center_[k] - p[d_ * members_[0] + k]);
      const double r = std::sqrt(r2);
      if (!(r < best)) continue;
      bool holds = true;
      for (int i = 0; i < k_ && holds; ++i) {
        double q2 = 0;
        for (int k = 0; k < d_; ++k) q2 += (center_[k] - p[d_ * i + k]) * (center_[k] - p[d_ * i + k]);
        holds = std::sqrt(q2) <= r * (1 + 1e-12);
      }
      if (holds) best = r;
    }
    return best;
  }

private:
  // The center of the members' circumscribed ball in their affine hull:
  // p0 + sum_j x_j (p_j - p0) with G x = diag(G) / 2, G the Gram matrix of the p_j - p0.
  bool circumcenter(const double* p) {
    const int m = static_cast<int>(members_.size()) - 1;
    const double* o = p + d_ * members_[0];
    edges_.assign(static_cast<std::size_t>(m * d_), 0.0);
    for (int j = 0; j < m; ++j)
      for (int k = 0; k < d_; ++k) edges_[j * d_ + k] = p[d_ * members_[j + 1] + k] - o[k];
    gram_.assign(static_cast<std::size_t>(m * (m + 1)), 0.0);  // m rows, right-hand side last
    double largest = 0;
    for (int i = 0; i < m; ++i) {
      for (int j = 0; j < m; ++j) {
        double g = 0;
        for (int k = 0; k < d_; ++k) g += edges_[i * d_ + k] * edges_[j * d_ + k];
        gram_[i * (m + 1) + j] = g;
      }
      gram_[i * (m + 1) + m] = 0.5 * gram_[i * (m + 1) + i];
      largest = std::max(largest, gram_[i * (m + 1) + i]);
    }
    // Gaussian elimination with partial pivoting; a tiny pivot means affinely dependent.
    for (int c = 0; c < m; ++c) {
      int pivot = c;
      for (int r = c + 1; r < m; ++r)
        if (std::abs(gram_[r * (m + 1) + c]) > std::abs(gram_[pivot * (m + 1) + c])) pivot = r;
      if (!(std::abs(gram_[pivot * (m + 1) + c]) > 1e-13 * largest)) return false;
      for (int k = 0; k <= m; ++k) std::swap(gram_[c * (m + 1) + k], gram_[pivot * (m + 1) + k]);
      for (int r = c + 1; r < m; ++r) {
        const double f = gram_[r * (m + 1) + c] / gram_[c * (m + 1) + c];
        for (int k = c; k <= m; ++k) gram_[r * (m + 1) + k] -= f * gram_[c * (m + 1) + k];
      }
    }
    center_.assign(o, o + d_);
    for (int c = m - 1; c >= 0; --c) {
      double x = gram_[c * (m + 1) + m];
      for (int k = c + 1; k < m; ++k) x -= gram_[c * (m + 1) + k] * gram_[k * (m + 1) + m];
      x /= gram_[c * (m + 1) + c];
      gram_[c * (m + 1) + m] = x;
      for (int k = 0; k < d_; ++k) center_[k] += x * edges_[c * d_ + k];
    }
    return true;
  }

  int d_, k_;
  std::vector<int> members_;
  std::vector<double> edges_, gram_, center_;
};

}  // namespace

double max_enclosing_radius(std::span<const double> coordinates, std::span<const std::uint32_t> simplices, int dimension) {
  if (dimension < 1 || dimension > 12)
    throw InputError("max_enclosing_radius: the dimension must be 1 to 12, not " + std::to_string(dimension));
  const auto d = static_cast<std::size_t>(dimension);
  const std::size_t n = coordinates.size() / d, k = d + 1;
  EnclosingBall ball(dimension, dimension + 1);
  std::vector<double> p(k * d);
  double largest = 0.0;
  for (std::size_t t = 0; t + d < simplices.size(); t += k) {
    for (std::size_t i = 0; i < k; ++i)
      if (simplices[t + i] >= n)
        throw InputError("simplex " + std::to_string(t / k) + ": vertex " + std::to_string(simplices[t + i]) +
                         " is not one of the " + std::to_string(n) + " points");
    // Relative to the first corner, scaled by a power of two to about unit size.
    const double* o = &coordinates[d * simplices[t]];
    double extent = 0.0;
    for (std::size_t i = 0; i < k; ++i)
      for (std::size_t c = 0; c < d; ++c) {
        p[i * d + c] = coordinates[d * simplices[t + i] + c] - o[c];
        extent = std::max(extent, std::abs(p[i * d + c]));
      }
    if (extent == 0) continue;
    const int shift = -std::ilogb(extent);
    for (double& x : p) x = std::ldexp(x, shift);
    largest = std::max(largest, std::ldexp(ball.radius(p.data()), -shift));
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
