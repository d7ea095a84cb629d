// The Voronoi diagram of points in the plane, the dual of their Delaunay triangulation, and
// its cells clipped to a box or a convex polygon.
//
// Duality (seed 000): every finite Delaunay triangle gives a Voronoi vertex, its circumcenter;
// every Delaunay edge (a, b) gives the Voronoi edge shared by the cells of a and b, the part of
// their perpendicular bisector between the circumcenters of the edge's two triangles: a
// segment, or a ray beyond a hull edge. In dimension 1 (all points collinear) the edges are
// whole lines, the bisectors of consecutive points, and the cells are slabs between them.
//
// Orientation of an edge (the same for segments, rays and lines):
//
//                  vertex[1]          (or: far away along `direction`)
//                      ^
//          site[1]     |     site[0]  site[1] is on the left of the directed edge,
//             *        |        *     site[0] on its right; the Delaunay edge
//                      |              site[0] -> site[1] has the triangle of vertex[0]
//                  vertex[0]          on its left.
//
// Constructions are in double precision and never decide anything combinatorial: each
// circumcenter is computed relative to a vertex of its triangle (exactly, then rounded, when
// the triangle is too flat for plain doubles). Triangles with exactly the same circumcircle
// (cocircular points, decided by the exact in-circle test) get bit-identical circumcenters,
// so the Voronoi edge between them has length zero and the sites do not count as Voronoi
// neighbours. Coordinates are rounded to doubles in absolute terms: near 1e6 the diagram is
// only as fine as the doubles there (an ulp is 1e-10).
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "tessera/delaunay2.hpp"
#include "tessera/regular2.hpp"

namespace tessera {

struct VoronoiEdge2 {
  // The two vertices (representatives of duplicates) whose cells share this edge.
  std::uint32_t site[2];
  // Indices into Voronoi2::vertices() / 2, which are triangle indices of dt.triangles().
  // vertex[1] == kNone for a ray; both kNone for a line (dimension 1, it passes through the
  // midpoint of its sites).
  std::uint32_t vertex[2];
  // Unit vector: for a ray, its direction away from vertex[0] (out of the hull, normal to
  // the hull edge); for a line, its direction; (0, 0) for a segment.
  double direction[2];
};

class Voronoi2 {
public:
  Voronoi2() = default;
  explicit Voronoi2(const Delaunay2& dt);

  // Two coordinates per finite triangle of dt.triangles(), in that order: its circumcenter.
  // Empty in dimension < 2.
  std::span<const double> vertices() const noexcept { return vertices_; }
  // One per Delaunay edge, in the order of dt.triangles() (edge i of triangle t, each edge
  // at its first triangle); in dimension 1, one line per pair of consecutive points.
  std::span<const VoronoiEdge2> edges() const noexcept { return edges_; }

private:
  std::vector<double> vertices_;
  std::vector<VoronoiEdge2> edges_;
};

// Voronoi cells intersected with a convex region, one per INPUT point, in input order.
// The cells of the distinct points (representative[i] == i) partition the region: their
// areas add up to its area (to rounding). The partition has no gaps or overlaps by
// construction: neighbouring cells share their common edge as the same two doubles, and
// cut it at the region's sides at the same points. On a box those points lie exactly on the
// sides; on a slanted side of a polygon they are rounded to doubles, so the outline that
// the cells tile may differ from the polygon by an ulp of the coordinates. Cell vertices
// are circumcenters computed in floating point: around nearly cocircular points they may
// zigzag by their rounding error, so a cell is convex only up to that.
// A duplicate input point gets a copy of the cell of the vertex it was merged onto
// (representative[i] != i), so it is counted twice in a sum over all inputs. A point outside
// the region may get an empty cell (no vertices, area 0), and so does a point removed from a
// dynamic Delaunay2 (representative kNone).
struct ClippedCells2 {
  // Polygon vertices x0, y0, x1, y1, ... of all cells, each cell counter-clockwise, without
  // repeated consecutive vertices. A cell that the region's boundary cuts down to zero width
  // may keep one or two vertices (area 0).
  std::vector<double> xy;
  // Cell i has the vertices [offsets[i], offsets[i+1]) (vertex k at xy[2k], xy[2k+1]);
  // n + 1 entries for n input points.
  std::vector<std::uint32_t> offsets;
  // Per cell: area (n values), centroid (2n values), computed relative to the cell's first
  // vertex. An area underflows or overflows when cells are smaller than about 1e-154 or
  // larger than 1e154 (the polygon and centroid do not). The centroid of a cell of zero area
  // is the mean of its vertices; of an empty cell, NaN.
  std::vector<double> area, centroid;
  // Voronoi neighbours of cell i, [neighbor_offsets[i], neighbor_offsets[i+1]) in
  // `neighbors`: the vertices (representatives) whose shared edge keeps a positive length
  // after clipping, counter-clockwise around the cell. The relation is symmetric over the
  // representatives.
  std::vector<std::uint32_t> neighbor_offsets, neighbors;
  // dt.vertex_of_input(): the vertex whose cell each input point shares (kNone: removed).
  std::vector<std::uint32_t> representative;

  std::size_t size() const noexcept { return area.size(); }
  std::span<const double> cell_xy(std::size_t i) const {
    return std::span<const double>(xy).subspan(2 * std::size_t{offsets[i]},
                                               2 * std::size_t{offsets[i + 1] - offsets[i]});
  }
  std::span<const std::uint32_t> cell_neighbors(std::size_t i) const {
    return std::span<const std::uint32_t>(neighbors).subspan(
        neighbor_offsets[i], neighbor_offsets[i + 1] - neighbor_offsets[i]);
  }
};

// The box the cells are clipped to by default, (xmin, ymin, xmax, ymax): the points'
// bounding box grown on every side by `margin` times its larger side, so that the outer
// cells show some of their unbounded extent and collinear points still get an area (a
// single point: margin times its largest coordinate magnitude, at least margin); no points:
// the unit square.
std::array<double, 4> default_clip_box(std::span<const double> xy, double margin = 0.1);

// Cells clipped to the box [xmin, xmax] x [ymin, ymax]. Throws InputError unless the bounds
// are finite with xmin < xmax and ymin < ymax.
ClippedCells2 clip_cells(const Delaunay2& dt, double xmin, double ymin, double xmax, double ymax);
// Cells clipped to a convex polygon given as x0, y0, x1, y1, ... counter-clockwise (a
// closing copy of the first vertex is allowed). Throws InputError if a coordinate is not
// finite, or the polygon is not strictly convex and counter-clockwise (three consecutive
// collinear vertices are refused too).
ClippedCells2 clip_cells(const Delaunay2& dt, std::span<const double> convex_polygon_xy);

// The power cells of a regular triangulation (seed 000: the power diagram, its dual), the
// same way: the cell of weighted point p is where its power distance |x - p|^2 - w_p is the
// least, a polygon of the power centers of p's triangles (the centers of their orthogonal
// circles, bit-identical where the exact power test says two triangles share one), closed
// far away beyond the hull. A site may lie outside its own cell; a hidden point (and an
// input merged onto it) has an empty cell.
ClippedCells2 clip_cells(const Regular2& rt, double xmin, double ymin, double xmax, double ymax);
ClippedCells2 clip_cells(const Regular2& rt, std::span<const double> convex_polygon_xy);

// The largest empty circle: the largest circle with no point inside whose center lies in the
// convex hull (seed 000). Its center is a Voronoi vertex inside the hull, or a point where a
// Voronoi edge crosses the hull boundary. Which Voronoi vertices lie inside the hull, and in
// which order the bisectors cross a hull edge, are decided exactly (orient2d_circumcenter,
// compare_bisector_crossings); the centers and radii are computed in double and the largest
// radius wins. On a line (dimension 1): the middle of the largest gap. `sites` are the
// points on the circle that define it: three, or two on the hull boundary.
struct EmptyCircle {
  double center[2] = {0.0, 0.0};
  double radius = 0.0;
  std::uint32_t sites[3] = {kNone, kNone, kNone};
};
EmptyCircle largest_empty_circle(const Delaunay2& dt);

}  // namespace tessera
