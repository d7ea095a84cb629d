// Hilbert and BRIO insertion orders (include/tessera/spatial_sort.hpp).
//
// Each point is quantised to an integer cell over the points' bounding cube, the cell's
// Hilbert index and the point's index are packed into one 64-bit word, and the words are
// radix sorted; points that share a cell are sorted again over their own bounding cube. The
// Hilbert index follows Hamilton's formulation
// ("Compact Hilbert Indices", Dalhousie TR CS-2006-07): the curve inside a sub-cube is the
// parent curve under a transform (entry corner e, direction d), so one level is a step of a
// finite automaton over (e, d). The automaton is unrolled at compile time into tables that
// consume several levels per lookup, which makes a key a handful of dependent loads.

#include "tessera/spatial_sort.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <bit>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <limits>
#include <memory>
#include <mutex>
#include <new>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>

#include "kernel/huge_pages.hpp"

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace tessera {
namespace {

// ---------------------------------------------------------------------------------------
// Hilbert automaton

constexpr unsigned rotate_right(unsigned x, unsigned r, unsigned n) {
  const unsigned mask = (1u << n) - 1;
  return r == 0 ? x : ((x >> r) | (x << (n - r))) & mask;
}

constexpr unsigned rotate_left(unsigned x, unsigned r, unsigned n) {
  return rotate_right(x, (n - r) % n, n);
}

constexpr unsigned gray(unsigned i) { return i ^ (i >> 1); }

constexpr unsigned gray_inverse(unsigned g) {
  unsigned i = g;
  for (unsigned shift = 1; shift < 32; shift <<= 1) i ^= i >> shift;
  return i;
}

constexpr unsigned trailing_ones(unsigned i) {
  unsigned count = 0;
  while (i & 1u) {
    ++count;
    i >>= 1;
  }
  return count;
}

// Hamilton's e(w): the corner where the curve enters sub-cube w.
constexpr unsigned entry_corner(unsigned w) { return w == 0 ? 0 : gray(2 * ((w - 1) / 2)); }

// Hamilton's d(w): the axis joining the entry and exit corners of sub-cube w.
constexpr unsigned direction(unsigned w, unsigned n) {
  if (w == 0) return 0;
  return (w % 2 == 0 ? trailing_ones(w - 1) : trailing_ones(w)) % n;
}

// States are numbered e * n + d. The digit is the position of the sub-cube along the curve.
struct Transition {
  unsigned digit;
  unsigned next;
};

constexpr Transition hilbert_step(unsigned n, unsigned state, unsigned cell_bits) {
  const unsigned e = state / n;
  const unsigned d = state % n;
  const unsigned r = (d + 1) % n;
  const unsigned w = gray_inverse(rotate_right(cell_bits ^ e, r, n));
  const unsigned next_e = e ^ rotate_left(entry_corner(w), r, n);
  const unsigned next_d = (d + direction(w, n) + 1) % n;
  return {w, next_e * n + next_d};
}

// Table[state][chunk] for `levels` levels of an n-dimensional Morton code: the low
// levels * n bits hold the digits, the bits above the state reached.
template <unsigned n, unsigned levels>
struct HilbertTable {
  static constexpr unsigned kStates = n << n;
  static constexpr unsigned kChunkBits = n * levels;
  static constexpr unsigned kChunks = 1u << kChunkBits;
  std::array<std::array<std::uint16_t, kChunks>, kStates> entry{};
};

template <unsigned n, unsigned levels>
constexpr HilbertTable<n, levels> make_hilbert_table() {
  using Table = HilbertTable<n, levels>;
  static_assert(Table::kChunkBits + 5 <= 16, "entries must fit 16 bits");
  Table table;
  for (unsigned state = 0; state < Table::kStates; ++state) {
    for (unsigned chunk = 0; chunk < Table::kChunks; ++chunk) {
      unsigned s = state;
      unsigned digits = 0;
      for (unsigned level = levels; level-- > 0;) {
        const Transition t = hilbert_step(n, s, (chunk >> (level * n)) & ((1u << n) - 1));
        digits = (digits << n) | t.digit;
        s = t.next;
      }
      table.entry[state][chunk] = static_cast<std::uint16_t>(digits | (s << Table::kChunkBits));
    }
  }
  return table;
}

// 2D: 4 levels (8 bits) per lookup; 3D: 2 levels (6 bits) per lookup, a 3 KiB table that
// stays in L1 while sorting.
constexpr auto kTable2 = make_hilbert_table<2, 4>();
constexpr auto kTable3 = make_hilbert_table<3, 2>();

// Morton interleaving puts the bits of one level side by side: axis k at bit k of each group.
constexpr std::uint64_t spread_2(std::uint32_t v) {
  std::uint64_t x = v;
  x = (x | (x << 16)) & 0x0000FFFF0000FFFFull;
  x = (x | (x << 8)) & 0x00FF00FF00FF00FFull;
  x = (x | (x << 4)) & 0x0F0F0F0F0F0F0F0Full;
  x = (x | (x << 2)) & 0x3333333333333333ull;
  x = (x | (x << 1)) & 0x5555555555555555ull;
  return x;
}

constexpr std::uint64_t spread_3(std::uint32_t v) {
  std::uint64_t x = v & 0x1FFFFFu;
  x = (x | (x << 32)) & 0x001F00000000FFFFull;
  x = (x | (x << 16)) & 0x001F0000FF0000FFull;
  x = (x | (x << 8)) & 0x100F00F00F00F00Full;
  x = (x | (x << 4)) & 0x10C30C30C30C30C3ull;
  x = (x | (x << 2)) & 0x1249249249249249ull;
  return x;
}

struct Key {
  std::uint64_t hilbert;
  unsigned end_state;  // the transform of the curve inside the point's cell
};

template <int D>
struct Dim;

template <>
struct Dim<2> {
  static constexpr int kLevelsPerLookup = 4;
  static constexpr int kMaxBits = 28;
  static Key key(const std::array<std::uint32_t, 2>& q, int lookups, unsigned state) {
    const std::uint64_t morton = spread_2(q[0]) | (spread_2(q[1]) << 1);
    std::uint64_t hilbert = 0;
    for (int chunk = lookups - 1; chunk >= 0; --chunk) {
      const unsigned e = kTable2.entry[state][(morton >> (8 * chunk)) & 0xFFu];
      hilbert = (hilbert << 8) | (e & 0xFFu);
      state = e >> 8;
    }
    return {hilbert, state};
  }
};

template <>
struct Dim<3> {
  static constexpr int kLevelsPerLookup = 2;
  static constexpr int kMaxBits = 20;
  static Key key(const std::array<std::uint32_t, 3>& q, int lookups, unsigned state) {
    const std::uint64_t morton = spread_3(q[0]) | (spread_3(q[1]) << 1) | (spread_3(q[2]) << 2);
    std::uint64_t hilbert = 0;
    for (int chunk = lookups - 1; chunk >= 0; --chunk) {
      const unsigned e = kTable3.entry[state][(morton >> (6 * chunk)) & 0x3Fu];
      hilbert = (hilbert << 6) | (e & 0x3Fu);
      state = e >> 6;
    }
    return {hilbert, state};
  }
};

// A point's key and its index share one 64-bit word, key above: half the memory traffic of a
// (key, index) pair, and sorting the words breaks ties by index for free. The index takes
// the bits that n needs, the key the rest, in whole table lookups: for 10^6 points 20 bits
// per axis in 2D, 14 in 3D; never fewer than 16 and 10. Points that share a cell at this
// resolution are ordered by a finer curve of their own (see hilbert_sort).
using Entry = std::uint64_t;

struct Layout {
  int index_bits;
  int bits_per_axis;
  int lookups;
  Entry index_mask;

  std::uint32_t point_of(Entry e) const { return static_cast<std::uint32_t>(e & index_mask); }
  Entry key_of(Entry e) const { return e >> index_bits; }
};

template <int D>
Layout make_layout(std::size_t n) {
  const int index_bits =
      std::max(1, static_cast<int>(std::bit_width(std::max<std::size_t>(n, 2) - 1)));
  int bits = (64 - index_bits) / D;
  bits = std::min(Dim<D>::kMaxBits, bits - bits % Dim<D>::kLevelsPerLookup);
  return {index_bits, bits, bits / Dim<D>::kLevelsPerLookup, (Entry{1} << index_bits) - 1};
}

// The points a sort sees: entry index i is point i, or members[i] for one BRIO round, so that
// a round is sorted exactly as hilbert_order would sort its points alone.
template <int D>
struct PointSet {
  const double* coordinates;
  const std::uint32_t* members;  // null: the identity

  std::uint32_t id(std::uint32_t i) const { return members ? members[i] : i; }
  const double* operator[](std::uint32_t i) const { return coordinates + D * std::size_t{id(i)}; }
};

// ---------------------------------------------------------------------------------------
// Quantisation

// Maps the cube [lo, lo + h]^D onto the grid [0, 2^bits)^D. The scale 2^bits / h is split
// into two power-of-two factors so that neither overflows for extents down to the smallest
// subnormal. Per coordinate there is one subtraction and two multiplications, each correctly
// rounded and none fusable into an FMA (no product feeds an addition), so the cells are the
// same on every IEEE platform and whatever -ffp-contract says, and monotone in each
// coordinate.
template <int D>
class Quantiser {
 public:
  // False when the points coincide (or the input is not finite): there is nothing to order.
  bool init(const PointSet<D>& points, const Entry* entries, std::size_t count,
            const Layout& layout) {
    std::array<double, D> hi;
    const double* first = points[layout.point_of(entries[0])];
    for (int k = 0; k < D; ++k) lo_[k] = hi[k] = first[k];
    for (std::size_t i = 1; i < count; ++i) {
      const double* p = points[layout.point_of(entries[i])];
      for (int k = 0; k < D; ++k) {
        lo_[k] = std::min(lo_[k], p[k]);
        hi[k] = std::max(hi[k], p[k]);
      }
    }
    double extent = 0.0;
    for (int k = 0; k < D; ++k) extent = std::max(extent, hi[k] - lo_[k]);
    if (!std::isfinite(extent)) {
      // hi - lo overflows only when the points straddle zero near +-DBL_MAX; halved
      // coordinates stay finite. Halving is exact there except for subnormals, which are
      // then far below one cell.
      halved_ = true;
      extent = 0.0;
      for (int k = 0; k < D; ++k) {
        lo_[k] = std::ldexp(lo_[k], -1);
        extent = std::max(extent, std::ldexp(hi[k], -1) - lo_[k]);
      }
    }
    if (!(extent > 0.0) || !std::isfinite(extent)) return false;
    // cell = t / extent * 2^bits with t in [0, extent], computed as
    // (t * 2^a) * (2^bits / mantissa * 2^b) where a + b = -exponent.
    const int exponent = std::ilogb(extent);
    const double mantissa = std::ldexp(extent, -exponent);
    const int a = -exponent / 2;
    const int b = -exponent - a;
    pre_scale_ = std::ldexp(1.0, a);
    scale_ = std::ldexp(std::ldexp(1.0, layout.bits_per_axis) / mantissa, b);
    limit_ = std::ldexp(1.0, layout.bits_per_axis);
    max_ = (std::uint32_t{1} << layout.bits_per_axis) - 1;
    return true;
  }

  std::array<std::uint32_t, D> cell(const double* p) const {
    std::array<std::uint32_t, D> q;
    if (halved_) {
      for (int k = 0; k < D; ++k)
        q[k] = to_grid(((std::ldexp(p[k], -1) - lo_[k]) * pre_scale_) * scale_);
    } else {
      for (int k = 0; k < D; ++k) q[k] = to_grid(((p[k] - lo_[k]) * pre_scale_) * scale_);
    }
    return q;
  }

 private:
  std::uint32_t to_grid(double v) const {
    // The far faces of the cube land exactly on the limit; NaN (unvalidated input) goes
    // there too, rather than into an undefined conversion.
    if (v >= 0.0 && v < limit_) return static_cast<std::uint32_t>(v);
    return v < 0.0 ? 0 : max_;
  }

  std::array<double, D> lo_{};
  bool halved_ = false;
  double pre_scale_ = 1.0;
  double scale_ = 1.0;
  double limit_ = 1.0;
  std::uint32_t max_ = 0;
};

// ---------------------------------------------------------------------------------------
// Sorting

constexpr int kDigitBits = 11;
constexpr std::size_t kBuckets = std::size_t{1} << kDigitBits;
constexpr std::size_t kRadixMin = 512;  // below this, std::sort beats clearing the histograms

int radix_passes(const Layout& layout, int dim) {
  return (dim * layout.bits_per_axis + kDigitBits - 1) / kDigitBits;
}

// Uninitialised storage: zero-filling tens of megabytes that are overwritten at once costs as
// much as the sort itself. Large buffers ask Linux for transparent huge pages: the radix
// scatter writes to 2048 places at once, which 4 KiB pages turn into TLB misses, and first
// touching 4 KiB pages one fault at a time is slow (worst in virtual machines).
template <class T>
class Storage {
 public:
  Storage() = default;
  explicit Storage(std::size_t n) : data_(allocate(n)), size_(n) {}
  T* get(std::size_t n) {
    if (size_ < n) *this = Storage(n);
    return data_.get();
  }
  T* data() { return data_.get(); }

 private:
  struct Free {
    void operator()(T* p) const { std::free(p); }
  };

  static T* allocate(std::size_t n) {
    if (n == 0) return nullptr;
    std::size_t bytes = n * sizeof(T);
    void* p = nullptr;
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    constexpr std::size_t kHugePage = std::size_t{2} << 20;
    if (bytes >= 2 * kHugePage) {
      bytes = (bytes + kHugePage - 1) / kHugePage * kHugePage;
      p = std::aligned_alloc(kHugePage, bytes);
      if (p) madvise(p, bytes, MADV_HUGEPAGE);  // advice only: failure changes nothing
    }
#endif
    if (!p) p = std::malloc(bytes);
    if (!p) throw std::bad_alloc();
    return static_cast<T*>(p);
  }

  std::unique_ptr<T, Free> data_;
  std::size_t size_ = 0;
};

using Buffer = Storage<Entry>;

// Stable LSD radix sort on the key part of each word, given the digit histograms. Entries
// arrive in ascending index order, so ties come out by index, the order std::sort gives.
void radix_sort(Entry* a, std::size_t n, int passes, int index_bits, std::uint32_t* histogram,
                Buffer& scratch) {
  Entry* from = a;
  Entry* to = scratch.get(n);
  for (int pass = 0; pass < passes; ++pass) {
    std::uint32_t* count = histogram + pass * kBuckets;
    const int shift = index_bits + kDigitBits * pass;
    // A digit shared by all keys (the high bits of clustered input) orders nothing.
    if (count[(a[0] >> shift) & (kBuckets - 1)] == n) continue;
    std::uint32_t sum = 0;
    for (std::size_t d = 0; d < kBuckets; ++d) {
      const std::uint32_t c = count[d];
      count[d] = sum;
      sum += c;
    }
    for (std::size_t i = 0; i < n; ++i) {
      const Entry e = from[i];
      to[count[(e >> shift) & (kBuckets - 1)]++] = e;
    }
    std::swap(from, to);
  }
  if (from != a) std::copy(from, from + n, a);
}

// Sorts entries (given in ascending index order) along the curve. A cell shared by several
// distinct points is re-sorted with a curve over their own bounding cube that starts in the
// transform of that cell, so the refined order continues the parent curve; clustered input
// thus gets the resolution it needs, level by level. Each refinement splits its range (the
// extreme points of the largest extent fall in the first and last cells) and shrinks the
// extent by 2^bits, so the loop ends.
template <int D>
void hilbert_sort(const PointSet<D>& points, Entry* entries, std::size_t count,
                  const Layout& layout, Buffer& scratch) {
  struct Range {
    std::size_t begin;
    std::size_t end;
    unsigned state;
  };
  const int passes = radix_passes(layout, D);
  std::vector<std::uint32_t> histogram;
  std::vector<Range> pending{{0, count, 0}};
  while (!pending.empty()) {
    const Range range = pending.back();
    pending.pop_back();
    const std::size_t n = range.end - range.begin;
    if (n < 2) continue;
    Entry* e = entries + range.begin;
    Quantiser<D> quantiser;
    if (!quantiser.init(points, e, n, layout)) continue;  // coincident: input order already
    const auto key = [&](Entry entry) {
      return Dim<D>::key(quantiser.cell(points[layout.point_of(entry)]), layout.lookups,
                         range.state);
    };
    if (n < kRadixMin) {
      for (std::size_t i = 0; i < n; ++i)
        e[i] = key(e[i]).hilbert << layout.index_bits | (e[i] & layout.index_mask);
      std::sort(e, e + n);
    } else {
      histogram.assign(passes * kBuckets, 0);
      for (std::size_t i = 0; i < n; ++i) {
        const std::uint64_t k = key(e[i]).hilbert;
        e[i] = k << layout.index_bits | (e[i] & layout.index_mask);
        for (int pass = 0; pass < passes; ++pass)
          ++histogram[pass * kBuckets + ((k >> (kDigitBits * pass)) & (kBuckets - 1))];
      }
      radix_sort(e, n, passes, layout.index_bits, histogram.data(), scratch);
    }
    for (std::size_t i = 0; i < n;) {
      std::size_t j = i + 1;
      while (j < n && layout.key_of(e[j]) == layout.key_of(e[i])) ++j;
      if (j - i >= 2 && j - i < n)
        pending.push_back({range.begin + i, range.begin + j, key(e[i]).end_state});
      i = j;
    }
  }
}

template <int D>
std::size_t point_count(std::span<const double> coordinates, const char* function) {
  if (coordinates.size() % D != 0)
    throw std::invalid_argument(std::string(function) + ": " + std::to_string(coordinates.size()) +
                                " coordinates is not a multiple of " + std::to_string(D));
  const std::size_t n = coordinates.size() / D;
  if (n > std::numeric_limits<std::uint32_t>::max())
    throw std::invalid_argument(std::string(function) + ": more than 2^32 - 1 points");
  return n;
}

// Writes the ids of `points` (count of them) to `order` in curve order.
template <int D>
void sort_along_curve(const PointSet<D>& points, std::size_t count, std::uint32_t* order,
                      Buffer& entries, Buffer& scratch) {
  const Layout layout = make_layout<D>(count);
  Entry* e = entries.get(count);
  for (std::size_t i = 0; i < count; ++i) e[i] = i;
  hilbert_sort<D>(points, e, count, layout, scratch);
  for (std::size_t i = 0; i < count; ++i) order[i] = points.id(layout.point_of(e[i]));
}

template <int D>
std::vector<std::uint32_t> hilbert_order(std::span<const double> coordinates,
                                         const char* function) {
  const std::size_t n = point_count<D>(coordinates, function);
  std::vector<std::uint32_t> order(n);
  Buffer entries;
  Buffer scratch;
  sort_along_curve<D>({coordinates.data(), nullptr}, n, order.data(), entries, scratch);
  return order;
}

// ---------------------------------------------------------------------------------------
// BRIO

// splitmix64 (Steele, Lea, Flood, "Fast splittable pseudorandom number generators", 2014):
// fully specified by its integer arithmetic, unlike the std:: distributions.
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  // Uniform in [0, range), range >= 1, without modulo bias (Lemire, "Fast random integer
  // generation in an interval", 2019).
  std::uint32_t below(std::uint32_t range) {
    std::uint64_t m = (next() >> 32) * range;
    auto low = static_cast<std::uint32_t>(m);
    if (low < range) {
      const std::uint32_t threshold = static_cast<std::uint32_t>(0u - range) % range;
      while (low < threshold) {
        m = (next() >> 32) * range;
        low = static_cast<std::uint32_t>(m);
      }
    }
    return static_cast<std::uint32_t>(m >> 32);
  }

 private:
  std::uint64_t state_;
};

template <int D>
std::vector<std::uint32_t> brio_order(std::span<const double> coordinates, std::uint64_t seed,
                                      unsigned threads, const char* function) {
  const std::size_t n = point_count<D>(coordinates, function);
  if (n == 0) return {};
  const std::vector<std::uint32_t> offsets = brio_round_offsets(n);
  std::vector<std::uint32_t> shuffled;
  shuffled.reserve(n);
  detail::advise_huge_pages(shuffled);
  Storage<std::uint32_t> members(n);
  if (threads > 1) {
    // The first-touch page faults of the two large arrays, on every thread: they are most of
    // the time of the sequential part below.
    detail::populate_pages(shuffled.data(), n * sizeof(std::uint32_t), threads);
    detail::populate_pages(members.data(), n * sizeof(std::uint32_t), threads);
  }
  shuffled.resize(n);
  for (std::size_t i = 0; i < n; ++i) shuffled[i] = static_cast<std::uint32_t>(i);
  SplitMix64 random(seed);
  for (std::size_t i = n; i > 1; --i)
    std::swap(shuffled[i - 1], shuffled[random.below(static_cast<std::uint32_t>(i))]);

  // The shuffle only decides which round each point joins; listing each round's members in
  // index order makes a round's order exactly hilbert_order of its points.
  std::vector<std::uint8_t> round_of(n);
  for (std::size_t r = 0; r + 1 < offsets.size(); ++r)
    for (std::size_t p = offsets[r]; p < offsets[r + 1]; ++p)
      round_of[shuffled[p]] = static_cast<std::uint8_t>(r);
  std::vector<std::uint32_t> cursor(offsets.begin(), offsets.end());
  for (std::size_t i = 0; i < n; ++i)
    members.data()[cursor[round_of[i]]++] = static_cast<std::uint32_t>(i);

  // Rounds run largest first, so the buffers are allocated once (per thread). With several
  // threads, rounds are shared out: the last round holds half the points, the others the
  // other half.
  const std::ptrdiff_t rounds = static_cast<std::ptrdiff_t>(offsets.size()) - 1;
  auto sort_round = [&](std::ptrdiff_t r, Buffer& entries, Buffer& scratch) {
    sort_along_curve<D>({coordinates.data(), members.data() + offsets[r]}, offsets[r + 1] - offsets[r],
                        shuffled.data() + offsets[r], entries, scratch);
  };
  if (threads <= 1 || n < (std::size_t{1} << 16)) {
    Buffer entries;
    Buffer scratch;
    for (std::ptrdiff_t r = rounds; r-- > 0;) sort_round(r, entries, scratch);
    return shuffled;
  }
  // Rounds are handed out one at a time, largest first, to std::threads (the kernel has no
  // dependency: no OpenMP here). An exception of any comes back after all have finished.
  std::atomic<std::ptrdiff_t> next{0};
  std::exception_ptr failure;
  std::mutex failed;
  auto work = [&] {
    try {
      Buffer entries;
      Buffer scratch;
      for (std::ptrdiff_t k; (k = next.fetch_add(1)) < rounds;) sort_round(rounds - 1 - k, entries, scratch);
    } catch (...) {
      const std::lock_guard lock(failed);
      failure = std::current_exception();
      next.store(rounds);
    }
  };
  {
    std::vector<std::jthread> team;
    for (unsigned w = 1; w < threads; ++w) team.emplace_back(work);
    work();
  }
  if (failure) std::rethrow_exception(failure);
  return shuffled;
}

}  // namespace

std::vector<std::uint32_t> hilbert_order_2d(std::span<const double> xy) {
  return hilbert_order<2>(xy, "hilbert_order_2d");
}

std::vector<std::uint32_t> hilbert_order_3d(std::span<const double> xyz) {
  return hilbert_order<3>(xyz, "hilbert_order_3d");
}

std::vector<std::uint32_t> brio_order_2d(std::span<const double> xy, std::uint64_t seed, unsigned threads) {
  return brio_order<2>(xy, seed, threads, "brio_order_2d");
}

std::vector<std::uint32_t> brio_order_3d(std::span<const double> xyz, std::uint64_t seed, unsigned threads) {
  return brio_order<3>(xyz, seed, threads, "brio_order_3d");
}

std::vector<std::uint32_t> brio_round_offsets(std::size_t n) {
  if (n > std::numeric_limits<std::uint32_t>::max())
    throw std::invalid_argument("brio_round_offsets: more than 2^32 - 1 points");
  if (n == 0) return {};
  // A first round of a few dozen points is cheap to triangulate in any order; below that the
  // geometric split would only add rounds of one or two points.
  constexpr std::size_t kFirstRoundMax = 64;
  std::vector<std::uint32_t> offsets{static_cast<std::uint32_t>(n)};
  for (std::size_t m = n; m > kFirstRoundMax; m /= 2)
    offsets.push_back(static_cast<std::uint32_t>(m / 2));
  offsets.push_back(0);
  std::reverse(offsets.begin(), offsets.end());
  return offsets;
}

}  // namespace tessera
