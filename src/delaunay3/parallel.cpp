// The parallel rounds of the 3D build (OpenMP: one team of workers per pass and a barrier
// at its end, which is all this needs; libgomp comes with GCC, so no extra dependency).
//
// Each worker inserts the round's points of one slab (by x), in the round's Hilbert order,
// taking every cell it reads through its owner byte (builder.hpp, Sharing::kOwnerBytes): two
// workers never touch the same cell, and an insertion that meets a cell held by another
// gives back what it took. What is left after the round's passes (the last twelfth of the
// last round, for peak memory; below) goes to slab workers that need no owner bytes
// (Sharing::kSlab), in slabs by x; the points given back, which lie near the cuts between
// the slabs by x, to slabs by y, what is left then to slabs by z, and the few left after
// that to one slab worker over all of space. The Delaunay triangulation of the (perturbed)
// points is unique, so the result is the sequential build's, cell for cell up to the
// numbering of the slots.
#if defined(__linux__)
#include <sys/mman.h>
#endif

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <exception>
#include <memory>
#include <new>
#include <span>
#include <vector>

#include "builder.hpp"
#include "kernel/huge_pages.hpp"
#include "kernel/workers.hpp"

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

template <class Workers>
void set_slabs(const Workers& workers, const std::vector<double>& cuts, int axis) {
  for (std::size_t w = 0; w < workers.size(); ++w) {
    workers[w]->slab_axis_ = axis;
    workers[w]->slab_lo_ = w == 0 ? -INFINITY : cuts[w - 1];
    workers[w]->slab_hi_ = w + 1 == workers.size() ? INFINITY : cuts[w];
  }
}

}  // namespace

// Cells up to `limit` in the arrays (free), so that the workers take them without resizing;
// all threads fault in the new pages.
template <ConflictTest3 C>
void Builder3<C>::grow_to(std::size_t limit, unsigned threads) {
  if (4 * limit <= dt.tds_.tet.size()) return;
  populate_in_parallel(dt.tds_.tet, 4 * limit, threads);
  populate_in_parallel(dt.tds_.adj, 4 * limit, threads);
  dt.tds_.tet.resize(4 * limit, kFree);
  dt.tds_.adj.resize(4 * limit, kNone);
}

// Workers beside this builder, which share its free cells out in runs (each stays its
// worker's until used; with owner bytes, owned by it) and take the reserve from `next` on.
template <ConflictTest3 C>
typename Builder3<C>::Workers Builder3<C>::make_workers(unsigned threads, std::uint8_t* owners,
                                                       std::atomic<std::size_t>& next) {
  Workers workers;
  for (unsigned w = 0; w < threads; ++w) {
    workers.push_back(std::make_unique<Builder3>(*this, static_cast<std::uint8_t>(w + 1)));
    Builder3& b = *workers.back();
    b.owner_ = owners;
    b.next_cell_ = &next;
    b.stable_cells_ = used_cells_;
  }
  for (std::size_t k = 0; k < dt.tds_.free_slots.size(); ++k) {
    Builder3& b = *workers[k * threads / dt.tds_.free_slots.size()];
    if (owners) b.owner(dt.tds_.free_slots[k]).store(b.tag_, std::memory_order_relaxed);
    b.own_free_.push_back(dt.tds_.free_slots[k]);
  }
  dt.tds_.free_slots.clear();
  return workers;
}

// One thread again: the workers' results join this builder's (their free cells, the rest of
// their runs of the reserve, counts and duplicates). `next` is where the reserve was taken to.
template <ConflictTest3 C>
void Builder3<C>::join_workers(const Workers& workers, std::size_t next, std::size_t limit) {
  used_cells_ = std::min(next, limit);
  for (const auto& b : workers) {
    dt.tds_.free_slots.insert(dt.tds_.free_slots.end(), b->own_free_.begin(), b->own_free_.end());
    for (std::size_t t = b->chunk_next_; t < b->chunk_end_; ++t) {
      dt.tds_.tet[4 * t] = kFree;
      dt.tds_.free_slots.push_back(static_cast<std::uint32_t>(t));
    }
    finite_delta_ += b->finite_delta_;
    merged_ += b->merged_;
    merged_onto_.insert(merged_onto_.end(), b->merged_onto_.begin(), b->merged_onto_.end());
    hidden_.insert(hidden_.end(), b->hidden_.begin(), b->hidden_.end());
  }
}

// A live cell to go on from: a worker's last, unless another worker freed it since.
template <ConflictTest3 C>
std::uint32_t Builder3<C>::live_cell(std::span<const std::uint32_t> last) const {
  for (const std::uint32_t h : last)
    if (h != kNone && dt.tds_.tet[4 * std::size_t{h}] != kFree) return h;
  for (std::size_t t = 0;; ++t)
    if (dt.tds_.tet[4 * t] != kFree) return static_cast<std::uint32_t>(t);
}

template <ConflictTest3 C>
std::uint32_t Builder3<C>::insert_parallel(std::uint32_t begin, std::uint32_t end, unsigned threads,
                                           std::uint32_t hint) {
  const std::size_t count = end - begin;
  // One owner byte per cell, zeroed by the system: pages of cells the round never reaches
  // stay off the resident set. Mapped directly rather than through malloc, whose threshold
  // for mapping would otherwise rise to this size when it is freed, keeping later large
  // temporaries on the heap (and resident after their release).
  const std::size_t most = std::min<std::size_t>(kMaxCells, used_cells_ + 8 * count + 65536);
  ZeroedBytes owners(most);
  // The last round keeps its last twelfth from the owner-byte workers: the owner bytes are
  // gone when those points are inserted, and their cells outweigh them, so the round's peak
  // stays below the finished triangulation's.
  std::vector<std::uint32_t> tail;
  std::vector<std::uint32_t> back = insert_in_slabs<Sharing::kOwnerBytes>(
      {begin, end, {}}, threads, hint, {.keep = end == points_ ? count / 12 : 0, .owners = owners.data(), .most = most},
      &tail);
  owners.release();
  // The tail goes to slab workers by x; the points given back, which lie near the cuts
  // between the slabs by x, with those of the tail given back, to slabs by y, what is left
  // then to slabs by z, and the few left after that to one slab worker over all of space,
  // which gives nothing back.
  if (tail.size() >= kParallelRest) tail = insert_in_slabs<Sharing::kSlab>({0, 0, tail}, threads, hint, {.axis = 0});
  std::vector<std::uint32_t> rest(back.size() + tail.size());
  std::merge(back.begin(), back.end(), tail.begin(), tail.end(), rest.begin());
  for (int axis = 1; axis < 3 && rest.size() >= kParallelRest; ++axis)
    rest = insert_in_slabs<Sharing::kSlab>({0, 0, rest}, threads, hint, {.axis = axis});
  if (!rest.empty()) rest = insert_in_slabs<Sharing::kSlab>({0, 0, rest}, 1, hint, {});
  if (!rest.empty()) {  // (only if its reserve ran short eight times)
    dt.cell_marks_.resize((dt.tds_.tet.size() / 4 + 31) / 32, 0);
    for (const std::uint32_t r : rest) hint = insert(r, hint);
  }
  return hint;
}

template <ConflictTest3 C>
template <typename Builder3<C>::Sharing S>
std::vector<std::uint32_t> Builder3<C>::insert_in_slabs(const Ranks& ranks, unsigned threads, std::uint32_t& hint,
                                                        const SlabPasses& how, std::vector<std::uint32_t>* left) {
  const std::size_t count = ranks.size();
  const int axis = how.axis;
  std::atomic<std::size_t> next{used_cells_};
  Workers workers = make_workers(threads, how.owners, next);
  const std::vector<double> cuts = detail::slab_cuts(count, threads, [&](std::size_t k) { return point(ranks[k])[axis]; });
  set_slabs(workers, cuts, axis);
  // (kOwnerBytes: any start, the owner bytes decide; kSlab: a worker without one in its slab
  // gives back all its points.)
  std::vector<std::uint32_t> last = detail::slab_starts(
      threads, count, axis, [&](std::size_t k) { return point(ranks[k]); },
      [&](unsigned w) { return workers[w]->slab_lo_; }, [&](unsigned w) { return workers[w]->slab_hi_; },
      [&](const double* p) { return locate(p, hint); },
      [&](unsigned w, std::uint32_t t) { return S == Sharing::kOwnerBytes || workers[w]->in_slab(cell(t)); });

  // Cells are never allocated by resizing while the workers run: each pass has a reserve
  // [used, limit) that they share. Peak memory is what limits it (its pages are resident
  // once the arrays grow): the first pass has a little fewer cells than the points need (a
  // triangulation ends with about 6.7 per point, and a round doubles the points), the next
  // ones the rate of the pass before, with 2% (and, unless points are kept, two runs per
  // worker) of slack, for the points left.
  std::vector<std::size_t> resume(threads, 0);  // each worker's next position in `ranks`
  std::vector<std::vector<std::uint32_t>> given_back(threads);
  std::size_t to_do = count, limit = used_cells_;
  double cells_per_point = 6.0;
  // (Several workers: a pass for few points is not worth it. One takes them all.)
  const std::size_t least = threads == 1 ? 1 : kParallelRest;
  for (int pass = 0; pass < 8 && to_do > how.keep && (pass == 0 || to_do - how.keep >= least); ++pass) {
    const std::size_t start = limit;
    const double slack = pass == 0 ? 1.0 : 1.02;
    limit = std::min(how.most, limit +
                                   static_cast<std::size_t>(cells_per_point * slack *
                                                            static_cast<double>(to_do - how.keep)) +
                                   (pass == 0 || how.keep > 0 ? 0 : 2 * kChunk * threads));
    grow_to(limit, threads);
    for (const auto& b : workers) {
      b->cell_limit_ = limit;
      b->out_of_cells_ = false;
    }
    std::vector<std::size_t> inserted(threads, 0);
    detail::run_workers(threads, [&](unsigned w) {
      Builder3& b = *workers[w];
      std::uint32_t h = last[w];
      std::size_t k = resume[w], done = 0;  // (a local count: the entries of `inserted` share a cache line)
      for (; k < count; ++k) {
        const std::uint32_t r = ranks[k];
        if (!b.in_slab(b.point(r))) continue;
        const std::uint32_t t = h == kNone ? kNone : b.template insert_impl<S>(r, h);
        if (t != kNone) {
          h = t;
          ++done;
        } else if (b.out_of_cells_) {
          break;  // r again in the next pass
        } else {
          given_back[w].push_back(r);
        }
      }
      resume[w] = k;
      last[w] = h;
      inserted[w] = done;
    });
    // Cells of this pass's reserve beyond the workers' runs were never handed out.
    next.store(std::min(next.load(), limit));
    std::size_t done = 0;
    for (const std::size_t i : inserted) done += i;
    dt.parallel_insertions_ += done;
    if (done > 0) cells_per_point = static_cast<double>(limit - start) / static_cast<double>(done);
    to_do = 0;
    for (unsigned w = 0; w < threads; ++w)
      for (std::size_t k = resume[w]; k < count; ++k) to_do += workers[w]->in_slab(point(ranks[k]));
  }
  join_workers(workers, next.load(), limit);
  hint = live_cell(last);
  std::vector<std::uint32_t> back, rest;
  for (unsigned w = 0; w < threads; ++w) {
    back.insert(back.end(), given_back[w].begin(), given_back[w].end());
    for (std::size_t k = resume[w]; k < count; ++k)
      if (workers[w]->in_slab(point(ranks[k]))) rest.push_back(ranks[k]);
  }
  if (left) {
    std::sort(rest.begin(), rest.end());
    *left = std::move(rest);
  } else {
    back.insert(back.end(), rest.begin(), rest.end());
  }
  std::sort(back.begin(), back.end());
  return back;
}

#define TESSERA_PARALLEL(C)                                                                                 \
  template void Builder3<C>::grow_to(std::size_t, unsigned);                                                \
  template Builder3<C>::Workers Builder3<C>::make_workers(unsigned, std::uint8_t*, std::atomic<std::size_t>&); \
  template void Builder3<C>::join_workers(const Workers&, std::size_t, std::size_t);                        \
  template std::uint32_t Builder3<C>::live_cell(std::span<const std::uint32_t>) const;                      \
  template std::uint32_t Builder3<C>::insert_parallel(std::uint32_t, std::uint32_t, unsigned, std::uint32_t);
TESSERA_PARALLEL(InSphere3)
TESSERA_PARALLEL(PowerTest3)
#undef TESSERA_PARALLEL

}  // namespace tessera
