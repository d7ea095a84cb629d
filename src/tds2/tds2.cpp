// Tds2: the parts that are not inline (see tds2.hpp).
#include "tessera/tds2.hpp"

namespace tessera {

std::size_t Tds2::finite_triangle_count() const noexcept {
  std::size_t n = 0;
  for (std::uint32_t t = 0; t < slot_count(); ++t) n += is_finite(t);
  return n;
}

std::vector<std::uint32_t> Tds2::finite_triangles() const {
  std::vector<std::uint32_t> out;
  for_each_finite_triangle([&](std::uint32_t t) { out.insert(out.end(), vertices(t), vertices(t) + 3); });
  return out;
}

std::vector<std::uint32_t> Tds2::finite_neighbors() const {
  std::vector<std::uint32_t> rank(slot_count());
  std::vector<std::uint32_t> out(3 * std::size_t{rank_finite(rank)});
  write_finite(rank, {}, out);
  return out;
}

std::uint32_t Tds2::rank_finite(std::span<std::uint32_t> rank) const {
  std::uint32_t count = 0;
  for (std::uint32_t t = 0; t < slot_count(); ++t) rank[t] = is_finite(t) ? count++ : kNone;
  return count;
}

void Tds2::write_finite(std::span<const std::uint32_t> rank, std::span<std::uint32_t> triangles,
                        std::span<std::uint32_t> neighbors) const {
  for (std::uint32_t t = 0; t < slot_count(); ++t) {
    const std::size_t f = rank[t];
    if (f == kNone) continue;
    for (std::uint32_t i = 0; i < 3; ++i) {
      if (!triangles.empty()) triangles[3 * f + i] = vertex(t, i);
      if (!neighbors.empty()) neighbors[3 * f + i] = rank[neighbor(t, i)];
    }
  }
}

}  // namespace tessera
