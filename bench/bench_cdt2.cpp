// Constrained Delaunay triangulation and Delaunay refinement against CGAL's
// Constrained_Delaunay_triangulation_2 and Delaunay_mesher_2 (Epick), on the same PSLGs and
// criteria. Run each case in its own process, for example
//   for c in mesh/tessera mesh/cgal cdt/tessera cdt/cgal; do
//     bench_cdt2 --benchmark_filter=$c --benchmark_repetitions=3 --benchmark_report_aggregates_only=true; done
// Counters: the triangles of the domain.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include "bench_points.hpp"
#include "tessera/cdt2.hpp"
#include "tessera/mesh2.hpp"

#ifdef TESSERA_HAVE_CGAL
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_size_criteria_2.h>
#include <CGAL/Delaunay_mesh_vertex_base_2.h>
#include <CGAL/Delaunay_mesher_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#endif

namespace {

// The unit square with a circular hole of 1000 segments (center (0.5, 0.5), radius 0.25).
struct SquareWithHole {
  std::vector<double> xy;
  std::vector<std::uint32_t> segments;
  SquareWithHole() {
    xy = {0, 0, 1, 0, 1, 1, 0, 1};
    segments = {0, 1, 1, 2, 2, 3, 3, 0};
    constexpr std::uint32_t n = 1000;
    for (std::uint32_t k = 0; k < n; ++k) {
      const double a = 2 * std::numbers::pi * k / n;
      xy.push_back(0.5 + 0.25 * std::cos(a));
      xy.push_back(0.5 + 0.25 * std::sin(a));
      segments.insert(segments.end(), {4 + k, 4 + (k + 1) % n});
    }
  }
};

// Minimum angle 20.7 degrees: CGAL's shape bound B = sin^2(angle) = 0.125. The size bound: the
// longest edge at most kEdge for CGAL; the area of the equilateral triangle of that side for us.
constexpr double kMinAngle = 20.7;
constexpr double kCgalShape = 0.125;
constexpr double kEdge = 1.6e-3;
const double kMaxArea = kEdge * kEdge * std::numbers::sqrt3 / 4;

// 10^6 uniform points and 10^4 constraints that cannot cross: one segment per cell of a
// 100 x 100 grid, between two of the points in that cell (cells are disjoint and convex).
struct PointsAndConstraints {
  std::vector<double> xy = tessera::bench::uniform_points(1000000);
  std::vector<std::uint32_t> segments;
  PointsAndConstraints() {
    constexpr int side = 100;
    std::vector<std::uint32_t> first(side * side, UINT32_MAX);
    std::vector<char> done(side * side, 0);
    for (std::uint32_t i = 0; i < xy.size() / 2; ++i) {
      const int cx = std::min(side - 1, static_cast<int>(xy[2 * i] * side));
      const int cy = std::min(side - 1, static_cast<int>(xy[2 * i + 1] * side));
      const int c = cy * side + cx;
      if (done[c]) continue;
      if (first[c] == UINT32_MAX) {
        first[c] = i;
      } else {
        segments.insert(segments.end(), {first[c], i});
        done[c] = 1;
      }
    }
  }
};

void tessera_mesh(benchmark::State& state) {
  const SquareWithHole pslg;
  std::size_t triangles = 0;
  for (auto _ : state) {
    tessera::Cdt2 cdt(pslg.xy, pslg.segments);
    cdt.set_domain({tessera::DomainRule::enclosed, {0.5, 0.5}, {}});
    tessera::MeshOptions options;
    options.min_angle = kMinAngle;
    options.max_area = kMaxArea;
    const tessera::MeshReport report = tessera::refine(cdt, options);
    triangles = cdt.triangle_count();
    state.counters["bad_left"] = static_cast<double>(report.remaining_count);
    state.counters["min_angle"] = report.quality.min_angle;
  }
  state.counters["triangles"] = static_cast<double>(triangles);
}
BENCHMARK(tessera_mesh)->Name("mesh/tessera")->Unit(benchmark::kMillisecond)->Iterations(1);

void tessera_cdt(benchmark::State& state) {
  const PointsAndConstraints input;
  std::size_t triangles = 0;
  for (auto _ : state) {
    const tessera::Cdt2 cdt(input.xy, input.segments);
    triangles = cdt.triangle_count();
  }
  state.counters["triangles"] = static_cast<double>(triangles);
  state.counters["constraints"] = static_cast<double>(input.segments.size() / 2);
}
BENCHMARK(tessera_cdt)->Name("cdt/tessera")->Unit(benchmark::kMillisecond)->Iterations(1);

#ifdef TESSERA_HAVE_CGAL
using K = CGAL::Exact_predicates_inexact_constructions_kernel;

void cgal_mesh(benchmark::State& state) {
  using Vb = CGAL::Delaunay_mesh_vertex_base_2<K>;
  using Fb = CGAL::Delaunay_mesh_face_base_2<K>;
  using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
  using CDT = CGAL::Constrained_Delaunay_triangulation_2<K, Tds>;
  using Criteria = CGAL::Delaunay_mesh_size_criteria_2<CDT>;
  const SquareWithHole pslg;
  std::size_t triangles = 0;
  for (auto _ : state) {
    CDT cdt;
    std::vector<CDT::Vertex_handle> v;
    v.reserve(pslg.xy.size() / 2);
    for (std::size_t i = 0; i < pslg.xy.size() / 2; ++i) v.push_back(cdt.insert(K::Point_2(pslg.xy[2 * i], pslg.xy[2 * i + 1])));
    for (std::size_t s = 0; s < pslg.segments.size() / 2; ++s) cdt.insert_constraint(v[pslg.segments[2 * s]], v[pslg.segments[2 * s + 1]]);
    const std::vector<K::Point_2> seeds = {K::Point_2(0.5, 0.5)};
    CGAL::refine_Delaunay_mesh_2(cdt, seeds.begin(), seeds.end(), Criteria(kCgalShape, kEdge));  // the seed marks the hole
    triangles = 0;
    for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) triangles += f->is_in_domain() ? 1 : 0;
  }
  state.counters["triangles"] = static_cast<double>(triangles);
}
BENCHMARK(cgal_mesh)->Name("mesh/cgal")->Unit(benchmark::kMillisecond)->Iterations(1);

void cgal_cdt(benchmark::State& state) {
  using Vb = CGAL::Triangulation_vertex_base_with_info_2<std::uint32_t, K>;
  using Fb = CGAL::Constrained_triangulation_face_base_2<K>;
  using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
  using CDT = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::No_constraint_intersection_tag>;
  const PointsAndConstraints input;
  std::vector<std::pair<K::Point_2, std::uint32_t>> points;
  for (std::uint32_t i = 0; i < input.xy.size() / 2; ++i) points.emplace_back(K::Point_2(input.xy[2 * i], input.xy[2 * i + 1]), i);
  std::size_t triangles = 0;
  for (auto _ : state) {
    CDT cdt;
    cdt.insert(points.begin(), points.end());  // spatially sorted, as ours
    std::vector<CDT::Vertex_handle> handle(points.size());
    for (auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v) handle[v->info()] = v;
    for (std::size_t s = 0; s < input.segments.size() / 2; ++s)
      cdt.insert_constraint(handle[input.segments[2 * s]], handle[input.segments[2 * s + 1]]);
    triangles = cdt.number_of_faces();
  }
  state.counters["triangles"] = static_cast<double>(triangles);
}
BENCHMARK(cgal_cdt)->Name("cdt/cgal")->Unit(benchmark::kMillisecond)->Iterations(1);
#endif

}  // namespace

BENCHMARK_MAIN();
