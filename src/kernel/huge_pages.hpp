// Transparent huge pages for the large buffers of the library (Linux; elsewhere a
// no-op).
//
// Why: at 10^6 points the Voronoi cells and their scratch arrays touch about 250 MB of fresh
// memory, and with 4 KiB pages the first-touch page faults took a third of clip_cells'
// time (measured with perf; they are dearer still in virtual machines). Where the system
// runs THP in "madvise" mode (a common default) a 2 MiB page needs one fault for 512.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <thread>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace tessera::detail {

// Advises the kernel to back [data, data + bytes) with huge pages: a hint, failures ignored.
// Call before the memory is first written.
inline void advise_huge_pages(const void* data, std::size_t bytes) noexcept {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::size_t kPage = 4096, kWorthIt = std::size_t{4} << 20;
  if (bytes < kWorthIt) return;
  const auto first = (reinterpret_cast<std::uintptr_t>(data) + kPage - 1) & ~(kPage - 1);
  const auto last = (reinterpret_cast<std::uintptr_t>(data) + bytes) & ~(kPage - 1);
  if (last > first) madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
#else
  (void)data;
  (void)bytes;
#endif
}

// Faults in the pages of [data, data + bytes) on `threads` threads at once, 2 MiB at a time:
// first-touch page faults are expensive (on this project's virtual machines about 1.5 ms
// per MiB) and would otherwise all fall on the one thread that writes the memory first.
// Advice only, the contents are unchanged: without MADV_POPULATE_WRITE (Linux 5.14) the
// first writes fault the pages as usual.
inline void populate_pages(const void* data, std::size_t bytes, unsigned threads) noexcept {
#if defined(__linux__) && defined(MADV_POPULATE_WRITE)
  constexpr std::uintptr_t kPage = 4096, kChunk = std::uintptr_t{2} << 20;
  const auto from = (reinterpret_cast<std::uintptr_t>(data) + kPage - 1) & ~(kPage - 1);
  const auto to = (reinterpret_cast<std::uintptr_t>(data) + bytes) & ~(kPage - 1);
  if (to <= from) return;
  const std::uintptr_t base = from & ~(kChunk - 1);
  const std::uintptr_t chunks = (to - base + kChunk - 1) / kChunk;
  // std::thread, not OpenMP: the kernel (spatial sort) calls this too, and has no dependency.
  auto populate = [=](std::uintptr_t first) {
    for (std::uintptr_t k = first; k < chunks; k += threads) {
      const std::uintptr_t a = std::max(from, base + k * kChunk), b = std::min(to, base + (k + 1) * kChunk);
      if (a < b) madvise(reinterpret_cast<void*>(a), b - a, MADV_POPULATE_WRITE);
    }
  };
  std::vector<std::thread> team;
  try {
    for (unsigned w = 1; w < threads && w < chunks; ++w) team.emplace_back(populate, w);
  } catch (...) {  // no thread to be had: the advice is optional
  }
  // The chunks of threads that could not start are this thread's too.
  for (std::uintptr_t w = team.size() + 1; w < threads; ++w) populate(w);
  populate(0);
  for (std::thread& t : team) t.join();
#else
  (void)data;
  (void)bytes;
  (void)threads;
#endif
}

// For a std::vector right after reserve(): its whole capacity.
template <class Vector>
void advise_huge_pages(const Vector& v) noexcept {
  advise_huge_pages(v.data(), v.capacity() * sizeof(typename Vector::value_type));
}

}  // namespace tessera::detail
