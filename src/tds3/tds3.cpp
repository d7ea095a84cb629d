// Tds3: the parts that are not inline (see tds3.hpp).
#include "tessera/tds3.hpp"

namespace tessera {

std::vector<std::uint32_t> Tds3::finite_cells() const {
  std::vector<std::uint32_t> out;
  for_each_finite_cell([&](std::uint32_t t) { out.insert(out.end(), vertices(t), vertices(t) + 4); });
  return out;
}

std::vector<std::uint32_t> Tds3::finite_neighbors() const {
  std::vector<std::uint32_t> index(slot_count(), kNone);  // slot -> rank among finite ones
  std::uint32_t count = 0;
  for_each_finite_cell([&](std::uint32_t t) { index[t] = count++; });
  std::vector<std::uint32_t> out;
  out.reserve(4 * std::size_t{count});
  for_each_finite_cell([&](std::uint32_t t) {
    for (std::uint32_t i = 0; i < 4; ++i) out.push_back(index[neighbor(t, i)]);
  });
  return out;
}

std::vector<std::uint32_t> Tds3::hull_triangles() const {
  std::vector<std::uint32_t> out;
  for_each_hull_facet([&](Facet f) {
    for (int k = 0; k < 3; ++k) out.push_back(facet_vertex(f, k));
  });
  return out;
}

}  // namespace tessera
