// The boundary of a solid in a triangulation as a 2-manifold, for alpha shapes and the
// reconstructed surfaces.
#pragma once

#include <cstdint>
#include <span>

#include "tessera/alpha.hpp"

namespace tessera::detail {

// The boundary facets between the top simplices t with solid[t] and the others (or the
// outside of the convex hull), in dimension K = 2 or 3: K + 1 vertex ids per top simplex
// (positively oriented), neighbours across each facet (kNone past the hull). Pinched edges
// and vertices are split as AlphaComplex::manifold_boundary describes; every field of the
// result but vertices_inside is set.
AlphaBoundary manifold_solid_boundary(int K, std::span<const std::uint32_t> top_vertices,
                                      std::span<const std::uint32_t> neighbors, std::span<const char> solid);

}  // namespace tessera::detail
