// What the alpha complex's files share: the flags, a simplex's points, the builder's entry
// (and util/union_find.hpp).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "tessera/alpha.hpp"
#include "util/union_find.hpp"

namespace tessera::detail {

inline constexpr std::uint8_t kAlphaAttached = 1, kAlphaHull = 2;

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
