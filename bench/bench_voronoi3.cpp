// Voronoi3 against voro++ on the same uniform points in the unit cube: the volume and the
// neighbour list of every cell. voro++ computes cells from its own block grid (its time
// includes filling the container); tessera from a Delaunay3 (tessera_total includes the
// build; tessera_cells is the cells alone). The tessera cases take a thread count as their
// second argument (the Delaunay3 build and the cells both use it); every case reports wall
// time (UseRealTime). Each figure in its own process:
//   bench_voronoi3 --benchmark_filter='^voropp/1000000$' (or tessera_total/1000000/2, ...)
// The counter `volume` (the sum of the volumes) is 1 for both, up to rounding.
//
// Power cells (radical Voronoi): the same points with weights uniform in [0, 1e-4] (radii
// up to 0.01, as bench_regular's), voro++'s container_poly against Regular3 + Voronoi3
// (power_total, power_cells). power_agreement/10000 compares the two cell by cell: the
// largest relative volume difference and the cells whose neighbour sets differ.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <set>
#include <vector>

#include <voro++/voro++.hh>

#include "tessera/delaunay3.hpp"
#include "tessera/regular3.hpp"
#include "tessera/voronoi3.hpp"

namespace {

// n points uniform in the unit cube, from the fixed generator of bench_points.hpp.
const std::vector<double>& points(std::size_t n) {
  static std::vector<double> cache;
  static std::size_t cached_n = 0;
  if (cached_n != n) {
    cache.assign(3 * n, 0.0);
    std::uint64_t s = 12345;
    for (double& v : cache) {
      s = s * 6364136223846793005ull + 1442695040888963407ull;
      v = static_cast<double>(s >> 11) * 0x1p-53;
    }
    cached_n = n;
  }
  return cache;
}

// One weight per point, uniform in [0, 1e-4], from its own fixed generator.
const std::vector<double>& weights(std::size_t n) {
  static std::vector<double> cache;
  if (cache.size() != n) {
    cache.assign(n, 0.0);
    std::uint64_t s = 987654321;
    for (double& w : cache) {
      s = s * 6364136223846793005ull + 1442695040888963407ull;
      w = static_cast<double>(s >> 11) * 0x1p-53 * 1e-4;
    }
  }
  return cache;
}

void report(benchmark::State& state, double volume, std::size_t neighbours) {
  state.counters["volume"] = volume;
  state.counters["neighbours_per_cell"] = static_cast<double>(neighbours) / static_cast<double>(state.range(0));
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * state.range(0));
}

// voro++'s documented advice: about five particles per block.
void voropp(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto& xyz = points(n);
  const int blocks = std::max(1, static_cast<int>(std::lround(std::cbrt(static_cast<double>(n) / 5.0))));
  double volume = 0.0;
  std::size_t neighbours = 0;
  for (auto _ : state) {
    voro::container con(0, 1, 0, 1, 0, 1, blocks, blocks, blocks, false, false, false, 8);
    for (std::size_t i = 0; i < n; ++i) con.put(static_cast<int>(i), xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);
    voro::c_loop_all loop(con);
    voro::voronoicell_neighbor cell;
    std::vector<int> nb;
    volume = 0.0;
    neighbours = 0;
    if (loop.start()) do {
        if (con.compute_cell(cell, loop)) {
          volume += cell.volume();
          cell.neighbors(nb);
          neighbours += nb.size();
        }
      } while (loop.inc());
    benchmark::DoNotOptimize(volume);
  }
  report(state, volume, neighbours);
}

// container_poly: radical (power) cells of balls of radius sqrt(w).
template <class Visit>
void voropp_poly_cells(std::size_t n, Visit&& visit) {
  const auto& xyz = points(n);
  const auto& w = weights(n);
  const int blocks = std::max(1, static_cast<int>(std::lround(std::cbrt(static_cast<double>(n) / 5.0))));
  voro::container_poly con(0, 1, 0, 1, 0, 1, blocks, blocks, blocks, false, false, false, 8);
  for (std::size_t i = 0; i < n; ++i)
    con.put(static_cast<int>(i), xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2], std::sqrt(w[i]));
  voro::c_loop_all loop(con);
  voro::voronoicell_neighbor cell;
  if (loop.start()) do {
      if (con.compute_cell(cell, loop)) visit(loop.pid(), cell);
    } while (loop.inc());
}

void voropp_poly(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  double volume = 0.0;
  std::size_t neighbours = 0;
  for (auto _ : state) {
    volume = 0.0;
    neighbours = 0;
    std::vector<int> nb;
    voropp_poly_cells(n, [&](int, voro::voronoicell_neighbor& cell) {
      volume += cell.volume();
      cell.neighbors(nb);
      neighbours += nb.size();
    });
    benchmark::DoNotOptimize(volume);
  }
  report(state, volume, neighbours);
}

void sum_up(const tessera::Voronoi3& cells, double& volume, std::size_t& neighbours) {
  volume = 0.0;
  neighbours = 0;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    volume += cells.volume(i);
    neighbours += cells.neighbors(i).size();
  }
}

const tessera::ClipRegion3 kUnitCube = tessera::ClipRegion3::box(0, 0, 0, 1, 1, 1);

tessera::Voronoi3Options volumes_and_neighbours(unsigned threads) {
  tessera::Voronoi3Options o;
  o.geometry = false;
  o.threads = threads;
  return o;
}

tessera::Delaunay3Options build_options(unsigned threads) {
  tessera::Delaunay3Options o;
  o.threads = threads;
  return o;
}

// Delaunay3 + Voronoi3 (volumes and neighbours): what to compare with voro++.
void tessera_total(benchmark::State& state) {
  const auto& xyz = points(static_cast<std::size_t>(state.range(0)));
  const auto threads = static_cast<unsigned>(state.range(1));
  double volume = 0.0;
  std::size_t neighbours = 0;
  for (auto _ : state) {
    const tessera::Delaunay3 dt(xyz, build_options(threads));
    const tessera::Voronoi3 cells(dt, kUnitCube, volumes_and_neighbours(threads));
    sum_up(cells, volume, neighbours);
    benchmark::DoNotOptimize(volume);
  }
  report(state, volume, neighbours);
}

void tessera_delaunay(benchmark::State& state) {
  const auto& xyz = points(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) {
    const tessera::Delaunay3 dt(xyz, build_options(static_cast<unsigned>(state.range(1))));
    benchmark::DoNotOptimize(dt.tetrahedron_count());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * state.range(0));
}

template <bool Geometry>
void tessera_cells(benchmark::State& state) {
  const auto& xyz = points(static_cast<std::size_t>(state.range(0)));
  const tessera::Delaunay3 dt(xyz);
  tessera::Voronoi3Options options;
  options.geometry = Geometry;
  options.threads = static_cast<unsigned>(state.range(1));
  double volume = 0.0;
  std::size_t neighbours = 0;
  for (auto _ : state) {
    const tessera::Voronoi3 cells(dt, kUnitCube, options);
    sum_up(cells, volume, neighbours);
    benchmark::DoNotOptimize(volume);
  }
  report(state, volume, neighbours);
}

// Regular3 + its power cells (volumes and neighbours): what to compare with container_poly.
void power_total(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto threads = static_cast<unsigned>(state.range(1));
  double volume = 0.0;
  std::size_t neighbours = 0;
  for (auto _ : state) {
    const tessera::Regular3 rt(points(n), weights(n), build_options(threads));
    const tessera::Voronoi3 cells(rt, kUnitCube, volumes_and_neighbours(threads));
    sum_up(cells, volume, neighbours);
    benchmark::DoNotOptimize(volume);
  }
  report(state, volume, neighbours);
}

void power_cells(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const tessera::Regular3 rt(points(n), weights(n));
  double volume = 0.0;
  std::size_t neighbours = 0;
  for (auto _ : state) {
    const tessera::Voronoi3 cells(rt, kUnitCube, volumes_and_neighbours(static_cast<unsigned>(state.range(1))));
    sum_up(cells, volume, neighbours);
    benchmark::DoNotOptimize(volume);
  }
  report(state, volume, neighbours);
}

// Cell by cell against voro++: `max_relative_volume_difference` over the cells voro++
// computes (it skips empty ones: hidden points), `empty_cells` for each, and
// `neighbour_mismatches`, the cells whose sets of site neighbours differ (walls aside).
void power_agreement(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const tessera::Regular3 rt(points(n), weights(n));
  const tessera::Voronoi3 cells(rt, kUnitCube, volumes_and_neighbours(1));
  double worst = 0.0;
  std::size_t mismatches = 0, voropp_cells = 0;
  for (auto _ : state) {
    worst = 0.0;
    mismatches = voropp_cells = 0;
    std::vector<int> nb;
    voropp_poly_cells(n, [&](int id, voro::voronoicell_neighbor& cell) {
      ++voropp_cells;
      const auto i = static_cast<std::size_t>(id);
      worst = std::max(worst, std::abs(cell.volume() - cells.volume(i)) / cell.volume());
      cell.neighbors(nb);
      std::set<int> theirs, ours;
      for (const int j : nb)
        if (j >= 0) theirs.insert(j);
      for (const std::int32_t j : cells.neighbors(i))
        if (j >= 0) ours.insert(j);
      mismatches += theirs != ours;
    });
  }
  std::size_t empty = 0;
  for (std::size_t i = 0; i < n; ++i) empty += cells.neighbors(i).empty();
  state.counters["max_relative_volume_difference"] = worst;
  state.counters["neighbour_mismatches"] = static_cast<double>(mismatches);
  state.counters["voropp_empty_cells"] = static_cast<double>(n - voropp_cells);
  state.counters["tessera_empty_cells"] = static_cast<double>(empty);
  state.counters["tessera_hidden"] = static_cast<double>(rt.hidden_count());
}

// Points x threads (1, 2, 4).
void sizes_and_threads(benchmark::internal::Benchmark* b) {
  for (const std::int64_t n : {100000, 1000000})
    for (const std::int64_t threads : {1, 2, 4}) b->Args({n, threads});
  b->UseRealTime()->Unit(benchmark::kMillisecond);
}

BENCHMARK(voropp)->Arg(100000)->Arg(1000000)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(voropp_poly)->Arg(100000)->Arg(1000000)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(power_total)->Apply(sizes_and_threads);
BENCHMARK(power_cells)->Apply(sizes_and_threads);
BENCHMARK(power_agreement)->Arg(10000)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(tessera_total)->Apply(sizes_and_threads);
BENCHMARK(tessera_delaunay)->Apply(sizes_and_threads);
BENCHMARK(tessera_cells<false>)->Name("tessera_cells")->Apply(sizes_and_threads);
BENCHMARK(tessera_cells<true>)->Name("tessera_cells_geometry")->Apply(sizes_and_threads);

}  // namespace

BENCHMARK_MAIN();
