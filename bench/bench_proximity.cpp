// Proximity graphs of 10^6 uniform points, each timed from a built triangulation, beside the
// triangulation's own build time (the target: EMST <= 2x the build).
#include <benchmark/benchmark.h>

#include "bench_points.hpp"
#include "tessera/delaunay2.hpp"
#include "tessera/proximity.hpp"

namespace {

const tessera::Delaunay2& triangulation(std::size_t n) {
  static const tessera::Delaunay2 dt(tessera::bench::uniform_points(n));
  return dt;
}

void delaunay_build(benchmark::State& state) {
  const auto xy = tessera::bench::uniform_points(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) {
    tessera::Delaunay2 dt(xy);
    benchmark::DoNotOptimize(dt.triangle_count());
  }
}

template <auto Graph>
void graph(benchmark::State& state) {
  const auto& dt = triangulation(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(Graph(dt).size());
}

// Lambdas, not the functions: they are overloaded for Delaunay2 and Delaunay3.
constexpr auto mst = [](const tessera::Delaunay2& dt) { return tessera::euclidean_mst(dt); };
constexpr auto rng = [](const tessera::Delaunay2& dt) { return tessera::relative_neighborhood_graph(dt); };
constexpr auto gabriel = [](const tessera::Delaunay2& dt) { return tessera::gabriel_graph(dt); };
constexpr auto edges = [](const tessera::Delaunay2& dt) { return tessera::delaunay_edges(dt); };
constexpr auto nearest = [](const tessera::Delaunay2& dt) { return tessera::nearest_neighbors(dt); };
constexpr auto knn8 = [](const tessera::Delaunay2& dt) { return tessera::k_nearest_neighbors(dt, 8); };

BENCHMARK(delaunay_build)->Arg(1000000)->Unit(benchmark::kMillisecond);
BENCHMARK(graph<mst>)->Name("euclidean_mst")->Arg(1000000)->Unit(benchmark::kMillisecond);
BENCHMARK(graph<rng>)->Name("relative_neighborhood_graph")->Arg(1000000)->Unit(benchmark::kMillisecond);
BENCHMARK(graph<gabriel>)->Name("gabriel_graph")->Arg(1000000)->Unit(benchmark::kMillisecond);
BENCHMARK(graph<edges>)->Name("delaunay_edges")->Arg(1000000)->Unit(benchmark::kMillisecond);
BENCHMARK(graph<nearest>)->Name("nearest_neighbors")->Arg(1000000)->Unit(benchmark::kMillisecond);
BENCHMARK(graph<knn8>)->Name("k_nearest_neighbors_8")->Arg(1000000)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
