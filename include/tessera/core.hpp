// What every triangulation shares: the sentinel ids of the index arrays, and the result of
// a validator.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace tessera {

// "No such cell or vertex" in every index array.
inline constexpr std::uint32_t kNone = 0xFFFFFFFFu;
// The vertex that closes the hull (as in CGAL): every hull edge (2D) or hull triangle (3D)
// has an infinite cell beyond it, so insertion outside the hull is no special case.
inline constexpr std::uint32_t kInfinite = 0xFFFFFFFEu;
// First vertex of a cell slot that is free (on the free list).
inline constexpr std::uint32_t kFree = 0xFFFFFFFDu;
// Delaunay3 of coplanar points: the extra vertex of every finite cell, a point off the plane
// whose link is the planar triangulation (delaunay3.hpp).
inline constexpr std::uint32_t kApex = 0xFFFFFFFCu;

// Result of a validator: empty `problems` means valid.
struct Validation {
  std::vector<std::string> problems;
  bool ok() const noexcept { return problems.empty(); }
};

}  // namespace tessera
