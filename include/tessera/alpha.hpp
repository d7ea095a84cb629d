// Alpha complexes and alpha shapes of points and weighted points in the plane and in space
// (Edelsbrunner, Kirkpatrick and Seidel 1983; Edelsbrunner and Mücke 1994; seeds 002, 004).
//
// Every simplex of a Delaunay (or regular) triangulation has a critical value alpha^2: the
// squared radius of the smallest sphere orthogonal to its vertices' balls (a weighted point
// (p, w) is the ball of centre p and squared radius w; unweighted points have w = 0) that no
// other weighted point is inside, if its own smallest orthogonal sphere is empty (the
// simplex is "Gabriel", unattached), and otherwise the smallest value among its cofacets
// (it is "attached"). The alpha complex at alpha^2 = a is the set of simplices whose value is
// at most a; the filtration lists every simplex in increasing value, ties broken by
// dimension, then by index, so every face comes before its cofaces. Values are squared
// radii, and with weights they can be negative. This is GUDHI's AlphaComplex and CGAL's
// Alpha_shape_2/3 in GENERAL mode (alpha_min of Gabriel simplices, alpha_mid otherwise).
//
// Exact: every decision (attached or not, the order of two values, a value against a given
// alpha^2) is an exact comparison of the rational numbers involved, computed with the
// kernel's floating-point expansions when the double filter cannot tell. values() reports
// each value as a double never below the exact value and never above the next larger
// critical value's report, so classify(s, values()[s]) includes s, and equal values are
// reported as equal doubles.
//
// Shapes (CGAL's classification): at alpha^2 = a a top-dimensional simplex is INTERIOR if
// its value is at most a and EXTERIOR otherwise; a lower-dimensional simplex is INTERIOR if
// every top simplex around it is interior (and it is not on the convex hull), REGULAR if it
// is on the boundary of the interior (some top simplex around it is interior; GENERAL mode:
// some cofacet is in the complex), SINGULAR if it is in the complex with no cofacet in it
// (GENERAL mode only), and EXTERIOR otherwise. In REGULARIZED mode only the top simplices
// count: the shape is the closure of the interior ones.
//
// Degenerate input is a valid result: points on a plane in space give the complex of their
// planar triangulation (dimension 2), points on a line a chain of edges (dimension 1), one
// point a vertex. Hidden weighted points are in no simplex.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "tessera/core.hpp"

namespace tessera {

class Delaunay2;
class Delaunay3;
class Regular2;
class Regular3;

class AlphaComplex;
namespace detail {
struct AlphaSimplex;
void alpha_prepare(AlphaComplex& ac, std::span<const double> points, std::span<const double> weights,
                   int ambient, int dimension);
}  // namespace detail

enum class AlphaMode : std::uint8_t { general, regularized };
enum class AlphaClass : std::uint8_t { exterior, singular, regular, interior };

// One pair of the persistence diagram of the alpha filtration: a class of homology in
// `dimension` born when simplex `birth_simplex` enters (at alpha^2 = birth) and dying when
// `death_simplex` does (death; +infinity and kNone for the one essential class).
struct PersistencePair {
  int dimension = 0;
  double birth = 0.0, death = std::numeric_limits<double>::infinity();
  std::uint32_t birth_simplex = kNone, death_simplex = kNone;  // global ids (AlphaComplex::offset)
};

// The boundary of an alpha shape: facets of dimension() - 1 (2D: edges, each directed with
// the interior on its left; 3D: triangles, counter-clockwise seen from outside) that are
// REGULAR, then, in GENERAL mode, the SINGULAR ones (in no interior cell: their orientation
// means nothing) and the lower-dimensional singular simplices.
struct AlphaBoundary {
  std::vector<std::uint32_t> facets;          // dimension() input ids each
  std::size_t regular_facets = 0;             // the first ones in facets
  std::vector<std::uint32_t> singular_edges;  // 3D, GENERAL: 2 ids each
  std::vector<std::uint32_t> singular_vertices;
  // Facets of the boundary that are not a 2-manifold there (3D: edges with more than two
  // boundary triangles; 2D: vertices with more than two boundary edges), for the report.
  std::size_t non_manifold = 0;
  // Vertices of the triangulation on the boundary (or on a singular simplex), and inside.
  std::size_t vertices_on_boundary = 0, vertices_inside = 0;
  // manifold_boundary only: facets refer to these vertices (an input id each; a pinched
  // vertex has a copy per fan of triangles, 2D per pair of edges), and how many input
  // edges (3D) and vertices were split into copies.
  std::vector<std::uint32_t> copies;
  std::size_t split_edges = 0, split_vertices = 0;
};

// The union of the balls B_i = (p_i, sqrt(w_i + alpha^2)) (Edelsbrunner 1995, "The union of
// balls and its dual shape"): in space its volume and boundary area, in the plane its area
// and perimeter (in `volume` and `area`). Per input point, the exposed part of its sphere
// (circle) and the volume (area) of its ball inside its power cell, which partition the
// union; zero for points whose ball is covered by the others.
struct UnionOfBalls {
  double volume = 0.0, area = 0.0;
  std::vector<double> ball_volume, ball_area;
};

// The alpha complex of a triangulation: it copies what it needs, so the triangulation may go.
class AlphaComplex {
public:
  AlphaComplex() = default;
  explicit AlphaComplex(const Delaunay2& dt);
  explicit AlphaComplex(const Delaunay3& dt);
  explicit AlphaComplex(const Regular2& rt);
  explicit AlphaComplex(const Regular3& rt);

  // Of the complex: 3 in space, 2 in the plane or for coplanar points in space, 1 for
  // collinear points, 0 for one point, -1 for none.
  int dimension() const noexcept { return dimension_; }
  int ambient_dimension() const noexcept { return ambient_; }
  bool weighted() const noexcept { return !weights_.empty(); }

  // The k-simplices (0 <= k <= dimension()): k + 1 input ids each. Vertices in the order
  // the triangulation's cells meet them (coherent in space); in space, edges by their
  // vertices' indices (smaller first); facets of the top simplices oriented as boundary
  // facets of the first top simplex they were met in (3D: counter-clockwise seen from it,
  // 2D: it on their left); top simplices positively oriented (3D) or counter-clockwise (2D).
  std::size_t count(int k) const noexcept { return k >= 0 && k <= dimension_ ? counts_[k] : 0; }
  std::span<const std::uint32_t> simplices(int k) const noexcept;
  // Their critical values alpha^2, as reported doubles (see above).
  std::span<const double> values(int k) const noexcept;
  // Whether each k-simplex (k < dimension()) is attached (not Gabriel): its value is a
  // cofacet's, not its own sphere's.
  bool attached(int k, std::uint32_t index) const;
  // Whether each k-simplex (k < dimension()) is on the convex hull.
  bool on_hull(int k, std::uint32_t index) const;

  // All simplices, as global ids offset(k) + index, in filtration order.
  std::span<const std::uint32_t> filtration() const noexcept { return filtration_; }
  std::size_t offset(int k) const noexcept { return offsets_[k]; }
  std::size_t size() const noexcept { return filtration_.size(); }
  // The dimension and index of a global id.
  std::array<std::uint32_t, 2> simplex_of(std::uint32_t global) const;

  // ---- Shapes. Every comparison with `alpha2` (a squared radius) is exact.
  AlphaClass classify(int k, std::uint32_t index, double alpha2, AlphaMode mode = AlphaMode::general) const;
  // The distinct values at which the shape changes: GENERAL, every top simplex's value and
  // every Gabriel simplex's own; REGULARIZED, the top simplices' values. Increasing.
  std::vector<double> spectrum(AlphaMode mode = AlphaMode::general) const;
  // The number of connected components of the interior top simplices at alpha2, two being
  // connected when they share a facet (CGAL's number_of_solid_components).
  std::size_t solid_components(double alpha2) const;
  // The smallest alpha^2 at which every vertex is in an interior top simplex (CGAL's
  // find_alpha_solid); +infinity when some vertex is in none (a dimension-deficient complex
  // has none).
  double alpha_solid() const;
  // The smallest value of the spectrum (in `mode`) that is at least alpha_solid() and at
  // which at most `components` solid components remain; +infinity when none is. Throws
  // std::invalid_argument for components < 1.
  double optimal_alpha(std::size_t components = 1, AlphaMode mode = AlphaMode::general) const;
  // CGAL's find_optimal_alpha step for step: from alpha_solid, a binary search of the
  // spectrum that assumes the count of solid components never grows with alpha. It does
  // grow at times (a new top simplex meeting the others only at an edge or a vertex), and
  // then this can be larger than optimal_alpha(); for comparisons with CGAL.
  double optimal_alpha_by_bisection(std::size_t components = 1, AlphaMode mode = AlphaMode::general) const;
  // The boundary of the shape at alpha2.
  AlphaBoundary boundary(double alpha2, AlphaMode mode = AlphaMode::general) const;
  // The boundary of the solid part (REGULARIZED) at alpha2 as a closed 2-manifold (2D: a
  // set of disjoint closed polygons), oriented as boundary() orients it: where the solid
  // pinches, an edge of 2k boundary triangles is split into k edges, pairing the two
  // triangles of each solid wedge around it, and a vertex gets one copy per fan of
  // triangles (2D: per pair of boundary edges at it), so that every edge has two
  // triangles and every vertex one fan. facets index copies; vertices_on_boundary counts
  // input points.
  AlphaBoundary manifold_boundary(double alpha2) const;

  // ---- The union of balls at alpha2 (weighted points: alpha2 = 0 gives the balls of
  // squared radius w, the van der Waals body of a molecule; unweighted: the balls of
  // radius sqrt(alpha2)). Which intersections count is exact: the simplices of the complex
  // at alpha2 (its nerve), and the measure is the short inclusion-exclusion over them: per
  // sphere, the caps, two-cap lenses and three-cap triangles cut by its edges, triangles
  // and tetrahedra (their areas by Gauss-Bonnet, their vector areas by Stokes; the volume
  // by the divergence theorem). The per-ball volumes are computed apart, from the power
  // faces; their sum equals `volume` up to rounding. Needs dimension() == ambient or less
  // (coplanar balls in space are fine); empty for an empty complex. Throws
  // std::invalid_argument for a NaN alpha2.
  UnionOfBalls union_of_balls(double alpha2 = 0.0) const;

  // ---- Persistence (Z/2 coefficients: subcomplexes of the plane and of space have no
  // torsion, so any field gives the same diagram). keep_zero_length keeps every pair;
  // otherwise pairs whose birth and death values are exactly equal are left out, and those
  // with death - birth (as reported doubles) at most min_persistence. Sorted by dimension,
  // then birth, death.
  std::vector<PersistencePair> persistence(double min_persistence = 0.0, bool keep_zero_length = false) const;
  // Betti numbers b0, b1, b2 of the complex at alpha2.
  std::array<std::size_t, 3> betti(double alpha2) const;

  // ---- The values as exact numbers, for tests and the front ends: the sign of
  // value(global a) - value(global b), and of value(global a) - alpha2.
  int compare(std::uint32_t a, std::uint32_t b) const;
  int compare(std::uint32_t a, double alpha2) const;

private:
  template <int K, int D>
  friend struct AlphaBuilder;
  friend void detail::alpha_prepare(AlphaComplex& ac, std::span<const double> points,
                                    std::span<const double> weights, int ambient, int dimension);
  // Whether simplex `global`'s value is at most alpha2.
  bool included(std::uint32_t global, double alpha2) const;
  detail::AlphaSimplex simplex_points(std::uint32_t global) const;
  void finish();

  int dimension_ = -1, ambient_ = 0;
  int scale_ = 0;                   // the points are stored times 2^scale_
  std::vector<double> points_;      // per input id, scaled
  std::vector<double> weights_;     // per input id, scaled by 2^(2 scale_); empty: unweighted
  std::array<std::size_t, 4> counts_{};
  std::array<std::size_t, 5> offsets_{};
  std::array<std::vector<std::uint32_t>, 4> vertices_;  // per dimension
  // Per simplex (global id): whose own sphere gives its value (GENERAL mode), the cofacet
  // simplex of smallest value (alpha_mid), the same over the top simplices only
  // (REGULARIZED), the top simplex of largest value around it (alpha_max; kNone on the
  // hull), and flags.
  std::vector<std::uint32_t> source_, mid_, mid_top_, max_;
  std::vector<std::uint8_t> flags_;
  // Per simplex that is a source: bounds of its exact value (scaled).
  std::vector<double> lower_, upper_;
  // Per simplex: the reported value (unscaled).
  std::vector<double> reported_;
  std::vector<std::uint32_t> filtration_;
  std::vector<std::uint32_t> facet_side_;  // per facet: the top simplex it was listed from (t << 2 | i)
  std::vector<std::uint32_t> neighbors_;  // per top simplex, dimension() + 1 (kNone: hull)
  // Solid components after each top simplex of the filtration enters (in filtration order
  // of the top simplices).
  std::vector<std::uint32_t> top_order_, components_;
};

}  // namespace tessera
