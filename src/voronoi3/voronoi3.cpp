// Voronoi3: the cells of a Delaunay3's vertices clipped to a region, each the region's
// polyhedron cut by the bisector planes of the vertex's Delaunay neighbours.
//
// Why cut a polyhedron rather than join circumcenters: a cut handles the cells of hull
// points (unbounded before clipping), of coplanar and collinear points (prisms and slabs,
// whose neighbours come from the planar triangulation or the chain) and the region's
// half-spaces all in one way, and it needs no Voronoi vertex of the whole diagram. What the
// circumcenters would give exactly, the zero-area faces of cospherical groups, is asked of
// the exact predicates where a cut is too close to call (zero_area_face).
#include "tessera/voronoi3.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <thread>

#include "cell_polyhedron.hpp"
#include "kernel/huge_pages.hpp"
#include "tessera/error.hpp"
#include "tessera/predicates.hpp"
#include "tessera/spatial_sort.hpp"

namespace tessera {

namespace {

// A cut whose plane passes within this fraction of the cell's size of one of its vertices
// may be an artefact of rounding (the plane of a zero-area face touching the cell):
// generous, since it only decides when to ask the exact predicates.
constexpr double kMarginal = 0x1p-30;
// Vertices this close to a cutting plane (same units) are taken to lie on it: well above
// the rounding of the vertices, well below what moves a volume visibly (a cell keeps at
// most a slab this thin beyond its true face).
constexpr double kSnap = 0x1p-44;
// Circumcenters count as inside the region when this far inside, in units of its size.
constexpr double kInsideMargin = 0x1p-40;

// How many cells ahead the loop prefetches the first cell of a vertex's star.
constexpr std::size_t kLookAhead = 4;
// Runs of consecutive cells (in Hilbert order) go to the threads one at a time: long enough
// that a run's stars share their cells in the cache, short enough to balance the threads
// (about eight runs per thread). The result does not depend on their length.
constexpr std::size_t kShortestRun = 64, kLongestRun = 4096;

inline void prefetch(const void* p) noexcept {
#if defined(__GNUC__)
  __builtin_prefetch(p);
#else
  (void)p;
#endif
}

bool has(const std::uint32_t* c, std::uint32_t v) noexcept {
  return c[0] == v || c[1] == v || c[2] == v || c[3] == v;
}

void check_region(const ClipRegion3& region) {
  for (int a = 0; a < 3; ++a) {
    if (!std::isfinite(region.lo[a]) || !std::isfinite(region.hi[a]))
      throw InputError("Voronoi3: the box bounds must be finite");
    if (!(region.lo[a] < region.hi[a]))
      throw InputError("Voronoi3: empty box: on axis " + std::to_string(a) + ", " + std::to_string(region.lo[a]) +
                       " is not below " + std::to_string(region.hi[a]));
  }
  for (std::size_t k = 0; k < region.half_spaces.size(); ++k) {
    const HalfSpace3& h = region.half_spaces[k];
    const bool finite = std::isfinite(h.normal[0]) && std::isfinite(h.normal[1]) && std::isfinite(h.normal[2]) &&
                        std::isfinite(h.offset);
    if (!finite) throw InputError("Voronoi3: half-space " + std::to_string(k) + " is not finite");
    if (h.normal[0] == 0.0 && h.normal[1] == 0.0 && h.normal[2] == 0.0)
      throw InputError("Voronoi3: half-space " + std::to_string(k) + " has a zero normal");
  }
}

// The variable-length data of a run of consecutive cells (in the order they are computed),
// with the records' offsets relative to the run: the runs are joined in order afterwards, so
// the result is the same for any number of threads.
struct CellSink {
  std::vector<double> vertices;
  std::vector<std::uint32_t> face_end, loop;
  std::vector<std::int32_t> face_neighbor;
};

}  // namespace

// What every cell reads: the region, the triangulation's arrays, the stars' first cells, the
// order of the vertices and (without geometry) the circumcenters. Set up once; the cells are
// then made by CellMakers, one per thread.
struct Voronoi3Builder {
  // `weights`: empty for Voronoi cells, one per input for power cells.
  Voronoi3Builder(const Delaunay3& dt, std::span<const double> weights, const ClipRegion3& region, Voronoi3& out)
      : dt_(dt), weights_(weights), region_(region), out_(out), tet_(dt.tds().raw_tetrahedra()) {
    // Local coordinates are in units of 2^e near the region's size: no underflow of the
    // squared distances at 1e-200, no overflow at 1e200.
    double size = 0.0;
    for (int a = 0; a < 3; ++a) size = std::max(size, region.hi[a] - region.lo[a]);
    if (!std::isfinite(size)) size = std::numeric_limits<double>::max();
    exponent_ = std::ilogb(size);
    unit_ = std::ldexp(1.0, -exponent_);
    build_region();
  }

  void run(unsigned threads);
  class CellMaker;

  bool weighted() const noexcept { return !weights_.empty(); }
  // The weight of vertex v in local units (squared); 0 unweighted and for the apex.
  double local_weight(std::uint32_t v) const noexcept {
    return weighted() && v < kApex ? weights_[v] * unit_ * unit_ : 0.0;
  }

  struct LocalPlane {
    double n[3], c, norm;  // n . x <= c in local units relative to the region's center
  };

  const double* point(std::uint32_t v) const noexcept { return dt_.point(v); }
  const std::uint32_t* cell(std::uint32_t t) const noexcept { return &tet_[4 * std::size_t{t}]; }

  // The region's polyhedron in true coordinates: the box cut by the half-spaces (in
  // coordinates relative to the box's center), its vertices on the box walls put back
  // exactly on them.
  void build_region() {
    double center[3], lo[3], hi[3];
    for (int a = 0; a < 3; ++a) {
      center[a] = 0.5 * region_.lo[a] + 0.5 * region_.hi[a];
      lo[a] = (region_.lo[a] - center[a]) * unit_;
      hi[a] = (region_.hi[a] - center[a]) * unit_;
    }
    region_shape_.set_box(lo, hi);
    for (std::size_t k = 0; k < region_.half_spaces.size(); ++k) {
      const HalfSpace3& h = region_.half_spaces[k];
      // n . (center + x / unit) <= b  <=>  (s n) . x <= s (b - n . center) unit, for s a
      // power of two that brings n near 1.
      const double m = std::max({std::abs(h.normal[0]), std::abs(h.normal[1]), std::abs(h.normal[2])});
      const double s = std::ldexp(1.0, -std::ilogb(m));
      const double normal[3] = {h.normal[0] * s, h.normal[1] * s, h.normal[2] * s};
      const double offset = (h.offset * s - (normal[0] * center[0] + normal[1] * center[1] + normal[2] * center[2])) * unit_;
      local_half_spaces_.push_back({{normal[0], normal[1], normal[2]}, offset,
                                    std::abs(normal[0]) + std::abs(normal[1]) + std::abs(normal[2])});
      if (region_shape_.classify(normal, offset, 0.0, 0.0) != 0) region_shape_.cut(half_space_wall(k));
      if (region_shape_.empty()) throw InputError("Voronoi3: the clip region is empty");
    }
    for (int a = 0; a < 3; ++a) region_center_[a] = center[a];
    region_shape_.unload(center, unit_);
    snap_to_walls(region_shape_);
  }

  // Vertices of faces on the box walls get the wall's coordinate exactly.
  void snap_to_walls(detail::CellPolyhedron& shape) const {
    for (std::size_t f = 0; f < shape.face_count(); ++f) {
      const std::int32_t label = shape.label(f);
      if (label >= 0 || label < kWallZMax) continue;
      const int wall = -1 - label;
      const int axis = wall / 2;
      const double value = wall % 2 == 0 ? region_.lo[axis] : region_.hi[axis];
      for (std::uint32_t k = shape.face_begin(f); k < shape.face_end(f); ++k)
        shape.set_coordinate(shape.loop(k), axis, value);
    }
  }

  // One live cell per vertex (the walks of the stars start there), and the vertices in
  // Hilbert order: consecutive stars then share most of their cells, which stay in the cache
  // (in input order every star is a round of cache misses; measured: the cell loop ran
  // about twice as long in the order of the cells' slots).
  void index_stars() {
    first_cell_ = dt_.tds().cell_per_vertex(dt_.input_size());
    order_.clear();
    order_.reserve(dt_.vertex_count());
    for (const std::uint32_t v : hilbert_order_3d(dt_.points()))
      if (first_cell_[v] != kNone) order_.push_back(v);
  }

  // Circumcenters of the finite cells, in local units relative to the region's center
  // (computed relative to a vertex of the cell, then moved: accurate for data far from the
  // origin), and whether each lies strictly inside the region, by a margin far above its
  // rounding error (those on the region's boundary leave their cells to the cut): a center
  // outside, or of an infinite cell, is stored as NaN (a flag in its own cache line would
  // be one more miss per cell of a star: about 5% of the cells' time, median of 3).
  void compute_circumcenters(int threads) {
    const std::size_t slots = tet_.size() / 4;
    // Not value-initialised, and advised before the first write (which the threads share):
    // zero-filling 24 bytes per slot with 4 KiB pages cost as much as a tenth of the cells'
    // time in page faults and memset (perf).
    center_.reset(new double[3 * slots]);
    detail::advise_huge_pages(center_.get(), 3 * slots * sizeof(double));
    double lo[3], hi[3];
    for (int a = 0; a < 3; ++a) {
      lo[a] = (region_.lo[a] - region_center_[a]) * unit_ + kInsideMargin;
      hi[a] = (region_.hi[a] - region_center_[a]) * unit_ - kInsideMargin;
    }
    const auto count = static_cast<std::ptrdiff_t>(slots);
#pragma omp parallel for schedule(static) num_threads(threads)
    for (std::ptrdiff_t i = 0; i < count; ++i) {
      const auto t = static_cast<std::size_t>(i);
      const std::uint32_t* c = cell(static_cast<std::uint32_t>(t));
      if (c[0] >= kApex || c[1] >= kApex || c[2] >= kApex || c[3] >= kApex) {
        center_[3 * t] = kOutside;
        continue;
      }
      const double* a = point(c[0]);
      const double* b = point(c[1]);
      const double* d = point(c[2]);
      const double* e = point(c[3]);
      const double ux = (b[0] - a[0]) * unit_, uy = (b[1] - a[1]) * unit_, uz = (b[2] - a[2]) * unit_;
      const double vx = (d[0] - a[0]) * unit_, vy = (d[1] - a[1]) * unit_, vz = (d[2] - a[2]) * unit_;
      const double wx = (e[0] - a[0]) * unit_, wy = (e[1] - a[1]) * unit_, wz = (e[2] - a[2]) * unit_;
      double u2 = ux * ux + uy * uy + uz * uz, v2 = vx * vx + vy * vy + vz * vz, w2 = wx * wx + wy * wy + wz * wz;
      if (weighted()) {
        // The power center (orthocenter) solves 2 x . (b - a) = |b - a|^2 + w_a - w_b.
        const double wa = local_weight(c[0]);
        u2 += wa - local_weight(c[1]);
        v2 += wa - local_weight(c[2]);
        w2 += wa - local_weight(c[3]);
      }
      const double vwx = vy * wz - vz * wy, vwy = vz * wx - vx * wz, vwz = vx * wy - vy * wx;
      const double wux = wy * uz - wz * uy, wuy = wz * ux - wx * uz, wuz = wx * uy - wy * ux;
      const double uvx = uy * vz - uz * vy, uvy = uz * vx - ux * vz, uvz = ux * vy - uy * vx;
      const double det = ux * vwx + uy * vwy + uz * vwz;
      const double half_inverse = 0.5 / det;
      double* out = &center_[3 * t];
      out[0] = (a[0] - region_center_[0]) * unit_ + (u2 * vwx + v2 * wux + w2 * uvx) * half_inverse;
      out[1] = (a[1] - region_center_[1]) * unit_ + (u2 * vwy + v2 * wuy + w2 * uvy) * half_inverse;
      out[2] = (a[2] - region_center_[2]) * unit_ + (u2 * vwz + v2 * wuz + w2 * uvz) * half_inverse;
      bool in = out[0] > lo[0] && out[0] < hi[0] && out[1] > lo[1] && out[1] < hi[1] && out[2] > lo[2] && out[2] < hi[2];
      for (std::size_t k = 0; in && k < local_half_spaces_.size(); ++k) {
        const LocalPlane& h = local_half_spaces_[k];
        in = h.n[0] * out[0] + h.n[1] * out[1] + h.n[2] * out[2] < h.c - kInsideMargin * h.norm;
      }
      if (!in) out[0] = kOutside;
    }
  }

  const Delaunay3& dt_;
  std::span<const double> weights_;
  const ClipRegion3& region_;
  Voronoi3& out_;
  std::span<const std::uint32_t> tet_;
  int exponent_ = 0;
  double unit_ = 1.0;
  detail::CellPolyhedron region_shape_;
  std::vector<std::uint32_t> first_cell_, order_;
  double region_center_[3] = {0.0, 0.0, 0.0};
  std::vector<LocalPlane> local_half_spaces_;
  std::unique_ptr<double[]> center_;  // per cell slot (dual_cell); kOutside: not inside
  static constexpr double kOutside = std::numeric_limits<double>::quiet_NaN();
};

// The cells of runs of vertices, on one thread: its own cutting polyhedron and lists. Writes
// the per-vertex measures and records of its vertices (no other thread has them) and the
// rest into the run's sink.
class Voronoi3Builder::CellMaker {
public:
  explicit CellMaker(const Voronoi3Builder& b)
      : b_(b), dt_(b.dt_), out_(b.out_), tet_(b.tet_), exponent_(b.exponent_), unit_(b.unit_) {}

  void make(std::span<const std::uint32_t> vertices, CellSink& sink) {
    sink_ = &sink;
    // Without geometry, the cells of interior points come straight from the circumcenters
    // (see dual_cell); the cut serves the others.
    const bool dual = !out_.geometry_ && dt_.dimension() == 3;
    for (std::size_t k = 0; k < vertices.size(); ++k) {
      if (k + kLookAhead < vertices.size())
        prefetch(&tet_[4 * std::size_t{b_.first_cell_[vertices[k + kLookAhead]]}]);
      const std::uint32_t v = vertices[k];
      collect_star(v);
      if (dual && dual_cell(v)) continue;
      collect_neighbours(v);
      build_cell(v);
    }
  }

  // Collinear points: the neighbours along the chain.
  void make_chain(std::span<const std::uint32_t> chain, CellSink& sink) {
    sink_ = &sink;
    for (std::size_t k = 0; k < chain.size(); ++k) {
      const std::uint32_t v = chain[k];
      neighbours_.clear();
      if (k > 0) add_neighbour(v, chain[k - 1]);
      if (k + 1 < chain.size()) add_neighbour(v, chain[k + 1]);
      build_cell(v);
    }
  }

private:
  // A candidate face: the plane x . d <= offset (d = w - v, local units, relative to v)
  // and the order of the cuts, nearest plane first.
  struct Neighbour {
    double order, offset;
    std::uint32_t vertex;
  };

  const double* point(std::uint32_t v) const noexcept { return dt_.point(v); }
  const std::uint32_t* cell(std::uint32_t t) const noexcept { return &tet_[4 * std::size_t{t}]; }

  // The star of v: every cell having it.
  void collect_star(std::uint32_t v) { dt_.tds().star(v, b_.first_cell_[v], seen_, star_); }

  // The finite vertices of the star: v's Delaunay neighbours (in dimension 2, of the plane).
  void collect_neighbours(std::uint32_t v) {
    neighbours_.clear();
    seen_.clear();
    seen_.insert(v);
    for (const std::uint32_t t : star_) {
      const std::uint32_t* c = cell(t);
      for (int i = 0; i < 4; ++i) {
        const std::uint32_t u = c[i];
        if (u < kApex && seen_.insert(u)) add_neighbour(v, u);
      }
    }
  }

  // The cell of v from the circumcenters of its star, when none of them is infinite and all
  // lie inside the region (then the cell is unclipped): its faces are the rings of
  // circumcenters around v's Delaunay edges (seed 000), each fanned into tetrahedra with v.
  // About four times cheaper than cutting, and each circumcenter is computed once for its
  // four cells. Returns false (nothing stored) for a cell the cut must build.
  bool dual_cell(std::uint32_t v) {
    for (const std::uint32_t t : star_)
      if (std::isnan(b_.center_[3 * std::size_t{t}])) return false;
    const double* site = point(v);
    double s[3];
    for (int a = 0; a < 3; ++a) s[a] = (site[a] - b_.region_center_[a]) * unit_;
    Voronoi3::Record& r = out_.records_[v];
    r.face_begin = sink_->face_neighbor.size();
    r.face_count = 0;
    double volume6 = 0.0, area2 = 0.0, cen[3] = {0.0, 0.0, 0.0};
    double size2 = -1.0;  // weighted: the cell's scale, computed the first time a face is small
    // Each edge (v, w) once: w is listed when its ring is done (a short list, searched:
    // cheaper than a mark per vertex, whose ids are scattered in memory).
    done_.clear();
    for (const std::uint32_t t0 : star_) {
      const std::uint32_t* c0 = cell(t0);
      for (int j = 0; j < 4; ++j) {
        const std::uint32_t w = c0[j];
        if (w == v || std::find(done_.begin(), done_.end(), w) != done_.end()) continue;
        done_.push_back(w);
        ring_.clear();
        dt_.tds().for_each_cell_around_edge(v, w, t0, [&](std::uint32_t t) { ring_.push_back(t); });
        // The face polygon, relative to the site; fanned from its first vertex.
        const double* p0 = &b_.center_[3 * std::size_t{ring_[0]}];
        const double a0[3] = {p0[0] - s[0], p0[1] - s[1], p0[2] - s[2]};
        double face6 = 0.0, fc[3] = {0.0, 0.0, 0.0}, n[3] = {0.0, 0.0, 0.0};
        for (std::size_t k = 1; k + 1 < ring_.size(); ++k) {
          const double* p1 = &b_.center_[3 * std::size_t{ring_[k]}];
          const double* p2 = &b_.center_[3 * std::size_t{ring_[k + 1]}];
          const double b[3] = {p1[0] - s[0], p1[1] - s[1], p1[2] - s[2]};
          const double q[3] = {p2[0] - s[0], p2[1] - s[1], p2[2] - s[2]};
          const double t6 = a0[0] * (b[1] * q[2] - b[2] * q[1]) + a0[1] * (b[2] * q[0] - b[0] * q[2]) +
                            a0[2] * (b[0] * q[1] - b[1] * q[0]);
          face6 += t6;
          for (int a = 0; a < 3; ++a) fc[a] += t6 * (a0[a] + b[a] + q[a]);
          const double ux = b[0] - a0[0], uy = b[1] - a0[1], uz = b[2] - a0[2];
          const double wx = q[0] - a0[0], wy = q[1] - a0[1], wz = q[2] - a0[2];
          n[0] += uy * wz - uz * wy;
          n[1] += uz * wx - ux * wz;
          n[2] += ux * wy - uy * wx;
        }
        const double face_area2 = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        // A face of (nearly) zero area: dropped if exactly so (cospherical cells around the
        // edge), as the cut drops it.
        // (Measured against the squared distance to a vertex of the face: at least a quarter
        // of |v - w|^2, and no load of w's coordinates.)
        // Weighted, the site need not lie in its cell, so the scale is the cell's.
        bool marginal = face_area2 <= kMarginal * (a0[0] * a0[0] + a0[1] * a0[1] + a0[2] * a0[2]);
        if (!marginal && b_.weighted()) {
          if (size2 < 0.0) size2 = cell_size2(v);
          marginal = face_area2 <= kMarginal * size2;
        }
        if (marginal && zero_area_face(w)) continue;
        // The ring runs either way around the edge: orient every face outwards, which for a
        // Voronoi cell (the site inside) is to make its fan volumes positive; a power
        // cell's site may lie outside, so there the face normal must point along w - v.
        double sign = face6 < 0.0 ? -1.0 : 1.0;
        if (b_.weighted()) {
          const double* q = point(w);
          const double* p = site;
          sign = n[0] * (q[0] - p[0]) + n[1] * (q[1] - p[1]) + n[2] * (q[2] - p[2]) < 0.0 ? -1.0 : 1.0;
        }
        volume6 += sign * face6;
        for (int a = 0; a < 3; ++a) cen[a] += sign * fc[a];
        area2 += face_area2;
        sink_->face_neighbor.push_back(static_cast<std::int32_t>(w));
        ++r.face_count;
      }
    }
    out_.volume_[v] = std::ldexp(volume6 / 6.0, 3 * exponent_);
    out_.area_[v] = std::ldexp(area2 / 2.0, 2 * exponent_);
    for (int a = 0; a < 3; ++a)
      out_.centroid_[3 * std::size_t{v} + a] = site[a] + std::ldexp(cen[a] / (4.0 * volume6), exponent_);
    return true;
  }

  // A quarter of the squared distance from the site to its nearest neighbour in the star
  // (local units): a scale of the cell.
  double cell_size2(std::uint32_t v) const noexcept {
    double best = std::numeric_limits<double>::infinity();
    const double* p = point(v);
    for (const std::uint32_t t : star_) {
      const std::uint32_t* c = cell(t);
      for (int i = 0; i < 4; ++i) {
        if (c[i] == v || c[i] >= kApex) continue;
        const double* q = point(c[i]);
        const double dx = (q[0] - p[0]) * unit_, dy = (q[1] - p[1]) * unit_, dz = (q[2] - p[2]) * unit_;
        best = std::min(best, dx * dx + dy * dy + dz * dz);
      }
    }
    return 0.25 * best;
  }

  void add_neighbour(std::uint32_t v, std::uint32_t w) {
    const double* p = point(v);
    const double* q = point(w);
    const double dx = (q[0] - p[0]) * unit_, dy = (q[1] - p[1]) * unit_, dz = (q[2] - p[2]) * unit_;
    const double d2 = dx * dx + dy * dy + dz * dz;
    // The bisector x . d <= |d|^2 / 2; the radical plane x . d <= (|d|^2 + w_v - w_w) / 2
    // (|x|^2 - w_v <= |x - d|^2 - w_w). Ordered by the signed distance offset / |d| (as
    // offset |offset| / |d|^2, without a root); for Voronoi cells that is by |d|^2 itself.
    const double offset = 0.5 * (d2 + (b_.local_weight(v) - b_.local_weight(w)));
    neighbours_.push_back({b_.weighted() ? offset * std::abs(offset) / d2 : d2, offset, w});
  }

  // Whether every vertex of cell c lies on the sphere through the cell s (weighted: on the
  // sphere orthogonal to it, power distance 0), exactly.
  bool on_sphere(const std::uint32_t* s, const std::uint32_t* c) const {
    for (int k = 0; k < 4; ++k) {
      if (has(s, c[k])) continue;
      const int side = b_.weighted()
                           ? power_test3d(point(s[0]), weight(s[0]), point(s[1]), weight(s[1]), point(s[2]),
                                          weight(s[2]), point(s[3]), weight(s[3]), point(c[k]), weight(c[k]))
                           : insphere(point(s[0]), point(s[1]), point(s[2]), point(s[3]), point(c[k]));
      if (side != 0) return false;
    }
    return true;
  }
  // The weight of a vertex in true units (the apex, off the plane of a planar
  // triangulation, has weight 0: the sphere orthogonal to a planar triangle's three and
  // through the apex meets the plane in the triangle's orthogonal circle).
  double weight(std::uint32_t v) const noexcept { return v < kApex ? b_.weights_[v] : 0.0; }

  // Whether the Voronoi face of v and w, before clipping, has zero area; decided exactly from
  // the cells around their Delaunay edge (in v's star). In space: the face is the polygon
  // of the circumcenters of those cells (seed 000), extended by rays normal to the hull
  // triangles for a hull edge; it has zero area when the circumcenters take at most two
  // values (cospherical groups: grids), or, on the hull, one value with both hull triangles
  // in one plane (then the two rays coincide). In a plane (dimension 2, the cells are cones
  // from the apex) the face is a Voronoi edge times a line: zero area when both triangles
  // have one circumcircle; never for a hull edge.
  bool zero_area_face(std::uint32_t w) const {
    const bool planar = dt_.dimension() == 2;
    const std::uint32_t* sphere[2] = {nullptr, nullptr};
    const std::uint32_t* hull[2] = {nullptr, nullptr};
    int hull_count = 0;
    for (const std::uint32_t t : star_) {
      const std::uint32_t* c = cell(t);
      if (!has(c, w)) continue;
      if (has(c, kInfinite)) {
        if (planar) {
          if (has(c, kApex)) return false;
          continue;  // the cell below a planar triangle
        }
        if (hull_count == 2) return false;
        hull[hull_count++] = c;
        continue;
      }
      if (sphere[0] == nullptr) sphere[0] = c;
      else if (on_sphere(sphere[0], c)) continue;
      else if (planar) return false;
      else if (sphere[1] == nullptr) sphere[1] = c;
      else if (!on_sphere(sphere[1], c)) return false;
    }
    if (sphere[0] == nullptr) return false;
    if (hull_count == 0) return true;
    if (hull_count != 2 || sphere[1] != nullptr) return false;
    // The two hull triangles (the finite vertices of the infinite cells) in one plane?
    const double* a[3];
    int m = 0;
    for (int k = 0; k < 4; ++k)
      if (hull[0][k] != kInfinite) a[m++] = point(hull[0][k]);
    for (int k = 0; k < 4; ++k)
      if (hull[1][k] != kInfinite && !has(hull[0], hull[1][k])) return orient3d(a[0], a[1], a[2], point(hull[1][k])) == 0;
    return false;
  }

  void build_cell(std::uint32_t v) {
    const double* site = point(v);
    std::sort(neighbours_.begin(), neighbours_.end(),
              [](const Neighbour& a, const Neighbour& b) { return a.order < b.order; });
    poly_.load(b_.region_shape_, site, unit_);
    for (const Neighbour& nb : neighbours_) {
      const double* q = point(nb.vertex);
      const double d[3] = {(q[0] - site[0]) * unit_, (q[1] - site[1]) * unit_, (q[2] - site[2]) * unit_};
      const double c = nb.offset;
      const double tolerance = kMarginal * (std::abs(d[0]) + std::abs(d[1]) + std::abs(d[2])) * poly_.extent();
      const int how = poly_.classify(d, c, tolerance, kSnap / kMarginal * tolerance);
      if (how == 0) continue;
      if (how == 2 && dt_.dimension() >= 2 && zero_area_face(nb.vertex)) continue;
      poly_.cut(static_cast<std::int32_t>(nb.vertex));
      if (poly_.empty()) break;
    }
    store(v);
  }

  // Volume, area and centroid (relative to the first vertex: terms as small as the cell),
  // then the record.
  void store(std::uint32_t v) {
    Voronoi3::Record& r = out_.records_[v];
    r.face_begin = sink_->face_neighbor.size();
    r.face_count = static_cast<std::uint32_t>(poly_.face_count());
    for (std::size_t f = 0; f < poly_.face_count(); ++f) sink_->face_neighbor.push_back(poly_.label(f));
    const double* site = point(v);
    if (!poly_.empty()) {
      const double* o = poly_.vertex(0);
      double volume6 = 0.0, area2 = 0.0, cx = 0.0, cy = 0.0, cz = 0.0;
      for (std::size_t f = 0; f < poly_.face_count(); ++f) {
        const std::uint32_t b = poly_.face_begin(f), e = poly_.face_end(f);
        const double* p0 = poly_.vertex(poly_.loop(b));
        const double ax = p0[0] - o[0], ay = p0[1] - o[1], az = p0[2] - o[2];
        for (std::uint32_t k = b + 1; k + 1 < e; ++k) {
          const double* p1 = poly_.vertex(poly_.loop(k));
          const double* p2 = poly_.vertex(poly_.loop(k + 1));
          const double bx = p1[0] - o[0], by = p1[1] - o[1], bz = p1[2] - o[2];
          const double qx = p2[0] - o[0], qy = p2[1] - o[1], qz = p2[2] - o[2];
          // Fan triangle (p0, p1, p2): area from its own edges, volume of the tetrahedron
          // with o.
          const double ux = bx - ax, uy = by - ay, uz = bz - az;
          const double wx = qx - ax, wy = qy - ay, wz = qz - az;
          const double nx = uy * wz - uz * wy, ny = uz * wx - ux * wz, nz = ux * wy - uy * wx;
          area2 += std::sqrt(nx * nx + ny * ny + nz * nz);
          const double t6 = ax * (by * qz - bz * qy) + ay * (bz * qx - bx * qz) + az * (bx * qy - by * qx);
          volume6 += t6;
          cx += t6 * (ax + bx + qx);
          cy += t6 * (ay + by + qy);
          cz += t6 * (az + bz + qz);
        }
      }
      out_.volume_[v] = std::ldexp(volume6 / 6.0, 3 * exponent_);
      out_.area_[v] = std::ldexp(area2 / 2.0, 2 * exponent_);
      double local[3];
      if (volume6 > 0.0) {
        local[0] = o[0] + cx / (4.0 * volume6);
        local[1] = o[1] + cy / (4.0 * volume6);
        local[2] = o[2] + cz / (4.0 * volume6);
      } else {
        local[0] = local[1] = local[2] = 0.0;
        for (std::size_t k = 0; k < poly_.vertex_count(); ++k)
          for (int a = 0; a < 3; ++a) local[a] += poly_.vertex(k)[a];
        for (double& x : local) x /= static_cast<double>(poly_.vertex_count());
      }
      for (int a = 0; a < 3; ++a) out_.centroid_[3 * std::size_t{v} + a] = site[a] + std::ldexp(local[a], exponent_);
    }
    if (!out_.geometry_) return;
    poly_.unload(site, unit_);
    b_.snap_to_walls(poly_);
    r.vertex_begin = sink_->vertices.size() / 3;
    r.vertex_count = static_cast<std::uint32_t>(poly_.vertex_count());
    r.loop_begin = sink_->loop.size();
    for (std::size_t k = 0; k < poly_.vertex_count(); ++k)
      sink_->vertices.insert(sink_->vertices.end(), poly_.vertex(k), poly_.vertex(k) + 3);
    for (std::size_t f = 0; f < poly_.face_count(); ++f) sink_->face_end.push_back(poly_.face_end(f));
    const std::uint32_t loop_size = poly_.face_count() == 0 ? 0 : poly_.face_end(poly_.face_count() - 1);
    for (std::uint32_t k = 0; k < loop_size; ++k) sink_->loop.push_back(poly_.loop(k));
  }

  const Voronoi3Builder& b_;
  const Delaunay3& dt_;
  Voronoi3& out_;
  std::span<const std::uint32_t> tet_;
  int exponent_;
  double unit_;
  CellSink* sink_ = nullptr;
  detail::CellPolyhedron poly_;
  std::vector<std::uint32_t> star_, ring_, done_;
  std::vector<Neighbour> neighbours_;
  IdSet seen_;
};

void Voronoi3Builder::run(unsigned threads) {
  const std::size_t n = dt_.input_size();
  out_.representative_.assign(dt_.vertex_of_input().begin(), dt_.vertex_of_input().end());
  // 72 bytes per point of fresh memory: huge pages, advised before the first write.
  out_.records_.reserve(n);
  out_.volume_.reserve(n);
  out_.area_.reserve(n);
  out_.centroid_.reserve(3 * n);
  detail::advise_huge_pages(out_.records_);
  detail::advise_huge_pages(out_.volume_);
  detail::advise_huge_pages(out_.area_);
  detail::advise_huge_pages(out_.centroid_);
  out_.records_.assign(n, {});
  out_.volume_.assign(n, 0.0);
  out_.area_.assign(n, 0.0);
  out_.centroid_.assign(3 * n, std::numeric_limits<double>::quiet_NaN());
  if (n == 0) return;
  std::vector<CellSink> sinks;
  std::vector<std::size_t> run_begin;  // into order_
  if (dt_.dimension() >= 2) {
    index_stars();
    const std::size_t length = std::clamp<std::size_t>(order_.size() / (8 * std::size_t{threads}), kShortestRun, kLongestRun);
    const std::size_t runs = (order_.size() + length - 1) / length;
    const int team = static_cast<int>(std::min<std::size_t>(threads, std::max<std::size_t>(runs, 1)));
    if (!out_.geometry_ && dt_.dimension() == 3) compute_circumcenters(team);
    sinks.resize(runs);
    for (std::size_t k = 0; k < runs; ++k) run_begin.push_back(k * length);
    run_begin.push_back(order_.size());
    const std::span<const std::uint32_t> order(order_);
    const auto count = static_cast<std::ptrdiff_t>(runs);
#pragma omp parallel num_threads(team)
    {
      CellMaker maker(*this);
#pragma omp for schedule(dynamic, 1)
      for (std::ptrdiff_t k = 0; k < count; ++k) {
        const auto r = static_cast<std::size_t>(k);
        CellSink& sink = sinks[r];
        // About 26 vertices, 15 faces and 80 loop entries per uniform cell (Euler).
        const std::size_t cells = run_begin[r + 1] - run_begin[r];
        sink.face_neighbor.reserve(16 * cells);
        if (out_.geometry_) {
          sink.vertices.reserve(80 * cells);
          sink.face_end.reserve(16 * cells);
          sink.loop.reserve(80 * cells);
        }
        maker.make(order.subspan(run_begin[r], cells), sink);
      }
    }
  } else {
    const auto chain = dt_.chain();
    order_.assign(chain.begin(), chain.end());
    sinks.resize(1);
    run_begin = {0, order_.size()};
    CellMaker(*this).make_chain(order_, sinks[0]);
  }
  // The runs joined in order; their records' offsets moved by what precedes them.
  std::size_t vertices = 0, faces = 0, loop = 0;
  for (const CellSink& s : sinks) {
    vertices += s.vertices.size();
    faces += s.face_neighbor.size();
    loop += s.loop.size();
  }
  out_.face_neighbor_.reserve(faces);
  detail::advise_huge_pages(out_.face_neighbor_);
  if (out_.geometry_) {
    out_.vertices_.reserve(vertices);
    out_.face_end_.reserve(faces);
    out_.loop_.reserve(loop);
    detail::advise_huge_pages(out_.vertices_);
    detail::advise_huge_pages(out_.face_end_);
    detail::advise_huge_pages(out_.loop_);
  }
  for (std::size_t k = 0; k < sinks.size(); ++k) {
    CellSink& s = sinks[k];
    const std::uint64_t vertex_base = out_.vertices_.size() / 3, face_base = out_.face_neighbor_.size(),
                        loop_base = out_.loop_.size();
    for (std::size_t i = run_begin[k]; i < run_begin[k + 1]; ++i) {
      Voronoi3::Record& r = out_.records_[order_[i]];
      r.vertex_begin += vertex_base;
      r.face_begin += face_base;
      r.loop_begin += loop_base;
    }
    out_.face_neighbor_.insert(out_.face_neighbor_.end(), s.face_neighbor.begin(), s.face_neighbor.end());
    out_.vertices_.insert(out_.vertices_.end(), s.vertices.begin(), s.vertices.end());
    out_.face_end_.insert(out_.face_end_.end(), s.face_end.begin(), s.face_end.end());
    out_.loop_.insert(out_.loop_.end(), s.loop.begin(), s.loop.end());
    s = CellSink{};  // given back as soon as copied
  }
}

Voronoi3::Voronoi3(const Delaunay3& dt, const ClipRegion3& region, const Voronoi3Options& options) {
  build(dt, {}, region, options);
}

Voronoi3::Voronoi3(const Regular3& rt, const ClipRegion3& region, const Voronoi3Options& options) {
  build(detail::engine_of(rt), rt.weights(), region, options);
}

void Voronoi3::build(const Delaunay3& dt, std::span<const double> weights, const ClipRegion3& region,
                     const Voronoi3Options& options) {
  check_region(region);
  geometry_ = options.geometry;
  Voronoi3Builder builder(dt, weights, region, *this);
  const unsigned threads = options.threads != 0 ? options.threads : std::thread::hardware_concurrency();
  builder.run(std::clamp(threads, 1u, 256u));
  // Duplicates share their representative's record (neighbors() reads it through
  // representative_); their measures are copied. Hidden points (and the inputs merged onto
  // them) have no star: their records stay empty.
  for (std::size_t i = 0; i < representative_.size(); ++i) {
    const std::uint32_t v = representative_[i];
    if (v == i || v == kNone) continue;  // (a removed point keeps its empty cell)
    volume_[i] = volume_[v];
    area_[i] = area_[v];
    for (int a = 0; a < 3; ++a) centroid_[3 * i + a] = centroid_[3 * std::size_t{v} + a];
  }
}

Cell3 Voronoi3::cell(std::size_t i) const {
  if (!geometry_) throw Error("Voronoi3::cell: the cells were computed without geometry");
  const Record& r = record(i);
  Cell3 c;
  c.vertices = std::span<const double>(vertices_).subspan(3 * r.vertex_begin, 3 * std::size_t{r.vertex_count});
  c.face_ends = std::span<const std::uint32_t>(face_end_).subspan(r.face_begin, r.face_count);
  const std::size_t loop_size = r.face_count == 0 ? 0 : face_end_[r.face_begin + r.face_count - 1];
  c.loop = std::span<const std::uint32_t>(loop_).subspan(r.loop_begin, loop_size);
  c.neighbors = std::span<const std::int32_t>(face_neighbor_).subspan(r.face_begin, r.face_count);
  return c;
}

Voronoi3 clip_cells(const Delaunay3& dt, const ClipRegion3& region, const Voronoi3Options& options) {
  return Voronoi3(dt, region, options);
}

Voronoi3 clip_cells(const Regular3& rt, const ClipRegion3& region, const Voronoi3Options& options) {
  return Voronoi3(rt, region, options);
}

}  // namespace tessera
