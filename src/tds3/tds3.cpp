// Tds3: the parts that are not inline (see tds3.hpp).
#include "tessera/tds3.hpp"

#include "tds2/finite_lists.hpp"

namespace tessera {

std::vector<std::uint32_t> Tds3::finite_cells() const {
  std::vector<std::uint32_t> rank(slot_count());
  std::vector<std::uint32_t> out(4 * std::size_t{rank_finite(rank)});
  write_finite(rank, out, {});
  return out;
}

std::vector<std::uint32_t> Tds3::finite_neighbors() const {
  std::vector<std::uint32_t> rank(slot_count());
  std::vector<std::uint32_t> out(4 * std::size_t{rank_finite(rank)});
  write_finite(rank, {}, out);
  return out;
}

std::uint32_t Tds3::rank_finite(std::span<std::uint32_t> rank) const { return detail::rank_finite(*this, rank); }

void Tds3::write_finite(std::span<const std::uint32_t> rank, std::span<std::uint32_t> cells,
                        std::span<std::uint32_t> neighbors) const {
  detail::write_finite<4>(*this, rank, cells, neighbors);
}

std::vector<std::uint32_t> Tds3::hull_triangles() const {
  std::vector<std::uint32_t> out;
  for_each_hull_facet([&](Facet f) {
    for (int k = 0; k < 3; ++k) out.push_back(facet_vertex(f, k));
  });
  return out;
}

}  // namespace tessera
