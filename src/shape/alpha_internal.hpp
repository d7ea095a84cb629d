// What the alpha complex's files share: the flags, a simplex's points, the builder's entry.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "tessera/alpha.hpp"

namespace tessera::detail {

inline constexpr std::uint8_t kAlphaAttached = 1, kAlphaHull = 2;

// Union-find with path halving. unite() links the first root under the second; callers
// that choose which root stays (persistence: the elder) write parent[] themselves.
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

// The vertices of a simplex: ids, scaled points and weights (0 unweighted).
struct AlphaSimplex {
  std::uint32_t ids[4] = {kNone, kNone, kNone, kNone};
  const double* p[4] = {};
  double w[4] = {};
  int m = 0;
};

// Sets the scaled points and weights of a K-complex in D dimensions, checking the range.
void alpha_prepare(AlphaComplex& ac, std::span<const double> points, std::span<const double> weights, int ambient,
                   int dimension);
// Builds it from its top simplices (K + 1 input ids each) and their neighbours across each
// facet (local indices, kNone on the hull).
template <int K, int D>
void alpha_build(AlphaComplex& ac, std::vector<std::uint32_t>&& tops, std::vector<std::uint32_t>&& neighbors);

}  // namespace tessera::detail
