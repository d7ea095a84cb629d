// Voronoi2 and clip_cells on generated inputs: the clipped cells partition the clip region,
// contain their sites and centroids, have symmetric neighbours; the Voronoi vertices are
// equidistant from their triangle's sites and the rays leave the hull. The power cells of
// Regular2 the same, with power distances, hidden points' cells empty.
#include <gmpxx.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <set>

#include "point_sets.hpp"
#include "tessera/delaunay2.hpp"
#include "tessera/error.hpp"
#include "tessera/predicates.hpp"
#include "tessera/regular2.hpp"
#include "tessera/voronoi2.hpp"

namespace tessera::test {
namespace {

struct Box {
  double xmin, ymin, xmax, ymax;
};

// The bounding box of the points, grown by a tenth of its size on every side.
Box box_around(std::span<const double> xy) {
  Box b{xy[0], xy[1], xy[0], xy[1]};
  for (std::size_t i = 0; i < xy.size(); i += 2) {
    b.xmin = std::min(b.xmin, xy[i]);
    b.xmax = std::max(b.xmax, xy[i]);
    b.ymin = std::min(b.ymin, xy[i + 1]);
    b.ymax = std::max(b.ymax, xy[i + 1]);
  }
  const double margin = 0.1 * std::max(b.xmax - b.xmin, b.ymax - b.ymin);
  return {b.xmin - margin, b.ymin - margin, b.xmax + margin, b.ymax + margin};
}

std::vector<double> box_polygon(const Box& b) {
  return {b.xmin, b.ymin, b.xmax, b.ymin, b.xmax, b.ymax, b.xmin, b.ymax};
}

// A regular 12-gon around the box's center, through the box's corners' circle: the points
// near the corners of the box lie outside it.
std::vector<double> dodecagon(const Box& b) {
  const double cx = 0.5 * b.xmin + 0.5 * b.xmax, cy = 0.5 * b.ymin + 0.5 * b.ymax;
  const double r = 0.5 * std::max(b.xmax - b.xmin, b.ymax - b.ymin);
  std::vector<double> p;
  for (int k = 0; k < 12; ++k) {
    const double a = 2 * std::numbers::pi * k / 12 + 0.1;
    p.push_back(cx + r * std::cos(a));
    p.push_back(cy + r * std::sin(a));
  }
  return p;
}

// Polygon measurements in units of `unit` (a power of two near the data's size) relative to
// `origin`, in long double: what the tests compare must not under- or overflow at 1e-200
// or 1e200.
struct Frame {
  double origin[2];
  int exponent;
  long double x(double v) const { return std::ldexp(static_cast<long double>(v) - origin[0], -exponent); }
  long double y(double v) const { return std::ldexp(static_cast<long double>(v) - origin[1], -exponent); }
};

Frame frame_of(const std::vector<double>& region) {
  double lo[2] = {region[0], region[1]}, hi[2] = {region[0], region[1]};
  for (std::size_t k = 0; k < region.size(); k += 2)
    for (int a = 0; a < 2; ++a) {
      lo[a] = std::min(lo[a], region[k + a]);
      hi[a] = std::max(hi[a], region[k + a]);
    }
  return {{0.5 * lo[0] + 0.5 * hi[0], 0.5 * lo[1] + 0.5 * hi[1]},
          std::ilogb(std::max(hi[0] - lo[0], hi[1] - lo[1]))};
}

long double polygon_area(std::span<const double> xy, const Frame& f) {
  long double twice = 0;
  const std::size_t m = xy.size() / 2;
  for (std::size_t k = 0; k < m; ++k) {
    const std::size_t l = (k + 1) % m;
    twice += f.x(xy[2 * k]) * f.y(xy[2 * l + 1]) - f.x(xy[2 * l]) * f.y(xy[2 * k + 1]);
  }
  return twice / 2;
}

// Whether p is in the convex polygon, up to `tolerance` (in frame units) from its edges.
bool in_convex(std::span<const double> xy, const double* p, const Frame& f, long double tolerance) {
  const std::size_t m = xy.size() / 2;
  const long double px = f.x(p[0]), py = f.y(p[1]);
  for (std::size_t k = 0; k < m; ++k) {
    const std::size_t l = (k + 1) % m;
    const long double ax = f.x(xy[2 * k]), ay = f.y(xy[2 * k + 1]);
    const long double ex = f.x(xy[2 * l]) - ax, ey = f.y(xy[2 * l + 1]) - ay;
    const long double length = std::hypot(ex, ey);
    if (length == 0) continue;
    if ((ex * (py - ay) - ey * (px - ax)) / length < -tolerance) return false;
  }
  return true;
}

// Whether p is in the polygon (winding number), or within `tolerance` of its boundary. A
// cell need not be exactly convex: the circumcenters of nearly cocircular points carry
// rounding errors that make tiny zigzags, whose edges' lines say nothing about far points.
bool contains(std::span<const double> xy, const double* p, const Frame& f, long double tolerance) {
  const std::size_t m = xy.size() / 2;
  if (m == 0) return false;
  const long double px = f.x(p[0]), py = f.y(p[1]);
  int winding = 0;
  long double nearest = std::numeric_limits<long double>::infinity();
  for (std::size_t k = 0; k < m; ++k) {
    const std::size_t l = (k + 1) % m;
    const long double ax = f.x(xy[2 * k]) - px, ay = f.y(xy[2 * k + 1]) - py;
    const long double bx = f.x(xy[2 * l]) - px, by = f.y(xy[2 * l + 1]) - py;
    const long double cross = ax * by - ay * bx;
    if (ay <= 0 && by > 0 && cross > 0) ++winding;
    if (ay > 0 && by <= 0 && cross < 0) --winding;
    const long double ex = bx - ax, ey = by - ay, e2 = ex * ex + ey * ey;
    const long double t = e2 > 0 ? std::clamp(-(ax * ex + ay * ey) / e2, 0.0L, 1.0L) : 0.0L;
    nearest = std::min(nearest, std::hypot(ax + t * ex, ay + t * ey));
  }
  return winding != 0 || nearest <= tolerance;
}

// The largest magnitude among the coordinates: absolute rounding is relative to it.
double magnitude(std::span<const double> xy) {
  double m = 0;
  for (double v : xy) m = std::max(m, std::abs(v));
  return m;
}

// Every property of the issue on one clip region (a box or a convex polygon). With weights
// (power cells): distances are power distances, and the site need not lie in its cell.
void check_cells(std::span<const double> points, const ClippedCells2& cells, const std::vector<double>& region,
                 const std::string& what, bool compare_library_area, std::span<const double> weights = {}) {
  const std::size_t n = points.size() / 2;
  ASSERT_EQ(cells.size(), n) << what;
  ASSERT_EQ(cells.offsets.size(), n + 1) << what;
  ASSERT_EQ(cells.neighbor_offsets.size(), n + 1) << what;
  ASSERT_EQ(cells.centroid.size(), 2 * n) << what;
  const Frame f = frame_of(region);
  const long double region_area = polygon_area(region, f);
  // Tolerance, in frame units: relative 1e-9 of the region, plus the rounding of absolute
  // coordinates (near 1e6 an ulp is 1e-10, as large as the whole data set there).
  const double ulp = std::max(magnitude(region), magnitude(points)) * 0x1p-52;
  const long double tolerance = 1e-9L + 16 * std::ldexp(static_cast<long double>(ulp), -f.exponent);

  long double sum = 0;
  long double library_sum = 0;
  const double scale = std::ldexp(1.0, f.exponent);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t r = cells.representative[i];
    const auto poly = cells.cell_xy(i);
    const double* site = &points[2 * i];
    if (r != i) {
      // Duplicates: the very same cell as their representative.
      ASSERT_LT(r, i);
      EXPECT_TRUE(std::equal(poly.begin(), poly.end(), cells.cell_xy(r).begin(), cells.cell_xy(r).end()))
          << what << ": duplicate " << i;
      const auto a = cells.cell_neighbors(i), b = cells.cell_neighbors(r);
      EXPECT_TRUE(std::equal(a.begin(), a.end(), b.begin(), b.end())) << what;
      EXPECT_EQ(cells.area[i], cells.area[r]) << what;
      continue;
    }
    const long double a = polygon_area(poly, f);
    EXPECT_GE(a, -tolerance * tolerance) << what << ": cell " << i;
    sum += a;
    library_sum += cells.area[i];
    if (compare_library_area) {
      EXPECT_NEAR(cells.area[i] / (scale * scale), static_cast<double>(a), 1e-9 * static_cast<double>(region_area))
          << what << ": cell " << i;
    }
    // The site is in its cell whenever it is in the region (Voronoi cells).
    if (weights.empty() && in_convex(region, site, f, 0)) {
      EXPECT_TRUE(contains(poly, site, f, tolerance)) << what << ": site " << i << " not in its cell";
    }
    // The cell is the right region: its vertices are nearest to its site (a sample of the
    // cells against every site). Power cells: the power distance, as a length (the root of
    // its excess over the least possible value, so that the tolerance reads the same).
    if (i % 23 == 0) {
      long double least = 0;
      for (std::size_t j = 0; j < weights.size(); ++j)
        least = std::max(least, std::ldexp(static_cast<long double>(weights[j]), -2 * f.exponent));
      for (std::size_t k = 0; k < poly.size(); k += 2) {
        auto distance = [&](std::size_t j) {
          const long double dx = f.x(poly[k]) - f.x(points[2 * j]), dy = f.y(poly[k + 1]) - f.y(points[2 * j + 1]);
          if (weights.empty()) return std::hypot(dx, dy);
          return std::sqrt(dx * dx + dy * dy - std::ldexp(static_cast<long double>(weights[j]), -2 * f.exponent) + least);
        };
        const long double own = distance(i);
        for (std::size_t j = 0; j < n; ++j)
          if (distance(j) + tolerance < own) {
            ADD_FAILURE() << what << ": a vertex of cell " << i << " is nearer to site " << j;
            break;
          }
      }
    }
    if (!poly.empty()) {
      EXPECT_TRUE(contains(poly, &cells.centroid[2 * i], f, tolerance)) << what << ": centroid of " << i;
      EXPECT_TRUE(in_convex(region, &cells.centroid[2 * i], f, tolerance)) << what << ": centroid of " << i;
      for (std::size_t k = 0; k < poly.size(); k += 2)
        EXPECT_TRUE(in_convex(region, &poly[k], f, tolerance)) << what << ": vertex of " << i;
    }
    // Symmetric neighbours, between representatives, never the cell itself.
    for (std::uint32_t j : cells.cell_neighbors(i)) {
      ASSERT_LT(j, n) << what;
      EXPECT_EQ(cells.representative[j], j) << what;
      EXPECT_NE(j, i) << what;
      const auto back = cells.cell_neighbors(j);
      EXPECT_NE(std::find(back.begin(), back.end(), static_cast<std::uint32_t>(i)), back.end())
          << what << ": " << i << " -> " << j << " but not back";
    }
  }
  // The partition: the cells' areas add up to the region's. On a box's sides the cut points
  // are exact (one coordinate is the bound); on a slanted side they are rounded to doubles,
  // which moves the outline the cells tile by up to an ulp of the coordinates.
  const bool box = region.size() == 8 && region[1] == region[3] && region[2] == region[4] &&
                   region[5] == region[7] && region[6] == region[0];
  long double perimeter = 0;
  for (std::size_t k = 0; k < region.size(); k += 2) {
    const std::size_t l = (k + 2) % region.size();
    perimeter += std::hypot(f.x(region[l]) - f.x(region[k]), f.y(region[l + 1]) - f.y(region[k + 1]));
  }
  const double outline = box ? 0.0
                             : static_cast<double>(2 * std::ldexp(static_cast<long double>(ulp), -f.exponent) *
                                                   perimeter / region_area);
  EXPECT_NEAR(static_cast<double>(sum / region_area), 1.0, 1e-12 + outline) << what;
  if (compare_library_area) {
    EXPECT_NEAR(static_cast<double>(library_sum / (static_cast<long double>(scale) * scale) / region_area), 1.0,
                1e-12 + outline)
        << what;
  }
}

// Whether the library's own area values can be compared (areas representable in doubles).
bool areas_representable(const Box& b) {
  const double s = std::max(b.xmax - b.xmin, b.ymax - b.ymin);
  return s > 1e-140 && s < 1e140;
}

TEST(Voronoi2, SquareGivesFourQuadrants) {
  const Delaunay2 dt(std::vector<double>{-1, -1, 1, -1, 1, 1, -1, 1});
  const Voronoi2 vd(dt);
  ASSERT_EQ(vd.vertices().size(), 4u);
  // Both triangles have the circumcenter (0, 0), bit for bit.
  for (double c : vd.vertices()) EXPECT_EQ(c, 0.0);
  EXPECT_EQ(vd.edges().size(), 5u);
  const ClippedCells2 cells = clip_cells(dt, -2, -2, 2, 2);
  const double expected_centroid[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_DOUBLE_EQ(cells.area[i], 4.0);
    EXPECT_DOUBLE_EQ(cells.centroid[2 * i], expected_centroid[i][0]);
    EXPECT_DOUBLE_EQ(cells.centroid[2 * i + 1], expected_centroid[i][1]);
    EXPECT_EQ(cells.cell_xy(i).size(), 8u);
    // The diagonal neighbour shares only the center: two Voronoi neighbours each.
    std::set<std::uint32_t> nb(cells.cell_neighbors(i).begin(), cells.cell_neighbors(i).end());
    EXPECT_EQ(nb, (std::set<std::uint32_t>{static_cast<std::uint32_t>((i + 1) % 4),
                                            static_cast<std::uint32_t>((i + 3) % 4)}));
  }
  // The cell of (-1, -1) is the square [-2, 0]^2, counter-clockwise.
  std::vector<std::pair<double, double>> v;
  const auto c0 = cells.cell_xy(0);
  for (std::size_t k = 0; k < c0.size(); k += 2) v.push_back({c0[k], c0[k + 1]});
  std::rotate(v.begin(), std::min_element(v.begin(), v.end()), v.end());
  EXPECT_EQ(v, (std::vector<std::pair<double, double>>{{-2, -2}, {0, -2}, {0, 0}, {-2, 0}}));
}

TEST(Voronoi2, FlatTriangleGetsAnAccurateCircumcenter) {
  // Too flat for plain doubles (the orientation determinant cancels up to 14 digits, of
  // rounded products): the exact path, checked against rational arithmetic.
  for (double d : {1e-6, 1e-9, 1e-12, 1e-14}) {
    const std::vector<double> xy = {0, 0, 0.7, 0.9, 0.35 + d * 0.9, 0.45 - d * 0.7};
    const Delaunay2 dt(xy);
    const Voronoi2 vd(dt);
    ASSERT_EQ(vd.vertices().size(), 2u);
    const mpq_class bx(xy[2]), by(xy[3]), cx(xy[4]), cy(xy[5]);
    const mpq_class det2 = 2 * (bx * cy - by * cx);
    const mpq_class b2 = bx * bx + by * by, c2 = cx * cx + cy * cy;
    const double ux = mpq_class((cy * b2 - by * c2) / det2).get_d();
    const double uy = mpq_class((bx * c2 - cx * b2) / det2).get_d();
    const double r = std::hypot(ux, uy);
    EXPECT_NEAR(vd.vertices()[0], ux, 1e-15 * r) << d;
    EXPECT_NEAR(vd.vertices()[1], uy, 1e-15 * r) << d;
  }
}

TEST(Voronoi2, VerticesAreEquidistantAndRaysLeaveTheHull) {
  for (const auto& set : standard_point_sets_2d(2000, 11)) {
    const Delaunay2 dt(set.xy);
    const Voronoi2 vd(dt);
    const auto tri = dt.triangles();
    const auto nb = dt.neighbors();
    const auto pts = dt.points();
    const Frame f = frame_of(box_polygon(box_around(set.xy)));
    ASSERT_EQ(vd.vertices().size(), 2 * dt.triangle_count()) << set.name;
    const double ulp = std::max(magnitude(pts), magnitude(vd.vertices())) * 0x1p-52;
    for (std::size_t t = 0; t < dt.triangle_count(); ++t) {
      const double* c = &vd.vertices()[2 * t];
      long double d[3];
      for (int k = 0; k < 3; ++k) {
        const double* p = &pts[2 * std::size_t{tri[3 * t + k]}];
        d[k] = std::hypot(f.x(c[0]) - f.x(p[0]), f.y(c[1]) - f.y(p[1]));
      }
      // 1e-9 relative to the circumradius, plus the rounding of c's absolute coordinates.
      const long double tol = 1e-9L * d[0] + 4 * std::ldexp(static_cast<long double>(ulp), -f.exponent);
      EXPECT_NEAR(static_cast<double>(d[1]), static_cast<double>(d[0]), static_cast<double>(tol)) << set.name << " " << t;
      EXPECT_NEAR(static_cast<double>(d[2]), static_cast<double>(d[0]), static_cast<double>(tol)) << set.name << " " << t;
    }
    // One Voronoi edge per Delaunay edge: e = 3n - 3 - k (dimension 2), n - 1 (dimension 1).
    const std::size_t hull = dt.hull().size();
    if (dt.dimension() == 2) {
      EXPECT_EQ(vd.edges().size(), 3 * dt.vertex_count() - 3 - hull) << set.name;
    } else {
      EXPECT_EQ(vd.edges().size(), dt.vertex_count() - 1) << set.name;
    }
    std::size_t rays = 0;
    for (const VoronoiEdge2& e : vd.edges()) {
      const double* a = &pts[2 * std::size_t{e.site[0]}];
      const double* b = &pts[2 * std::size_t{e.site[1]}];
      if (e.vertex[0] != kNone && e.vertex[1] != kNone) {
        // A segment: its triangles are the two sides of the Delaunay edge.
        const bool ab_in_first = std::count(&tri[3 * e.vertex[0]], &tri[3 * e.vertex[0]] + 3, e.site[0]) &&
                                 std::count(&tri[3 * e.vertex[0]], &tri[3 * e.vertex[0]] + 3, e.site[1]);
        EXPECT_TRUE(ab_in_first) << set.name;
        EXPECT_NE(std::find(&nb[3 * e.vertex[0]], &nb[3 * e.vertex[0]] + 3, e.vertex[1]), &nb[3 * e.vertex[0]] + 3);
        // Oriented with site[1] on its left (up to the rounding of its endpoints).
        const double* c0 = &vd.vertices()[2 * std::size_t{e.vertex[0]}];
        const double* c1 = &vd.vertices()[2 * std::size_t{e.vertex[1]}];
        const long double ex = f.x(b[0]) - f.x(a[0]), ey = f.y(b[1]) - f.y(a[1]);
        const long double along = (f.x(c1[0]) - f.x(c0[0])) * ey - (f.y(c1[1]) - f.y(c0[1])) * ex;
        EXPECT_GE(static_cast<double>(along / std::hypot(ex, ey)), -1e-9 - 8 * static_cast<double>(std::ldexp(static_cast<long double>(ulp), -f.exponent)))
            << set.name;
        continue;
      }
      const long double dx = e.direction[0], dy = e.direction[1];
      EXPECT_NEAR(static_cast<double>(dx * dx + dy * dy), 1.0, 1e-12) << set.name;
      // Perpendicular to the sites, site[1] on its left.
      const long double ex = f.x(b[0]) - f.x(a[0]), ey = f.y(b[1]) - f.y(a[1]);
      const long double len = std::hypot(ex, ey);
      EXPECT_NEAR(static_cast<double>((dx * ex + dy * ey) / len), 0.0, 1e-9) << set.name;
      EXPECT_GT(dx * ey - dy * ex, 0) << set.name;
      if (e.vertex[0] == kNone) continue;  // a line (dimension 1)
      ++rays;
      // Away from the hull: no point lies beyond the hull edge in the ray's direction.
      for (std::size_t i = 0; i < pts.size(); i += 2) {
        const long double along = dx * (f.x(pts[i]) - f.x(a[0])) + dy * (f.y(pts[i + 1]) - f.y(a[1]));
        EXPECT_LE(static_cast<double>(along), 1e-9) << set.name;
      }
    }
    if (dt.dimension() == 2) {
      EXPECT_EQ(rays, hull) << set.name;
    }
  }
}

TEST(Voronoi2, CellsPartitionABox) {
  for (const auto& set : standard_point_sets_2d(2000, 12)) {
    const Delaunay2 dt(set.xy);
    const Box b = box_around(set.xy);
    const ClippedCells2 cells = clip_cells(dt, b.xmin, b.ymin, b.xmax, b.ymax);
    check_cells(dt.points(), cells, box_polygon(b), set.name + " (box)", areas_representable(b));
  }
}

TEST(Voronoi2, CellsPartitionAConvexPolygon) {
  for (const auto& set : standard_point_sets_2d(2000, 13)) {
    const Delaunay2 dt(set.xy);
    const Box b = box_around(set.xy);
    const std::vector<double> polygon = dodecagon(b);
    const ClippedCells2 cells = clip_cells(dt, polygon);
    check_cells(dt.points(), cells, polygon, set.name + " (12-gon)", areas_representable(b));
  }
}

TEST(Voronoi2, WindowInsideThePointSet) {
  // Most sites lie outside the window: their cells are empty, the others still tile it.
  for (const auto& set : standard_point_sets_2d(2000, 14)) {
    const Delaunay2 dt(set.xy);
    const Box outer = box_around(set.xy);
    const double w = outer.xmax - outer.xmin, h = outer.ymax - outer.ymin;
    const Box b{outer.xmin + 0.37 * w, outer.ymin + 0.41 * h, outer.xmin + 0.58 * w, outer.ymin + 0.55 * h};
    const ClippedCells2 cells = clip_cells(dt, b.xmin, b.ymin, b.xmax, b.ymax);
    check_cells(dt.points(), cells, box_polygon(b), set.name + " (window)", areas_representable(b));
  }
}

TEST(Voronoi2, CollinearPointsGiveSlabs) {
  // x = 0, 1, 3, 3 (duplicate), 7 on the line y = 0, unsorted.
  const Delaunay2 dt(std::vector<double>{3, 0, 0, 0, 7, 0, 1, 0, 3, 0});
  ASSERT_EQ(dt.dimension(), 1);
  const Voronoi2 vd(dt);
  EXPECT_TRUE(vd.vertices().empty());
  ASSERT_EQ(vd.edges().size(), 3u);
  const ClippedCells2 cells = clip_cells(dt, -1, -2, 9, 2);
  // Slabs [-1, 0.5], [0.5, 2], [2, 5], [5, 9] times height 4.
  EXPECT_DOUBLE_EQ(cells.area[1], 1.5 * 4);
  EXPECT_DOUBLE_EQ(cells.area[3], 1.5 * 4);
  EXPECT_DOUBLE_EQ(cells.area[0], 3.0 * 4);
  EXPECT_DOUBLE_EQ(cells.area[2], 4.0 * 4);
  EXPECT_EQ(cells.representative[4], 0u);
  EXPECT_DOUBLE_EQ(cells.area[4], cells.area[0]);
  EXPECT_DOUBLE_EQ(cells.centroid[0], 3.5);
  EXPECT_DOUBLE_EQ(cells.centroid[1], 0.0);
  auto nb = [&](std::size_t i) {
    return std::set<std::uint32_t>(cells.cell_neighbors(i).begin(), cells.cell_neighbors(i).end());
  };
  EXPECT_EQ(nb(1), (std::set<std::uint32_t>{3}));
  EXPECT_EQ(nb(3), (std::set<std::uint32_t>{1, 0}));
  EXPECT_EQ(nb(0), (std::set<std::uint32_t>{3, 2}));
  EXPECT_EQ(nb(2), (std::set<std::uint32_t>{0}));
  check_cells(dt.points(), cells, box_polygon({-1, -2, 9, 2}), "collinear", true);
  // Slanted line, exactly: (3 + 2t, 5t - 1) / 64 for integers t, clipped by a polygon.
  std::vector<double> slanted;
  for (int t : {4, -3, 0, 9, 1, 1, -7, 5}) {
    slanted.push_back((3 + 2 * t) / 64.0);
    slanted.push_back((5 * t - 1) / 64.0);
  }
  const Delaunay2 line(slanted);
  ASSERT_EQ(line.dimension(), 1);
  const std::vector<double> polygon = dodecagon(box_around(slanted));
  check_cells(line.points(), clip_cells(line, polygon), polygon, "slanted", true);
}

TEST(Voronoi2, CoincidentPointsShareTheWholeRegion) {
  const Delaunay2 dt(std::vector<double>{5, 5, 5, 5, 5, 5});
  ASSERT_EQ(dt.dimension(), 0);
  const ClippedCells2 cells = clip_cells(dt, 0, 0, 2, 1);
  ASSERT_EQ(cells.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(cells.representative[i], 0u);
    EXPECT_DOUBLE_EQ(cells.area[i], 2.0);
    EXPECT_DOUBLE_EQ(cells.centroid[2 * i], 1.0);
    EXPECT_DOUBLE_EQ(cells.centroid[2 * i + 1], 0.5);
    EXPECT_TRUE(cells.cell_neighbors(i).empty());
    EXPECT_EQ(cells.cell_xy(i).size(), 8u);
  }
  const Delaunay2 one(std::vector<double>{0.5, 0.5});
  const std::vector<double> triangle = {0, 0, 1, 0, 0, 1};
  const ClippedCells2 c1 = clip_cells(one, triangle);
  ASSERT_EQ(c1.size(), 1u);
  EXPECT_DOUBLE_EQ(c1.area[0], 0.5);
}

TEST(Voronoi2, NoPointsNoCells) {
  const Delaunay2 dt(std::vector<double>{});
  const ClippedCells2 cells = clip_cells(dt, 0, 0, 1, 1);
  EXPECT_EQ(cells.size(), 0u);
  EXPECT_EQ(cells.offsets, std::vector<std::uint32_t>{0});
  EXPECT_EQ(cells.neighbor_offsets, std::vector<std::uint32_t>{0});
  EXPECT_TRUE(cells.xy.empty());
  const Voronoi2 vd(dt);
  EXPECT_TRUE(vd.vertices().empty());
  EXPECT_TRUE(vd.edges().empty());
}

TEST(Voronoi2, ThreePointsAllUnbounded) {
  // Every cell is unbounded and closed far away; an obtuse triangle puts the Voronoi vertex
  // outside the hull, and a sharp one makes the far closure turn by almost a half turn.
  for (const auto& xy : {std::vector<double>{0, 0, 1, 0, 0.5, 0.05}, std::vector<double>{0, 0, 1, 0, 0, 1},
                         std::vector<double>{0, 0, 1e-3, 1, -1e-3, 1}}) {
    const Delaunay2 dt(xy);
    const Box b = box_around(xy);
    check_cells(dt.points(), clip_cells(dt, b.xmin, b.ymin, b.xmax, b.ymax), box_polygon(b), "three", true);
    const std::vector<double> polygon = dodecagon(b);
    check_cells(dt.points(), clip_cells(dt, polygon), polygon, "three (12-gon)", true);
  }
}

TEST(Voronoi2, RemovedPointsHaveNoCell) {
  Random rng(21);
  std::vector<double> xy;
  for (int i = 0; i < 400; ++i) {
    xy.push_back(rng.uniform());
    xy.push_back(rng.uniform());
  }
  Delaunay2 dt(xy);
  for (std::uint32_t id : {3u, 50u, 51u, 399u, 0u}) dt.remove(id);
  const ClippedCells2 cells = clip_cells(dt, -0.1, -0.1, 1.1, 1.1);
  ASSERT_EQ(cells.size(), 400u);
  for (std::uint32_t id : {3u, 50u, 51u, 399u, 0u}) {
    EXPECT_EQ(cells.representative[id], kNone);
    EXPECT_TRUE(cells.cell_xy(id).empty());
    EXPECT_EQ(cells.area[id], 0.0);
  }
  double sum = 0;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (cells.representative[i] != i) continue;
    sum += cells.area[i];
    for (std::uint32_t j : cells.cell_neighbors(i)) EXPECT_NE(cells.representative[j], kNone);
  }
  EXPECT_NEAR(sum, 1.44, 1.44e-12);
}

TEST(Voronoi2, RejectsBadRegions) {
  const Delaunay2 dt(std::vector<double>{0, 0, 1, 0, 0, 1});
  EXPECT_THROW(clip_cells(dt, 0, 0, 0, 1), InputError);
  EXPECT_THROW(clip_cells(dt, 0, 0, 1, NAN), InputError);
  EXPECT_THROW(clip_cells(dt, 1, 0, 0, 1), InputError);
  // Clockwise, not convex, self-intersecting (a pentagram turns left throughout), too few
  // vertices, collinear vertices, odd count.
  EXPECT_THROW(clip_cells(dt, std::vector<double>{0, 0, 0, 1, 1, 1, 1, 0}), InputError);
  EXPECT_THROW(clip_cells(dt, std::vector<double>{0, 0, 2, 0, 1, 0.5, 2, 2, 0, 2}), InputError);
  std::vector<double> star;
  for (int k = 0; k < 5; ++k) {
    const double a = 4 * std::numbers::pi * k / 5;
    star.push_back(std::cos(a));
    star.push_back(std::sin(a));
  }
  EXPECT_THROW(clip_cells(dt, star), InputError);
  EXPECT_THROW(clip_cells(dt, std::vector<double>{0, 0, 1, 0}), InputError);
  EXPECT_THROW(clip_cells(dt, std::vector<double>{0, 0, 1, 0, 2, 0, 1, 1}), InputError);
  EXPECT_THROW(clip_cells(dt, std::vector<double>{0, 0, 1, 0, 1}), InputError);
  // A closing copy of the first vertex is fine.
  const ClippedCells2 cells = clip_cells(dt, std::vector<double>{-1, -1, 2, -1, 2, 2, -1, 2, -1, -1});
  EXPECT_NEAR(cells.area[0] + cells.area[1] + cells.area[2], 9.0, 1e-12);
}

// ---- Power cells (Regular2).

// Weights uniform in [lo, hi] times the square of the points' extent; empty where such
// weights would leave the double range.
std::vector<double> weights_for(std::span<const double> xy, double lo, double hi, std::uint64_t seed) {
  const Box b = box_around(xy);
  const double extent = std::max(b.xmax - b.xmin, b.ymax - b.ymin);
  if (!(extent > 1e-100 && extent < 1e100)) return {};
  Random rng(seed);
  std::vector<double> w(xy.size() / 2);
  for (double& x : w) x = rng.uniform(lo, hi) * extent * extent;
  return w;
}

TEST(PowerCells2, PartitionABoxAndAPolygon) {
  for (const auto& set : standard_point_sets_2d(1000, 12)) {
    for (const auto& [lo, hi] : {std::pair{0.0, 1e-4}, std::pair{0.0, 0.01}, std::pair{-0.005, 0.002}}) {
      const std::vector<double> w = weights_for(set.xy, lo, hi, 5);
      if (w.empty()) continue;
      const std::string what = set.name + " weights in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
      std::unique_ptr<Regular2> rt;
      try {
        rt = std::make_unique<Regular2>(set.xy, w);
      } catch (const Error&) {
        continue;  // weighted points on a line: not supported
      }
      const Box b = box_around(set.xy);
      const ClippedCells2 cells = clip_cells(*rt, b.xmin, b.ymin, b.xmax, b.ymax);
      check_cells(set.xy, cells, box_polygon(b), what + " (box)", areas_representable(b), w);
      const std::vector<double> polygon = dodecagon(b);
      check_cells(set.xy, clip_cells(*rt, polygon), polygon, what + " (12-gon)", areas_representable(b), w);
      for (const std::uint32_t h : rt->hidden()) {
        EXPECT_TRUE(cells.cell_xy(h).empty()) << what;
        EXPECT_EQ(cells.area[h], 0.0) << what;
        EXPECT_TRUE(cells.cell_neighbors(h).empty()) << what;
      }
    }
  }
}

TEST(PowerCells2, EqualWeightsGiveTheVoronoiCells) {
  for (const auto& set : standard_point_sets_2d(1000, 14)) {
    const Box b = box_around(set.xy);
    const double extent = std::max(b.xmax - b.xmin, b.ymax - b.ymin);
    if (!(extent > 1e-100 && extent < 1e100)) continue;
    const std::vector<double> w(set.xy.size() / 2, 0.3 * extent * extent);
    std::unique_ptr<Regular2> rt;
    try {
      rt = std::make_unique<Regular2>(set.xy, w);
    } catch (const Error&) {
      continue;
    }
    const ClippedCells2 power = clip_cells(*rt, b.xmin, b.ymin, b.xmax, b.ymax);
    const ClippedCells2 voronoi = clip_cells(Delaunay2(set.xy), b.xmin, b.ymin, b.xmax, b.ymax);
    ASSERT_EQ(power.size(), voronoi.size());
    const double area = (b.xmax - b.xmin) * (b.ymax - b.ymin);
    for (std::size_t i = 0; i < power.size(); ++i) {
      EXPECT_NEAR(power.area[i], voronoi.area[i], 1e-12 * area) << set.name << " cell " << i;
      const auto p = power.cell_neighbors(i), v = voronoi.cell_neighbors(i);
      std::set<std::uint32_t> a(p.begin(), p.end()), c(v.begin(), v.end());
      EXPECT_EQ(a, c) << set.name << " cell " << i;
    }
  }
}

TEST(PowerCells2, AgreesWithTheRadicalLines) {
  // 40 weighted points: each cell's vertices lie on the radical lines of the neighbours
  // of its edges (equal power distance to both sites), and a fine sample of the box is
  // in the cell of its least power distance (by the exact comparison).
  Random rng(31);
  std::vector<double> xy, w;
  for (int i = 0; i < 40; ++i) {
    xy.push_back(rng.uniform());
    xy.push_back(rng.uniform());
    w.push_back(rng.uniform(-0.01, 0.03));
  }
  const Regular2 rt(xy, w);
  ASSERT_GT(rt.hidden_count(), 0u);
  const ClippedCells2 cells = clip_cells(rt, 0, 0, 1, 1);
  const Frame f = frame_of(box_polygon({0, 0, 1, 1}));
  for (int gx = 0; gx < 50; ++gx)
    for (int gy = 0; gy < 50; ++gy) {
      const double p[2] = {(gx + 0.5) / 50, (gy + 0.5) / 50};
      std::uint32_t best = 0;
      for (std::uint32_t j = 1; j < 40; ++j)
        if (compare_power_distance2d(p, &xy[2 * j], w[j], &xy[2 * best], w[best]) < 0) best = j;
      // Sample points within rounding of a cell boundary may fall either way.
      if (!contains(cells.cell_xy(best), p, f, 1e-9)) ADD_FAILURE() << "sample " << gx << ", " << gy << " not in cell " << best;
    }
  for (std::uint32_t i = 0; i < 40; ++i) {
    const auto poly = cells.cell_xy(i);
    if (rt.is_hidden(i)) {
      EXPECT_TRUE(poly.empty());
      continue;
    }
    for (std::size_t k = 0; k < poly.size(); k += 2) {
      const long double dx = poly[k] - xy[2 * i], dy = poly[k + 1] - xy[2 * i + 1];
      const long double own = dx * dx + dy * dy - w[i];
      for (std::uint32_t j : cells.cell_neighbors(i)) {
        const long double ex = poly[k] - xy[2 * j], ey = poly[k + 1] - xy[2 * j + 1];
        EXPECT_GE(ex * ex + ey * ey - w[j] + 1e-12L, own) << "cell " << i << " vertex " << k / 2;
      }
    }
  }
}

TEST(PowerCells2, EveryPowerTestDegenerate) {
  // |p|^2 - w affine in p: all radical lines pass through x0 = (0.15, -0.1) and every power
  // test is 0. The cells are wedges from x0 (the others' have no area); they tile the box.
  Random rng(53);
  std::vector<double> xy, w;
  for (int i = 0; i < 300; ++i) {
    xy.push_back(rng.uniform());
    xy.push_back(rng.uniform());
    w.push_back(xy[2 * i] * xy[2 * i] + xy[2 * i + 1] * xy[2 * i + 1] - (0.3 * xy[2 * i] - 0.2 * xy[2 * i + 1] + 0.05));
  }
  const Regular2 rt(xy, w);
  for (const Box& b : {Box{0, 0, 1, 1}, Box{-0.5, -0.5, 1.5, 1.5}})
    check_cells(xy, clip_cells(rt, b.xmin, b.ymin, b.xmax, b.ymax), box_polygon(b), "lifted plane", true, w);
}

TEST(PowerCells2, HeavyPointsPushCellsOffTheirSites) {
  // A heavy disk at the center hides what it covers; its neighbours' cells lie beyond
  // their sites, on the far side of their radical lines.
  Random rng(33);
  std::vector<double> xy = {0.5, 0.5}, w = {0.09};
  for (int i = 0; i < 500; ++i) {
    xy.push_back(rng.uniform());
    xy.push_back(rng.uniform());
    w.push_back(rng.uniform(0.0, 1e-4));
  }
  // A lighter copy of point 1 (hidden) and an equal copy of point 2 (merged onto it).
  xy.insert(xy.end(), {xy[2], xy[3], xy[4], xy[5]});
  w.push_back(w[1] / 2);
  w.push_back(w[2]);
  const Regular2 rt(xy, w);
  const ClippedCells2 cells = clip_cells(rt, 0, 0, 1, 1);
  EXPECT_GT(rt.hidden_count(), 10u);
  EXPECT_TRUE(rt.is_hidden(501));
  EXPECT_EQ(cells.representative[502], 2u);
  check_cells(xy, cells, box_polygon({0, 0, 1, 1}), "heavy center", true, w);
  std::size_t outside = 0;
  const Frame f = frame_of(box_polygon({0, 0, 1, 1}));
  for (std::uint32_t i = 1; i < 501; ++i)
    if (!rt.is_hidden(i) && !cells.cell_xy(i).empty() && !contains(cells.cell_xy(i), &xy[2 * i], f, 0)) ++outside;
  EXPECT_GT(outside, 0u);
}

}  // namespace
}  // namespace tessera::test
