// The alpha complex against CGAL's Alpha_shape_3 (Epick, GENERAL mode, built from the
// points: the triangulation and the full filtration, as issue 18 asks), on the same points
// in the same binary: n points uniform in the unit cube, the same weighted (weights uniform
// in [0, 1e-4)), and bunny_5000 from ../shared/data when it is there.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <filesystem>
#include <vector>

#include "tessera/alpha.hpp"
#include "tessera/delaunay3.hpp"
#include "tessera/io.hpp"
#include "tessera/regular3.hpp"

#ifdef TESSERA_HAVE_CGAL
#include <CGAL/Alpha_shape_3.h>
#include <CGAL/Alpha_shape_cell_base_3.h>
#include <CGAL/Alpha_shape_vertex_base_3.h>
#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Regular_triangulation_3.h>
#include <boost/iterator/function_output_iterator.hpp>
#endif

namespace {

struct Input {
  std::vector<double> xyz, weights;
};
const Input& uniform(std::size_t n) {
  static std::size_t cached = 0;
  static Input in;
  if (cached != n) {
    std::uint64_t s = 12345;
    auto next = [&] {
      s = s * 6364136223846793005ull + 1442695040888963407ull;
      return static_cast<double>(s >> 11) * 0x1p-53;
    };
    in.xyz.resize(3 * n);
    in.weights.resize(n);
    for (double& x : in.xyz) x = next();
    for (double& w : in.weights) w = 1e-4 * next();
    cached = n;
  }
  return in;
}
const Input& bunny() {
  static Input in = [] {
    Input b;
    const auto path = std::filesystem::path(TESSERA_SHARED_DATA) / "points3" / "bunny_5000.txt";
    if (std::filesystem::exists(path)) {
      tessera::ReadOptions options;
      options.dimension = 3;
      b.xyz = tessera::read_points(path.string(), options).coordinates;
    }
    return b;
  }();
  return in;
}
const Input& input(const benchmark::State& state) {
  return state.range(0) == 0 ? bunny() : uniform(static_cast<std::size_t>(state.range(0)));
}

template <bool Weighted>
void tessera_alpha(benchmark::State& state) {
  const Input& in = input(state);
  if (in.xyz.empty()) return state.SkipWithError("no ../shared/data");
  const tessera::Delaunay3Options options{.threads = static_cast<unsigned>(state.range(1))};
  for (auto _ : state) {
    const tessera::AlphaComplex ac = Weighted ? tessera::AlphaComplex(tessera::Regular3(in.xyz, in.weights, options))
                                              : tessera::AlphaComplex(tessera::Delaunay3(in.xyz, options));
    benchmark::DoNotOptimize(ac.filtration().data());
    state.counters["simplices"] = static_cast<double>(ac.size());
  }
}

void tessera_persistence(benchmark::State& state) {
  const Input& in = input(state);
  if (in.xyz.empty()) return state.SkipWithError("no ../shared/data");
  const tessera::Delaunay3Options options{.threads = static_cast<unsigned>(state.range(1))};
  for (auto _ : state) {
    const tessera::AlphaComplex ac{tessera::Delaunay3(in.xyz, options)};
    const auto pairs = ac.persistence();
    state.counters["pairs"] = static_cast<double>(pairs.size());
  }
}

#ifdef TESSERA_HAVE_CGAL
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Dt = CGAL::Delaunay_triangulation_3<K, CGAL::Triangulation_data_structure_3<CGAL::Alpha_shape_vertex_base_3<K>,
                                                                                    CGAL::Alpha_shape_cell_base_3<K>>>;
using Shape = CGAL::Alpha_shape_3<Dt>;
using Rt = CGAL::Regular_triangulation_3<
    K, CGAL::Triangulation_data_structure_3<CGAL::Alpha_shape_vertex_base_3<K, CGAL::Regular_triangulation_vertex_base_3<K>>,
                                            CGAL::Alpha_shape_cell_base_3<K, CGAL::Regular_triangulation_cell_base_3<K>>>>;
using WShape = CGAL::Alpha_shape_3<Rt>;

template <bool Weighted>
void cgal_alpha(benchmark::State& state) {
  const Input& in = input(state);
  if (in.xyz.empty()) return state.SkipWithError("no ../shared/data");
  const std::size_t n = in.xyz.size() / 3;
  for (auto _ : state) {
    if constexpr (Weighted) {
      std::vector<Rt::Weighted_point> points;
      for (std::size_t i = 0; i < n; ++i)
        points.emplace_back(K::Point_3(in.xyz[3 * i], in.xyz[3 * i + 1], in.xyz[3 * i + 2]), in.weights[i]);
      WShape shape(points.begin(), points.end(), 0, WShape::GENERAL);
      std::size_t count = 0;
      shape.filtration_with_alpha_values(CGAL::dispatch_output<CGAL::Object, WShape::FT>(
          boost::make_function_output_iterator([&](const CGAL::Object&) { ++count; }),
          boost::make_function_output_iterator([](const WShape::FT&) {})));
      state.counters["simplices"] = static_cast<double>(count);
    } else {
      std::vector<K::Point_3> points;
      for (std::size_t i = 0; i < n; ++i) points.emplace_back(in.xyz[3 * i], in.xyz[3 * i + 1], in.xyz[3 * i + 2]);
      Shape shape(points.begin(), points.end(), 0, Shape::GENERAL);
      std::size_t count = 0;
      shape.filtration_with_alpha_values(CGAL::dispatch_output<CGAL::Object, Shape::FT>(
          boost::make_function_output_iterator([&](const CGAL::Object&) { ++count; }),
          boost::make_function_output_iterator([](const Shape::FT&) {})));
      state.counters["simplices"] = static_cast<double>(count);
    }
  }
}
BENCHMARK(cgal_alpha<false>)->Args({0, 1})->Args({100000, 1})->Args({1000000, 1})->Unit(benchmark::kMillisecond);
BENCHMARK(cgal_alpha<true>)->Args({100000, 1})->Args({1000000, 1})->Unit(benchmark::kMillisecond);
#endif

BENCHMARK(tessera_alpha<false>)
    ->Args({0, 1})->Args({100000, 1})->Args({100000, 2})->Args({1000000, 1})->Args({1000000, 2})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(tessera_alpha<true>)->Args({100000, 1})->Args({1000000, 1})->Unit(benchmark::kMillisecond);
BENCHMARK(tessera_persistence)->Args({0, 1})->Args({100000, 1})->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
