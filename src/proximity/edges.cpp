#include "edges.hpp"

#include <algorithm>
#include <array>

namespace tessera::detail {

void radix_sort(std::vector<std::uint64_t>& keys, std::vector<std::uint32_t>* values, int bits) {
  std::vector<std::uint64_t> keys2(keys.size());
  std::vector<std::uint32_t> values2(values ? values->size() : 0);
  std::vector<std::size_t> count(65537);
  for (int shift = 0; shift < bits; shift += 16) {
    std::fill(count.begin(), count.end(), 0);
    for (const std::uint64_t k : keys) ++count[((k >> shift) & 0xFFFF) + 1];
    if (count[1] == keys.size()) continue;  // this digit is 0 everywhere
    for (std::size_t d = 0; d < 65536; ++d) count[d + 1] += count[d];
    for (std::size_t i = 0; i < keys.size(); ++i) {
      const std::size_t to = count[(keys[i] >> shift) & 0xFFFF]++;
      keys2[to] = keys[i];
      if (values) values2[to] = (*values)[i];
    }
    keys.swap(keys2);
    if (values) values->swap(values2);
  }
}

std::vector<Edge> sorted_edges(std::vector<std::uint64_t> keys) {
  radix_sort(keys, nullptr, 64);
  std::vector<Edge> out(keys.size());
  for (std::size_t k = 0; k < keys.size(); ++k)
    out[k] = {static_cast<std::uint32_t>(keys[k] >> 32), static_cast<std::uint32_t>(keys[k])};
  return out;
}

std::vector<Edge> undirected_edges(const std::vector<std::uint32_t>& from_to, std::size_t k) {
  std::vector<std::uint64_t> keys;
  for (std::size_t i = 0; i < from_to.size(); ++i)
    if (from_to[i] != kNone) keys.push_back(edge_key(static_cast<std::uint32_t>(i / k), from_to[i]));
  radix_sort(keys, nullptr, 64);
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  std::vector<Edge> out(keys.size());
  for (std::size_t j = 0; j < keys.size(); ++j)
    out[j] = {static_cast<std::uint32_t>(keys[j] >> 32), static_cast<std::uint32_t>(keys[j])};
  return out;
}

}  // namespace tessera::detail
