// Regular2 / Regular3 construction time against CGAL's Regular_triangulation_2 and
// Regular_triangulation_3 (Epick, range insertion, which sorts spatially too), on the same
// weighted points in the same binary. Input: the issue's, n points uniform in the unit
// cube (square) with weights uniform in [0, 1e-4]; the counters report the hidden points
// (CGAL's: the inputs that are not vertices) so that a run shows the two agree.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <vector>

#include "tessera/regular2.hpp"
#include "tessera/regular3.hpp"

#ifdef TESSERA_HAVE_CGAL
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Regular_triangulation_2.h>
#include <CGAL/Regular_triangulation_3.h>
#endif

namespace {

// n points with `dim` coordinates uniform in [0, 1) and a weight uniform in [0, 1e-4), from
// a fixed linear congruential generator (the same sequence on every platform).
struct Weighted {
  std::vector<double> coordinates, weights;
};
const Weighted& input(int dim, std::size_t n) {
  static Weighted cache[2];
  static std::size_t cached_n[2] = {0, 0};
  Weighted& w = cache[dim - 2];
  if (cached_n[dim - 2] != n) {
    std::uint64_t s = 12345;
    auto next = [&] {
      s = s * 6364136223846793005ull + 1442695040888963407ull;
      return static_cast<double>(s >> 11) * 0x1p-53;
    };
    w.coordinates.resize(dim * n);
    w.weights.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      for (int k = 0; k < dim; ++k) w.coordinates[dim * i + k] = next();
      w.weights[i] = 1e-4 * next();
    }
    cached_n[dim - 2] = n;
  }
  return w;
}

template <class RT, int Dim, unsigned threads>
void tessera_build(benchmark::State& state) {
  const Weighted& in = input(Dim, static_cast<std::size_t>(state.range(0)));
  std::size_t hidden = 0;
  for (auto _ : state) {
    RT rt(in.coordinates, in.weights, {.seed = 0, .threads = threads});
    hidden = rt.hidden_count();
    benchmark::DoNotOptimize(hidden);
  }
  state.counters["hidden"] = static_cast<double>(hidden);
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * state.range(0));
}
BENCHMARK_TEMPLATE(tessera_build, tessera::Regular2, 2, 1)->Name("tessera_regular2")->Arg(1000000)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(tessera_build, tessera::Regular3, 3, 1)->Name("tessera_regular3")->Arg(1000000)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(tessera_build, tessera::Regular3, 3, 2)
    ->Name("tessera_regular3_2threads")
    ->Arg(1000000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

#ifdef TESSERA_HAVE_CGAL
using K = CGAL::Exact_predicates_inexact_constructions_kernel;

void cgal_regular2(benchmark::State& state) {
  const Weighted& in = input(2, static_cast<std::size_t>(state.range(0)));
  std::vector<K::Weighted_point_2> points;
  for (std::size_t i = 0; i < in.weights.size(); ++i)
    points.emplace_back(K::Point_2(in.coordinates[2 * i], in.coordinates[2 * i + 1]), in.weights[i]);
  std::size_t hidden = 0;
  for (auto _ : state) {
    CGAL::Regular_triangulation_2<K> rt(points.begin(), points.end());
    hidden = points.size() - rt.number_of_vertices();
    benchmark::DoNotOptimize(hidden);
  }
  state.counters["hidden"] = static_cast<double>(hidden);
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * state.range(0));
}
BENCHMARK(cgal_regular2)->Arg(1000000)->Unit(benchmark::kMillisecond);

void cgal_regular3(benchmark::State& state) {
  const Weighted& in = input(3, static_cast<std::size_t>(state.range(0)));
  std::vector<K::Weighted_point_3> points;
  for (std::size_t i = 0; i < in.weights.size(); ++i)
    points.emplace_back(K::Point_3(in.coordinates[3 * i], in.coordinates[3 * i + 1], in.coordinates[3 * i + 2]),
                        in.weights[i]);
  std::size_t hidden = 0;
  for (auto _ : state) {
    CGAL::Regular_triangulation_3<K> rt(points.begin(), points.end());
    hidden = points.size() - rt.number_of_vertices();
    benchmark::DoNotOptimize(hidden);
  }
  state.counters["hidden"] = static_cast<double>(hidden);
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * state.range(0));
}
BENCHMARK(cgal_regular3)->Arg(1000000)->Unit(benchmark::kMillisecond);
#endif

}  // namespace

BENCHMARK_MAIN();
