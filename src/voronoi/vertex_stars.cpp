// VertexStars: counting sort of the triangle corners by vertex, then per vertex an ordering
// by following the counter-clockwise successor among its own few corners.
#include "vertex_stars.hpp"

#include "tessera/error.hpp"

#include "circumcentre.hpp"
#include "kernel/huge_pages.hpp"

namespace tessera::detail {

VertexStars::VertexStars(const Delaunay2& dt) : adj_(dt.tds().raw_adjacency()) {
  const auto tri = dt.tds().raw_triangles();
  const std::size_t slots = tri.size() / 3;
  const std::size_t n = dt.input_size();
  first_.assign(n + 1, 0);
  for (std::size_t t = 0; t < slots; ++t)
    if (is_finite_slot(tri, t))
      for (std::size_t i = 0; i < 3; ++i) ++first_[tri[3 * t + i] + 1];
  for (std::size_t v = 0; v < n; ++v) first_[v + 1] += first_[v];
  corners_ = std::make_unique_for_overwrite<std::uint32_t[]>(first_[n]);
  advise_huge_pages(corners_.get(), first_[n] * sizeof(std::uint32_t));
  // first_[v] serves as v's cursor, then is shifted back into place.
  for (std::uint32_t t = 0; t < slots; ++t)
    if (is_finite_slot(tri, t))
      for (std::uint32_t i = 0; i < 3; ++i) corners_[first_[tri[3 * std::size_t{t} + i]]++] = t << 2 | i;
  for (std::size_t v = n; v > 0; --v) first_[v] = first_[v - 1];
  first_[0] = 0;
}

void VertexStars::prefetch(std::uint32_t v, const std::uint32_t* tri, const double* centres) const noexcept {
  for (std::uint32_t k = first_[v]; k < first_[v + 1]; ++k) {
    const std::size_t t = corners_[k] >> 2;
    detail::prefetch(&adj_[3 * t]);
    detail::prefetch(tri + 3 * t);
    detail::prefetch(centres + 2 * t);
  }
}

bool VertexStars::around(std::uint32_t v, std::vector<Corner>& star,
                         std::vector<Corner>& scratch) const {
  scratch.clear();
  for (std::uint32_t k = first_[v]; k < first_[v + 1]; ++k) {
    const std::uint32_t t = corners_[k] >> 2, c = corners_[k] & 3;
    // Counter-clockwise around v: across the edge from corner c+2 back to v.
    scratch.push_back({t, c, adj_[3 * std::size_t{t} + (c + 1) % 3] >> 2});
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

}  // namespace tessera::detail
