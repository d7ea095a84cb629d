// Cdt2: construction (the Delaunay triangulation of the points, then the segments inserted
// exactly) and the flat arrays of the result.
#include "tessera/cdt2.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "kernel.hpp"
#include "tessera/error.hpp"
#include "tessera/range.hpp"

namespace tessera {

Cdt2::Cdt2(std::span<const double> xy, std::span<const std::uint32_t> segments, std::span<const int> segment_markers,
           const Cdt2Options& options)
    : options_(options) {
  if (xy.size() % 2 != 0)
    throw InputError("2D points need an even number of coordinates, got " + std::to_string(xy.size()));
  if (segments.size() % 2 != 0)
    throw InputError("segments need two endpoints each, got " + std::to_string(segments.size()) + " indices");
  const std::size_t n = xy.size() / 2;
  for (std::size_t k = 0; k < segments.size(); ++k)
    if (segments[k] >= n)
      throw SegmentError(k / 2, "segment " + std::to_string(k / 2) + ": endpoint " + std::to_string(segments[k]) +
                       " does not exist (there are " + std::to_string(n) + " points)");
  if (!segment_markers.empty() && segment_markers.size() != segments.size() / 2)
    throw InputError("segment markers: " + std::to_string(segment_markers.size()) + " for " +
                     std::to_string(segments.size() / 2) + " segments");
  segments_.assign(segments.begin(), segments.end());
  segment_markers_.assign(segment_markers.begin(), segment_markers.end());
  input_points_ = n;
  build(std::vector<double>(xy.begin(), xy.end()));
}

void Cdt2::build(std::vector<double> xy) {
  Delaunay2 dt(std::move(xy));  // checks the range, merges duplicates; keeps xy in input order
  dimension_ = dt.dimension();
  Delaunay2::Storage storage = std::move(dt).release();
  points_ = std::move(storage.points);
  for (const double v : points_) {
    const double m = std::abs(v);
    if (m == 0.0) continue;
    if (smallest_magnitude_ == 0.0 || m < smallest_magnitude_) smallest_magnitude_ = m;
    largest_magnitude_ = std::max(largest_magnitude_, m);
  }
  const std::size_t n = points_.size() / 2;
  vertex_of_input_ = std::move(storage.vertex_of_input);
  vertex_segment_.assign(n, kNone);
  vertex_tri_.assign(n, kNone);
  attributes_.resize(n * attribute_count_);
  tds_.clear();
  constraint_.clear();
  region_.clear();
  report_ = {};
  for (std::size_t s = 0; s < segments_.size() / 2; ++s)
    if (vertex_of_input_[segments_[2 * s]] == vertex_of_input_[segments_[2 * s + 1]])
      report_.degenerate_segments.push_back(static_cast<std::uint32_t>(s));
  if (dimension_ < 2) return;

  tds_ = std::move(storage.tds);
  constraint_.assign(tds_.tri.size(), kNone);
  region_.assign(tds_.slot_count(), -1);
  for (std::uint32_t t = 0; t < tds_.slot_count(); ++t) {
    if (tds_.is_free(t)) continue;
    if (!tds_.is_infinite(t)) {
      region_[t] = 0;
      last_slot_ = t;
    }
    for (int i = 0; i < 3; ++i)
      if (const std::uint32_t v = tds_.vertex(t, static_cast<std::uint32_t>(i)); v != kInfinite) vertex_tri_[v] = t;
  }

  Cdt2Kernel kernel(*this);
  kernel.split_crossings_ = options_.split_crossings;
  const std::size_t m = segments_.size() / 2;
  kernel.crossing_budget_ = std::min<std::size_t>(2 * m * m + 1024, std::size_t{1} << 28);
  for (std::size_t s = 0; s < m; ++s) {
    const std::uint32_t a = vertex_of_input_[segments_[2 * s]], b = vertex_of_input_[segments_[2 * s + 1]];
    if (a == b) continue;
    kernel.merged_onto_ = kNone;
    kernel.fresh_pieces_ = 0;
    kernel.insert_segment(a, b, static_cast<std::uint32_t>(s));
    if (kernel.merged_onto_ != kNone)
      report_.merged_segments.push_back({static_cast<std::uint32_t>(s), kernel.merged_onto_, kernel.fresh_pieces_ == 0});
  }
}

void Cdt2::set_vertex_attributes(std::size_t count, std::span<const double> values) {
  if (values.size() != count * input_points_)
    throw InputError("vertex attributes: " + std::to_string(values.size()) + " values for " + std::to_string(input_points_) +
                     " points with " + std::to_string(count) + " each");
  for (std::size_t k = 0; k < values.size(); ++k)
    if (!std::isfinite(values[k]))
      throw InputError("attribute " + std::to_string(k % count) + " of point " + std::to_string(k / count) + " is not finite");
  attribute_count_ = count;
  attributes_.assign(count * point_count(), 0.0);
  std::copy(values.begin(), values.end(), attributes_.begin());
  Cdt2Kernel kernel(*this);
  for (std::size_t v = input_points_; v < point_count() && count != 0; ++v) {
    const std::uint32_t s = vertex_segment_[v];
    if (vertex_of_input_[v] != v) continue;
    if (s >= segment_count())
      throw std::logic_error("Cdt2::set_vertex_attributes: call it before inserting Steiner points");
    kernel.interpolate_on_edge(static_cast<std::uint32_t>(v), vertex_of_input_[segments_[2 * s]],
                               vertex_of_input_[segments_[2 * s + 1]]);
  }
}

bool Cdt2::in_range(double x, double y) const {
  double probe[4] = {x, y};
  std::size_t count = 2;
  if (smallest_magnitude_ != 0.0) probe[count++] = smallest_magnitude_;
  if (largest_magnitude_ != 0.0) probe[count++] = largest_magnitude_;
  return !find_range_issue(std::span<const double>(probe, count), 2);
}

std::uint32_t Cdt2::insert(double x, double y) {
  if (!in_range(x, y))
    throw InputError("inserted point (" + std::to_string(x) + ", " + std::to_string(y) +
                     ") is not finite or outside the kernel's range of the points");
  if (dimension_ < 2) {
    // Collinear so far: rebuild with the point (a one-dimensional CDT has no triangles to grow).
    std::vector<double> xy = points_;
    xy.push_back(x);
    xy.push_back(y);
    const std::size_t inputs = input_points_;
    const Domain2 domain = domain_;
    if (attribute_count_ != 0 && !points_.empty()) {
      // Off the line of the others no linear interpolation exists: the nearest vertex's values.
      std::size_t nearest = 0;
      for (std::size_t v = 1; v < point_count(); ++v)
        if (std::hypot(points_[2 * v] - x, points_[2 * v + 1] - y) <
            std::hypot(points_[2 * nearest] - x, points_[2 * nearest + 1] - y))
          nearest = v;
      for (std::size_t j = 0; j < attribute_count_; ++j) attributes_.push_back(attributes_[attribute_count_ * nearest + j]);
    }
    build(std::move(xy));
    input_points_ = inputs;
    if (dimension_ == 2) set_domain(domain);
    return vertex_of_input_.back();
  }
  Cdt2Kernel kernel(*this);
  const double p[2] = {x, y};
  return kernel.insert_point(p, last_slot_);
}

std::vector<std::uint32_t> Cdt2::triangles() const {
  std::vector<std::uint32_t> out;
  for (std::size_t t = 0; t < region_.size(); ++t)
    if (region_[t] >= 0) out.insert(out.end(), &tds_.tri[3 * t], &tds_.tri[3 * t] + 3);
  return out;
}

std::size_t Cdt2::triangle_count() const {
  return static_cast<std::size_t>(std::count_if(region_.begin(), region_.end(), [](std::int32_t r) { return r >= 0; }));
}

std::vector<std::uint32_t> Cdt2::neighbors() const {
  std::vector<std::uint32_t> index(region_.size(), kNone);
  std::uint32_t count = 0;
  for (std::size_t t = 0; t < region_.size(); ++t)
    if (region_[t] >= 0) index[t] = count++;
  std::vector<std::uint32_t> out;
  out.reserve(3 * std::size_t{count});
  for (std::size_t t = 0; t < region_.size(); ++t)
    if (region_[t] >= 0)
      for (std::uint32_t i = 0; i < 3; ++i) out.push_back(index[tds_.neighbor(static_cast<std::uint32_t>(t), i)]);
  return out;
}

std::vector<double> Cdt2::triangle_attributes() const {
  std::vector<double> out;
  for (const std::int32_t r : region_)
    if (r >= 0) out.push_back(r == 0 ? 0.0 : domain_.regions[static_cast<std::size_t>(r - 1)].attribute);
  return out;
}

namespace {

// Marker of constraint id (see cdt2.hpp), before the boundary rule.
int marker_of(std::uint32_t id, std::span<const int> markers) {
  if (id == Cdt2::kHullSegment) return 1;
  return id < markers.size() ? markers[id] : 0;
}

}  // namespace

std::vector<std::uint32_t> Cdt2::constrained_edges() const {
  std::vector<std::uint32_t> out;
  for (std::size_t s = 0; s < constraint_.size(); ++s) {
    if (constraint_[s] == kNone) continue;
    const std::size_t t = s / 3, i = s % 3;
    const std::uint32_t a = tds_.tri[3 * t + (i + 1) % 3], b = tds_.tri[3 * t + (i + 2) % 3];
    if (a < b) {
      out.push_back(a);
      out.push_back(b);
    }
  }
  return out;
}

std::vector<int> Cdt2::constrained_edge_markers() const {
  std::vector<int> out;
  for (std::size_t s = 0; s < constraint_.size(); ++s) {
    if (constraint_[s] == kNone) continue;
    const std::size_t t = s / 3, i = s % 3;
    const std::uint32_t a = tds_.tri[3 * t + (i + 1) % 3], b = tds_.tri[3 * t + (i + 2) % 3];
    if (a >= b) continue;
    int marker = marker_of(constraint_[s], segment_markers_);
    const std::size_t u = HalfEdge::from_code(tds_.adj[s]).cell();
    if (marker == 0 && (region_[t] >= 0) != (region_[u] >= 0)) marker = 1;  // on the domain's boundary
    out.push_back(marker);
  }
  return out;
}

std::vector<int> Cdt2::vertex_markers() const {
  std::vector<int> out(point_count(), 0);
  std::vector<std::uint8_t> boundary(point_count(), 0);
  for (std::size_t s = 0; s < tds_.adj.size(); ++s) {
    const std::size_t t = s / 3, i = s % 3;
    if (tds_.tri[3 * t] == kFree) continue;
    const std::uint32_t a = tds_.tri[3 * t + (i + 1) % 3], b = tds_.tri[3 * t + (i + 2) % 3];
    if (a == kInfinite || b == kInfinite) continue;
    const std::size_t u = HalfEdge::from_code(tds_.adj[s]).cell();
    if (region_[t] >= 0 && region_[u] < 0) boundary[a] = boundary[b] = 1;
    if (constraint_[s] != kNone) {
      const int marker = marker_of(constraint_[s], segment_markers_);
      for (const std::uint32_t v : {a, b})
        if (out[v] == 0) out[v] = marker;
    }
  }
  for (std::size_t v = 0; v < out.size(); ++v)
    if (out[v] == 0 && boundary[v]) out[v] = 1;
  return out;
}

}  // namespace tessera
