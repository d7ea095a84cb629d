// interpolate(): linear (the triangle's plane) and natural-neighbour (Sibson) interpolation
// at many query points, each walk starting where the previous one ended.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "delaunay2/builder.hpp"
#include "natural_neighbor.hpp"
#include "tessera/error.hpp"
#include "tessera/predicates.hpp"
#include "tessera/spatial_sort.hpp"

namespace tessera {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The plane through the values at the corners of the raw triangle `slot` (or, on a hull
// edge, the line through its ends), at q. NaN outside the hull.
Interpolated linear_at(const Delaunay2& dt, std::span<const double> values, std::uint32_t slot, const double* q) {
  if (slot == kNone) return {kNaN, {kNaN, kNaN}};
  if (dt.tds().is_infinite(slot)) return {kNaN, {kNaN, kNaN}};
  const std::uint32_t* c = dt.tds().vertices(slot);
  const auto xy = dt.points();
  auto point = [&](std::uint32_t v) { return &xy[2 * std::size_t{v}]; };
  auto value = [&](std::uint32_t v) { return values[v]; };  // a vertex: its own input
  // Relative to the first corner, scaled by a power of two to about unit size (no overflow
  // or underflow at 1e+-200): the plane f = f0 + g . (p - p0).
  const double* p0 = point(c[0]);
  double ax = point(c[1])[0] - p0[0], ay = point(c[1])[1] - p0[1];
  double bx = point(c[2])[0] - p0[0], by = point(c[2])[1] - p0[1];
  const double extent = std::max({std::abs(ax), std::abs(ay), std::abs(bx), std::abs(by)});
  const int shift = -std::ilogb(extent);
  ax = std::ldexp(ax, shift), ay = std::ldexp(ay, shift), bx = std::ldexp(bx, shift), by = std::ldexp(by, shift);
  const double qx = std::ldexp(q[0] - p0[0], shift), qy = std::ldexp(q[1] - p0[1], shift);
  const double fa = value(c[1]) - value(c[0]), fb = value(c[2]) - value(c[0]);
  const double det = ax * by - ay * bx;
  const double gx = (fa * by - fb * ay) / det, gy = (fb * ax - fa * bx) / det;
  return {value(c[0]) + gx * qx + gy * qy, {std::ldexp(gx, shift), std::ldexp(gy, shift)}};
}

}  // namespace

std::vector<Interpolated> interpolate(const Delaunay2& dt, std::span<const double> values,
                                      std::span<const double> queries, InterpolationMethod method) {
  if (values.size() != dt.input_size())
    throw InputError("interpolate: " + std::to_string(values.size()) + " values for " +
                     std::to_string(dt.input_size()) + " points");
  if (queries.size() % 2 != 0)
    throw InputError("interpolate: queries need an even number of coordinates, got " + std::to_string(queries.size()));
  std::vector<Interpolated> out(queries.size() / 2);
  // Finite before sorting; the range check with the points comes with each walk.
  for (std::size_t i = 0; i < queries.size(); ++i)
    if (!std::isfinite(queries[i]))
      throw InputError("interpolate: query " + std::to_string(i / 2) + " has a coordinate that is not finite");
  // In Hilbert order each walk is short, whatever order the queries come in.
  const std::vector<std::uint32_t> order = hilbert_order_2d(queries);
  detail::NaturalNeighborQuery query(dt);
  std::uint32_t slot = kNone;
  for (const std::uint32_t k : order) {
    const double* q = &queries[2 * std::size_t{k}];
    if (method == InterpolationMethod::linear) {
      slot = dt.locate_slot(q[0], q[1], slot);
      out[k] = linear_at(dt, values, slot, q);
      continue;
    }
    using Where = detail::NaturalNeighborQuery::Where;
    const Where where = query.evaluate(q[0], q[1], true);
    Interpolated r{0.0, {0.0, 0.0}};
    const auto& neighbors = query.neighbors();
    for (std::size_t j = 0; j < neighbors.size(); ++j) {
      const double f = values[neighbors[j].vertex];
      r.value += neighbors[j].weight * f;
      if (where == Where::inside) {
        r.gradient[0] += query.gradients()[2 * j] * f;
        r.gradient[1] += query.gradients()[2 * j + 1] * f;
      }
    }
    if (where == Where::outside) r = {kNaN, {kNaN, kNaN}};
    // Sibson's interpolant is C1 except at the data points, and not differentiable there.
    if (where == Where::on_vertex || where == Where::on_hull_edge) r.gradient[0] = r.gradient[1] = kNaN;
    out[k] = r;
  }
  return out;
}

}  // namespace tessera
