// The dimension-free array views of simplices.hpp.
#include "tessera/arrays.hpp"

#include <numeric>

namespace tessera {

std::vector<std::uint32_t> vertex_to_simplex(const Simplices& s, std::size_t input_size) {
  std::vector<std::uint32_t> out(input_size, kNone);
  for (std::size_t k = 0; k < s.vertices.size(); ++k) {
    std::uint32_t& first = out[s.vertices[k]];
    if (first == kNone) first = static_cast<std::uint32_t>(k / s.width);
  }
  return out;
}

Adjacency vertex_simplices(const Simplices& s, std::size_t input_size) {
  Adjacency a;
  a.offsets.assign(input_size + 1, 0);
  for (const std::uint32_t v : s.vertices) ++a.offsets[v + 1];
  std::partial_sum(a.offsets.begin(), a.offsets.end(), a.offsets.begin());
  a.indices.resize(s.vertices.size());
  std::vector<std::uint32_t> fill(a.offsets.begin(), a.offsets.end() - 1);
  for (std::size_t k = 0; k < s.vertices.size(); ++k) a.indices[fill[s.vertices[k]]++] = static_cast<std::uint32_t>(k / s.width);
  return a;
}

std::vector<std::uint32_t> duplicate_rows(std::span<const std::uint32_t> vertex_of_input,
                                          std::span<const std::uint32_t> vertex_to_simplex) {
  std::vector<std::uint32_t> out;
  for (std::size_t i = 0; i < vertex_of_input.size(); ++i)
    if (vertex_of_input[i] != kNone && vertex_of_input[i] != i) {
      out.push_back(static_cast<std::uint32_t>(i));
      out.push_back(vertex_to_simplex[vertex_of_input[i]]);
      out.push_back(vertex_of_input[i]);
    }
  return out;
}

}  // namespace tessera
