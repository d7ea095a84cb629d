// What the tests of Voronoi3 check on any cells, Voronoi or power: measurements in long
// double independent of the library's, the partition of the region, symmetric faces, the
// Voronoi (power) property of every vertex, and a brute-force cell from all the planes.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "tessera/delaunay3.hpp"
#include "tessera/regular3.hpp"
#include "tessera/voronoi3.hpp"

namespace tessera::test {
// EXPECT_NEAR for long doubles (the measurements of the tests).
#define EXPECT_NEAR_L(a, b, tolerance)                                                              \
  EXPECT_LE(std::abs(static_cast<long double>(a) - static_cast<long double>(b)),                  \
            static_cast<long double>(tolerance))                                                  \
      << static_cast<long double>(a) << " vs " << static_cast<long double>(b)

// The points' bounding box grown by a tenth of its largest side (a single point: by 1).
inline ClipRegion3 box_around(std::span<const double> xyz) {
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
inline Measure measure(const Cell3& cell, const Frame& frame) {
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

inline long double region_volume(const ClipRegion3& r, const Frame& frame) {
  long double v = 1;
  for (int a = 0; a < 3; ++a) v *= (static_cast<long double>(r.hi[a]) - r.lo[a]) * frame.unit;
  return v;
}

inline long double distance2(const double* x, const double* p, const Frame& frame) {
  long double s = 0;
  for (int a = 0; a < 3; ++a) {
    const long double d = frame.at(x, a) - frame.at(p, a);
    s += d * d;
  }
  return s;
}

// Every property the header promises, on one input and region. `expected_volume` is in
// frame units. With weights, of the power cells: distances are power distances, and hidden
// points have empty cells.
inline void check_cells(const std::string& name, std::span<const double> xyz, const ClipRegion3& region,
                        long double expected_volume, bool check_voronoi_property = true,
                        std::span<const double> weights = {}) {
  SCOPED_TRACE(name);
  const bool weighted = !weights.empty();
  const Voronoi3 cells = weighted ? Voronoi3(Regular3(xyz, weights), region) : Voronoi3(Delaunay3(xyz), region);
  const Frame frame(region);
  const std::size_t n = xyz.size() / 3;
  // The power distance in frame units (squared); the distance without weights.
  auto power = [&](const double* x, std::size_t j) {
    return distance2(x, &xyz[3 * j], frame) - (weighted ? weights[j] * frame.unit * frame.unit : 0.0L);
  };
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
    if (r == kNone) {
      EXPECT_EQ(c.face_count(), 0u);
      continue;
    }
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
      const long double own = power(x, i);
      for (std::size_t f = 0; f < c.face_count(); ++f) {
        const auto loop = c.face(f);
        if (c.neighbors[f] < 0 || std::find(loop.begin(), loop.end(), k) == loop.end()) continue;
        const long double other = power(x, std::size_t(c.neighbors[f]));
        EXPECT_NEAR_L(own, other, 1e-10L + 2 * grain) << "cell " << i << " vertex " << k;
      }
      if (check_voronoi_property) {
        for (std::size_t j = 0; j < n; ++j)
          EXPECT_LE(own, power(x, j) + 1e-10L + 2 * grain) << "cell " << i << " site " << j;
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

// The cell of site i as the brute-force intersection of the region with all n - 1
// bisectors: every triple of planes meeting in a point that satisfies all of them is a
// vertex; the vertices on each plane, ordered around their mean, fan into the volume.
struct Plane {
  long double n[3], c;  // n . x <= c
};

inline long double brute_force_volume(const std::vector<Plane>& planes, std::vector<std::array<long double, 3>>& vertices) {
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


// The planes bounding cell i: the region's box walls, and the bisector (weighted: the
// radical plane |x - p|^2 - w_p <= |x - q|^2 - w_q) of every other point.
inline std::vector<Plane> brute_force_planes(const ClipRegion3& region, std::span<const double> xyz, std::size_t i,
                                             std::span<const double> weights = {}) {
  std::vector<Plane> planes;
  for (int a = 0; a < 3; ++a) {
    Plane lo{{0, 0, 0}, -region.lo[a]}, hi{{0, 0, 0}, region.hi[a]};
    lo.n[a] = -1;
    hi.n[a] = 1;
    planes.push_back(lo);
    planes.push_back(hi);
  }
  const double* p = &xyz[3 * i];
  for (std::size_t j = 0; j < xyz.size() / 3; ++j) {
    if (j == i) continue;
    const double* q = &xyz[3 * j];
    Plane h{};
    long double c = weights.empty() ? 0 : (static_cast<long double>(weights[i]) - weights[j]) / 2;
    for (int a = 0; a < 3; ++a) {
      h.n[a] = static_cast<long double>(q[a]) - p[a];
      c += (static_cast<long double>(q[a]) * q[a] - static_cast<long double>(p[a]) * p[a]) / 2;
    }
    h.c = c;
    planes.push_back(h);
  }
  return planes;
}

// The cell's vertices and the brute force's are the same points (the library's may repeat
// a vertex of degree > 3 within rounding).
inline void expect_same_vertices(const Cell3& c, const std::vector<std::array<long double, 3>>& vertices,
                                 std::size_t i) {
  auto distance = [&](std::size_t k, const std::array<long double, 3>& y) {
    return std::abs(c.vertices[3 * k] - y[0]) + std::abs(c.vertices[3 * k + 1] - y[1]) +
           std::abs(c.vertices[3 * k + 2] - y[2]);
  };
  for (const auto& y : vertices) {
    long double best = 1;
    for (std::size_t k = 0; k < c.vertex_count(); ++k) best = std::min(best, distance(k, y));
    EXPECT_LT(best, 1e-12L) << "cell " << i;
  }
  for (std::size_t k = 0; k < c.vertex_count(); ++k) {
    long double best = 1;
    for (const auto& y : vertices) best = std::min(best, distance(k, y));
    EXPECT_LT(best, 1e-12L) << "cell " << i;
  }
}

}  // namespace tessera::test
