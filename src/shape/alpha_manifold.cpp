// The boundary of an alpha shape's solid part as a 2-manifold (shape/solid_boundary.cpp
// does the work, shared with the reconstructed surfaces).
#include <algorithm>

#include "shape/solid_boundary.hpp"
#include "tessera/alpha.hpp"

namespace tessera {

AlphaBoundary AlphaComplex::manifold_boundary(double alpha2) const {
  if (dimension_ < 2) {
    AlphaBoundary out = boundary(alpha2, AlphaMode::regularized);
    out.copies.assign(out.facets.begin(), out.facets.end());
    std::sort(out.copies.begin(), out.copies.end());
    out.copies.erase(std::unique(out.copies.begin(), out.copies.end()), out.copies.end());
    for (std::uint32_t& v : out.facets)
      v = static_cast<std::uint32_t>(std::lower_bound(out.copies.begin(), out.copies.end(), v) - out.copies.begin());
    return out;
  }
  const int K = dimension_;
  const std::uint32_t top0 = static_cast<std::uint32_t>(offsets_[K]);
  std::vector<char> solid(counts_[K]);
  for (std::size_t t = 0; t < solid.size(); ++t) solid[t] = included(top0 + static_cast<std::uint32_t>(t), alpha2);
  AlphaBoundary out = detail::manifold_solid_boundary(K, vertices_[K], neighbors_, solid);
  for (std::uint32_t v = 0; v < counts_[0]; ++v)
    out.vertices_inside += classify(0, v, alpha2, AlphaMode::regularized) == AlphaClass::interior;
  return out;
}

}  // namespace tessera
