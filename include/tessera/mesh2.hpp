// Quality mesh generation on a Cdt2: Delaunay refinement (Ruppert; Shewchuk's Triangle;
// seed 002) and conforming Delaunay triangulation.
//
// Rules, applied until nothing applies (or a Steiner budget, if set, is spent):
//   1. a subsegment whose diametral circle holds a vertex of an adjacent domain triangle
//      (it is "encroached") is split: at its midpoint, or, when exactly one endpoint was a
//      vertex before refinement, at the power-of-two distance from it nearest to half its
//      length (concentric shells, which keep small input angles from cascading);
//   2. a bad triangle (smallest angle below the bound, or area above the limit that applies)
//      gets its circumcenter inserted, or, for a small angle, Üngör's off-center when that is
//      nearer its shortest edge, unless the point encroaches a subsegment: then those
//      subsegments are split instead (rule 1). Bad triangles are taken shortest edge first
//      (Triangle's order).
// A split point is rounded, so it may lie an ulp off its segment: the subsegment is then
// re-routed through it (the triangles stay positively oriented under exact predicates, and
// the sliver between the point and the old line joins the other side).
// Triangles that cannot be improved are left alone and reported: an angle between two input
// segments smaller than the bound, and "seditious" edges (Shewchuk): a shortest edge joining
// two segments that meet at a small input angle, on the same concentric shell around the
// apex.
// The refinement floor makes it terminate for every angle bound in [0, 60] and every input,
// with no budget: no point (circumcenter, off-center, split point) goes in nearer to a vertex
// than a fraction of a local size field that is bounded below by a positive 1-Lipschitz
// function, so the vertices pack and their number is bounded (Ruppert's and Shewchuk's
// insertion-radius argument, with lfs replaced by that size field). Area-driven points are
// exempt (a triangle of area above A has a circumradius of at least 0.877 sqrt(A)).
// Constructions (circumcenters, split points) are computed in double; whether to insert them
// and where is decided by exact predicates (orient2d, incircle_sos, dot_sign2d).
// The angle bound: up to 34 degrees, one pass; the size field is the input's local feature
// size estimate (shortest edge and smallest altitude at each input vertex of the CDT) and
// the floor 1/4096 of it, a safeguard that does not change the meshes of ordinary inputs
// (those without input angles below the bound reach 34 with no bad triangle left; the
// angle guarantee itself is proven up to about 20.7). Above 34 degrees, a second pass
// starts from the 34 degree mesh: its edge lengths are the size field, the floor a quarter
// of them, and a point that would make a triangle with an angle below 34 is not inserted.
// So a bound above 34 ends with at most a constant times the vertices of the 34 degree mesh
// (about 1.1 to 1.5 times on the test inputs), never a smaller angle than that mesh, and
// the triangles below the bound listed in MeshReport::remaining, with the reason (the
// floor, or the 34 degree guard, "beyond what refinement can guarantee").
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "tessera/cdt2.hpp"

namespace tessera {

struct MeshOptions {
  double min_angle = 20.0;  // degrees, at most 60; 0: no angle bound
  double max_area = -1.0;   // <= 0: no global limit
  // Per-region limits (Region2::max_area) apply when set; `max_area_at`, if given, is a
  // size function: the largest area wanted for a triangle whose centroid is at (x, y)
  // (<= 0 there: no limit).
  std::function<double(double x, double y)> max_area_at;
  // Steiner point budget; not needed for termination (the refinement floor above).
  std::size_t max_steiner = std::numeric_limits<std::size_t>::max();
  // Which subsegments may be split (Triangle's -Y and -YY): all; none on the boundary (a
  // constrained edge with the domain on one side only); none. A circumcenter that encroaches
  // only subsegments that may not be split is inserted anyway (as Triangle does); one beyond
  // such a subsegment leaves its triangle bad, reported.
  enum class SegmentSplits { all, interior_only, none };
  SegmentSplits segment_splits = SegmentSplits::all;
  // Conforming Delaunay instead of quality: split subsegments (both sides, domain or not)
  // until every one is a Gabriel edge; no triangle is split and the other options are unused.
  bool conforming = false;
};

// Histograms of the domain's triangles (Triangle's -V statistics).
struct MeshQuality {
  std::size_t triangles = 0;
  double min_angle = 0.0, max_angle = 0.0;  // degrees, over all triangles
  double max_radius_edge = 0.0;             // circumradius / shortest edge (>= 1/sqrt(3))
  double area = 0.0;
  std::vector<std::size_t> angle_histogram;  // every angle, bins of 10 degrees: [0,10) .. [170,180]
  // Radius-edge ratios: bins with upper bounds kRadiusEdgeBins, the last open.
  static constexpr double kRadiusEdgeBins[] = {0.6, 0.7, 0.8, 1.0, 1.5, 2.0, 5.0, 10.0, 100.0};
  std::vector<std::size_t> radius_edge_histogram;
};
MeshQuality mesh_quality(const Cdt2& cdt);

// A triangle still bad after refinement, and why.
struct BadTriangle {
  std::uint32_t vertices[3] = {kNone, kNone, kNone};
  double min_angle = 0.0;  // degrees
  double area = 0.0;
  std::string reason;      // e.g. "angle 0.01 deg between input segments 3 and 4 at vertex 17"
};

struct MeshReport {
  std::size_t steiner_points = 0;     // vertices added
  std::size_t segment_splits = 0, circumcenters = 0, rejected_circumcenters = 0;
  std::size_t below_floor = 0;        // points not inserted: nearer a vertex than the floor allows
  bool budget_exhausted = false;
  std::vector<BadTriangle> remaining;  // at most 1000 listed; remaining_count counts all
  std::size_t remaining_count = 0;
  std::size_t unsplit_subsegments = 0;  // conforming: subsegments left encroached (budget)
  MeshQuality quality;
};

// Refines the domain of `cdt` (Cdt2::set_domain; hull edges bounding the domain become
// boundary segments). Throws InputError for a min_angle outside [0, 60] or a max_area that is
// not a number.
MeshReport refine(Cdt2& cdt, const MeshOptions& options = {});

// Quality and conforming Delaunay both (Triangle's -q -D): quality refinement as refine()
// with `options` (options.conforming is not read), then the conforming pass, which splits
// the subsegments that quality left encroached from outside the domain, and quality again
// on what that changed, four rounds at most. Without any quality bound (min_angle 0, no
// area limit, no region limit) the conforming pass alone. The report's counts are the
// rounds' sums; its bad triangles those of the last quality round; its quality the final
// mesh's.
MeshReport refine_conforming(Cdt2& cdt, const MeshOptions& options = {});

}  // namespace tessera
