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
#if defined(__linux__)
#include <sys/mman.h>
#endif

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <new>
#include <vector>

#include "builder.hpp"
#include "kernel/huge_pages.hpp"

namespace tessera {
namespace {

// Zero-filled bytes whose pages become resident only when written.
class ZeroedBytes {
public:
  explicit ZeroedBytes(std::size_t n) : size_(n) {
#if defined(__linux__)
    void* p = mmap(nullptr, n, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (p == MAP_FAILED) throw std::bad_alloc();
    data_ = static_cast<std::uint8_t*>(p);
#else
    data_ = static_cast<std::uint8_t*>(std::calloc(n, 1));
    if (!data_) throw std::bad_alloc();
#endif
  }
  ~ZeroedBytes() { release(); }
  ZeroedBytes(const ZeroedBytes&) = delete;
  ZeroedBytes& operator=(const ZeroedBytes&) = delete;
  std::uint8_t* data() const noexcept { return data_; }
  void release() noexcept {
    if (!data_) return;
#if defined(__linux__)
    munmap(data_, size_);
#else
    std::free(data_);
#endif
    data_ = nullptr;
  }

private:
  std::uint8_t* data_ = nullptr;
  std::size_t size_ = 0;
};

// The part of v's capacity that a resize to new_size first touches (see populate_pages).
template <class T>
void populate_in_parallel(const std::vector<T>& v, std::size_t new_size, unsigned threads) {
  if (new_size <= v.size() || new_size > v.capacity()) return;
  detail::populate_pages(v.data() + v.size(), (new_size - v.size()) * sizeof(T), threads);
}

}  // namespace

std::uint32_t Delaunay3Builder::insert_parallel(std::uint32_t begin, std::uint32_t end, unsigned threads,
                                                std::uint32_t hint) {
  const std::size_t count = end - begin;
  // Cells are never allocated by resizing while the workers run: each pass of the round
  // has a reserve of cells [used, limit) that the workers share. Peak memory is what limits
  // the reserve (every cell of it is written when the arrays grow): a first pass sized for
  // a little fewer cells than the points need (the triangulation ends with about 6.7 cells
  // per point, and a round doubles the points), then passes for the points left, sized by
  // the cells per point the previous pass took, until few are left; those are inserted
  // after the round like the others given back.
  const std::size_t most = std::min<std::size_t>(std::size_t{1} << 30, used_cells_ + 8 * count + 65536);
  // One owner byte per cell, zeroed by the system: pages of cells the round never reaches
  // stay off the resident set. Mapped directly rather than through malloc, whose threshold
  // for mapping would otherwise rise to this size when it is freed, keeping later large
  // temporaries on the heap (and resident after their release).
  ZeroedBytes owners(most);
  std::atomic<std::size_t> next{used_cells_};

  std::vector<std::unique_ptr<Delaunay3Builder>> workers;
  for (unsigned w = 0; w < threads; ++w) {
    workers.push_back(std::make_unique<Delaunay3Builder>(*this, static_cast<std::uint8_t>(w + 1)));
    Delaunay3Builder& b = *workers.back();
    b.owner_ = owners.data();
    b.next_cell_ = &next;
    b.stable_cells_ = used_cells_;
  }
  // The free cells, shared out in runs (each stays owned by its worker until used).
  for (std::size_t k = 0; k < dt.free_slots_.size(); ++k) {
    Delaunay3Builder& b = *workers[k * threads / dt.free_slots_.size()];
    b.owner(dt.free_slots_[k]).store(b.tag_, std::memory_order_relaxed);
    b.own_free_.push_back(dt.free_slots_[k]);
  }
  dt.free_slots_.clear();

  // Slabs by x with equal shares of the round's points (estimated on a sample: the slabs
  // only balance the work, the result does not depend on them); each worker takes the
  // points of its slab in the round's (Hilbert) order.
  std::vector<double> cuts;
  {
    const std::size_t stride = std::max<std::size_t>(1, count / 4096);
    std::vector<double> x;
    for (std::size_t k = 0; k < count; k += stride) x.push_back(point(begin + static_cast<std::uint32_t>(k))[0]);
    for (unsigned w = 1; w < threads; ++w) {
      auto at = x.begin() + static_cast<std::ptrdiff_t>(x.size() * w / threads);
      std::nth_element(x.begin(), at, x.end());
      cuts.push_back(*at);
    }
  }
  for (unsigned w = 0; w < threads; ++w) {
    workers[w]->slab_lo_ = w == 0 ? -INFINITY : cuts[w - 1];
    workers[w]->slab_hi_ = w + 1 == threads ? INFINITY : cuts[w];
  }
  std::vector<std::vector<std::uint32_t>> given_back(threads);
  // Each worker starts from a cell at its first point (a walk from a cell among another
  // worker's could fail on every insertion).
  std::vector<std::uint32_t> last(threads, hint);
  for (unsigned w = 0; w < threads; ++w)
    for (std::uint32_t r = begin; r < end; ++r) {
      const double x = point(r)[0];
      if (x >= workers[w]->slab_lo_ && x < workers[w]->slab_hi_) {
        last[w] = locate(point(r), hint);
        break;
      }
    }
  std::vector<std::uint32_t> resume(threads, begin);  // each worker's next rank
  std::size_t left = count;
  double cells_per_point = 6.0;
  std::size_t limit = used_cells_;
  // The last round leaves its last twelfth to the insertions one by one: the owner bytes
  // are gone by then, and the cells of those points outweigh them, so the round's peak
  // stays below the finished triangulation's.
  const std::size_t tail = end == points_ ? count / 12 : 0;
  for (int pass = 0; pass < 8 && left > tail; ++pass) {
    // After the first pass: the rate of the last one, and 2% and two runs per worker of
    // slack; a pass for very few points is not worth it.
    const double slack = pass == 0 ? 1.0 : 1.02;
    if (pass > 0 && left - tail < 256) break;
    const std::size_t start = limit;
    limit = std::min(most, limit + static_cast<std::size_t>(cells_per_point * slack * static_cast<double>(left - tail)) +
                               (pass == 0 || tail > 0 ? 0 : 2 * kChunk * threads));
    if (4 * limit > dt.tet_.size()) {
      populate_in_parallel(dt.tet_, 4 * limit, threads);
      populate_in_parallel(dt.adj_, 4 * limit, threads);
      dt.tet_.resize(4 * limit, kFree);
      dt.adj_.resize(4 * limit, kNone);
    }
    for (const auto& b : workers) {
      b->cell_limit_ = limit;
      b->out_of_cells_ = false;
    }
    std::vector<std::size_t> inserted(threads, 0);
#pragma omp parallel num_threads(static_cast<int>(threads))
    {
      const auto w = static_cast<unsigned>(omp_get_thread_num());
      if (w < threads) {
        Delaunay3Builder& b = *workers[w];
        std::uint32_t h = last[w];
        std::uint32_t r = resume[w];
        for (; r < end; ++r) {
          const double x = b.point(r)[0];
          if (!(x >= b.slab_lo_ && x < b.slab_hi_)) continue;
          const std::uint32_t t = b.insert_concurrent(r, h);
          if (t != kNone) {
            h = t;
            ++inserted[w];
          } else if (b.out_of_cells_) {
            break;  // r again in the next pass
          } else {
            given_back[w].push_back(r);
          }
        }
        resume[w] = r;
        last[w] = h;
      }
    }
    // Cells of this pass's reserve beyond the workers' runs were never handed out.
    next.store(std::min(next.load(), limit));
    std::size_t done = 0;
    for (const std::size_t i : inserted) done += i;
    if (done > 0) cells_per_point = static_cast<double>(limit - start) / static_cast<double>(done);
    left = 0;
    for (unsigned w = 0; w < threads; ++w)
      for (std::uint32_t r = resume[w]; r < end; ++r) {
        const double x = point(r)[0];
        left += x >= workers[w]->slab_lo_ && x < workers[w]->slab_hi_;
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
  // The workers and the owner bytes go before the insertions one by one (peak memory);
  // their cavity marks are for every cell made in the round.
  std::vector<double> slab_lo(threads), slab_hi(threads);
  for (unsigned w = 0; w < threads; ++w) {
    slab_lo[w] = workers[w]->slab_lo_;
    slab_hi[w] = workers[w]->slab_hi_;
  }
  workers.clear();
  owners.release();
  dt.cell_marks_.resize((dt.tet_.size() / 4 + 31) / 32, 0);
  for (const auto& points : given_back)
    for (const std::uint32_t r : points) hint = insert(r, hint);
  for (unsigned w = 0; w < threads; ++w)
    for (std::uint32_t r = resume[w]; r < end; ++r) {
      const double x = point(r)[0];
      if (x >= slab_lo[w] && x < slab_hi[w]) hint = insert(r, hint);
    }
  return hint;
}

}  // namespace tessera
