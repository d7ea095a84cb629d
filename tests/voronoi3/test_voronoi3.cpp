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
#include "cells3_checks.hpp"
#include "tessera/delaunay3.hpp"
#include "tessera/error.hpp"
#include "tessera/voronoi3.hpp"

namespace tessera::test {
namespace {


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
    const long double volume = brute_force_volume(brute_force_planes(region, xyz, i), vertices);
    EXPECT_NEAR_L(cells.volume(i), volume, 1e-12) << "cell " << i;
    expect_same_vertices(cells.cell(i), vertices, i);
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
