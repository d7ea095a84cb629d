// Delaunay2 construction time against CGAL's Delaunay_triangulation_2 (Epick, range
// insertion, which spatially sorts too), on the same points in the same binary.
// Inputs: uniform random in the unit square, and the integer grid.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "bench_points.hpp"
#include "tessera/delaunay2.hpp"

#ifdef TESSERA_HAVE_CGAL
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#endif

namespace {

using tessera::bench::uniform_points;

std::vector<double> grid_points(std::size_t n) {
  const auto side = static_cast<std::size_t>(std::sqrt(static_cast<double>(n)));
  std::vector<double> xy;
  xy.reserve(2 * side * side);
  for (std::size_t i = 0; i < side; ++i)
    for (std::size_t j = 0; j < side; ++j) {
      xy.push_back(static_cast<double>(i));
      xy.push_back(static_cast<double>(j));
    }
  return xy;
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

// 10% of the points, in a fixed random order: the removal benchmark's victims.
std::vector<std::uint32_t> victims(std::size_t n) {
  std::vector<std::uint32_t> all(n);
  for (std::uint32_t i = 0; i < n; ++i) all[i] = i;
  std::uint64_t s = 777;
  for (std::size_t i = n; i > 1; --i) {
    s = s * 6364136223846793005ull + 1442695040888963407ull;
    std::swap(all[i - 1], all[(s >> 33) % i]);
  }
  all.resize(n / 10);
  return all;
}

void tessera_remove(benchmark::State& state) {
  const auto& xy = input(0, static_cast<std::size_t>(state.range(0)));
  const auto gone = victims(xy.size() / 2);
  for (auto _ : state) {
    state.PauseTiming();
    tessera::Delaunay2 dt(xy, {.threads = 1});
    state.ResumeTiming();
    for (const std::uint32_t v : gone) dt.remove(v);
    benchmark::DoNotOptimize(dt.triangle_count());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * gone.size()));
}
BENCHMARK(tessera_remove)->Arg(1000000)->Unit(benchmark::kMillisecond)->Iterations(1);

void tessera_build(benchmark::State& state, int kind, unsigned threads) {
  const auto& xy = input(kind, static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) {
    tessera::Delaunay2 dt(xy, {.threads = threads});
    benchmark::DoNotOptimize(dt.triangle_count());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * state.range(0));
}

#ifdef TESSERA_HAVE_CGAL
void cgal_build(benchmark::State& state, int kind) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  const auto& xy = input(kind, static_cast<std::size_t>(state.range(0)));
  std::vector<K::Point_2> points;
  for (std::size_t i = 0; i < xy.size(); i += 2) points.emplace_back(xy[i], xy[i + 1]);
  for (auto _ : state) {
    CGAL::Delaunay_triangulation_2<K> dt(points.begin(), points.end());
    benchmark::DoNotOptimize(dt.number_of_faces());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * state.range(0));
}
void cgal_remove(benchmark::State& state) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Vb = CGAL::Triangulation_vertex_base_with_info_2<std::uint32_t, K>;
  using Tds = CGAL::Triangulation_data_structure_2<Vb>;
  using Dt = CGAL::Delaunay_triangulation_2<K, Tds>;
  const auto& xy = input(0, static_cast<std::size_t>(state.range(0)));
  const auto gone = victims(xy.size() / 2);
  std::vector<std::pair<K::Point_2, std::uint32_t>> points;
  for (std::size_t i = 0; i < xy.size(); i += 2)
    points.emplace_back(K::Point_2(xy[i], xy[i + 1]), static_cast<std::uint32_t>(i / 2));
  for (auto _ : state) {
    state.PauseTiming();
    Dt dt(points.begin(), points.end());
    std::vector<Dt::Vertex_handle> handle(points.size());
    for (auto v = dt.finite_vertices_begin(); v != dt.finite_vertices_end(); ++v) handle[v->info()] = v;
    state.ResumeTiming();
    for (const std::uint32_t v : gone) dt.remove(handle[v]);
    benchmark::DoNotOptimize(dt.number_of_faces());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * gone.size()));
}
BENCHMARK(cgal_remove)->Arg(1000000)->Unit(benchmark::kMillisecond)->Iterations(1);

BENCHMARK_CAPTURE(cgal_build, uniform, 0)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(cgal_build, grid, 1)->Arg(1000000)->Unit(benchmark::kMillisecond);
#endif
BENCHMARK_CAPTURE(tessera_build, uniform, 0, 1)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(tessera_build, grid, 1, 1)->Arg(1000000)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(tessera_build, uniform_2threads, 0, 2)->Arg(1000000)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
