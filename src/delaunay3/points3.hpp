// Small exact tests on points in space shared by the 3D triangulation's sources.
#pragma once

#include "tessera/predicates.hpp"

namespace tessera::detail {

inline bool same_point(const double* a, const double* b) {
  return a[0] == b[0] && a[1] == b[1] && a[2] == b[2];
}

// Exactly collinear: all three projections onto the coordinate planes are.
inline bool collinear(const double* a, const double* b, const double* c) {
  return orient2d_projected(a, b, c, 0) == 0 && orient2d_projected(a, b, c, 1) == 0 &&
         orient2d_projected(a, b, c, 2) == 0;
}

}  // namespace tessera::detail
