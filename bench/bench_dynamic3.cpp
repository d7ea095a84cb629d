// Delaunay3 vertex removal against CGAL's Delaunay_triangulation_3::remove (Epick), on the
// same points in the same binary: half of the points removed in a random order, from 10^5
// uniform points in the unit cube and from the 40^3 integer grid (cospherical holes, flat
// links on the hull). The builds are not timed.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <random>
#include <vector>

#include "tessera/delaunay3.hpp"

#ifdef TESSERA_HAVE_CGAL
#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#endif

namespace {

std::vector<double> points(int kind) {
  std::vector<double> xyz;
  if (kind == 0) {
    std::uint64_t s = 12345;
    for (int i = 0; i < 300000; ++i) {
      s = s * 6364136223846793005ull + 1442695040888963407ull;
      xyz.push_back(static_cast<double>(s >> 11) * 0x1p-53);
    }
  } else {
    for (int i = 0; i < 40; ++i)
      for (int j = 0; j < 40; ++j)
        for (int k = 0; k < 40; ++k) xyz.insert(xyz.end(), {double(i), double(j), double(k)});
  }
  return xyz;
}

// The ids to remove: the first half of a fixed shuffle.
std::vector<std::uint32_t> victims(std::size_t n) {
  std::vector<std::uint32_t> ids(n);
  std::iota(ids.begin(), ids.end(), 0u);
  std::shuffle(ids.begin(), ids.end(), std::mt19937_64(7));
  ids.resize(n / 2);
  return ids;
}

void tessera_remove(benchmark::State& state, int kind) {
  const auto xyz = points(kind);
  const auto ids = victims(xyz.size() / 3);
  for (auto _ : state) {
    state.PauseTiming();
    tessera::Delaunay3 dt(xyz, {.seed = 0, .threads = 1});
    state.ResumeTiming();
    for (const std::uint32_t id : ids) dt.remove(id);
    benchmark::DoNotOptimize(dt.tetrahedron_count());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * ids.size()));
}
BENCHMARK_CAPTURE(tessera_remove, uniform, 0)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(tessera_remove, grid, 1)->Unit(benchmark::kMillisecond);

#ifdef TESSERA_HAVE_CGAL
void cgal_remove(benchmark::State& state, int kind) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Dt = CGAL::Delaunay_triangulation_3<K>;
  const auto xyz = points(kind);
  const auto ids = victims(xyz.size() / 3);
  std::vector<K::Point_3> pts;
  for (std::size_t i = 0; i < xyz.size(); i += 3) pts.emplace_back(xyz[i], xyz[i + 1], xyz[i + 2]);
  for (auto _ : state) {
    state.PauseTiming();
    Dt dt;
    std::vector<Dt::Vertex_handle> handle(pts.size());
    Dt::Vertex_handle hint;
    for (std::size_t i = 0; i < pts.size(); ++i) hint = handle[i] = dt.insert(pts[i], hint);
    state.ResumeTiming();
    for (const std::uint32_t id : ids) dt.remove(handle[id]);
    benchmark::DoNotOptimize(dt.number_of_finite_cells());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * ids.size()));
}
BENCHMARK_CAPTURE(cgal_remove, uniform, 0)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(cgal_remove, grid, 1)->Unit(benchmark::kMillisecond);
#endif

}  // namespace

BENCHMARK_MAIN();
