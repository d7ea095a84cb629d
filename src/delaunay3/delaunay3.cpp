// Delaunay3: construction entry points (input check, insertion order, degenerate
// dimensions), the flat arrays of finite cells, and insertion after construction.
//
// Coplanar input (dimension 2) is triangulated in space, as the cone of one extra vertex,
// the apex, off the plane over the planar triangulation. Why that gives the planar Delaunay
// triangulation, exactly: the sphere through a, b, c and the apex meets the plane in the
// circumcircle of a, b, c, so insphere(a, b, c, apex, p) for p in the plane has the sign of
// the in-circle test of p in the plane itself, which no projection onto a coordinate plane
// preserves. When it is zero the perturbation decides by the cofactors of the lifted column
// in lexicographic order; the apex's cofactor is orient3d(a, b, c, p) = 0, and the others
// depend on the apex only through its side of the plane, so the decision is a perturbed
// in-circle test of the plane, independent of where the apex is. Every finite cell of the
// three-dimensional triangulation of the points and the apex has the apex as a vertex
// (the points are coplanar), and its facet opposite the apex is a planar Delaunay triangle.
// The apex lies on a coordinate axis through a point of the plane, at a magnitude of the
// data, so it adds nothing to the range of the coordinates. Insertion of coplanar points
// continues the same cone; a point off the plane rebuilds in dimension 3.
#include "tessera/delaunay3.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <thread>

#include "builder.hpp"
#include "engine.hpp"
#include "points3.hpp"
#include "../kernel/hidden_points.hpp"
#include "../kernel/dynamic_inputs.hpp"
#include "tessera/error.hpp"
#include "tessera/predicates.hpp"
#include "tessera/range.hpp"
#include "tessera/spatial_sort.hpp"

namespace tessera {
namespace {

using detail::collinear;
using detail::same_point;

}  // namespace

void Delaunay3::track_magnitudes(std::span<const double> xyz) {
  detail::track_magnitudes(xyz, smallest_magnitude_, largest_magnitude_);
}

Delaunay3::Delaunay3(std::span<const double> xyz, const Delaunay3Options& options)
    : Delaunay3(xyz, std::span<const double>(), options) {}

Delaunay3::Delaunay3(std::span<const double> xyz, std::span<const double> weights, const Delaunay3Options& options) {
  if (xyz.size() % 3 != 0)
    throw InputError("3D points need a multiple of 3 coordinates, got " +
                     std::to_string(xyz.size()));
  if (xyz.size() / 3 > kMaxPoints)
    throw InputError("too many points: " + std::to_string(xyz.size() / 3) + " (at most " +
                     std::to_string(kMaxPoints) + ")");
  check_range(xyz, 3, weights);
  track_magnitudes(xyz);
  detail::track_weight_magnitudes(weights, smallest_magnitude_, largest_magnitude_);
  const unsigned threads =
      std::clamp(options.threads != 0 ? options.threads : std::thread::hardware_concurrency(), 1u, 63u);
  weights_.assign(weights.begin(), weights.end());
  if (weighted()) detail::build3<PowerTest3>(*this, xyz, options.seed, threads);
  else detail::build3<InSphere3>(*this, xyz, options.seed, threads);
}

Delaunay3::Delaunay3(std::vector<double>&& xyz, const Delaunay3Options& options)
    : Delaunay3(std::span<const double>(xyz), options) {
  std::vector<double>().swap(xyz);
}

namespace detail {

template <ConflictTest3 C>
void build3(Triangulation3& dt, std::span<const double> xyz, std::uint64_t seed, unsigned threads) {
  const std::size_t n = xyz.size() / 3;
  dt.live_inputs_ = n;
  if (n == 0) return;
  std::vector<std::uint32_t> order = brio_order_3d(xyz, seed, threads);
  auto at = [&](std::size_t k) { return &xyz[3 * std::size_t{order[k]}]; };
  // The first affinely independent points in insertion order.
  const double* a = at(0);
  std::size_t ib = 1;
  while (ib < n && same_point(at(ib), a)) ++ib;
  std::size_t ic = ib + 1;
  if (ib < n)
    while (ic < n && collinear(a, at(ib), at(ic))) ++ic;
  std::size_t id = ic + 1;
  if (ic < n)
    while (id < n && orient3d(a, at(ib), at(ic), at(id)) == 0) ++id;

  if (ic >= n) {
    if constexpr (C::kHides) throw Error("weighted points on a line: not supported yet");
    // Dimension 0 or 1: the distinct points in lexicographic order, duplicates merged onto
    // the first index. On one line this is the order along the line.
    dt.points_.assign(xyz.begin(), xyz.end());
    dt.vertex_of_input_.resize(n);
    std::iota(dt.vertex_of_input_.begin(), dt.vertex_of_input_.end(), 0u);
    std::vector<std::uint32_t> sorted(n);
    std::iota(sorted.begin(), sorted.end(), 0u);
    std::sort(sorted.begin(), sorted.end(), [&](std::uint32_t i, std::uint32_t j) {
      const double* p = dt.point(i);
      const double* q = dt.point(j);
      if (p[0] != q[0]) return p[0] < q[0];
      if (p[1] != q[1]) return p[1] < q[1];
      if (p[2] != q[2]) return p[2] < q[2];
      return i < j;
    });
    for (const std::uint32_t v : sorted) {
      if (!dt.chain_.empty() && same_point(dt.point(dt.chain_.back()), dt.point(v)))
        dt.vertex_of_input_[v] = dt.chain_.back();
      else
        dt.chain_.push_back(v);
    }
    dt.vertex_count_ = dt.chain_.size();
    dt.dimension_ = ib >= n ? 0 : 1;
    return;
  }

  std::vector<std::uint32_t> first = {0, static_cast<std::uint32_t>(ib), static_cast<std::uint32_t>(ic)};
  if (id < n) {
    dt.dimension_ = 3;
    first.push_back(static_cast<std::uint32_t>(id));
  } else {
    dt.dimension_ = 2;
    // The coordinate plane onto which the plane projects best (any with a nonzero exact
    // projected orientation would do).
    double best = -1.0;
    for (int axis = 0; axis < 3; ++axis) {
      if (orient2d_projected(a, at(ib), at(ic), axis) == 0) continue;
      const int u = (axis + 1) % 3, w = (axis + 2) % 3;
      const double area = std::abs((at(ib)[u] - a[u]) * (at(ic)[w] - a[w]) -
                                   (at(ib)[w] - a[w]) * (at(ic)[u] - a[u]));
      if (area > best) {
        best = area;
        dt.plane_axis_ = axis;
      }
    }
    // Below a along the axis (above if a is at -largest there), at a magnitude of the data:
    // off the plane, since the plane is a graph over the coordinate plane.
    std::copy(a, a + 3, dt.apex_);
    const double largest = dt.largest_magnitude_;
    dt.apex_[dt.plane_axis_] = a[dt.plane_axis_] > -largest ? -largest : largest;
    dt.apex_below_ = dt.apex_[dt.plane_axis_] < a[dt.plane_axis_];
  }
  {
    // The builder keeps its own copy of the coordinates in insertion order, whose storage
    // then takes the points in input order. (Holding the order through the build adds
    // nothing to the peak: vertex_of_input is made from its storage.)
    Builder3<C> builder(dt, xyz, order, threads);
    builder.build(first, threads);
    builder.renumber(order, threads);
    dt.points_ = std::move(builder.xyz_);
    dt.hidden_ = std::move(builder.hidden_);
  }
  std::copy(xyz.begin(), xyz.end(), dt.points_.begin());
  // The cavity marks serve insertions only: made again by the first one (dynamic use).
  dt.cell_marks_ = {};
  dt.vertex_count_ = 0;
  for (std::size_t i = 0; i < n; ++i) dt.vertex_count_ += dt.vertex_of_input_[i] == i;
  dt.vertex_count_ -= dt.hidden_.size();
  std::size_t finite = 0;
  const std::ptrdiff_t cells = static_cast<std::ptrdiff_t>(dt.tds_.tet.size() / 4);
#pragma omp parallel for num_threads(static_cast<int>(threads)) if (threads > 1) reduction(+ : finite)
  for (std::ptrdiff_t t = 0; t < cells; ++t) finite += Tds3::is_finite(&dt.tds_.tet[4 * static_cast<std::size_t>(t)]);
  dt.finite_cells_ = finite;
}


template void build3<InSphere3>(Triangulation3&, std::span<const double>, std::uint64_t, unsigned);
template void build3<PowerTest3>(Triangulation3&, std::span<const double>, std::uint64_t, unsigned);

}  // namespace detail

std::vector<std::uint32_t> Delaunay3::tetrahedra() const {
  return dimension_ == 3 ? tds_.finite_cells() : std::vector<std::uint32_t>{};
}

std::vector<std::uint32_t> Delaunay3::neighbors() const {
  return dimension_ == 3 ? tds_.finite_neighbors() : std::vector<std::uint32_t>{};
}

std::vector<std::uint32_t> Delaunay3::hull() const {
  return dimension_ == 3 ? tds_.hull_triangles() : std::vector<std::uint32_t>{};
}

std::vector<std::uint32_t> Delaunay3::triangles() const {
  std::vector<std::uint32_t> out;
  if (dimension_ != 2) return out;
  out.reserve(3 * finite_cells_);
  // Facet i opposite the apex is counter-clockwise seen from the apex's other side: from
  // above the plane (projected: counter-clockwise) when the apex is below it on the axis.
  tds_.for_each_finite_cell([&](std::uint32_t t) {
    for (const std::uint32_t k : planar_corners(t)) out.push_back(tds_.vertex(t, k));
  });
  return out;
}

void Delaunay3::rebuild() {
  // The points not removed, in id order: vertex k of the new triangulation is live[k].
  std::vector<std::uint32_t> live;
  std::vector<double> xyz, w;
  live.reserve(live_inputs_);
  xyz.reserve(3 * live_inputs_);
  for (std::uint32_t i = 0; i < input_size(); ++i)
    if (vertex_of_input_[i] != kNone) {
      live.push_back(i);
      xyz.insert(xyz.end(), point(i), point(i) + 3);
      if (weighted()) w.push_back(weights_[i]);
    }
  const Delaunay3 sub(xyz, w, {});
  auto global = [&](std::uint32_t v) { return v < kApex ? live[v] : v; };
  unhid_log_.insert(unhid_log_.end(), hidden_.begin(), hidden_.end());
  hidden_.resize(sub.hidden_.size());
  std::transform(sub.hidden_.begin(), sub.hidden_.end(), hidden_.begin(), global);
  hid_log_.insert(hid_log_.end(), hidden_.begin(), hidden_.end());
  hidden_grid_.forget();
  tds_.tet.resize(sub.tds_.tet.size());
  std::transform(sub.tds_.tet.begin(), sub.tds_.tet.end(), tds_.tet.begin(), global);
  chain_.resize(sub.chain_.size());
  std::transform(sub.chain_.begin(), sub.chain_.end(), chain_.begin(), global);
  for (std::size_t k = 0; k < live.size(); ++k) vertex_of_input_[live[k]] = live[sub.vertex_of_input_[k]];
  tds_.adj = std::move(sub.tds_.adj);
  tds_.free_slots = std::move(sub.tds_.free_slots);
  cell_marks_ = {};
  vertex_cell_ = {};
  std::copy(sub.apex_, sub.apex_ + 3, apex_);
  walk_start_ = 0;
  last_query_.cell.store(kNone, std::memory_order_relaxed);
  vertex_count_ = sub.vertex_count_;
  finite_cells_ = sub.finite_cells_;
  dimension_ = sub.dimension_;
  plane_axis_ = sub.plane_axis_;
  apex_below_ = sub.apex_below_;
}

std::uint32_t Delaunay3::insert(double x, double y, double z) {
  const double xyz[3] = {x, y, z};
  return insert(std::span<const double>(xyz, 3));
}

std::uint32_t Delaunay3::insert(std::span<const double> xyz) { return append(xyz, {}); }

std::uint32_t Delaunay3::append(std::span<const double> xyz, std::span<const double> weights) {
  if (xyz.size() % 3 != 0)
    throw InputError("3D points need a multiple of 3 coordinates, got " +
                     std::to_string(xyz.size()));
  if (input_size() + xyz.size() / 3 > kMaxPoints) throw InputError("too many points");
  detail::check_new_points(xyz, 3, smallest_magnitude_, largest_magnitude_, weights);
  const auto first = static_cast<std::uint32_t>(input_size());
  const std::size_t count = xyz.size() / 3;
  if (count == 0) return first;
  track_magnitudes(xyz);
  detail::track_weight_magnitudes(weights, smallest_magnitude_, largest_magnitude_);
  points_.insert(points_.end(), xyz.begin(), xyz.end());
  weights_.insert(weights_.end(), weights.begin(), weights.end());
  for (std::size_t k = 0; k < count; ++k) vertex_of_input_.push_back(first + static_cast<std::uint32_t>(k));
  live_inputs_ += count;
  bool rebuild_needed = dimension_ < 2;
  if (dimension_ == 2) {
    // Off the plane of a planar triangle: the dimension grows.
    std::size_t t = 0;
    while (!Tds3::is_finite(&tds_.tet[4 * t])) ++t;
    const std::uint32_t* c = &tds_.tet[4 * t];
    const double* q[3];
    int m = 0;
    for (int i = 0; i < 4; ++i)
      if (c[i] != kApex) q[m++] = point(c[i]);
    for (std::size_t k = 0; k < count && !rebuild_needed; ++k)
      rebuild_needed = orient3d(q[0], q[1], q[2], &xyz[3 * k]) != 0;
  }
  if (rebuild_needed) {
    rebuild();
    return first;
  }
  if (count == 1) {
    insert_vertices(std::span<const std::uint32_t>(&first, 1));
  } else {
    std::vector<std::uint32_t> ids = brio_order_3d(xyz);
    for (std::uint32_t& k : ids) k += first;
    insert_vertices(ids);
  }
  return first;
}

namespace {

// The dynamic insertion under test C; returns the vertices it hid (weighted points).
template <ConflictTest3 C>
void insert_with(detail::Triangulation3& dt, std::span<const std::uint32_t> ids) {
  dt.cell_marks_.resize((dt.tds_.tet.size() / 4 + 31) / 32, 0);
  Builder3<C> builder(dt);
  std::uint32_t hint = dt.walk_start_;
  if (hint >= dt.tds_.tet.size() / 4 || dt.tds_.tet[4 * std::size_t{hint}] == kFree) {
    hint = 0;
    while (dt.tds_.tet[4 * std::size_t{hint}] == kFree) ++hint;
  }
  if (!dt.vertex_cell_.empty()) dt.vertex_cell_.resize(dt.input_size(), kNone);
  for (const std::uint32_t v : ids) {
    hint = builder.insert(v, hint);
    if (!dt.vertex_cell_.empty()) dt.vertex_cell_[v] = hint;  // (unless v was merged or hidden: checked on use)
  }
  dt.walk_start_ = hint;
  dt.finite_cells_ = static_cast<std::size_t>(static_cast<std::ptrdiff_t>(dt.finite_cells_) + builder.finite_delta_);
  // A hidden point is no vertex: new ones never were, swallowed ones were counted.
  dt.vertex_count_ += ids.size() - builder.merged_ - builder.hidden_.size();
  dt.hidden_.insert(dt.hidden_.end(), builder.hidden_.begin(), builder.hidden_.end());
  if constexpr (C::kHides) dt.hid_log_.insert(dt.hid_log_.end(), builder.hidden_.begin(), builder.hidden_.end());
  // (Slots freed by the insertion are marked kFree by it, for the exports.)
}

}  // namespace

void Delaunay3::insert_vertices(std::span<const std::uint32_t> ids) {
  if (!weighted()) return insert_with<InSphere3>(*this, ids);
  const std::size_t before = hidden_.size();
  insert_with<PowerTest3>(*this, ids);
  detail::index_hidden<3>(engine(), before);
}

bool Delaunay3::is_hidden_vertex(std::uint32_t v) {
  detail::make_hidden_grid<3>(engine());
  return hidden_grid_.hidden(v);
}

void Delaunay3::restore_hidden(const double* lo, const double* hi) {
  if (dimension_ < 2) return;
  const std::vector<std::uint32_t> near = detail::take_hidden_near<3>(engine(), lo, hi);
  if (!near.empty()) insert_vertices(near);
}

}  // namespace tessera
