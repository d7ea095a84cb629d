// The 3D engine's entry points over a conflict test (conflict.hpp): the bulk build and the
// exact validator. Delaunay3 calls them with InSphere3; the weighted triangulation with
// PowerTest3.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "conflict.hpp"
#include "tessera/core.hpp"
#include "tessera/triangulation3.hpp"

namespace tessera::detail {

// Builds the triangulation of xyz (x, y, z per input; the weights, if C has them, in
// dt.weights_) into dt, which holds no points yet but the magnitudes of xyz (the input is
// checked): the insertion order, the first affinely independent points, the degenerate
// dimensions, the bulk insertion with `threads` threads.
template <ConflictTest3 C>
void build3(Triangulation3& dt, std::span<const double> xyz, std::uint64_t seed, unsigned threads);

// Checks dt exactly (see validate(const Delaunay3&)), with C deciding the local property
// of every interior facet and of the hull in its plane, and every hidden input in conflict
// with no cell: together they give the unique triangulation that C defines.
template <ConflictTest3 C>
Validation validate3(const Triangulation3& dt);

// Takes vertex v, with its star (the cells having it), out of dt of dimension 2 or 3 (the
// vertex map is the caller's): the hole is filled with the cells of the link's own
// triangulation under C on v's side (remove.cpp). False when the rest has a lower
// dimension, which only a rebuild gives. Weighted points hidden by the star's cells are
// not brought back here: that takes their list per cell (the weighted issue).
template <ConflictTest3 C>
bool remove_vertex3(Triangulation3& dt, std::uint32_t v, const std::vector<std::uint32_t>& star);

}  // namespace tessera::detail
