// Tds3: the parts that are not inline (see tds3.hpp).
#include "tessera/tds3.hpp"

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

std::uint32_t Tds3::rank_finite(std::span<std::uint32_t> rank) const {
  std::uint32_t count = 0;
  for (std::uint32_t t = 0; t < slot_count(); ++t) rank[t] = is_finite(t) ? count++ : kNone;
  return count;
}

void Tds3::write_finite(std::span<const std::uint32_t> rank, std::span<std::uint32_t> cells,
                        std::span<std::uint32_t> neighbors) const {
  for (std::uint32_t t = 0; t < slot_count(); ++t) {
    const std::size_t f = rank[t];
    if (f == kNone) continue;
    for (std::uint32_t i = 0; i < 4; ++i) {
      if (!cells.empty()) cells[4 * f + i] = vertex(t, i);
      if (!neighbors.empty()) neighbors[4 * f + i] = rank[neighbor(t, i)];
    }
  }
}

std::vector<std::uint32_t> Tds3::hull_triangles() const {
  std::vector<std::uint32_t> out;
  for_each_hull_facet([&](Facet f) {
    for (int k = 0; k < 3; ++k) out.push_back(facet_vertex(f, k));
  });
  return out;
}

}  // namespace tessera
