// The Voronoi cells of points in space, clipped to a box and optionally to a convex
// polyhedron given as half-spaces (the 3D counterpart of clip_cells in voronoi2.hpp).
//
// The cell of a site v is the intersection of the clip region with the half-spaces
// |x - v| <= |x - w| of its Delaunay neighbours w (seed 000: the Voronoi cell of a site is
// bounded by the bisectors of its Delaunay edges alone). Each cell is built by cutting the
// region's polyhedron with those bisector planes, nearest neighbour first (as voro++ does, but
// with the neighbours known from the triangulation instead of searched for). Coplanar and
// collinear points work the same way with the neighbours of their planar triangulation or
// of their chain: the cells are prisms or slabs; a single distinct point gets the region.
//
// What is exact and what is not. The neighbour candidates come from the exact Delaunay3.
// Whether a Voronoi face between two Delaunay neighbours has zero area before clipping (all
// the tetrahedra around their Delaunay edge on one sphere, as on grids, where many Voronoi
// vertices coincide) is decided exactly with insphere, whenever the floating-point cut is
// within rounding of touching the cell: such a neighbour is dropped by both cells, so grids
// give cubes with six faces, not slivers. Everything else is floating point: the cut of a
// cell by a plane classifies its vertices by the sign of a double (vertices within 2^-44 of
// the cell's size from the plane count as on it, so that the many planes through one point
// of cospherical input cut consistently), and every cell is computed on its own. The cells
// therefore partition the region up to rounding (volumes sum to its volume within 1e-12
// relative in the tests), and a Voronoi face whose clipped area is at the level of rounding
// may appear in one of its two cells only. Without geometry (Voronoi3Options), the cells of
// interior points (all their Voronoi vertices strictly inside the region) are assembled from
// the circumcenters of their tetrahedra instead of cut: the same cells up to rounding.
//
// Coordinates are taken relative to each site and scaled by a power of two near the region's
// size, so cells of points near 1e6 and regions of size 1e-200 or 1e200 are as accurate as
// any. Volumes and areas are returned in true units: they underflow or overflow for cells
// smaller than about 1e-100 or larger than 1e100 (the vertices do not).
//
// Duplicates and points outside the region, as in clip_cells: a duplicate input point gets
// the cell of the vertex it was merged onto (representative()[i] != i), so it is counted
// twice in a sum over all inputs; its neighbours are representatives. A point outside the
// region gets the part of its Voronoi cell inside the region, which is often empty (no
// faces, volume 0, centroid NaN); the cells of the distinct points still partition it. A
// point removed from the triangulation (representative kNone) has an empty cell too.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "tessera/delaunay3.hpp"
#include "tessera/regular3.hpp"

namespace tessera {

// The half-space normal . x <= offset.
struct HalfSpace3 {
  double normal[3];
  double offset;
};

// The box [lo, hi] intersected with the half-spaces (none: the box itself).
struct ClipRegion3 {
  double lo[3] = {0.0, 0.0, 0.0};
  double hi[3] = {1.0, 1.0, 1.0};
  std::vector<HalfSpace3> half_spaces;

  static ClipRegion3 box(double xmin, double ymin, double zmin, double xmax, double ymax, double zmax) {
    ClipRegion3 r;
    r.lo[0] = xmin, r.lo[1] = ymin, r.lo[2] = zmin;
    r.hi[0] = xmax, r.hi[1] = ymax, r.hi[2] = zmax;
    return r;
  }
};

// The default region of the cells: the points' bounding box grown as default_clip_box
// (voronoi2.hpp) grows it in 2D; no points: the unit cube.
ClipRegion3 default_clip_region(std::span<const double> xyz, double margin = 0.1);

// Face neighbour ids: a site's vertex id (>= 0), or a negative id naming the region's side
// the face lies on, as voro++ numbers its walls: -1 x = xmin, -2 x = xmax, -3 y = ymin,
// -4 y = ymax, -5 z = zmin, -6 z = zmax, and -7 - k for half-space k.
inline constexpr std::int32_t kWallXMin = -1, kWallXMax = -2, kWallYMin = -3, kWallYMax = -4,
                              kWallZMin = -5, kWallZMax = -6;
constexpr std::int32_t half_space_wall(std::size_t k) noexcept { return -7 - static_cast<std::int32_t>(k); }

struct Voronoi3Options {
  // false: keep only what voro++'s volume-and-neighbours loop gives (volume, area, centroid,
  // face neighbours), not the vertices and faces; about a third less memory traffic.
  bool geometry = true;
  // Threads for the cells (each cell is computed on its own); 0: one per core
  // (std::thread::hardware_concurrency). The result is identical for every count.
  unsigned threads = 0;
};

// One cell: its vertices (x, y, z interleaved, in true coordinates) and its faces, each a
// loop of indices into those vertices, counter-clockwise seen from outside the cell.
struct Cell3 {
  std::span<const double> vertices;
  std::span<const std::uint32_t> face_ends;  // face k: loop[face_ends[k-1] .. face_ends[k])
  std::span<const std::uint32_t> loop;
  std::span<const std::int32_t> neighbors;   // per face
  std::size_t vertex_count() const noexcept { return vertices.size() / 3; }
  std::size_t face_count() const noexcept { return neighbors.size(); }
  std::span<const std::uint32_t> face(std::size_t k) const {
    const std::uint32_t b = k == 0 ? 0 : face_ends[k - 1];
    return loop.subspan(b, face_ends[k] - b);
  }
};

class Voronoi3 {
public:
  Voronoi3() = default;
  // Throws InputError unless the region's bounds are finite with lo < hi on every axis, every
  // half-space has a finite non-zero normal and a finite offset, and the region is not empty.
  Voronoi3(const Delaunay3& dt, const ClipRegion3& region, const Voronoi3Options& options = {});
  // The power cells of a regular triangulation (seed 000: the power diagram, its dual): the
  // cell of a weighted point p is where its power distance |x - p|^2 - w_p is the least,
  // bounded by the radical planes of its neighbours in rt. Built as above, with the radical
  // plane in place of the bisector, cut in the order of the planes' distance to the site
  // (voro++'s radical mode), and the exact power test in place of insphere. A site may lie
  // outside its own cell; a hidden point (and an input merged onto it) has an empty cell.
  // The cells of the live, non-hidden points partition the region as the Voronoi cells do.
  Voronoi3(const Regular3& rt, const ClipRegion3& region, const Voronoi3Options& options = {});

  // One cell per input point, in input order.
  std::size_t size() const noexcept { return volume_.size(); }
  bool has_geometry() const noexcept { return geometry_; }
  // Vertices and faces of cell i (Error without geometry).
  Cell3 cell(std::size_t i) const;
  double volume(std::size_t i) const noexcept { return volume_[i]; }
  double area(std::size_t i) const noexcept { return area_[i]; }
  std::array<double, 3> centroid(std::size_t i) const noexcept {
    return {centroid_[3 * i], centroid_[3 * i + 1], centroid_[3 * i + 2]};
  }
  // The neighbour id of each face of cell i (see kWallXMin), in the order of cell(i)'s faces.
  std::span<const std::int32_t> neighbors(std::size_t i) const noexcept {
    const Record& r = record(i);
    return std::span<const std::int32_t>(face_neighbor_).subspan(r.face_begin, r.face_count);
  }
  std::span<const double> volumes() const noexcept { return volume_; }
  // dt.vertex_of_input(): the vertex whose cell each input point shares.
  std::span<const std::uint32_t> representative() const noexcept { return representative_; }

private:
  friend struct Voronoi3Builder;
  void build(const Delaunay3& dt, std::span<const double> weights, const ClipRegion3& region,
             const Voronoi3Options& options);
  // Per vertex (representative): where its cell is stored. Cells are stored in the order
  // they are computed (spatial), so the records point into the arrays.
  struct Record {
    std::uint64_t vertex_begin = 0, face_begin = 0, loop_begin = 0;
    std::uint32_t vertex_count = 0, face_count = 0;
  };
  std::vector<Record> records_;
  // Input i's record: its vertex's, or an empty one for a removed point.
  const Record& record(std::size_t i) const noexcept {
    static constexpr Record kEmpty{};
    return representative_[i] == kNone ? kEmpty : records_[representative_[i]];
  }
  std::vector<std::uint32_t> representative_;
  std::vector<double> volume_, area_, centroid_;
  std::vector<double> vertices_;
  std::vector<std::uint32_t> face_end_, loop_;
  std::vector<std::int32_t> face_neighbor_;
  bool geometry_ = false;
};

// The cells clipped to a region, beside voronoi2.hpp's clip_cells: the same as constructing
// the Voronoi3.
Voronoi3 clip_cells(const Delaunay3& dt, const ClipRegion3& region, const Voronoi3Options& options = {});
Voronoi3 clip_cells(const Regular3& rt, const ClipRegion3& region, const Voronoi3Options& options = {});

// A line of text per cell from a voro++-style format string, with voro++'s meanings:
//   %i id   %x %y %z %q position ("%x %y %z")   %r radius, sqrt(w) (power cells; nan for
//   w < 0)   %v volume   %F surface area
//   %c centroid relative to the site, %C in global coordinates ("x y z")
//   %w number of vertices   %p / %P vertices "(x,y,z) ..." relative to the site / global
//   %s number of faces   %n face neighbours (negative: walls)   %a face orders
//   %f face areas   %t face loops "(0,1,2) ..." (0-based indices into %p/%P)   %% a percent
// `xyz` are the input points, `weights` their weights (power cells: rt.weights(); %r needs
// them). Vertex and face entries need geometry (InputError without; so does an unknown %
// sequence).
std::string format_cell(const Voronoi3& cells, std::span<const double> xyz, std::size_t i,
                        std::string_view format, std::span<const double> weights = {});
// Throws InputError for a format that format_cell would refuse (checked once, up front).
void check_cell_format(std::string_view format, bool geometry, bool weighted = false);
// Whether a format uses per-vertex or per-face entries (needs Voronoi3Options::geometry).
bool cell_format_needs_geometry(std::string_view format);

// The largest sphere with no point inside whose center lies in the convex hull. Its center is
// a Voronoi vertex inside the hull, a point where a Voronoi edge crosses a hull triangle, or
// where a Voronoi face crosses a hull edge. Which Voronoi vertices lie inside the hull is
// decided exactly (orient3d_circumcenter); the crossings with the hull boundary are the
// vertices of the Voronoi cells restricted to each hull triangle, clipped in double; the
// largest radius wins. Coplanar points (dimension 2): the same restricted cells in each
// triangle of the plane; collinear: the middle of the largest gap. `sites` are the points on
// the sphere that define the center: four inside, three or two on the boundary (the rest
// kNone).
struct EmptySphere {
  double center[3] = {0.0, 0.0, 0.0};
  double radius = 0.0;
  std::uint32_t sites[4] = {kNone, kNone, kNone, kNone};
};
EmptySphere largest_empty_sphere(const Delaunay3& dt);

}  // namespace tessera
