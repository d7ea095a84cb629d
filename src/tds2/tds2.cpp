// Tds2: the parts that are not inline (see tds2.hpp).
#include "tessera/tds2.hpp"

#include "tds2/finite_lists.hpp"

namespace tessera {

std::size_t Tds2::finite_triangle_count() const noexcept {
  std::size_t n = 0;
  for (std::uint32_t t = 0; t < slot_count(); ++t) n += is_finite(t);
  return n;
}

std::vector<std::uint32_t> Tds2::finite_triangles() const {
  std::vector<std::uint32_t> rank(slot_count());
  std::vector<std::uint32_t> out(3 * std::size_t{rank_finite(rank)});
  write_finite(rank, out, {});
  return out;
}

std::vector<std::uint32_t> Tds2::finite_neighbors() const {
  std::vector<std::uint32_t> rank(slot_count());
  std::vector<std::uint32_t> out(3 * std::size_t{rank_finite(rank)});
  write_finite(rank, {}, out);
  return out;
}

std::uint32_t Tds2::rank_finite(std::span<std::uint32_t> rank) const { return detail::rank_finite(*this, rank); }

void Tds2::write_finite(std::span<const std::uint32_t> rank, std::span<std::uint32_t> triangles,
                        std::span<std::uint32_t> neighbors) const {
  detail::write_finite<3>(*this, rank, triangles, neighbors);
}

}  // namespace tessera
