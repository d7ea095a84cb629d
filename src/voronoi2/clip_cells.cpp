// Voronoi cells clipped to a convex region: per distinct point, its cell as a polygon of
// circumcenters (closed far away for hull points), cut by the region's sides; slabs in
// dimension 1, the whole region in dimension 0.
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "circumcenter.hpp"
#include "kernel/huge_pages.hpp"
#include "polygon_clip.hpp"
#include "tessera/tds2.hpp"
#include "tessera/error.hpp"
#include "tessera/voronoi2.hpp"

namespace tessera {
namespace {

using detail::CellPolygon;
using detail::CellVertex;
using detail::kBoundaryEdge;
using detail::kFarEdge;

// Far points of unbounded cells lie this many times (distance to the region's center +
// region size) out: the angle under which the region's center sees any far point then
// differs from its ray's direction by under a degree, which is what the closure relies on.
constexpr double kFarFactor = 64.0;

// How many points ahead the loop over cells prefetches their triangles.
constexpr std::uint32_t kLookAhead = 8;

// The clip region: a box, or a strictly convex counter-clockwise polygon.
class Region {
public:
  explicit Region(double xmin, double ymin, double xmax, double ymax)
      : box_(true), xmin_(xmin), ymin_(ymin), xmax_(xmax), ymax_(ymax) {
    corners_ = {xmin, ymin, xmax, ymin, xmax, ymax, xmin, ymax};
    finish();
  }
  explicit Region(std::vector<double> corners) : box_(false), corners_(std::move(corners)) {
    xmin_ = xmax_ = corners_[0];
    ymin_ = ymax_ = corners_[1];
    for (std::size_t k = 0; k < corners_.size(); k += 2) {
      xmin_ = std::min(xmin_, corners_[k]);
      xmax_ = std::max(xmax_, corners_[k]);
      ymin_ = std::min(ymin_, corners_[k + 1]);
      ymax_ = std::max(ymax_, corners_[k + 1]);
    }
    finish();
  }

  std::size_t corner_count() const noexcept { return corners_.size() / 2; }
  const double* corner(std::size_t k) const noexcept { return &corners_[2 * k]; }
  double center_x() const noexcept { return center_[0]; }
  double center_y() const noexcept { return center_[1]; }
  double size() const noexcept { return size_; }

  bool contains(const double* p) const noexcept {
    if (!(p[0] >= xmin_ && p[0] <= xmax_ && p[1] >= ymin_ && p[1] <= ymax_)) return false;
    if (box_) return true;
    const std::size_t m = corner_count();
    for (std::size_t k = 0; k < m; ++k)
      if (orient2d(corner(k), corner(k + 1 == m ? 0 : k + 1), p) < 0) return false;
    return true;
  }

  // poly = poly cut by every side; `scratch` and `sides` are reused buffers. Identical to
  // nothing when every vertex is in the region (the caller's fast path).
  void clip(CellPolygon& poly, CellPolygon& scratch, std::vector<signed char>& sides) const {
    if (box_) {
      const detail::BoxSide box_sides[4] = {
          {1, ymin_, true}, {0, xmax_, false}, {1, ymax_, false}, {0, xmin_, true}};
      for (const auto& s : box_sides) {
        if (detail::clip_half_plane(poly, s, scratch, sides)) poly.swap(scratch);
        if (poly.size() == 0) return;
      }
      return;
    }
    const std::size_t m = corner_count();
    for (std::size_t k = 0; k < m; ++k) {
      const detail::LineSide s{corner(k), corner(k + 1 == m ? 0 : k + 1), unit_};
      if (detail::clip_half_plane(poly, s, scratch, sides)) poly.swap(scratch);
      if (poly.size() == 0) return;
    }
  }

private:
  void finish() {
    center_[0] = 0.5 * xmin_ + 0.5 * xmax_;
    center_[1] = 0.5 * ymin_ + 0.5 * ymax_;
    size_ = std::max(xmax_ - xmin_, ymax_ - ymin_);
    unit_ = std::ldexp(1.0, -std::ilogb(size_));
  }

  bool box_;
  double xmin_ = 0, ymin_ = 0, xmax_ = 0, ymax_ = 0;
  std::vector<double> corners_;
  double center_[2] = {0, 0};
  double size_ = 0;
  double unit_ = 1;  // 2^-e for the region's size near 2^e
};

struct CellMeasure {
  double area = 0.0;
  double centroid[2] = {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
};

// Area and centroid, relative to the first vertex so that the terms are as small as the
// cell: with that origin every term of a convex polygon is >= 0, no cancellation, and the
// centroid quotient is accurate whenever the area is positive.
CellMeasure measure(const CellPolygon& poly) {
  CellMeasure r;
  const std::size_t m = poly.size();
  if (m == 0) return r;
  const double* o = poly[0].p;
  double extent = 0.0;
  for (std::size_t k = 1; k < m; ++k)
    extent = std::max({extent, std::abs(poly[k].p[0] - o[0]), std::abs(poly[k].p[1] - o[1])});
  // Cells smaller than 2^-250 or larger than 2^250 are measured in units of 2^e, so that the
  // cubic terms of the centroid neither underflow nor overflow.
  int e = 0;
  if (extent > 0.0 && !(extent >= 0x1p-250 && extent <= 0x1p250)) e = std::ilogb(extent);
  auto local = [&](std::size_t k, int axis) {
    const double d = poly[k].p[axis] - o[axis];
    return e == 0 ? d : std::ldexp(d, -e);
  };
  double twice_area = 0.0, sx = 0.0, sy = 0.0, mean_x = 0.0, mean_y = 0.0;
  double x0 = 0.0, y0 = 0.0;
  for (std::size_t k = 0; k < m; ++k) {
    const std::size_t l = k + 1 == m ? 0 : k + 1;
    const double x1 = local(l, 0), y1 = local(l, 1);
    const double c = x0 * y1 - x1 * y0;
    twice_area += c;
    sx += (x0 + x1) * c;
    sy += (y0 + y1) * c;
    mean_x += x0;
    mean_y += y0;
    x0 = x1;
    y0 = y1;
  }
  r.area = std::ldexp(0.5 * twice_area, 2 * e);
  const double ux = twice_area > 0.0 ? sx / (3.0 * twice_area) : mean_x / static_cast<double>(m);
  const double uy = twice_area > 0.0 ? sy / (3.0 * twice_area) : mean_y / static_cast<double>(m);
  r.centroid[0] = o[0] + std::ldexp(ux, e);
  r.centroid[1] = o[1] + std::ldexp(uy, e);
  return r;
}

// Whether the edge leaving vertex k is shared with a neighbouring cell (and not of length 0).
bool is_neighbour_edge(const CellPolygon& poly, std::size_t k) noexcept {
  const CellVertex& a = poly[k];
  const CellVertex& b = poly[k + 1 == poly.size() ? 0 : k + 1];
  return a.label < kFarEdge && (a.p[0] != b.p[0] || a.p[1] != b.p[1]);
}

std::uint32_t checked_count(std::size_t count) {
  if (count > kNone) throw Error("clip_cells: more than 2^32 cell vertices");
  return static_cast<std::uint32_t>(count);
}

// Writes the cells, in input order, into a ClippedCells2.
class CellWriter {
public:
  CellWriter(const Delaunay2& dt, ClippedCells2& out) : out_(out) {
    const std::size_t n = dt.input_size();
    out_.representative.assign(dt.vertex_of_input().begin(), dt.vertex_of_input().end());
    written_at_.assign(n, kNone);
    out_.offsets.reserve(n + 1);
    out_.neighbor_offsets.reserve(n + 1);
    out_.area.reserve(n);
    out_.centroid.reserve(2 * n);
    // About six vertices and neighbours per cell (Euler), plus the clipped boundary.
    out_.xy.reserve(14 * n);
    out_.neighbors.reserve(6 * n);
    detail::advise_huge_pages(out_.offsets);
    detail::advise_huge_pages(out_.neighbor_offsets);
    detail::advise_huge_pages(out_.area);
    detail::advise_huge_pages(out_.centroid);
    detail::advise_huge_pages(out_.xy);
    detail::advise_huge_pages(out_.neighbors);
    out_.offsets.push_back(0);
    out_.neighbor_offsets.push_back(0);
  }

  // Starts the record of input point i: returns the vertex whose cell the caller is to
  // add(), or kNone when the record is complete already (a copy of the cell of its vertex,
  // written for an earlier input point, or an empty cell for a removed point).
  std::uint32_t begin(std::uint32_t i) {
    const std::uint32_t v = out_.representative[i];
    if (v == kNone) {
      finish_cell(CellMeasure{});
      return kNone;
    }
    if (written_at_[v] != kNone) {
      add_copy(written_at_[v]);
      return kNone;
    }
    written_at_[v] = i;
    return v;
  }

  void add(const CellPolygon& poly) {
    for (std::size_t k = 0; k < poly.size(); ++k) {
      out_.xy.push_back(poly[k].p[0]);
      out_.xy.push_back(poly[k].p[1]);
      if (is_neighbour_edge(poly, k)) out_.neighbors.push_back(poly[k].label);
    }
    finish_cell(measure(poly));
  }

private:
  // Appends a copy of the record of an earlier input point.
  void add_copy(std::uint32_t of) {
    for (std::size_t k = 2 * std::size_t{out_.offsets[of]}; k < 2 * std::size_t{out_.offsets[of + 1]}; ++k) {
      const double x = out_.xy[k];
      out_.xy.push_back(x);
    }
    for (std::size_t k = out_.neighbor_offsets[of]; k < out_.neighbor_offsets[of + 1]; ++k) {
      const std::uint32_t v = out_.neighbors[k];
      out_.neighbors.push_back(v);
    }
    CellMeasure m;
    m.area = out_.area[of];
    m.centroid[0] = out_.centroid[2 * std::size_t{of}];
    m.centroid[1] = out_.centroid[2 * std::size_t{of} + 1];
    finish_cell(m);
  }

  void finish_cell(const CellMeasure& m) {
    out_.offsets.push_back(checked_count(out_.xy.size() / 2));
    out_.neighbor_offsets.push_back(checked_count(out_.neighbors.size()));
    out_.area.push_back(m.area);
    out_.centroid.push_back(m.centroid[0]);
    out_.centroid.push_back(m.centroid[1]);
  }

  ClippedCells2& out_;
  std::vector<std::uint32_t> written_at_;  // per vertex: the input point holding its cell
};

// Point where the Voronoi ray of the hull edge from -> to, leaving the circumcenter c, is
// taken to end. A function of (c, from, to) only, so both cells of the ray get the same one.
void far_point(const double* c, const double* from, const double* to, const Region& region,
               double* out) {
  double d[2];
  detail::right_normal(from, to, d);
  const double r = kFarFactor * (std::max(std::abs(c[0] - region.center_x()),
                                          std::abs(c[1] - region.center_y())) + region.size());
  out[0] = c[0] + r * d[0];
  out[1] = c[1] + r * d[1];
}

// Far point of the cell of hull vertex v between its two rays (hull edges p -> v -> q):
// along the outward bisector of v's normal cone, every point of which is in v's cell
// (seed 000: for y = v + n with n . (w - v) <= 0 for every site w, v is a nearest site).
// Splitting the far closure there keeps each of its steps under a right angle. A power
// cell holds those points only far enough out (its site need not be in it): `reach` is
// at least the distance of the rays' starting points from the region's center.
void far_apex(const double* p, const double* v, const double* q, const Region& region, double reach,
              double* out) {
  double d1[2], d2[2], u[2];
  detail::right_normal(p, v, d1);
  detail::right_normal(v, q, d2);
  // The sum of the normals cancels as the corner sharpens; their difference is then the
  // well-conditioned one (perpendicular to the bisector).
  if (d1[0] * d2[0] + d1[1] * d2[1] >= 0.0) detail::unit_vector(d1[0] + d2[0], d1[1] + d2[1], u);
  else detail::unit_vector(d2[1] - d1[1], d1[0] - d2[0], u);
  const double r = kFarFactor * (std::max({std::abs(v[0] - region.center_x()),
                                           std::abs(v[1] - region.center_y()), reach}) + region.size());
  out[0] = v[0] + r * u[0];
  out[1] = v[1] + r * u[1];
}

// The polygon of a vertex's cell before clipping: the circumcenters of its triangles
// counter-clockwise (seed 000: the Voronoi vertices of a cell are the circumcenters of the
// Delaunay triangles around its site, in angular order), closed far away beyond the hull.
class CellBuilder {
public:
  CellBuilder(const Delaunay2& dt, const double* centers, const Region& region, bool weighted)
      : points_(dt.points()), tri_(dt.tds().raw_triangles()), centers_(centers), region_(region),
        stars_(dt.tds(), dt.input_size()), weighted_(weighted) {}

  // Called a few vertices ahead of build(v): their loads go to random places.
  void prefetch(std::uint32_t v) const noexcept { stars_.prefetch(v, centers_); }

  // The cell of vertex v; returns whether every vertex of the polygon is in the region
  // (then clipping would leave it unchanged).
  bool build(std::uint32_t v, CellPolygon& poly) {
    const bool on_hull = stars_.around(v, star_, scratch_);
    // The edge between the circumcenters of consecutive triangles is dual to their common
    // edge (v, w), w = the corner after v's plus two: its label.
    poly.clear();
    bool inside = true;
    for (const auto& x : star_) {
      const double* p = center(x.slot);
      inside = inside && region_.contains(p);
      poly.push(p, tri_[3 * std::size_t{x.slot} + (x.corner + 2) % 3]);
    }
    if (on_hull) {
      // Out along the ray of hull edge p -> v, round by the far apex, back along the ray of
      // v -> q: a polygon whose part in the region is the cell's (the far points are
      // outside it), sharing its rays exactly with the neighbours p and q.
      const auto& last = star_.back();
      const auto& head = star_.front();
      const std::uint32_t p = tri_[3 * std::size_t{last.slot} + (last.corner + 2) % 3];
      const std::uint32_t q = tri_[3 * std::size_t{head.slot} + (head.corner + 1) % 3];
      double far_out[2], apex[2], far_in[2];
      far_point(center(last.slot), point(p), point(v), region_, far_out);
      double reach = 0.0;
      if (weighted_)
        for (const double* c : {center(last.slot), center(head.slot)})
          reach = std::max({reach, 2 * std::abs(c[0] - region_.center_x()), 2 * std::abs(c[1] - region_.center_y())});
      far_apex(point(p), point(v), point(q), region_, reach, apex);
      far_point(center(head.slot), point(v), point(q), region_, far_in);
      poly.push(far_out, kFarEdge);
      poly.push(apex, kFarEdge);
      poly.push(far_in, q);
      inside = false;
    }
    poly.close();
    return inside;
  }

private:
  const double* point(std::uint32_t v) const noexcept { return points_.data() + 2 * std::size_t{v}; }
  const double* center(std::uint32_t t) const noexcept { return centers_ + 2 * std::size_t{t}; }

  std::span<const double> points_;
  std::span<const std::uint32_t> tri_;
  const double* centers_;
  const Region& region_;
  VertexStars stars_;
  bool weighted_;
  std::vector<VertexStars::Corner> star_, scratch_;
};

// Weighted: the power cells (weights and, per vertex, whether it is hidden: its cell is
// empty).
struct Weights {
  std::span<const double> weights;
  std::vector<bool> hidden;
};

void clip_dimension2(const Delaunay2& dt, const Weights* weighted, const Region& region, CellWriter& writer) {
  const std::unique_ptr<double[]> centers =
      detail::slot_circumcenters(dt, weighted != nullptr ? weighted->weights : std::span<const double>{});
  CellBuilder builder(dt, centers.get(), region, weighted != nullptr);
  CellPolygon poly, scratch;
  std::vector<signed char> sides;
  const auto representative = dt.vertex_of_input();
  const std::size_t n = dt.input_size();
  for (std::uint32_t i = 0; i < n; ++i) {
    if (i + kLookAhead < n && representative[i + kLookAhead] != kNone)
      builder.prefetch(representative[i + kLookAhead]);
    const std::uint32_t v = writer.begin(i);
    if (v == kNone) continue;
    if (weighted != nullptr && weighted->hidden[v]) poly.clear();
    else if (!builder.build(v, poly)) region.clip(poly, scratch, sides);
    writer.add(poly);
  }
}

// Dimension 1: the cell of the k-th point along the line is the region between the
// bisectors of its neighbours along the line, all perpendicular to it: a slab
// sigma[k-1] <= s <= sigma[k] of s(x) = (x - base) . direction.
void clip_dimension1(const Delaunay2& dt, const Region& region, CellWriter& writer) {
  const auto points = dt.points();
  auto point = [&](std::uint32_t v) { return points.data() + 2 * std::size_t{v}; };
  const std::vector<std::uint32_t> chain = dt.hull();
  const std::size_t m = chain.size();
  const double* base = point(chain[0]);
  double direction[2];
  detail::unit_vector(point(chain[m - 1])[0] - base[0], point(chain[m - 1])[1] - base[1], direction);
  auto level = [&](const double* x) {
    return (x[0] - base[0]) * direction[0] + (x[1] - base[1]) * direction[1];
  };
  std::vector<std::uint32_t> rank(dt.input_size(), kNone);
  for (std::size_t k = 0; k < m; ++k) rank[chain[k]] = static_cast<std::uint32_t>(k);
  // Bisector levels, forced non-decreasing so that the slabs tile even where rounding
  // would make neighbouring ones overlap.
  std::vector<double> sigma(m - 1);
  double s_prev = level(point(chain[0]));
  for (std::size_t k = 0; k + 1 < m; ++k) {
    const double s_next = level(point(chain[k + 1]));
    sigma[k] = 0.5 * s_prev + 0.5 * s_next;
    if (k > 0) sigma[k] = std::max(sigma[k], sigma[k - 1]);
    s_prev = s_next;
  }
  const std::size_t corners = region.corner_count();
  std::vector<double> corner_level(corners);
  for (std::size_t j = 0; j < corners; ++j) corner_level[j] = level(region.corner(j));
  // Where side j of the region crosses level s: a function of (j, s) only, so that the two
  // slabs on either side of a bisector share their corners exactly.
  auto crossing = [&](std::size_t j, double s, double* out) {
    const std::size_t l = j + 1 == corners ? 0 : j + 1;
    const bool from_j = std::abs(corner_level[j] - s) <= std::abs(corner_level[l] - s);
    const double* a = region.corner(from_j ? j : l);
    const double* b = region.corner(from_j ? l : j);
    const double sa = corner_level[from_j ? j : l], sb = corner_level[from_j ? l : j];
    const double t = std::clamp((s - sa) / (sb - sa), 0.0, 1.0);
    out[0] = a[0] + t * (b[0] - a[0]);
    out[1] = a[1] + t * (b[1] - a[1]);
  };

  CellPolygon poly;
  const double infinity = std::numeric_limits<double>::infinity();
  double x[2];
  for (std::uint32_t i = 0; i < dt.input_size(); ++i) {
    const std::uint32_t v = writer.begin(i);
    if (v == kNone) continue;
    const std::size_t k = rank[v];
    const double lo = k > 0 ? sigma[k - 1] : -infinity;
    const double hi = k + 1 < m ? sigma[k] : infinity;
    const std::uint32_t below = k > 0 ? chain[k - 1] : kBoundaryEdge;
    const std::uint32_t above = k + 1 < m ? chain[k + 1] : kBoundaryEdge;
    poly.clear();
    // Walk the region's sides; emit the corners inside the slab and the crossings of the
    // slab's two lines, in order along each side. The label is that of the edge leaving a
    // point: along the side while inside, along a bisector after leaving through it.
    for (std::size_t j = 0; j < corners; ++j) {
      const std::size_t l = j + 1 == corners ? 0 : j + 1;
      const double sp = corner_level[j], sq = corner_level[l];
      if (sp >= lo && sp <= hi) {
        std::uint32_t label = kBoundaryEdge;
        if (sp == lo && sq < lo) label = below;
        if (sp == hi && sq > hi) label = above;
        poly.push(region.corner(j), label);
      }
      if (sp < sq) {
        if (sp < lo && lo < sq) {
          crossing(j, lo, x);
          poly.push(x, kBoundaryEdge);
        }
        if (sp < hi && hi < sq) {
          crossing(j, hi, x);
          poly.push(x, above);
        }
      } else if (sp > sq) {
        if (sq < hi && hi < sp) {
          crossing(j, hi, x);
          poly.push(x, kBoundaryEdge);
        }
        if (sq < lo && lo < sp) {
          crossing(j, lo, x);
          poly.push(x, below);
        }
      }
    }
    poly.close();
    writer.add(poly);
  }
}

ClippedCells2 clip_to_region(const Delaunay2& dt, const Weights* weighted, const Region& region) {
  ClippedCells2 out;
  CellWriter writer(dt, out);
  if (dt.dimension() == 2) {
    clip_dimension2(dt, weighted, region, writer);
  } else if (dt.dimension() == 1) {
    clip_dimension1(dt, region, writer);
  } else if (dt.dimension() == 0) {
    CellPolygon whole;
    for (std::size_t j = 0; j < region.corner_count(); ++j) whole.push(region.corner(j), kBoundaryEdge);
    for (std::uint32_t i = 0; i < dt.input_size(); ++i)
      if (writer.begin(i) != kNone) writer.add(whole);
  }
  return out;
}

Region box_region(double xmin, double ymin, double xmax, double ymax) {
  if (!(std::isfinite(xmin) && std::isfinite(ymin) && std::isfinite(xmax) && std::isfinite(ymax)))
    throw InputError("clip_cells: the box bounds must be finite");
  if (!(xmin < xmax && ymin < ymax))
    throw InputError("clip_cells: empty box [" + std::to_string(xmin) + ", " + std::to_string(xmax) +
                     "] x [" + std::to_string(ymin) + ", " + std::to_string(ymax) + "]");
  return Region(xmin, ymin, xmax, ymax);
}

Region polygon_region(std::span<const double> convex_polygon_xy) {
  if (convex_polygon_xy.size() % 2 != 0)
    throw InputError("clip_cells: the polygon needs an even number of coordinates, got " +
                     std::to_string(convex_polygon_xy.size()));
  for (std::size_t k = 0; k < convex_polygon_xy.size(); ++k)
    if (!std::isfinite(convex_polygon_xy[k]))
      throw InputError("clip_cells: polygon coordinate " + std::to_string(k) + " is not finite");
  std::vector<double> corners(convex_polygon_xy.begin(), convex_polygon_xy.end());
  if (corners.size() >= 4 && corners[0] == corners[corners.size() - 2] &&
      corners[1] == corners[corners.size() - 1])
    corners.resize(corners.size() - 2);
  const std::size_t m = corners.size() / 2;
  if (m < 3)
    throw InputError("clip_cells: the polygon needs at least 3 vertices, got " + std::to_string(m));
  auto c = [&](std::size_t k) { return &corners[2 * (k % m)]; };
  // Every turn strictly left, and every fan triangle from the first vertex counter-clockwise:
  // together they exclude the self-intersecting polygons that turn left throughout.
  for (std::size_t k = 0; k < m; ++k)
    if (orient2d(c(k), c(k + 1), c(k + 2)) <= 0)
      throw InputError("clip_cells: the polygon is not strictly convex and counter-clockwise at vertex " +
                       std::to_string((k + 1) % m));
  for (std::size_t k = 1; k + 1 < m; ++k)
    if (orient2d(c(0), c(k), c(k + 1)) <= 0)
      throw InputError("clip_cells: the polygon winds more than once (at vertex " + std::to_string(k) + ")");
  return Region(std::move(corners));
}

Weights weights_of(const Regular2& rt) {
  Weights w{rt.weights(), std::vector<bool>(rt.input_size(), false)};
  for (const std::uint32_t h : rt.hidden()) w.hidden[h] = true;
  return w;
}

}  // namespace

ClippedCells2 clip_cells(const Delaunay2& dt, double xmin, double ymin, double xmax, double ymax) {
  return clip_to_region(dt, nullptr, box_region(xmin, ymin, xmax, ymax));
}

ClippedCells2 clip_cells(const Delaunay2& dt, std::span<const double> convex_polygon_xy) {
  return clip_to_region(dt, nullptr, polygon_region(convex_polygon_xy));
}

ClippedCells2 clip_cells(const Regular2& rt, double xmin, double ymin, double xmax, double ymax) {
  const Weights w = weights_of(rt);
  return clip_to_region(detail::engine_of(rt), &w, box_region(xmin, ymin, xmax, ymax));
}

ClippedCells2 clip_cells(const Regular2& rt, std::span<const double> convex_polygon_xy) {
  const Weights w = weights_of(rt);
  return clip_to_region(detail::engine_of(rt), &w, polygon_region(convex_polygon_xy));
}

}  // namespace tessera
