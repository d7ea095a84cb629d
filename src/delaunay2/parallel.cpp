// The parallel rounds of the 2D build, on the scheme of the 3D one's slab passes
// (src/delaunay3/parallel.cpp). Each worker inserts the round's points of one slab of
// space, by x, in the round's Hilbert order, reading only triangles whose vertices are all
// in its slab and their neighbours, and writing only the former (builder.hpp): no other
// worker reads or writes those, so nothing is locked. An insertion whose walk or cavity
// meets another triangle gives up before its first write; those points, which lie near
// the cuts between the slabs, go to slabs by y, and what is left then is inserted one by
// one. The Delaunay triangulation of the (perturbed) points is unique, so the result is the
// sequential build's, triangle for triangle up to the numbering of the slots.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <memory>
#include <vector>

#include "insert.hpp"
#include "kernel/huge_pages.hpp"
#include "kernel/workers.hpp"
#include "tessera/error.hpp"

namespace tessera {

template <ConflictTest2 C>
Builder2<C>::Builder2(Builder2& main, unsigned worker)
    : dt(main.dt), coords_(main.coords_), conflict_(main.conflict_) {
  walk_random_ ^= (std::uint64_t{worker} + 1) * 0x9e3779b97f4a7c15ull;
}

template <ConflictTest2 C>
bool Builder2<C>::take_slots(std::size_t k) {
  while (own_free_.size() < k) {
    if (chunk_next_ == chunk_end_) {
      chunk_next_ = next_slot_->fetch_add(kChunk, std::memory_order_relaxed);
      chunk_end_ = std::min(chunk_next_ + kChunk, slot_limit_);
      if (chunk_next_ >= slot_limit_) {
        chunk_next_ = chunk_end_ = 0;
        return false;
      }
    }
    own_free_.push_back(static_cast<std::uint32_t>(chunk_next_++));
  }
  return true;
}

template <ConflictTest2 C>
std::uint32_t Builder2<C>::insert_parallel(std::uint32_t begin, std::uint32_t end, unsigned threads,
                                           std::uint32_t hint) {
  std::vector<std::uint32_t> ranks(end - begin);
  for (std::uint32_t r = begin; r < end; ++r) ranks[r - begin] = r;
  std::vector<std::uint32_t> back = insert_in_slabs(ranks, threads, 0, hint);
  if (back.size() >= kParallelRest) back = insert_in_slabs(back, threads, 1, hint);
  for (const std::uint32_t r : back) hint = insert(r, hint);
  return hint;
}

template <ConflictTest2 C>
std::vector<std::uint32_t> Builder2<C>::insert_in_slabs(std::span<const std::uint32_t> ranks, unsigned threads,
                                                        int axis, std::uint32_t& hint) {
  const std::size_t count = ranks.size();
  // The pass's reserve: an insertion makes two triangles more than it destroys (fewer if
  // it hides a vertex), and each worker may stop inside a run of the reserve. The arrays
  // grow before the workers start and shrink to what was used after.
  const std::size_t start = dt.tds_.slot_count();
  const std::size_t limit = start + 2 * count + 2 * threads * kChunk;
  if (limit >= (std::size_t{1} << 30)) throw Error("Delaunay2: more than 2^30 triangles");
  // (All threads fault in the new pages, where the capacity holds them already.)
  auto populate = [threads](const auto& v, std::size_t size) {
    if (size > v.size() && size <= v.capacity())
      detail::populate_pages(v.data() + v.size(), (size - v.size()) * sizeof(v[0]), threads);
  };
  populate(dt.tds_.tri, 3 * limit);
  populate(dt.tds_.adj, 3 * limit);
  dt.tds_.tri.resize(3 * limit, kFree);
  dt.tds_.adj.resize(3 * limit, kNone);
  if (dt.in_cavity_.size() < limit) dt.in_cavity_.resize(limit, 0);
  std::atomic<std::size_t> next{start};

  std::vector<std::unique_ptr<Builder2>> workers;
  const std::vector<double> cuts =
      detail::slab_cuts(count, threads, [&](std::size_t k) { return point(ranks[k])[axis]; });
  for (unsigned w = 0; w < threads; ++w) {
    workers.push_back(std::make_unique<Builder2>(*this, w));
    Builder2& b = *workers.back();
    b.slab_axis_ = axis;
    b.slab_lo_ = w == 0 ? -INFINITY : cuts[w - 1];
    b.slab_hi_ = w + 1 == threads ? INFINITY : cuts[w];
    b.next_slot_ = &next;
    b.slot_limit_ = limit;
  }
  for (std::size_t k = 0; k < dt.tds_.free_slots.size(); ++k)
    workers[k * threads / dt.tds_.free_slots.size()]->own_free_.push_back(dt.tds_.free_slots[k]);
  dt.tds_.free_slots.clear();

  std::vector<std::uint32_t> last = detail::slab_starts(
      threads, count, axis, [&](std::size_t k) { return point(ranks[k]); },
      [&](unsigned w) { return workers[w]->slab_lo_; }, [&](unsigned w) { return workers[w]->slab_hi_; },
      [&](const double* p) { return locate(p, hint); }, [&](unsigned w, std::uint32_t t) { return workers[w]->in_slab(t); });

  std::vector<std::vector<std::uint32_t>> given_back(threads);
  detail::run_workers(threads, [&](unsigned w) {
    Builder2& b = *workers[w];
    std::uint32_t h = last[w];
    for (std::size_t k = 0; k < count; ++k) {
      const std::uint32_t r = ranks[k];
      if (!b.in_slab(b.point(r))) continue;
      const std::uint32_t t = h == kNone ? kNone : b.template insert_impl<true>(r, h);
      if (t != kNone) {
        h = t;
        ++b.parallel_insertions_;
      } else {
        given_back[w].push_back(r);
      }
    }
    last[w] = h;
  });

  // One thread again: the workers' free slots, the rest of their runs and the reserve's
  // unused end, their counts and hidden points.
  const std::size_t used = std::min(next.load(), limit);
  for (const auto& b : workers) {
    for (std::size_t t = b->chunk_next_; t < b->chunk_end_; ++t) b->own_free_.push_back(static_cast<std::uint32_t>(t));
    for (const std::uint32_t t : b->own_free_) {
      dt.tds_.tri[3 * std::size_t{t}] = kFree;
      dt.tds_.free_slots.push_back(t);
    }
    finite_delta_ += b->finite_delta_;
    dt.parallel_insertions_ += b->parallel_insertions_;
    hidden_.insert(hidden_.end(), b->hidden_.begin(), b->hidden_.end());
  }
  dt.tds_.tri.resize(3 * used);
  dt.tds_.adj.resize(3 * used);
  // A live triangle to go on from: a worker's last (workers only rewrite slots, and free
  // ones only at the join above), else the first one.
  hint = kNone;
  for (const std::uint32_t h : last)
    if (h != kNone && !dt.tds_.is_free(h)) hint = h;
  for (std::uint32_t t = 0; hint == kNone; ++t)
    if (!dt.tds_.is_free(t)) hint = t;
  std::vector<std::uint32_t> back;
  for (const auto& g : given_back) back.insert(back.end(), g.begin(), g.end());
  std::sort(back.begin(), back.end());
  return back;
}

#define TESSERA_PARALLEL2(C)                                                                           \
  template Builder2<C>::Builder2(Builder2&, unsigned);                                                 \
  template bool Builder2<C>::take_slots(std::size_t);                                                  \
  template std::uint32_t Builder2<C>::insert_parallel(std::uint32_t, std::uint32_t, unsigned, std::uint32_t); \
  template std::vector<std::uint32_t> Builder2<C>::insert_in_slabs(std::span<const std::uint32_t>, unsigned, int, \
                                                                   std::uint32_t&);
TESSERA_PARALLEL2(InCircle2)
TESSERA_PARALLEL2(PowerTest2)
#undef TESSERA_PARALLEL2

}  // namespace tessera
