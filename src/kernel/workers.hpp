// What the parallel builds of both dimensions share (src/delaunay2/parallel.cpp,
// src/delaunay3/parallel.cpp): OpenMP teams whose exceptions come back to the caller, and
// cuts of space into slabs with equal shares of the points.
#pragma once

#include <omp.h>

#include <algorithm>
#include <cstddef>
#include <exception>
#include <vector>

namespace tessera::detail {

// Runs body(w) for w = 0 .. threads - 1, each on its own thread (OpenMP: one team and a
// barrier at its end, which is all the builds need; libgomp comes with GCC). An exception
// of any of them is rethrown after all have finished.
template <class Body>
void run_workers(unsigned threads, Body body) {
  std::exception_ptr failure;  // (an exception must not leave an OpenMP region)
#pragma omp parallel num_threads(static_cast<int>(threads))
  {
    const auto w = static_cast<unsigned>(omp_get_thread_num());
    if (w < threads) try {
        body(w);
      } catch (...) {
#pragma omp critical(tessera_worker_failure)
        failure = std::current_exception();
      }
  }
  if (failure) std::rethrow_exception(failure);
}

// Cuts between `threads` slabs with equal shares of `count` coordinates (estimated on a
// sample: the slabs only balance the work, the result does not depend on them).
template <class Coordinate>
std::vector<double> slab_cuts(std::size_t count, unsigned threads, Coordinate coordinate) {
  const std::size_t stride = std::max<std::size_t>(1, count / 4096);
  std::vector<double> x, cuts;
  for (std::size_t k = 0; k < count; k += stride) x.push_back(coordinate(k));
  for (unsigned w = 1; w < threads; ++w) {
    auto at = x.begin() + static_cast<std::ptrdiff_t>(x.size() * w / threads);
    std::nth_element(x.begin(), at, x.end());
    cuts.push_back(*at);
  }
  return cuts;
}

}  // namespace tessera::detail
