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
// tracked; three of the points are not collinear (dimension 2). The large rounds of the
// order go to `threads` workers (parallel.cpp).
template <ConflictTest2 C>
void build2(Triangulation2& dt, std::vector<std::uint32_t> order, unsigned threads = 1);

// Checks dt exactly (see validate(const Delaunay2&)), with C deciding the local property of
// every interior edge, and every hidden input in conflict with no triangle: together they
// give the unique triangulation that C defines.
template <ConflictTest2 C>
Validation validate2(const Triangulation2& dt);

// Takes vertex v out of dt of dimension 2, whose vertex-to-triangle map is kept and whose
// cavity marks are sized (dynamic.cpp): the hole of an interior vertex is filled by the
// pencil of C's circles through each hole edge, that of a hull vertex with the link's own
// triangulation. Weighted points hidden by the star's triangles are not brought back here:
// that takes their list per triangle (the weighted issue).
template <ConflictTest2 C>
void remove_vertex2(Triangulation2& dt, std::uint32_t v);

}  // namespace tessera::detail
