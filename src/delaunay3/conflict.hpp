// The conflict test: the one geometric decision in which the triangulations of the 3D
// engine differ. A new point destroys the cells it is in conflict with (the Bowyer-Watson
// cavity, star-shaped from it) and joins their boundary; the builder (builder.hpp), its
// parallel passes (parallel.cpp) and the validator (validate.cpp) are written once over
// this concept.
//
// - Delaunay (InSphere3): the point is inside the cell's circumsphere.
// - Regular (PowerTest3, seed 000): the weighted point has negative power distance to the
//   sphere orthogonal to the cell's weighted vertices. A point can then be in conflict with
//   no cell (it is hidden: the insertion makes no cell), and a cavity can take every cell
//   of a vertex, which is hidden from then on.
//
// Both resolve zeros by the same lexicographic perturbation of the lifted coordinate, so
// with equal weights the two give the same triangulation, cell for cell.
#pragma once

#include <concepts>
#include <cstdint>

#include "tessera/core.hpp"
#include "tessera/predicates.hpp"

namespace tessera {

// C(weights) is made from the per-vertex weights in the builder's numbering (nullptr for
// a test without them). in_conflict(a, b, c, d, p, ids, v): whether the point p of vertex
// v is in conflict with the positively oriented cell a b c d of vertices ids[0..3]
// (finite, the apex of dimension 2 possibly among them); never undecided (perturbed).
// duplicate(v, w): whether v, at the same point as vertex w, is merged onto it (otherwise
// the test decides which of them is hidden). kHides: whether points can be hidden.
template <class C>
concept ConflictTest3 = std::constructible_from<C, const double*> &&
                        requires(const C& c, const double* q, const std::uint32_t* ids, std::uint32_t v) {
                          { C::kHides } -> std::convertible_to<bool>;
                          { c.in_conflict(q, q, q, q, q, ids, v) } -> std::same_as<bool>;
                          { c.duplicate(v, v) } -> std::same_as<bool>;
                        };

struct InSphere3 {
  static constexpr bool kHides = false;
  explicit InSphere3(const double* = nullptr) {}
  // Every coordinate an integer, and the differences on each axis below 2^9 (integer
  // grids): the plain determinant is exact, no filter is needed (set by the builder).
  bool small_integers = false;
  [[gnu::always_inline]] bool in_conflict(const double* a, const double* b, const double* c, const double* d,
                                          const double* p, const std::uint32_t*, std::uint32_t) const {
    if (small_integers) {
      const double det = insphere_determinant(a, b, c, d, p);
      return det != 0.0 ? det > 0.0 : detail::insphere_perturbed(a, b, c, d, p) > 0;
    }
    return insphere_sos(a, b, c, d, p) > 0;
  }
  bool duplicate(std::uint32_t, std::uint32_t) const { return true; }
};

struct PowerTest3 {
  static constexpr bool kHides = true;
  explicit PowerTest3(const double* weights) : weights_(weights) {}
  // The apex of dimension 2 has weight 0: the sphere orthogonal to a planar triangle's
  // weighted vertices and any fourth point off the plane meets the plane in the triangle's
  // orthogonal circle, so the apex's weight does not change the sign for points on the
  // plane (as its position does not for in-sphere tests, delaunay3.cpp).
  double weight(std::uint32_t v) const { return v < kApex ? weights_[v] : 0.0; }
  bool in_conflict(const double* a, const double* b, const double* c, const double* d, const double* p,
                   const std::uint32_t* ids, std::uint32_t v) const {
    return power_test3d_sos(a, weight(ids[0]), b, weight(ids[1]), c, weight(ids[2]), d, weight(ids[3]), p,
                            weight(v)) > 0;
  }
  bool duplicate(std::uint32_t v, std::uint32_t w) const { return weights_[v] == weights_[w]; }

private:
  const double* weights_;
};

}  // namespace tessera
