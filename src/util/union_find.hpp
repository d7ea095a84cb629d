// Union-find with path halving, for the parts of the library that join things into
// components (alpha persistence and manifold boundaries, surface topology).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace tessera::detail {

// unite() links the first root under the second; callers that choose which root stays
// (persistence: the elder) write parent[] themselves.
struct UnionFind {
  std::vector<std::uint32_t> parent;
  explicit UnionFind(std::size_t n) : parent(n) {
    for (std::size_t i = 0; i < n; ++i) parent[i] = static_cast<std::uint32_t>(i);
  }
  std::uint32_t find(std::uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void unite(std::uint32_t a, std::uint32_t b) { parent[find(a)] = find(b); }
};

}  // namespace tessera::detail
