// Bookkeeping shared by the dynamic triangulations (Delaunay2, Delaunay3): the range check of
// new points against the existing ones, and which input ids a removal or a move takes out.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "tessera/delaunay2.hpp"  // kNone
#include "tessera/error.hpp"
#include "tessera/range.hpp"

namespace tessera::detail {

// An issue found among new values followed by old magnitudes (the probes below) names a new
// value: where the lowest magnitude is an old one, the value too far from it is the new
// largest.
inline void blame_new_values(RangeIssue& issue, std::span<const double> coords) {
  if (issue.index < coords.size()) return;
  std::size_t at = 0;
  for (std::size_t k = 1; k < coords.size(); ++k)
    if (std::abs(coords[k]) > std::abs(coords[at])) at = k;
  issue.index = at;
}

// The range issue of new coordinates (dim per point) next to the smallest and largest
// nonzero magnitudes so far, with its index among the new values.
inline std::optional<RangeIssue> new_points_issue(std::span<const double> coords, int dim, double smallest,
                                                  double largest, std::span<const double> weights = {}) {
  std::vector<double> probe(coords.begin(), coords.end());
  if (smallest != 0.0) probe.push_back(smallest);
  if (largest != 0.0) probe.push_back(largest);
  auto issue = find_range_issue(probe, dim, weights);
  if (issue && !issue->in_weights) blame_new_values(*issue, coords);
  return issue;
}

// Throws RangeError if the new coordinates (and weights, if any: one per point, whose square
// roots count as magnitudes) leave the kernel's range together with the old ones; `what`
// names them ("new point", "query point").
inline void check_new_points(std::span<const double> coords, int dim, double smallest, double largest,
                             std::span<const double> weights = {}, const char* what = "new point") {
  if (auto issue = new_points_issue(coords, dim, smallest, largest, weights)) {
    const std::size_t point = issue->in_weights ? issue->index : issue->index / static_cast<std::size_t>(dim);
    std::string message = issue->message;
    message.append(" (").append(what);
    if (coords.size() > static_cast<std::size_t>(dim)) message.append(" ").append(std::to_string(point));
    message.append(issue->kind == RangeIssue::Kind::spread ? ", next to the existing points)" : ")");
    throw RangeError(std::move(*issue), dim, message);
  }
}

// Widens [smallest, largest] (nonzero magnitudes; 0: none yet) to the new coordinates.
inline void track_magnitudes(std::span<const double> coords, double& smallest, double& largest) {
  for (const double x : coords) {
    const double m = std::abs(x);
    if (m == 0.0) continue;
    if (smallest == 0.0 || m < smallest) smallest = m;
    largest = std::max(largest, m);
  }
}

// The same for weights: their square roots are the magnitudes that count.
inline void track_weight_magnitudes(std::span<const double> weights, double& smallest, double& largest) {
  for (const double w : weights) {
    const double m = std::sqrt(std::abs(w));
    if (m == 0.0) continue;
    if (smallest == 0.0 || m < smallest) smallest = m;
    largest = std::max(largest, m);
  }
}

// Removal of input `id`: its vertex and every input merged onto it become kNone (a scan only
// when duplicates exist: live inputs outnumber the inputs that are their own vertex,
// `vertex_count`, which counts hidden points too). Returns the vertex; `live` counts the
// inputs left. Throws InputError for an unknown or removed id.
inline std::uint32_t remove_inputs_of(std::vector<std::uint32_t>& vertex_of_input, std::uint32_t id,
                                      std::size_t& live, std::size_t vertex_count) {
  if (id >= vertex_of_input.size()) throw InputError("no point " + std::to_string(id) + " to remove");
  const std::uint32_t v = vertex_of_input[id];
  if (v == kNone) throw InputError("point " + std::to_string(id) + " is already removed");
  std::size_t gone = 1;
  if (live > vertex_count) {
    gone = 0;
    for (auto& r : vertex_of_input)
      if (r == v) {
        r = kNone;
        ++gone;
      }
  } else {
    vertex_of_input[v] = kNone;
  }
  live -= gone;
  return v;
}

// Another input than `id` merged onto vertex v, the smallest (kNone if none): the vertex's
// representative once `id` moves away.
inline std::uint32_t heir_of(std::span<const std::uint32_t> vertex_of_input, std::uint32_t id, std::uint32_t v,
                             std::size_t live, std::size_t vertex_count) {
  if (live > vertex_count)
    for (std::uint32_t k = 0; k < vertex_of_input.size(); ++k)
      if (k != id && vertex_of_input[k] == v) return k;
  return kNone;
}

}  // namespace tessera::detail
