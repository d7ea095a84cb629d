// What the builders of both dimensions share (src/delaunay2/, src/delaunay3/): OpenMP teams
// whose exceptions come back to the caller, cuts of space into slabs with equal shares of
// the points, the workers' starting cells, and a difference of small id lists.
#pragma once

#include <omp.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <iterator>
#include <mutex>
#include <thread>
#include <utility>
#include <exception>
#include <vector>

namespace tessera::detail {

// Runs body(w) for w = 0 .. threads - 1, each on its own thread (OpenMP: one team and a
// barrier at its end, which is all the builds need; libgomp comes with GCC). An exception
// of any of them is rethrown after all have finished.
template <class Body>
void run_workers(unsigned threads, Body body) {
  std::exception_ptr failure;  // (an exception must not leave an OpenMP region)
#if defined(__SANITIZE_THREAD__)
  // ThreadSanitizer cannot see libgomp's barriers (libgomp is not instrumented), so that
  // its builds would report every pass as racing with the next: threads it follows instead.
  std::mutex failed;
  std::vector<std::thread> team;
  for (unsigned w = 0; w < threads; ++w)
    team.emplace_back([&, w] {
      try {
        body(w);
      } catch (...) {
        const std::lock_guard lock(failed);
        failure = std::current_exception();
      }
    });
  for (std::thread& t : team) t.join();
  if (failure) std::rethrow_exception(failure);
  return;
#endif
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

// Where each worker of a slab pass starts: a cell in its slab at one of its points, tried
// farthest from the cuts first (a walk from a cell among another worker's could fail on
// every insertion), or kNone if none of the eight tried is (it then gives its points back).
// point(k): the k-th of the pass's `count` points; worker w's slab is [lo(w), hi(w)) along
// `axis`; locate(p) is the sequential walk; accept(w, t) says whether cell t is in w's slab.
template <class Point, class Low, class High, class Locate, class Accept>
std::vector<std::uint32_t> slab_starts(unsigned threads, std::size_t count, int axis, Point point, Low lo, High hi,
                                       Locate locate, Accept accept) {
  std::vector<std::uint32_t> start(threads, 0xFFFFFFFFu);
  for (unsigned w = 0; w < threads; ++w) {
    std::vector<std::pair<double, std::size_t>> tries;  // (distance to the slab's ends, k)
    for (std::size_t k = 0; k < count; k += std::max<std::size_t>(1, count / (64 * threads))) {
      const double x = point(k)[axis];
      if (x >= lo(w) && x < hi(w)) tries.emplace_back(std::min(x - lo(w), hi(w) - x), k);
    }
    std::sort(tries.rbegin(), tries.rend());
    for (std::size_t k = 0; k < std::min<std::size_t>(tries.size(), 8) && start[w] == 0xFFFFFFFFu; ++k) {
      const std::uint32_t t = locate(point(tries[k].second));
      if (accept(w, t)) start[w] = t;
    }
  }
  return start;
}

// Appends to `out` the ids of `ids` that are not in `kept`, each once (both are sorted and
// made unique first): the vertices a cavity swallows, for instance. Sorted lists beat a
// map per vertex for the few dozen ids of a cavity.
inline void append_difference(std::vector<std::uint32_t>& ids, std::vector<std::uint32_t>& kept,
                              std::vector<std::uint32_t>& out) {
  for (std::vector<std::uint32_t>* list : {&ids, &kept}) {
    std::sort(list->begin(), list->end());
    list->erase(std::unique(list->begin(), list->end()), list->end());
  }
  std::set_difference(ids.begin(), ids.end(), kept.begin(), kept.end(), std::back_inserter(out));
}

}  // namespace tessera::detail
