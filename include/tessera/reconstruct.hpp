// Reconstruction of curves and surfaces from points sampled on them, by Voronoi filtering
// (seed 004; Amenta, Bern and Eppstein; Dey and Kumar; Amenta, Choi, Dey and Leekha).
//
// Curves in the plane. Both methods keep a subset of the Delaunay edges, decided exactly:
//   crust     an edge pq is kept when some circle through p and q holds no sample and
//             neither Voronoi vertex of pq's own two triangles inside: Gold and Snoeyink's
//             one-step test of the crust of Amenta, Bern and Eppstein (the Delaunay edges of
//             the samples and all the Voronoi vertices that join two samples), one exact
//             predicate per edge (crust_edge_sign). It keeps every edge that crust keeps,
//             and the same edges on the epsilon-samples below; on sparse or noisy samples it
//             can keep an edge whose circles all hold some farther Voronoi vertex.
//   nn-crust  each sample p keeps the edge to its nearest neighbour q and the edge to its
//             nearest neighbour r with angle qpr at least 90 degrees (Dey and Kumar).
// On an epsilon-sample of closed smooth curves (every point of a curve has a sample within
// epsilon times its local feature size: epsilon < 0.25 for the crust, < 1/3 for the
// nn-crust) the result is exactly the polygons through the samples in their order along
// the curves. Elsewhere (noise, corners, open curves, undersampling) it is whatever the rule
// gives, returned as paths between the vertices of degree other than two, and counted.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "tessera/proximity.hpp"

namespace tessera {

class Delaunay2;
class Delaunay3;

enum class CurveMethod { crust, nn_crust };
// "crust", "nn-crust".
std::optional<CurveMethod> parse_curve_method(std::string_view name);
std::string_view curve_method_name(CurveMethod method);

// A curve as vertex ids (the triangulation's: input indices, duplicates merged onto their
// first occurrence). Closed: the last vertex joins the first; it starts at its smallest id
// and runs counter-clockwise. Open: from the smaller end id.
struct Polyline {
  std::vector<std::uint32_t> vertices;
  bool closed = false;
};

struct CurveReconstruction {
  std::vector<Edge> edges;       // the kept edges, sorted
  std::vector<Polyline> curves;  // closed ones first, each list by its first vertex
  // Vertices on no kept edge, on one (curve ends), and on more than two (where a curve
  // branches: never on an epsilon-sample of closed curves).
  std::size_t isolated_vertices = 0, end_vertices = 0, branch_vertices = 0;
};

CurveReconstruction reconstruct_curve(const Delaunay2& dt, CurveMethod method = CurveMethod::crust);

// The curves through kept edges: maximal paths between vertices whose degree is not two,
// and the cycles of degree-two vertices. `points`: x, y per vertex id (the cycles are
// oriented by them).
std::vector<Polyline> assemble_curves(std::span<const Edge> edges, std::span<const double> points);

// ---- Surfaces in space (seed 004: Amenta, Choi, Dey and Leekha's cocone).
//
// The Voronoi cell of a sample p on a smooth surface is long and thin along the normal: its
// farthest vertex, the pole p+, gives the normal's direction (the pole vector p+ - p; for a
// sample on the convex hull, whose cell is unbounded, the mean of the outward normals of its
// hull triangles). The cocone of p is the part of its cell within an angle theta of the plane
// normal to the pole vector. The cocone triangles are the Delaunay triangles whose dual
// Voronoi edge meets the cocones of all three vertices; on a dense sample they lie close to
// the surface. Constructions (circumcentres, angles) are in double: they choose candidates;
// what follows is combinatorial and exact, so the result is always a valid closed manifold.

// Per sample (vertex id; merged duplicates and removed ids get NaN): the pole, the unit pole
// vector (the normal up to sign), and the pole's distance (infinite on the convex hull).
struct Poles {
  std::vector<double> pole;    // 3 per id (NaN on the hull: at infinity)
  std::vector<double> normal;  // 3 per id, unit
  std::vector<double> radius;  // per id
};
Poles poles(const Delaunay3& dt);

struct SurfaceOptions {
  double cocone_angle = 0.39269908169872414;  // theta, radians (pi / 8, the papers' choice)
};

// The surface: vertex copies (pinched vertices split, as AlphaComplex::manifold_boundary
// splits them), and triangles over them, each oriented counter-clockwise seen from outside.
struct SurfaceReconstruction {
  std::vector<std::uint32_t> triangles;  // 3 copy indices each
  std::vector<std::uint32_t> copies;     // the vertex id of each copy
  std::size_t candidates = 0;            // cocone triangles
  std::size_t pruned = 0;                // of those, removed at sharp edges
  std::size_t split_edges = 0, split_vertices = 0, non_manifold = 0;
  std::size_t samples_on_surface = 0, samples = 0;
};

// Cocone: the cocone triangles, pruned at sharp edges (whose triangles around them leave a
// gap wider than 3 pi / 2; a free edge stays, since pruning it would unravel a hole's rim),
// then the outer boundary of what they
// enclose: the tetrahedra reached from outside the convex hull without crossing a kept
// triangle are outside, the others solid, and the surface is the solid's boundary, a closed
// oriented 2-manifold. For closed surfaces: where the cocone triangles leave a hole, the
// outside floods in and that part is lost (tight and bound cocone, which handle holes and
// open scans, are not built yet). Needs dimension() == 3 (else the result is empty).
SurfaceReconstruction cocone(const Delaunay3& dt, const SurfaceOptions& options = {});

}  // namespace tessera
