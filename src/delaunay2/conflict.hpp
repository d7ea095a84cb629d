// The conflict test: the one geometric decision in which the triangulations of the 2D
// engine differ (the 3D engine's src/delaunay3/conflict.hpp, one dimension down). A new
// point destroys the triangles it is in conflict with and joins their boundary; the
// builder (builder.hpp) and the validator (validate.cpp) are written once over it.
//
// - Delaunay (InCircle2): the point is inside the triangle's circumcircle.
// - Regular (PowerTest2, seed 000): the weighted point has negative power distance to the
//   circle orthogonal to the triangle's weighted vertices; a point can then be hidden.
//
// Both resolve zeros by the same lexicographic perturbation of the lifted coordinate, so
// with equal weights the two give the same triangulation, triangle for triangle.
#pragma once

#include <concepts>
#include <cstdint>

#include "tessera/core.hpp"
#include "tessera/predicates.hpp"

namespace tessera {

// C(weights) is made from the per-vertex weights in the builder's numbering (nullptr for
// a test without them). in_conflict(a, b, c, p, ids, v): whether the point p of vertex v is
// in conflict with the counter-clockwise triangle a b c of vertices ids[0..2]; never
// undecided (perturbed). duplicate(v, w): whether v, at the same point as vertex w, is
// merged onto it (otherwise the test decides which of them is hidden). kHides: whether
// points can be hidden.
template <class C>
concept ConflictTest2 = std::constructible_from<C, const double*> &&
                        requires(const C& c, const double* q, const std::uint32_t* ids, std::uint32_t v) {
                          { C::kHides } -> std::convertible_to<bool>;
                          { c.in_conflict(q, q, q, q, ids, v) } -> std::same_as<bool>;
                          { c.duplicate(v, v) } -> std::same_as<bool>;
                        };

struct InCircle2 {
  static constexpr bool kHides = false;
  explicit InCircle2(const double* = nullptr) {}
  bool in_conflict(const double* a, const double* b, const double* c, const double* p, const std::uint32_t*,
                   std::uint32_t) const {
    return incircle_sos(a, b, c, p) > 0;
  }
  bool duplicate(std::uint32_t, std::uint32_t) const { return true; }
};

struct PowerTest2 {
  static constexpr bool kHides = true;
  explicit PowerTest2(const double* weights) : weights_(weights) {}
  bool in_conflict(const double* a, const double* b, const double* c, const double* p, const std::uint32_t* ids,
                   std::uint32_t v) const {
    return power_test2d_sos(a, weights_[ids[0]], b, weights_[ids[1]], c, weights_[ids[2]], p, weights_[v]) > 0;
  }
  bool duplicate(std::uint32_t v, std::uint32_t w) const { return weights_[v] == weights_[w]; }

private:
  const double* weights_;
};

}  // namespace tessera
