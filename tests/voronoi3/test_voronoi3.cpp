// Voronoi3 on generated inputs: the clipped cells partition the region, their faces are
// shared symmetrically, their vertices lie in the region and are as near to the sites of
// their faces as to the cell's own and nearer than to any other; volumes, areas and
// centroids agree with an independent measurement, and cells agree with a brute-force
// intersection of all bisectors on small inputs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

#include "../delaunay3/point_sets3.hpp"
#include "tessera/delaunay3.hpp"
#include "tessera/error.hpp"
#include "tessera/voronoi3.hpp"

namespace tessera::test {
namespace {

// EXPECT_NEAR for long doubles (the measurements of the tests).
#define EXPECT_NEAR_L(a, b, tolerance)                                                              \
  EXPECT_LE(std::abs(static_cast<long double>(a) - static_cast<long double>(b)),                  \
            static_cast<long double>(tolerance))                                                  \
      << static_cast<long double>(a) << " vs " << static_cast<long double>(b)

// The points' bounding box grown by a tenth of its largest side (a single point: by 1).
ClipRegion3 box_around(std::span<const double> xyz) {
  ClipRegion3 r;
  for (int a = 0; a < 3; ++a) r.lo[a] = r.hi[a] = xyz[a];
  for (std::size_t i = 0; i < xyz.size(); i += 3)
    for (int a = 0; a < 3; ++a) {
      r.lo[a] = std::min(r.lo[a], xyz[i + a]);
      r.hi[a] = std::max(r.hi[a], xyz[i + a]);
    }
  double size = 0.0;
  for (int a = 0; a < 3; ++a) size = std::max(size, r.hi[a] - r.lo[a]);
  const double margin = size > 0.0 ? 0.1 * size : 1.0;
  for (int a = 0; a < 3; ++a) {
    r.lo[a] -= margin;
    r.hi[a] += margin;
  }
  return r;
}

// Measurements in long double, in units of a power of two near the region's size and
// relative to its corner: nothing under- or overflows at 1e-200 or 1e200.
struct Frame {
  double origin[3];
  long double unit;
  explicit Frame(const ClipRegion3& r) {
    double size = 0.0;
    for (int a = 0; a < 3; ++a) {
      origin[a] = r.lo[a];
      size = std::max(size, r.hi[a] - r.lo[a]);
    }
    unit = std::ldexp(1.0L, -std::ilogb(size));
  }
  long double at(const double* p, int a) const { return (static_cast<long double>(p[a]) - origin[a]) * unit; }
};

struct Measure {
  long double volume = 0, area = 0, centroid[3] = {0, 0, 0};
  std::vector<long double> face_area;
};

// Divergence theorem over the faces, each fanned from its first vertex, tetrahedra from
// the frame's origin (independent of the library's choice of origin).
Measure measure(const Cell3& cell, const Frame& frame) {
  Measure m;
  auto p = [&](std::uint32_t k, int a) { return frame.at(&cell.vertices[3 * std::size_t{k}], a); };
  for (std::size_t f = 0; f < cell.face_count(); ++f) {
    const auto loop = cell.face(f);
    long double n[3] = {0, 0, 0};
    for (std::size_t j = 1; j + 1 < loop.size(); ++j) {
      const long double a[3] = {p(loop[0], 0), p(loop[0], 1), p(loop[0], 2)};
      const long double b[3] = {p(loop[j], 0), p(loop[j], 1), p(loop[j], 2)};
      const long double c[3] = {p(loop[j + 1], 0), p(loop[j + 1], 1), p(loop[j + 1], 2)};
      const long double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
      const long double w[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
      n[0] += u[1] * w[2] - u[2] * w[1];
      n[1] += u[2] * w[0] - u[0] * w[2];
      n[2] += u[0] * w[1] - u[1] * w[0];
      const long double t6 = a[0] * (b[1] * c[2] - b[2] * c[1]) + a[1] * (b[2] * c[0] - b[0] * c[2]) +
                             a[2] * (b[0] * c[1] - b[1] * c[0]);
      m.volume += t6 / 6;
      for (int k = 0; k < 3; ++k) m.centroid[k] += t6 / 6 * (a[k] + b[k] + c[k]) / 4;
    }
    const long double area = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]) / 2;
    m.face_area.push_back(area);
    m.area += area;
  }
  if (m.volume > 0)
    for (long double& c : m.centroid) c /= m.volume;
  return m;
}

long double region_volume(const ClipRegion3& r, const Frame& frame) {
  long double v = 1;
  for (int a = 0; a < 3; ++a) v *= (static_cast<long double>(r.hi[a]) - r.lo[a]) * frame.unit;
  return v;
}

long double distance2(const double* x, const double* p, const Frame& frame) {
  long double s = 0;
  for (int a = 0; a < 3; ++a) {
    const long double d = frame.at(x, a) - frame.at(p, a);
    s += d * d;
  }
  return s;
}

// Every property the header promises, on one input and region. `region_volume_expected`
// is in frame units.
void check_cells(const std::string& name, std::span<const double> xyz, const ClipRegion3& region,
                 long double expected_volume, bool check_voronoi_property = true) {
  SCOPED_TRACE(name);
  const Delaunay3 dt(xyz);
  const Voronoi3 cells(dt, region);
  const Frame frame(region);
  const std::size_t n = dt.input_size();
  ASSERT_EQ(cells.size(), n);
  std::vector<Measure> m(n);
  long double total = 0;
  // Faces by (cell, neighbour): area.
  std::map<std::pair<std::uint32_t, std::uint32_t>, long double> shared;
  const double scale = std::ldexp(1.0, std::ilogb(std::max({region.hi[0] - region.lo[0], region.hi[1] - region.lo[1],
                                                            region.hi[2] - region.lo[2]})));
  // Volumes in true units are doubles: they overflow or underflow beyond about 1e+-100.
  const bool representable = std::isnormal(static_cast<double>(expected_volume) * scale * scale * scale * 1e-10);
  // Vertices are returned in true coordinates, rounded there: near 1e6 a region of size 1e-9
  // holds only a few doubles per axis. `grain` is that rounding in frame units; the checks
  // of vertex positions allow a few of it (and the library's volumes, computed before the
  // rounding, stand for the partition).
  double largest = 0.0;
  for (const double x : xyz) largest = std::max(largest, std::abs(x));
  for (int a = 0; a < 3; ++a) largest = std::max({largest, std::abs(region.lo[a]), std::abs(region.hi[a])});
  const long double grain = std::max(1e-12L, 8 * static_cast<long double>(std::nextafter(largest, INFINITY) - largest) / scale);
  const bool coarse = grain > 1e-9L;
  long double library_total = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t r = cells.representative()[i];
    const Cell3 c = cells.cell(i);
    ASSERT_EQ(c.face_count(), cells.neighbors(i).size());
    if (r != i) {
      EXPECT_EQ(cells.volume(i), cells.volume(r));
      EXPECT_TRUE(std::equal(c.neighbors.begin(), c.neighbors.end(), cells.neighbors(r).begin()));
      continue;
    }
    m[i] = measure(c, frame);
    total += m[i].volume;
    library_total += cells.volume(i) / (static_cast<long double>(scale) * scale * scale);
    EXPECT_GE(m[i].volume, -1e-15L * expected_volume);
    const long double cube = std::pow(static_cast<long double>(scale), 3), square = scale * static_cast<long double>(scale);
    if (representable && !coarse && m[i].volume > 1e-9L * expected_volume) {
      EXPECT_NEAR_L(cells.volume(i) / cube, m[i].volume, 1e-12L * expected_volume) << "cell " << i;
      EXPECT_NEAR_L(cells.area(i) / square, m[i].area, 1e-12L * (1 + m[i].area)) << "cell " << i;
      const auto centroid = cells.centroid(i);
      for (int a = 0; a < 3; ++a)
        EXPECT_NEAR_L(frame.at(centroid.data(), a), m[i].centroid[a], 1e-9L) << "cell " << i << " axis " << a;
    }
    for (std::size_t f = 0; f < c.face_count(); ++f) {
      const std::int32_t j = c.neighbors[f];
      EXPECT_GE(c.face(f).size(), 3u);
      if (j >= 0) {
        EXPECT_NE(static_cast<std::size_t>(j), i);
        EXPECT_EQ(cells.representative()[static_cast<std::size_t>(j)], static_cast<std::uint32_t>(j));
        shared[{static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j)}] += m[i].face_area[f];
      } else {
        EXPECT_GE(j, half_space_wall(region.half_spaces.size() - 1));
      }
    }
    // Vertices: in the region, equidistant from the sites of their faces, no site nearer.
    const double* site = &xyz[3 * i];
    for (std::size_t k = 0; k < c.vertex_count(); ++k) {
      const double* x = &c.vertices[3 * k];
      for (int a = 0; a < 3; ++a) {
        EXPECT_GE(frame.at(x, a), frame.at(region.lo, a) - grain);
        EXPECT_LE(frame.at(x, a), frame.at(region.hi, a) + grain);
      }
      for (const HalfSpace3& h : region.half_spaces) {
        const double norm = std::abs(h.normal[0]) + std::abs(h.normal[1]) + std::abs(h.normal[2]);
        EXPECT_LE((h.normal[0] * x[0] + h.normal[1] * x[1] + h.normal[2] * x[2] - h.offset) / norm, 1e-12 * scale);
      }
      const long double own = distance2(x, site, frame);
      for (std::size_t f = 0; f < c.face_count(); ++f) {
        const auto loop = c.face(f);
        if (c.neighbors[f] < 0 || std::find(loop.begin(), loop.end(), k) == loop.end()) continue;
        const long double other = distance2(x, &xyz[3 * std::size_t(c.neighbors[f])], frame);
        EXPECT_NEAR_L(std::sqrt(own), std::sqrt(other), 1e-10L + 2 * grain) << "cell " << i << " vertex " << k;
      }
      if (check_voronoi_property) {
        for (std::size_t j = 0; j < n; ++j)
          EXPECT_LE(std::sqrt(own), std::sqrt(distance2(x, &xyz[3 * j], frame)) + 1e-10L + 2 * grain) << "cell " << i << " site " << j;
      }
    }
  }
  if (!coarse) {
    EXPECT_NEAR_L(total, expected_volume, 1e-12L * expected_volume);
  }
  if (representable) {
    EXPECT_NEAR_L(library_total, expected_volume, 1e-12L * expected_volume);
  }
  // Shared faces: the same area seen from both cells; only faces of rounding-level area may
  // be one-sided.
  for (const auto& [key, area] : shared) {
    const auto other = shared.find({key.second, key.first});
    const long double twin = other == shared.end() ? 0 : other->second;
 EXPECT_NEAR_L(area, twin, 1e-10L + 4 * grain) << "face " << key.first << " - " << key.second;
  }
}

TEST(Voronoi3, StandardSetsPartitionTheBox) {
  for (const PointSet3& s : standard_point_sets_3d(150, 7)) {
    const ClipRegion3 region = box_around(s.xyz);
    check_cells(s.name, s.xyz, region, region_volume(region, Frame(region)));
  }
}

TEST(Voronoi3, CenterOfALatticeSphere) {
  // The cell of the center of 150 exactly cospherical points: a polytope whose vertices
  // each lie on many bisectors. Rounding once classified them inconsistently and a cut's
  // hole did not close (0.25% of the box lost); vertices near a plane now snap onto it.
  for (const PointSet3& s : standard_point_sets_3d(200, 13)) {
    if (s.name != "lattice_sphere_with_center") continue;
    const ClipRegion3 region = box_around(s.xyz);
    check_cells(s.name, s.xyz, region, region_volume(region, Frame(region)));
  }
}

TEST(Voronoi3, BoxInsideThePoints) {
  // Points outside the region: their cells are what of their Voronoi cells lies inside.
  for (const PointSet3& s : standard_point_sets_3d(150, 11)) {
    if (s.name != "uniform" && s.name != "integer_grid" && s.name != "coplanar_tilted") continue;
    ClipRegion3 region = box_around(s.xyz);
    for (int a = 0; a < 3; ++a) {
      const double w = region.hi[a] - region.lo[a];
      region.lo[a] += 0.3 * w;
      region.hi[a] -= 0.3 * w;
    }
    check_cells(s.name + " in a smaller box", s.xyz, region, region_volume(region, Frame(region)));
  }
}

TEST(Voronoi3, GridCellsAreCubes) {
  // Cospherical groups of 8: every Voronoi face through a diagonal Delaunay edge has zero
  // area and is dropped by both cells; what remains is a unit cube with six faces.
  for (const double scale : {1.0, 1e-200, 1e200, 0.1}) {
    SCOPED_TRACE(scale);
    const int side = 5;
    std::vector<double> xyz;
    for (int i = 0; i < side; ++i)
      for (int j = 0; j < side; ++j)
        for (int k = 0; k < side; ++k) xyz.insert(xyz.end(), {i * scale, j * scale, k * scale});
    const Delaunay3 dt(xyz);
    const ClipRegion3 region = ClipRegion3::box(-0.5 * scale, -0.5 * scale, -0.5 * scale, (side - 0.5) * scale,
                                                (side - 0.5) * scale, (side - 0.5) * scale);
    const Voronoi3 cells(dt, region);
    const Frame frame(region);
    for (std::size_t i = 0; i < cells.size(); ++i) {
      const Cell3 c = cells.cell(i);
      EXPECT_EQ(c.face_count(), 6u) << "cell " << i;
      EXPECT_EQ(c.vertex_count(), 8u) << "cell " << i;
      EXPECT_NEAR_L(measure(c, frame).volume, std::pow(scale * static_cast<long double>(frame.unit), 3), 1e-15L);
    }
    check_cells("grid", xyz, region, region_volume(region, frame));
  }
}

TEST(Voronoi3, DegenerateDimensions) {
  // Two points: two halves of the box; one point (or all equal): the box; a line: slabs.
  {
    const std::vector<double> xyz = {0.25, 0.5, 0.5, 0.75, 0.5, 0.5};
    const Delaunay3 dt(xyz);
    const Voronoi3 cells(dt, ClipRegion3::box(0, 0, 0, 1, 1, 1));
    EXPECT_DOUBLE_EQ(cells.volume(0), 0.5);
    EXPECT_DOUBLE_EQ(cells.volume(1), 0.5);
    EXPECT_DOUBLE_EQ(cells.area(0), 4.0);
    const auto nb = cells.neighbors(0);
    std::vector<std::int32_t> sorted(nb.begin(), nb.end());
    std::sort(sorted.begin(), sorted.end());
    EXPECT_EQ(sorted, (std::vector<std::int32_t>{-6, -5, -4, -3, -1, 1}));
  }
  for (const auto& xyz : {std::vector<double>{1, 2, 3}, std::vector<double>{1, 2, 3, 1, 2, 3, 1, 2, 3}}) {
    const Delaunay3 dt(xyz);
    const Voronoi3 cells(dt, ClipRegion3::box(0, 0, 0, 2, 3, 4));
    for (std::size_t i = 0; i < cells.size(); ++i) {
      EXPECT_DOUBLE_EQ(cells.volume(i), 24.0);
      EXPECT_EQ(cells.neighbors(i).size(), 6u);
      EXPECT_DOUBLE_EQ(cells.centroid(i)[2], 2.0);
    }
  }
  std::vector<double> line;
  for (int k = 0; k < 10; ++k) line.insert(line.end(), {0.05 + 0.1 * k, 0.5, 0.5});
  const ClipRegion3 unit_box = ClipRegion3::box(0, 0, 0, 1, 1, 1);
  check_cells("line along x", line, unit_box, 1.0L);
  const Voronoi3 slabs(Delaunay3(line), unit_box);
  for (std::size_t i = 0; i < slabs.size(); ++i) EXPECT_NEAR_L(slabs.volume(i), 0.1, 1e-15);
  const std::vector<double> empty;
  EXPECT_EQ(Voronoi3(Delaunay3(empty), unit_box).size(), 0u);
}

// The cell of site i as the brute-force intersection of the region with all n - 1
// bisectors: every triple of planes meeting in a point that satisfies all of them is a
// vertex; the vertices on each plane, ordered around their mean, fan into the volume.
struct Plane {
  long double n[3], c;  // n . x <= c
};

long double brute_force_volume(const std::vector<Plane>& planes, std::vector<std::array<long double, 3>>& vertices) {
  vertices.clear();
  const std::size_t m = planes.size();
  for (std::size_t a = 0; a < m; ++a)
    for (std::size_t b = a + 1; b < m; ++b)
      for (std::size_t c = b + 1; c < m; ++c) {
        const auto& p = planes[a].n;
        const auto& q = planes[b].n;
        const auto& r = planes[c].n;
        const long double det = p[0] * (q[1] * r[2] - q[2] * r[1]) - p[1] * (q[0] * r[2] - q[2] * r[0]) +
                                p[2] * (q[0] * r[1] - q[1] * r[0]);
        if (std::abs(det) < 1e-12L) continue;
        // Cramer's rule.
        std::array<long double, 3> x{};
        const long double d[3] = {planes[a].c, planes[b].c, planes[c].c};
        x[0] = (d[0] * (q[1] * r[2] - q[2] * r[1]) - p[1] * (d[1] * r[2] - q[2] * d[2]) + p[2] * (d[1] * r[1] - q[1] * d[2])) / det;
        x[1] = (p[0] * (d[1] * r[2] - q[2] * d[2]) - d[0] * (q[0] * r[2] - q[2] * r[0]) + p[2] * (q[0] * d[2] - d[1] * r[0])) / det;
        x[2] = (p[0] * (q[1] * d[2] - d[1] * r[1]) - p[1] * (q[0] * d[2] - d[1] * r[0]) + d[0] * (q[0] * r[1] - q[1] * r[0])) / det;
        bool inside = true;
        for (const Plane& h : planes)
          inside = inside && h.n[0] * x[0] + h.n[1] * x[1] + h.n[2] * x[2] <= h.c + 1e-12L;
        if (!inside) continue;
        bool known = false;
        for (const auto& y : vertices)
          known = known || (std::abs(y[0] - x[0]) + std::abs(y[1] - x[1]) + std::abs(y[2] - x[2]) < 1e-10L);
        if (!known) vertices.push_back(x);
      }
  if (vertices.size() < 4) return 0;
  std::array<long double, 3> center{};
  for (const auto& y : vertices)
    for (int k = 0; k < 3; ++k) center[k] += y[k] / vertices.size();
  long double volume = 0;
  for (const Plane& h : planes) {
    std::vector<std::array<long double, 3>> on;
    for (const auto& y : vertices)
      if (std::abs(h.n[0] * y[0] + h.n[1] * y[1] + h.n[2] * y[2] - h.c) < 1e-10L) on.push_back(y);
    if (on.size() < 3) continue;
    std::array<long double, 3> mid{};
    for (const auto& y : on)
      for (int k = 0; k < 3; ++k) mid[k] += y[k] / on.size();
    // An orthonormal-ish frame (u, w) in the plane.
    const long double* nn = h.n;
    long double u[3] = {on[0][0] - mid[0], on[0][1] - mid[1], on[0][2] - mid[2]};
    const long double w[3] = {nn[1] * u[2] - nn[2] * u[1], nn[2] * u[0] - nn[0] * u[2], nn[0] * u[1] - nn[1] * u[0]};
    std::sort(on.begin(), on.end(), [&](const auto& y, const auto& z) {
      auto angle = [&](const auto& t) {
        const long double d[3] = {t[0] - mid[0], t[1] - mid[1], t[2] - mid[2]};
        return std::atan2(d[0] * w[0] + d[1] * w[1] + d[2] * w[2], d[0] * u[0] + d[1] * u[1] + d[2] * u[2]);
      };
      return angle(y) < angle(z);
    });
    for (std::size_t k = 0; k < on.size(); ++k) {
      const auto& a = on[k];
      const auto& b = on[(k + 1) % on.size()];
      const long double p[3] = {a[0] - center[0], a[1] - center[1], a[2] - center[2]};
      const long double q[3] = {b[0] - center[0], b[1] - center[1], b[2] - center[2]};
      const long double r[3] = {mid[0] - center[0], mid[1] - center[1], mid[2] - center[2]};
      volume += std::abs(p[0] * (q[1] * r[2] - q[2] * r[1]) - p[1] * (q[0] * r[2] - q[2] * r[0]) +
                         p[2] * (q[0] * r[1] - q[1] * r[0])) / 6;
    }
  }
  return volume;
}

TEST(Voronoi3, AgreesWithBruteForce) {
  Random rng(5);
  std::vector<double> xyz;
  for (int i = 0; i < 3 * 24; ++i) xyz.push_back(rng.uniform());
  // Some points outside the box, too.
  const ClipRegion3 region = ClipRegion3::box(0.1, 0.05, 0.0, 0.9, 1.0, 0.8);
  const Delaunay3 dt(xyz);
  const Voronoi3 cells(dt, region);
  std::vector<std::array<long double, 3>> vertices;
  const std::size_t n = xyz.size() / 3;
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<Plane> planes;
    for (int a = 0; a < 3; ++a) {
      Plane lo{{0, 0, 0}, -region.lo[a]}, hi{{0, 0, 0}, region.hi[a]};
      lo.n[a] = -1;
      hi.n[a] = 1;
      planes.push_back(lo);
      planes.push_back(hi);
    }
    const double* p = &xyz[3 * i];
    for (std::size_t j = 0; j < n; ++j) {
      if (j == i) continue;
      const double* q = &xyz[3 * j];
      Plane h{};
      long double c = 0;
      for (int a = 0; a < 3; ++a) {
        h.n[a] = static_cast<long double>(q[a]) - p[a];
        c += (static_cast<long double>(q[a]) * q[a] - static_cast<long double>(p[a]) * p[a]) / 2;
      }
      h.c = c;
      planes.push_back(h);
    }
    const long double volume = brute_force_volume(planes, vertices);
    EXPECT_NEAR_L(cells.volume(i), volume, 1e-12) << "cell " << i;
    const Cell3 c = cells.cell(i);
    // The same vertices (the library's may repeat a vertex of degree > 3 within rounding).
    for (const auto& y : vertices) {
      long double best = 1;
      for (std::size_t k = 0; k < c.vertex_count(); ++k)
        best = std::min(best, std::abs(c.vertices[3 * k] - y[0]) + std::abs(c.vertices[3 * k + 1] - y[1]) +
                                  std::abs(c.vertices[3 * k + 2] - y[2]));
      EXPECT_LT(best, 1e-12L) << "cell " << i;
    }
    for (std::size_t k = 0; k < c.vertex_count(); ++k) {
      long double best = 1;
      for (const auto& y : vertices)
        best = std::min(best, std::abs(c.vertices[3 * k] - y[0]) + std::abs(c.vertices[3 * k + 1] - y[1]) +
                                  std::abs(c.vertices[3 * k + 2] - y[2]));
      EXPECT_LT(best, 1e-12L) << "cell " << i;
    }
  }
}

TEST(Voronoi3, ConvexRegions) {
  Random rng(9);
  std::vector<double> xyz;
  for (int i = 0; i < 3 * 200; ++i) xyz.push_back(rng.uniform(-1, 1));
  // The octahedron |x| + |y| + |z| <= 1 (volume 4/3) in the box [-1, 1]^3.
  ClipRegion3 octahedron = ClipRegion3::box(-1, -1, -1, 1, 1, 1);
  for (int s = 0; s < 8; ++s)
    octahedron.half_spaces.push_back({{(s & 1) ? -1.0 : 1.0, (s & 2) ? -1.0 : 1.0, (s & 4) ? -1.0 : 1.0}, 1.0});
  const Frame frame(octahedron);
  check_cells("octahedron", xyz, octahedron, 4.0L / 3 * std::pow(frame.unit, 3));
  // The tetrahedron x, y, z >= -1, x + y + z <= -1.2 (a corner of the box, edge 1.8), given
  // with a tiny normal.
  ClipRegion3 tetrahedron = ClipRegion3::box(-1, -1, -1, 1, 1, 1);
  tetrahedron.half_spaces.push_back({{1e-30, 1e-30, 1e-30}, -1.2e-30});
  const long double edge = 1.8L;
  check_cells("tetrahedron", xyz, tetrahedron, edge * edge * edge / 6 * std::pow(frame.unit, 3));
  // Coplanar and collinear points in the octahedron.
  for (const PointSet3& s : standard_point_sets_3d(100, 3)) {
    if (s.dimension == 3) continue;
    std::vector<double> p = s.xyz;
    double m = 0;
    for (const double x : p) m = std::max(m, std::abs(x));
    for (double& x : p) x /= 2 * m;
    check_cells(s.name + " in the octahedron", p, octahedron, 4.0L / 3 * std::pow(frame.unit, 3));
  }
}

TEST(Voronoi3, CheapPathGivesTheSameVolumesAndNeighbours) {
  // Without geometry, interior cells come from the circumcenters instead of the cut: the
  // same cells up to rounding, and the same neighbours.
  for (const PointSet3& s : standard_point_sets_3d(200, 13)) {
    SCOPED_TRACE(s.name);
    const Delaunay3 dt(s.xyz);
    const ClipRegion3 region = box_around(s.xyz);
    const Voronoi3 full(dt, region);
    Voronoi3Options options;
    options.geometry = false;
    const Voronoi3 cheap(dt, region, options);
    EXPECT_FALSE(cheap.has_geometry());
    EXPECT_THROW((void)cheap.cell(0), Error);
    const Frame frame(region);
    const long double cube = std::pow(static_cast<long double>(frame.unit), 3);
    const long double box = region_volume(region, frame);
    if (!std::isnormal(static_cast<double>(box / cube) * 1e-10)) continue;  // volumes not representable
    long double total = 0;
    for (std::size_t i = 0; i < full.size(); ++i) {
      EXPECT_NEAR_L(full.volume(i) * cube, cheap.volume(i) * cube, 1e-13L * box) << "cell " << i;
      EXPECT_NEAR_L(full.area(i), cheap.area(i), 1e-9L * full.area(i)) << "cell " << i;
      for (int a = 0; a < 3; ++a)
        EXPECT_NEAR_L(frame.at(full.centroid(i).data(), a), frame.at(cheap.centroid(i).data(), a), 1e-9L) << "cell " << i;
      std::vector<std::int32_t> a(full.neighbors(i).begin(), full.neighbors(i).end());
      std::vector<std::int32_t> b(cheap.neighbors(i).begin(), cheap.neighbors(i).end());
      std::sort(a.begin(), a.end());
      std::sort(b.begin(), b.end());
      EXPECT_EQ(a, b) << "cell " << i;
      if (cheap.representative()[i] == i) total += cheap.volume(i) * cube;
    }
    EXPECT_NEAR_L(total, box, 1e-12L * box);
  }
}

TEST(Voronoi3, ThreadsGiveIdenticalCells) {
  // Each cell is computed on its own and the runs of cells are joined in order: any thread
  // count gives the same doubles and ids. 640 points make 10 runs (of at least 64 cells).
  for (const PointSet3& s : standard_point_sets_3d(640, 17)) {
    if (s.name != "uniform" && s.name != "integer_grid" && s.name != "half_duplicates" &&
        s.name != "coplanar_tilted" && s.name != "collinear")
      continue;
    SCOPED_TRACE(s.name);
    const Delaunay3 dt(s.xyz);
    const ClipRegion3 region = box_around(s.xyz);
    for (const bool geometry : {true, false}) {
      SCOPED_TRACE(geometry);
      Voronoi3Options options;
      options.geometry = geometry;
      options.threads = 1;
      const Voronoi3 one(dt, region, options);
      long double total = 0;
      for (std::size_t i = 0; i < one.size(); ++i)
        if (one.representative()[i] == i) total += one.volume(i);
      const long double box = (static_cast<long double>(region.hi[0]) - region.lo[0]) *
                              (static_cast<long double>(region.hi[1]) - region.lo[1]) *
                              (static_cast<long double>(region.hi[2]) - region.lo[2]);
      EXPECT_NEAR_L(total, box, 1e-12L * box);
      for (const unsigned threads : {2u, 5u}) {
        SCOPED_TRACE(threads);
        options.threads = threads;
        const Voronoi3 many(dt, region, options);
        ASSERT_EQ(many.size(), one.size());
        for (std::size_t i = 0; i < one.size(); ++i) {
          ASSERT_EQ(many.volume(i), one.volume(i)) << "cell " << i;
          ASSERT_EQ(many.area(i), one.area(i)) << "cell " << i;
          const auto a = one.neighbors(i), b = many.neighbors(i);
          ASSERT_TRUE(std::equal(a.begin(), a.end(), b.begin(), b.end())) << "cell " << i;
          if (!geometry) continue;
          const Cell3 x = one.cell(i), y = many.cell(i);
          ASSERT_TRUE(std::equal(x.vertices.begin(), x.vertices.end(), y.vertices.begin(), y.vertices.end())) << "cell " << i;
          ASSERT_TRUE(std::equal(x.face_ends.begin(), x.face_ends.end(), y.face_ends.begin(), y.face_ends.end())) << "cell " << i;
          ASSERT_TRUE(std::equal(x.loop.begin(), x.loop.end(), y.loop.begin(), y.loop.end())) << "cell " << i;
        }
      }
    }
  }
}

TEST(Voronoi3, BadRegions) {
  const std::vector<double> xyz = {0, 0, 0, 1, 1, 1};
  const Delaunay3 dt(xyz);
  EXPECT_THROW(Voronoi3(dt, ClipRegion3::box(0, 0, 0, 0, 1, 1)), InputError);
  EXPECT_THROW(Voronoi3(dt, ClipRegion3::box(0, 0, 0, 1, std::nan(""), 1)), InputError);
  EXPECT_THROW(Voronoi3(dt, ClipRegion3::box(0, 0, 0, 1, 1, INFINITY)), InputError);
  ClipRegion3 r = ClipRegion3::box(0, 0, 0, 1, 1, 1);
  r.half_spaces.push_back({{0, 0, 0}, 1});
  EXPECT_THROW(Voronoi3(dt, r), InputError);
  r.half_spaces.back() = {{1, 0, 0}, -1};  // x <= -1: nothing of the box is left
  EXPECT_THROW(Voronoi3(dt, r), InputError);
  r.half_spaces.back() = {{1, 0, NAN}, 1};
  EXPECT_THROW(Voronoi3(dt, r), InputError);
}

TEST(Voronoi3, FormatStrings) {
  const std::vector<double> xyz = {0.25, 0.5, 0.5, 0.75, 0.5, 0.5, 0.25, 0.5, 0.5};
  const Delaunay3 dt(xyz);
  const Voronoi3 cells(dt, ClipRegion3::box(0, 0, 0, 1, 1, 1));
  EXPECT_EQ(format_cell(cells, xyz, 1, "%i %q %v %F %c %C %w %s 100%%"), "1 0.75 0.5 0.5 0.5 4 0 0 0 0.75 0.5 0.5 8 6 100%");
  // The duplicate (input 2) has the cell of input 0.
  EXPECT_EQ(format_cell(cells, xyz, 2, "%i %x %y %z %v"), "2 0.25 0.5 0.5 0.5");
  const Cell3 c = cells.cell(0);
  std::string faces, orders, areas, neighbours;
  for (std::size_t f = 0; f < c.face_count(); ++f) {
    const auto loop = c.face(f);
    if (f > 0) {
      faces.push_back(' ');
      orders.push_back(' ');
      areas.push_back(' ');
      neighbours.push_back(' ');
    }
    faces.push_back('(');
    for (std::size_t j = 0; j < loop.size(); ++j) {
      if (j > 0) faces.push_back(',');
      faces.append(std::to_string(loop[j]));
    }
    faces.push_back(')');
    orders.append(std::to_string(loop.size()));
    areas.append(c.neighbors[f] == kWallXMin || c.neighbors[f] == 1 ? "1" : "0.5");
    neighbours.append(std::to_string(c.neighbors[f]));
  }
  EXPECT_EQ(format_cell(cells, xyz, 0, "%t"), faces);
  EXPECT_EQ(format_cell(cells, xyz, 0, "%a"), orders);
  EXPECT_EQ(format_cell(cells, xyz, 0, "%f"), areas);
  EXPECT_EQ(format_cell(cells, xyz, 0, "%n"), neighbours);
  EXPECT_EQ(format_cell(cells, xyz, 2, "%n"), neighbours);
  // %P lists the vertices in global coordinates, %p relative to the site.
  const std::string global = format_cell(cells, xyz, 0, "%P");
  EXPECT_EQ(std::count(global.begin(), global.end(), '('), 8);
  EXPECT_NE(global.find("(0.5,1,1)"), std::string::npos);
  EXPECT_NE(format_cell(cells, xyz, 0, "%p").find("(0.25,0.5,0.5)"), std::string::npos);
  EXPECT_THROW(format_cell(cells, xyz, 0, "%Q"), InputError);
  EXPECT_THROW(format_cell(cells, xyz, 0, "volume %"), InputError);
  EXPECT_NO_THROW(check_cell_format("%i %v %n %s %F %c", false));
  EXPECT_THROW(check_cell_format("%i %P", false), InputError);
  EXPECT_TRUE(cell_format_needs_geometry("%i %t"));
  EXPECT_FALSE(cell_format_needs_geometry("%i %v %n 100%%"));
}

}  // namespace
}  // namespace tessera::test
