// Interpolation speed: 10^6 queries on a triangulation of 10^5 uniform points (the target:
// >= 10^6 natural-neighbour queries per second), on a 1000 x 1000 raster (the way grids are
// made) and in random order.
#include <benchmark/benchmark.h>

#include <cmath>

#include "bench_points.hpp"
#include "tessera/delaunay2.hpp"
#include "tessera/interpolate.hpp"

namespace {

struct Setup {
  std::vector<double> xy = tessera::bench::uniform_points(100000);
  tessera::Delaunay2 dt{xy};
  std::vector<double> values, raster, scattered;
  Setup() {
    for (std::size_t i = 0; i < xy.size() / 2; ++i) values.push_back(std::sin(7 * xy[2 * i]) * std::cos(5 * xy[2 * i + 1]));
    for (int r = 0; r < 1000; ++r)
      for (int c = 0; c < 1000; ++c) {
        raster.push_back((c + 0.5) / 1000);
        raster.push_back((r + 0.5) / 1000);
      }
    scattered = tessera::bench::uniform_points(1000000);
  }
};

const Setup& setup() {
  static const Setup s;
  return s;
}

void run(benchmark::State& state, tessera::InterpolationMethod method, bool raster) {
  const Setup& s = setup();
  const auto& q = raster ? s.raster : s.scattered;
  for (auto _ : state) benchmark::DoNotOptimize(tessera::interpolate(s.dt, s.values, q, method).data());
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * (q.size() / 2)));
}

BENCHMARK_CAPTURE(run, natural_neighbor_raster, tessera::InterpolationMethod::natural_neighbor, true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(run, natural_neighbor_random, tessera::InterpolationMethod::natural_neighbor, false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(run, linear_raster, tessera::InterpolationMethod::linear, true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(run, linear_random, tessera::InterpolationMethod::linear, false)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
