// Small exact tests on points in space shared by the 3D triangulation's sources.
#pragma once

#include "tessera/predicates.hpp"

namespace tessera::detail {

inline bool same_point(const double* a, const double* b) {
  return a[0] == b[0] && a[1] == b[1] && a[2] == b[2];
}

// The orientation of a, b, c projected onto the coordinate plane normal to `axis`, its
// other two axes in cyclic order (so that orient3d with a point below, along `axis`, has
// the same sign).
inline int orient_projected(const double* a, const double* b, const double* c, int axis) {
  const int u = (axis + 1) % 3, w = (axis + 2) % 3;
  const double pa[2] = {a[u], a[w]}, pb[2] = {b[u], b[w]}, pc[2] = {c[u], c[w]};
  return orient2d(pa, pb, pc);
}

// Exactly collinear: all three projections onto the coordinate planes are.
inline bool collinear(const double* a, const double* b, const double* c) {
  return orient_projected(a, b, c, 0) == 0 && orient_projected(a, b, c, 1) == 0 &&
         orient_projected(a, b, c, 2) == 0;
}

}  // namespace tessera::detail
