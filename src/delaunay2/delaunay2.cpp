// Delaunay2: construction entry points (input check, insertion order, degenerate
// dimensions) and the flat arrays of finite triangles.
#include "kernel/names.hpp"
#include "tessera/delaunay2.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <thread>

#include "algorithms.hpp"
#include "builder.hpp"
#include "engine.hpp"
#include "../kernel/dynamic_inputs.hpp"
#include "tessera/error.hpp"
#include "tessera/predicates.hpp"
#include "tessera/range.hpp"
#include "tessera/spatial_sort.hpp"

namespace tessera {
namespace {
constexpr detail::Named<Delaunay2Algorithm> kAlgorithms[] = {
    {Delaunay2Algorithm::incremental, "incremental"},
    {Delaunay2Algorithm::lawson_flip, "lawson_flip"},
    {Delaunay2Algorithm::divide_and_conquer, "divide_and_conquer"},
    {Delaunay2Algorithm::lifting_map, "lifting_map"},
};
}  // namespace

std::optional<Delaunay2Algorithm> parse_delaunay2_algorithm(std::string_view name) {
  return detail::parse_named(kAlgorithms, name);
}
std::string_view delaunay2_algorithm_name(Delaunay2Algorithm algorithm) { return detail::name_of(kAlgorithms, algorithm); }
std::vector<std::string_view> delaunay2_algorithm_names() { return detail::names_of(kAlgorithms); }
namespace detail {

template <ConflictTest2 C>
void build2(Triangulation2& dt, std::vector<std::uint32_t> order, unsigned threads) {
  dt.dimension_ = 2;
  {
    Builder2<C> builder(dt, std::move(order), threads);
    builder.build(threads);
    dt.hidden_ = std::move(builder.hidden_);
  }
  dt.in_cavity_ = {};  // made again by the first insertion: no memory kept for it
  dt.vertex_count_ = 0;
  for (std::size_t i = 0; i < dt.input_size(); ++i) dt.vertex_count_ += dt.vertex_of_input_[i] == i;
  dt.vertex_count_ -= dt.hidden_.size();
  dt.finite_triangles_ = 0;
  for (std::size_t t = 0; t < dt.tds_.slot_count(); ++t)
    dt.finite_triangles_ += dt.tds_.is_finite(static_cast<std::uint32_t>(t));
}

template void build2<InCircle2>(Triangulation2&, std::vector<std::uint32_t>, unsigned);
template void build2<PowerTest2>(Triangulation2&, std::vector<std::uint32_t>, unsigned);

}  // namespace detail

Delaunay2::Delaunay2(std::span<const double> x, std::span<const double> y,
                     const Delaunay2Options& options)
    : Delaunay2([&] {
        if (x.size() != y.size())
          throw InputError("x has " + std::to_string(x.size()) + " values but y has " +
                           std::to_string(y.size()));
        std::vector<double> xy(2 * x.size());
        for (std::size_t i = 0; i < x.size(); ++i) {
          xy[2 * i] = x[i];
          xy[2 * i + 1] = y[i];
        }
        return xy;
      }(), options) {}

Delaunay2::Delaunay2(std::span<const double> xy, const Delaunay2Options& options)
    : Delaunay2(std::vector<double>(xy.begin(), xy.end()), options) {}

Delaunay2::Delaunay2(std::vector<double>&& xy, const Delaunay2Options& options)
    : Delaunay2(std::move(xy), std::span<const double>(), options) {}

Delaunay2::Delaunay2(std::vector<double>&& xy, std::span<const double> weights, const Delaunay2Options& options) {
  if (xy.size() % 2 != 0)
    throw InputError("2D points need an even number of coordinates, got " +
                     std::to_string(xy.size()));
  if (xy.size() / 2 > kMaxPoints)
    throw InputError("too many points: " + std::to_string(xy.size() / 2) + " (at most " +
                     std::to_string(kMaxPoints) + ")");
  check_range(xy, 2, weights);
  if (!weights.empty() && options.algorithm != Delaunay2Algorithm::incremental)
    throw InputError("weighted points are triangulated by the incremental algorithm only");
  points_ = std::move(xy);
  weights_.assign(weights.begin(), weights.end());
  track_magnitudes(points_);
  detail::track_weight_magnitudes(weights, smallest_magnitude_, largest_magnitude_);
  const std::size_t n = points_.size() / 2;
  live_inputs_ = n;
  if (n == 0) return;

  const unsigned threads =
      options.algorithm != Delaunay2Algorithm::incremental
          ? 1u
          : std::clamp(options.threads != 0 ? options.threads : std::thread::hardware_concurrency(), 1u, 63u);
  std::vector<std::uint32_t> order = brio_order_2d(points_, options.seed, threads);
  // Dimension: is there a point off the line of the first two distinct points?
  auto point = [&](std::size_t k) { return &points_[2 * std::size_t{order[k]}]; };
  const double* a = point(0);
  std::size_t ib = 1;
  while (ib < n && point(ib)[0] == a[0] && point(ib)[1] == a[1]) ++ib;
  std::size_t ic = ib + 1;
  if (ib < n)
    while (ic < n && orient2d(a, point(ib), point(ic)) == 0) ++ic;

  if (ic < n && options.algorithm == Delaunay2Algorithm::incremental) {
    if (weighted()) detail::build2<PowerTest2>(*this, std::move(order), threads);
    else detail::build2<InCircle2>(*this, std::move(order), threads);
    index_vertex_cells();
    return;
  }
  if (weighted()) throw Error("weighted points on a line: not supported yet");

  order = {};
  vertex_of_input_.resize(n);
  std::iota(vertex_of_input_.begin(), vertex_of_input_.end(), 0u);
  // The distinct points in lexicographic order, duplicates merged onto the first index.
  // On one line this is the order along the line: the chain of a 1-dimensional result.
  std::vector<std::uint32_t> sorted(n);
  std::iota(sorted.begin(), sorted.end(), 0u);
  std::sort(sorted.begin(), sorted.end(), [&](std::uint32_t i, std::uint32_t j) {
    if (points_[2 * i] != points_[2 * j]) return points_[2 * i] < points_[2 * j];
    if (points_[2 * i + 1] != points_[2 * j + 1]) return points_[2 * i + 1] < points_[2 * j + 1];
    return i < j;
  });
  std::vector<std::uint32_t> distinct;
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint32_t v = sorted[k];
    if (!distinct.empty() && points_[2 * distinct.back()] == points_[2 * v] &&
        points_[2 * distinct.back() + 1] == points_[2 * v + 1]) {
      vertex_of_input_[v] = distinct.back();
    } else {
      distinct.push_back(v);
    }
  }
  vertex_count_ = distinct.size();
  if (ic >= n) {
    dimension_ = ib >= n ? 0 : 1;
    chain_ = std::move(distinct);
    return;
  }
  dimension_ = 2;
  std::vector<std::uint32_t> triangles;
  switch (options.algorithm) {
    case Delaunay2Algorithm::lawson_flip: triangles = detail::delaunay2_lawson_flip(points_, distinct); break;
    case Delaunay2Algorithm::divide_and_conquer:
      triangles = detail::delaunay2_divide_and_conquer(points_, distinct);
      break;
    case Delaunay2Algorithm::lifting_map: triangles = detail::delaunay2_lifting_map(points_, distinct); break;
    case Delaunay2Algorithm::incremental: break;
  }
  assemble(triangles);
  index_vertex_cells();
}

std::vector<std::uint32_t> Delaunay2::triangles() const { return tds_.finite_triangles(); }

std::vector<std::uint32_t> Delaunay2::neighbors() const { return tds_.finite_neighbors(); }

std::vector<std::uint32_t> Delaunay2::hull() const {
  if (dimension_ < 2) return chain_;
  std::vector<std::uint32_t> next(input_size(), kNone);
  std::uint32_t start = kNone;
  tds_.for_each_hull_edge([&](HalfEdge h) {
    start = tds_.origin(h);
    next[start] = tds_.destination(h);
  });
  std::vector<std::uint32_t> out;
  std::uint32_t v = start;
  do {
    out.push_back(v);
    v = next[v];
  } while (v != start && v != kNone && out.size() <= input_size());
  return out;
}

Delaunay2::Storage Delaunay2::release() && {
  Storage storage{std::move(points_), std::move(vertex_of_input_), std::move(tds_)};
  *this = Delaunay2();
  return storage;
}

}  // namespace tessera
