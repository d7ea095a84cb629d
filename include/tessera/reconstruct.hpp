// Reconstruction of curves and surfaces from points sampled on them, by Voronoi filtering
// (seed 004; Amenta, Bern and Eppstein; Dey and Kumar).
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

}  // namespace tessera
