// VertexStars: counting sort of the triangle corners by vertex, then per vertex an ordering
// by following the counter-clockwise successor among its own few corners.
#include "kernel/huge_pages.hpp"
#include "tessera/error.hpp"
#include "tessera/tds2.hpp"

namespace tessera {

VertexStars::VertexStars(const Tds2& tds, std::size_t vertex_count) : tds_(tds) {
  const std::size_t n = vertex_count;
  first_.assign(n + 1, 0);
  tds.for_each_finite_triangle([&](std::uint32_t t) {
    for (std::uint32_t i = 0; i < 3; ++i) ++first_[tds.vertex(t, i) + 1];
  });
  for (std::size_t v = 0; v < n; ++v) first_[v + 1] += first_[v];
  corners_ = std::make_unique_for_overwrite<std::uint32_t[]>(first_[n]);
  detail::advise_huge_pages(corners_.get(), first_[n] * sizeof(std::uint32_t));
  // first_[v] serves as v's cursor, then is shifted back into place.
  tds.for_each_finite_triangle([&](std::uint32_t t) {
    for (std::uint32_t i = 0; i < 3; ++i) corners_[first_[tds.vertex(t, i)]++] = HalfEdge(t, i).code();
  });
  for (std::size_t v = n; v > 0; --v) first_[v] = first_[v - 1];
  first_[0] = 0;
}

void VertexStars::prefetch(std::uint32_t v, const double* centers) const noexcept {
  for (std::uint32_t k = first_[v]; k < first_[v + 1]; ++k) {
    const std::size_t t = HalfEdge::from_code(corners_[k]).cell();
    __builtin_prefetch(&tds_.adj[3 * t]);
    __builtin_prefetch(&tds_.tri[3 * t]);
    __builtin_prefetch(centers + 2 * t);
  }
}

bool VertexStars::around(std::uint32_t v, std::vector<Corner>& star,
                         std::vector<Corner>& scratch) const {
  scratch.clear();
  for (std::uint32_t k = first_[v]; k < first_[v + 1]; ++k) {
    const HalfEdge h = HalfEdge::from_code(corners_[k]);
    // Counter-clockwise around v: across the edge from corner c+2 back to v.
    scratch.push_back({h.cell(), h.index(), tds_.neighbor(h.cell(), next3(h.index()))});
  }
  const std::size_t d = scratch.size();
  star.clear();
  if (d == 0) return false;
  // The triangle that no other one precedes starts the star of a hull vertex (an infinite
  // triangle precedes it); around an interior vertex every triangle has a predecessor.
  std::size_t start = 0;
  bool on_hull = false;
  for (std::size_t a = 0; a < d && !on_hull; ++a) {
    bool preceded = false;
    for (std::size_t b = 0; b < d && !preceded; ++b) preceded = scratch[b].next == scratch[a].slot;
    if (!preceded) {
      start = a;
      on_hull = true;
    }
  }
  star.push_back(scratch[start]);
  while (star.size() < d) {
    const std::uint32_t next = star.back().next;
    std::size_t b = 0;
    while (b < d && scratch[b].slot != next) ++b;
    if (b == d) throw Error("VertexStars: the triangles around a vertex do not form a fan (internal error)");
    star.push_back(scratch[b]);
  }
  return on_hull;
}

}  // namespace tessera
