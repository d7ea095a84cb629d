// The 2D engine's entry points over a conflict test (conflict.hpp): the incremental bulk
// build and the exact validator. Delaunay2 calls them with InCircle2; the weighted
// triangulation with PowerTest2.
#pragma once

#include <cstdint>
#include <vector>

#include "conflict.hpp"
#include "tessera/core.hpp"
#include "tessera/triangulation2.hpp"

namespace tessera::detail {

// Builds the triangulation of dt.points_ (and dt.weights_, if C has them), inserted in
// `order` (a permutation of the inputs, spatially sorted), into dt, whose magnitudes are
// tracked; three of the points are not collinear (dimension 2).
template <ConflictTest2 C>
void build2(Triangulation2& dt, std::vector<std::uint32_t> order);

// Checks dt exactly (see validate(const Delaunay2&)), with C deciding the local property of
// every interior edge, and every hidden input in conflict with no triangle: together they
// give the unique triangulation that C defines.
template <ConflictTest2 C>
Validation validate2(const Triangulation2& dt);

}  // namespace tessera::detail
