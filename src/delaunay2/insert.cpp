// The 2D insertion (insert.hpp) for the Delaunay triangulation (Delaunay2), and what the
// insertion of any conflict test shares: the walk and the reordering of the points.
#include "insert.hpp"

namespace tessera {
namespace detail {

// Point k of the result is point order[k] of xy, scaled by 2^shift. Out of place: the
// loads are independent, so they overlap (in place, following the permutation's cycles,
// each waits for the previous one; this is four times faster at 10^6 points). The peak
// memory of a build comes later, when the triangles are there and xy is gone.
std::vector<double> gather_points(std::span<const double> xy, std::span<const std::uint32_t> order, int shift,
                                  unsigned threads) {
  std::vector<double> out;
  out.reserve(xy.size());
  detail::advise_huge_pages(out);
  if (threads > 1) detail::populate_pages(out.data(), xy.size() * sizeof(double), threads);
  out.resize(xy.size());
  const auto n = static_cast<std::ptrdiff_t>(order.size());
#pragma omp parallel for num_threads(static_cast<int>(threads)) if (threads > 1) schedule(static)
  for (std::ptrdiff_t k = 0; k < n; ++k) {
    const double* p = &xy[2 * std::size_t{order[static_cast<std::size_t>(k)]}];
    // ldexp, not a multiplication by 2^shift: for subnormal data 2^shift overflows.
    out[2 * k] = shift == 0 ? p[0] : std::ldexp(p[0], shift);
    out[2 * k + 1] = shift == 0 ? p[1] : std::ldexp(p[1], shift);
  }
  return out;
}

// The inverse, in place (here the triangles are built and a second array would raise the
// peak): point order[k] becomes point k scaled by 2^-shift. A walker takes the point at its
// start k and carries it along k's cycle of the permutation (k -> order[k] -> ...), each
// point it meets moving on in its place, until it reaches a start, where it leaves the
// point it carries. One walker is latency-bound (each step's address comes from the
// previous load), so sixteen walk at once, each covering the stretch of a cycle up to the
// next start: their cache misses overlap.
void scatter_points(std::vector<double>& xy, std::span<const std::uint32_t> order, int shift) {
  struct Point {
    double x, y;
  };
  auto scaled = [shift](Point p) {
    return shift == 0 ? p : Point{std::ldexp(p.x, -shift), std::ldexp(p.y, -shift)};
  };
  auto at = [&](std::size_t k) -> Point { return {xy[2 * k], xy[2 * k + 1]}; };
  auto put = [&](std::size_t k, Point p) {
    xy[2 * k] = p.x;
    xy[2 * k + 1] = p.y;
  };
  const std::size_t n = order.size();
  // taken: written or a start (the scan for new starts skips it); start: a walker began here.
  std::vector<std::uint64_t> taken((n + 63) / 64, 0), start((n + 63) / 64, 0);
  auto test = [](const std::vector<std::uint64_t>& bits, std::size_t k) { return bits[k / 64] >> (k % 64) & 1; };
  auto set = [](std::vector<std::uint64_t>& bits, std::size_t k) { bits[k / 64] |= std::uint64_t{1} << (k % 64); };
  struct Walker {
    Point carried;
    std::size_t to;
    bool busy;
  };
  constexpr std::size_t kWalkers = 16;
  Walker walkers[kWalkers] = {};
  std::size_t cursor = 0, busy = 0;
  auto launch = [&](Walker& w) {
    while (cursor < n && test(taken, cursor)) ++cursor;
    if (cursor == n) return;
    set(taken, cursor);
    set(start, cursor);
    w = {at(cursor), order[cursor], true};
    ++busy;
  };
  for (Walker& w : walkers) launch(w);
  while (busy > 0)
    for (Walker& w : walkers) {
      if (!w.busy) continue;
      if (test(start, w.to)) {  // the start's own point left with its walker
        put(w.to, scaled(w.carried));
        w.busy = false;
        --busy;
        launch(w);
        continue;
      }
      const Point next = at(w.to);
      put(w.to, scaled(w.carried));
      set(taken, w.to);
      w.carried = next;
      w.to = order[w.to];
    }
}

}  // namespace detail

std::uint32_t visibility_walk(const Tds2& tds, const double* coords, const double* p, std::uint32_t t,
                              std::uint64_t& random) {
  return visibility_walk(tds, coords, p, t, random, [](std::uint32_t) { return true; });
}

TESSERA_BUILDER2(InCircle2)

}  // namespace tessera
