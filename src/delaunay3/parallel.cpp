// The parallel rounds of the 3D build (OpenMP: one team of workers per round and a barrier
// at its end, which is all this needs; libgomp comes with GCC, so no extra dependency).
//
// Each worker inserts the round's points of one slab (by x), in the round's Hilbert order,
// with the concurrent insertion of builder.hpp: it owns every cell it reads, so two workers
// never touch the same cell, and an insertion that meets a cell held by another gives back
// what it took.
// Those points are inserted after the round, one by one. The Delaunay triangulation of the
// (perturbed) points is unique, so the result is the sequential build's, cell for cell up to
// the numbering of the slots.
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "builder.hpp"

namespace tessera {

std::uint32_t Delaunay3Builder::insert_parallel(std::uint32_t begin, std::uint32_t end, unsigned threads,
                                                std::uint32_t hint) {
  const std::size_t count = end - begin;
  // Room for the round (the triangulation ends with about 6.7 cells per point; a round
  // doubles the points): cells are never allocated by resizing while the workers run. When
  // it runs out, the points left are inserted after the round like the others given back.
  const std::size_t limit = std::min<std::size_t>(std::size_t{1} << 30, used_cells_ + 7 * count + 65536);
  if (4 * limit > dt.tet_.size()) {
    dt.tet_.resize(4 * limit, kFree);
    dt.adj_.resize(4 * limit, kNone);
    dt.cell_marks_.resize((limit + 31) / 32, 0);
  }
  const std::unique_ptr<std::atomic<std::uint8_t>[]> owners(new std::atomic<std::uint8_t>[limit]);
  for (std::size_t t = 0; t < limit; ++t) owners[t].store(0, std::memory_order_relaxed);
  std::atomic<std::size_t> next{used_cells_};

  std::vector<std::unique_ptr<Delaunay3Builder>> workers;
  for (unsigned w = 0; w < threads; ++w) {
    workers.push_back(std::make_unique<Delaunay3Builder>(*this, static_cast<std::uint8_t>(w + 1)));
    Delaunay3Builder& b = *workers.back();
    b.owner_ = owners.get();
    b.next_cell_ = &next;
    b.cell_limit_ = limit;
    b.stable_cells_ = used_cells_;
  }
  // The free cells, shared out in runs (each stays owned by its worker until used).
  for (std::size_t k = 0; k < dt.free_slots_.size(); ++k) {
    Delaunay3Builder& b = *workers[k * threads / dt.free_slots_.size()];
    owners[dt.free_slots_[k]].store(b.tag_, std::memory_order_relaxed);
    b.own_free_.push_back(dt.free_slots_[k]);
  }
  dt.free_slots_.clear();

  // Slabs by x with equal shares of the round's points; each worker takes the points of
  // its slab in the round's (Hilbert) order.
  std::vector<double> cuts;
  {
    std::vector<double> x(count);
    for (std::size_t k = 0; k < count; ++k) x[k] = point(begin + static_cast<std::uint32_t>(k))[0];
    for (unsigned w = 1; w < threads; ++w) {
      auto at = x.begin() + static_cast<std::ptrdiff_t>(count * w / threads);
      std::nth_element(x.begin(), at, x.end());
      cuts.push_back(*at);
    }
  }
  for (unsigned w = 0; w < threads; ++w) {
    workers[w]->slab_lo_ = w == 0 ? -INFINITY : cuts[w - 1];
    workers[w]->slab_hi_ = w + 1 == threads ? INFINITY : cuts[w];
  }
  std::vector<std::vector<std::uint32_t>> given_back(threads);
  std::vector<std::uint32_t> last(threads, hint);
#pragma omp parallel num_threads(static_cast<int>(threads))
  {
    const auto w = static_cast<unsigned>(omp_get_thread_num());
    if (w < threads) {
      Delaunay3Builder& b = *workers[w];
      std::uint32_t h = hint;
      for (std::uint32_t r = begin; r < end; ++r) {
        const double x = b.point(r)[0];
        if (!(x >= b.slab_lo_ && x < b.slab_hi_)) continue;
        const std::uint32_t t = b.insert_concurrent(r, h);
        if (t == kNone) given_back[w].push_back(r);
        else h = t;
      }
      last[w] = h;
    }
  }

  // One thread again: the workers' results join the builder's.
  used_cells_ = std::min(next.load(), limit);
  for (const auto& b : workers) {
    dt.free_slots_.insert(dt.free_slots_.end(), b->own_free_.begin(), b->own_free_.end());
    for (std::size_t t = b->chunk_next_; t < b->chunk_end_; ++t) {  // the rest of its run
      dt.tet_[4 * t] = kFree;
      dt.free_slots_.push_back(static_cast<std::uint32_t>(t));
    }
    finite_delta_ += b->finite_delta_;
    merged_ += b->merged_;
    merged_onto_.insert(merged_onto_.end(), b->merged_onto_.begin(), b->merged_onto_.end());
  }
  // A live cell to go on from: a worker's last, unless another worker freed it since.
  hint = kNone;
  for (const std::uint32_t h : last)
    if (dt.tet_[4 * std::size_t{h}] != kFree) hint = h;
  for (std::size_t t = 0; hint == kNone; ++t)
    if (dt.tet_[4 * t] != kFree) hint = static_cast<std::uint32_t>(t);
  for (const auto& points : given_back)
    for (const std::uint32_t r : points) hint = insert(r, hint);
  return hint;
}

}  // namespace tessera
