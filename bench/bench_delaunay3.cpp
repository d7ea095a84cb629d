// Delaunay3 construction time against CGAL's Delaunay_triangulation_3 (Epick, range
// insertion, which spatially sorts too), on the same points in the same binary; with one
// thread, and with two (ours: OpenMP; CGAL: Parallel_tag with TBB, its locking grid of 50^3
// cells). Inputs: uniform random in the unit cube, and the integer grid (cospherical
// everywhere). The threaded cases report wall time (UseRealTime).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "tessera/delaunay3.hpp"

#ifdef TESSERA_HAVE_CGAL
#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#ifdef CGAL_LINKED_WITH_TBB
#include <CGAL/Delaunay_triangulation_cell_base_3.h>
#include <CGAL/Triangulation_data_structure_3.h>
#include <CGAL/Triangulation_vertex_base_3.h>
#include <tbb/global_control.h>
#endif
#endif

namespace {

// n points uniform in the unit cube, interleaved x, y, z, from a fixed linear congruential
// generator (the same sequence on every platform).
std::vector<double> uniform_points(std::size_t n) {
  std::vector<double> xyz(3 * n);
  std::uint64_t s = 12345;
  for (double& v : xyz) {
    s = s * 6364136223846793005ull + 1442695040888963407ull;
    v = static_cast<double>(s >> 11) * 0x1p-53;
  }
  return xyz;
}

std::vector<double> grid_points(std::size_t n) {
  const auto side = static_cast<std::size_t>(std::llround(std::cbrt(static_cast<double>(n))));
  std::vector<double> xyz;
  xyz.reserve(3 * side * side * side);
  for (std::size_t i = 0; i < side; ++i)
    for (std::size_t j = 0; j < side; ++j)
      for (std::size_t k = 0; k < side; ++k) {
        xyz.push_back(static_cast<double>(i));
        xyz.push_back(static_cast<double>(j));
        xyz.push_back(static_cast<double>(k));
      }
  return xyz;
}

const std::vector<double>& input(int kind, std::size_t n) {
  static std::vector<double> cache[2];
  static std::size_t cached_n[2] = {0, 0};
  if (cached_n[kind] != n) {
    cache[kind] = kind == 0 ? uniform_points(n) : grid_points(n);
    cached_n[kind] = n;
  }
  return cache[kind];
}

void tessera_build(benchmark::State& state, int kind, unsigned threads) {
  const auto& xyz = input(kind, static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) {
    tessera::Delaunay3 dt(xyz, {.seed = 0, .threads = threads});
    benchmark::DoNotOptimize(dt.tetrahedron_count());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * state.range(0));
}

#ifdef TESSERA_HAVE_CGAL
void cgal_build(benchmark::State& state, int kind) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  const auto& xyz = input(kind, static_cast<std::size_t>(state.range(0)));
  std::vector<K::Point_3> points;
  for (std::size_t i = 0; i < xyz.size(); i += 3) points.emplace_back(xyz[i], xyz[i + 1], xyz[i + 2]);
  for (auto _ : state) {
    CGAL::Delaunay_triangulation_3<K> dt(points.begin(), points.end());
    benchmark::DoNotOptimize(dt.number_of_finite_cells());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * state.range(0));
}
BENCHMARK_CAPTURE(cgal_build, uniform, 0)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(cgal_build, grid, 1)->Arg(1000000)->Unit(benchmark::kMillisecond);

#ifdef CGAL_LINKED_WITH_TBB
void cgal_parallel_build(benchmark::State& state, int kind) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Tds = CGAL::Triangulation_data_structure_3<CGAL::Triangulation_vertex_base_3<K>,
                                                   CGAL::Delaunay_triangulation_cell_base_3<K>, CGAL::Parallel_tag>;
  using Dt = CGAL::Delaunay_triangulation_3<K, Tds>;
  const auto& xyz = input(kind, static_cast<std::size_t>(state.range(0)));
  std::vector<K::Point_3> points;
  double hi = 0;
  for (std::size_t i = 0; i < xyz.size(); i += 3) {
    points.emplace_back(xyz[i], xyz[i + 1], xyz[i + 2]);
    hi = std::max({hi, xyz[i], xyz[i + 1], xyz[i + 2]});
  }
  tbb::global_control threads(tbb::global_control::max_allowed_parallelism, 2);
  for (auto _ : state) {
    Dt::Lock_data_structure locks(CGAL::Bbox_3(0, 0, 0, hi, hi, hi), 50);
    Dt dt(points.begin(), points.end(), &locks);
    benchmark::DoNotOptimize(dt.number_of_finite_cells());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * state.range(0));
}
BENCHMARK_CAPTURE(cgal_parallel_build, uniform_2threads, 0)->Arg(1000000)->Unit(benchmark::kMillisecond)->UseRealTime();
#endif
#endif
BENCHMARK_CAPTURE(tessera_build, uniform, 0, 1)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(tessera_build, grid, 1, 1)->Arg(1000000)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(tessera_build, uniform_2threads, 0, 2)->Arg(1000000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(tessera_build, grid_2threads, 1, 2)->Arg(1000000)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
