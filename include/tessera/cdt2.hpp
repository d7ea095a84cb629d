// The constrained Delaunay triangulation (CDT) of a planar straight-line graph: points and
// constraint segments between them (seed 002).
//
// Exact: every decision is an exact predicate; the unconstrained edges are locally Delaunay
// under the kernel's lexicographic perturbation (incircle_sos), which for a CDT implies the
// global constrained Delaunay property (every triangle's circumcircle holds no vertex
// visible from its interior; seed 002, the CDT lemma).
//
// The triangles are a Tds2, as in Delaunay2 (tds2.hpp: the picture, the half-edges, the
// infinite vertex, the traversal). Side arrays add what a CDT needs: per half-edge slot the
// input segment a constrained edge belongs to (kNone: unconstrained), per triangle its region
// (-1: outside the domain).
//
// Degenerate input is handled, never rejected:
//   * a point equal to an earlier one is merged onto it (vertex_of_input), as in Delaunay2;
//   * a vertex lying exactly on a segment splits it there (orient2d == 0 and betweenness);
//   * collinear overlapping segments are merged (the overlap is one constrained polyline);
//   * a segment identical to an earlier one, or with equal endpoints, is reported;
//   * crossing segments are split at their intersection, computed in double and inserted as a
//     new vertex; the rounded point need not lie exactly on either segment: both become
//     polylines through it, so the structure is valid whatever the rounding
//     (Cdt2Options::split_crossings = false turns a crossing into an InputError instead).
// Vertex ids: input points keep their index; vertices added later (crossings, refinement)
// get the next ids.
// Vertex attributes (Triangle's .node attributes), if set, are interpolated linearly for the
// vertices added later, as Triangle does: along the edge for a point that splits one (a
// segment split), barycentrically in the triangle holding it otherwise.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "tessera/delaunay2.hpp"

namespace tessera {

struct Cdt2Options {
  // Crossing segments: split at the intersection (true), or InputError naming the pair.
  bool split_crossings = true;
};

// What the construction merged or split: nothing is dropped silently.
struct Cdt2Report {
  struct Merge {
    std::uint32_t segment;  // an input segment...
    std::uint32_t onto;     // ...sharing a collinear piece with this earlier one
    bool whole;             // the entire segment coincides with constrained edges already there
  };
  std::vector<Merge> merged_segments;
  std::vector<std::uint32_t> degenerate_segments;  // both endpoints the same vertex
  struct Crossing {
    std::uint32_t segment_a, segment_b;  // input segments that cross
    std::uint32_t vertex;                // the vertex inserted (or met) at the crossing
  };
  std::vector<Crossing> crossings;
};

// Which triangles form the domain (what triangles() returns and refinement meshes).
enum class DomainRule {
  hull,      // every triangle of the convex hull (Triangle's -c)
  enclosed,  // those enclosed by segments: the ones reachable from outside the hull without
             // crossing a segment are removed (Triangle's -p default)
  even_odd,  // nested polygons: a triangle is inside when the least number of segments crossed
             // on a path from outside the hull to it is odd (holes found automatically)
};
// The rules by name: "hull", "enclosed", "even-odd".
std::optional<DomainRule> parse_domain_rule(std::string_view name);
std::string_view domain_rule_name(DomainRule rule);
std::vector<std::string_view> domain_rule_names();

// A regional attribute and area limit, spread from a seed point up to the segments.
struct Region2 {
  double x = 0.0, y = 0.0;
  double attribute = 0.0;
  double max_area = -1.0;  // <= 0: no limit of its own (Triangle's convention for negative)
};

struct Domain2 {
  DomainRule rule = DomainRule::enclosed;
  std::vector<double> holes;     // hole seed points, x, y interleaved: the triangles reached
                                 // from a seed without crossing a segment are removed
  std::vector<Region2> regions;  // applied in order (a later seed overrides an earlier one)
};

class Cdt2 {
public:
  Cdt2() = default;
  // Points (x0, y0, x1, ...) and segments (pairs of point indices). `segment_markers` is empty
  // or one boundary marker per segment (Triangle's .poly markers), carried to the edges and
  // vertices that come from it. Throws InputError for coordinates outside the kernel's range,
  // a segment index out of range, or (split_crossings false) two crossing segments.
  Cdt2(std::span<const double> xy, std::span<const std::uint32_t> segments,
       std::span<const int> segment_markers = {}, const Cdt2Options& options = {});

  // Sets `count` attributes per input point (values: count * input_size(), point by point).
  // Vertices already added (at crossings) get them interpolated along their input segment;
  // later ones as they are inserted. Throws InputError for a wrong number of values or one
  // that is not finite, std::logic_error once Steiner points off the segments were inserted.
  void set_vertex_attributes(std::size_t count, std::span<const double> values);
  std::size_t attribute_count() const noexcept { return attribute_count_; }
  // attribute_count() values per vertex, for every vertex (point_count()).
  std::span<const double> vertex_attributes() const noexcept { return attributes_; }

  // Classifies the triangles (the default after construction is DomainRule::hull with no
  // holes). Throws InputError if a hole or region seed lies outside the convex hull.
  void set_domain(const Domain2& domain);
  const Domain2& domain() const noexcept { return domain_; }

  std::size_t input_size() const noexcept { return input_points_; }
  std::size_t segment_count() const noexcept { return segments_.size() / 2; }
  // All vertices so far, inputs first (merged duplicates stay as unused ids).
  std::size_t point_count() const noexcept { return points_.size() / 2; }
  std::span<const double> points() const noexcept { return points_; }
  std::span<const std::uint32_t> vertex_of_input() const noexcept { return vertex_of_input_; }
  std::span<const std::uint32_t> input_segments() const noexcept { return segments_; }
  // -1 without points, 0 all equal, 1 collinear (no triangles), 2 otherwise.
  int dimension() const noexcept { return dimension_; }
  const Cdt2Report& report() const noexcept { return report_; }

  // The domain's triangles, counter-clockwise.
  std::vector<std::uint32_t> triangles() const;
  // Per domain triangle (triangles() order): the domain triangle across edge i or kNone.
  std::vector<std::uint32_t> neighbors() const;
  // Per domain triangle: its regional attribute (0 outside every region).
  std::vector<double> triangle_attributes() const;
  // Every constrained edge once (a, b pairs), and its boundary marker (the marker of the
  // segment it comes from; 1 for hull edges made boundaries by refinement, 0 without markers).
  std::vector<std::uint32_t> constrained_edges() const;
  std::vector<int> constrained_edge_markers() const;
  // Per vertex: the marker of a segment through it (the first one), else 0; 1 for vertices
  // on the convex hull without segment markers (as Triangle writes them).
  std::vector<int> vertex_markers() const;
  std::size_t triangle_count() const;  // of the domain

  // Inserts a vertex (a Steiner point) exactly; a point on a constrained edge splits it.
  // Returns its id (an existing vertex at that point is returned instead). Throws InputError
  // for a point that is not finite or outside the kernel's range together with the others.
  std::uint32_t insert(double x, double y);

  // All triangles, infinite and free slots included (tds2.hpp); empty below dimension 2.
  const Tds2& tds() const noexcept { return tds_; }
  // Dimension 2: a triangle slot having vertex v, kNone if v is no vertex (a merged
  // duplicate); where the traversal around v starts (Tds2::for_each_edge_from).
  std::uint32_t cell_of(std::uint32_t v) const noexcept {
    return dimension_ == 2 && v < vertex_tri_.size() && vertex_of_input_[v] == v ? vertex_tri_[v] : kNone;
  }
  // Constraint id of the hull edges that refinement turns into boundaries.
  static constexpr std::uint32_t kHullSegment = 0xFFFFFFFEu;
  // Per half-edge slot 3t+i: the input segment the edge belongs to, kHullSegment, or kNone.
  std::span<const std::uint32_t> raw_constraints() const noexcept { return constraint_; }
  // Per triangle slot: -1 outside the domain, 0 in it outside every region, k for region k-1.
  std::span<const std::int32_t> raw_regions() const noexcept { return region_; }
  // Per vertex: the input segment it was inserted on (kNone for input points and free ones).
  std::span<const std::uint32_t> raw_vertex_segments() const noexcept { return vertex_segment_; }
  // Whether (x, y) lies within the kernel's range together with the points.
  bool in_range(double x, double y) const;

private:
  friend struct Cdt2Kernel;
  friend struct Cdt2Refiner;
  void build(std::vector<double> xy);
  Cdt2Options options_;
  std::size_t input_points_ = 0;
  std::vector<double> points_;
  std::vector<std::uint32_t> vertex_of_input_;
  std::vector<std::uint32_t> segments_;
  std::vector<int> segment_markers_;
  Tds2 tds_;
  std::vector<std::uint32_t> constraint_;
  std::vector<std::int32_t> region_;
  std::vector<std::uint32_t> vertex_tri_;      // one triangle slot per vertex (kNone if unused)
  std::vector<std::uint32_t> vertex_segment_;  // see raw_vertex_segments()
  std::size_t attribute_count_ = 0;
  std::vector<double> attributes_;             // attribute_count_ per vertex
  std::uint32_t last_slot_ = 0;  // near the last change: where walks start
  Domain2 domain_{DomainRule::hull, {}, {}};
  Cdt2Report report_;
  int dimension_ = -1;
  double smallest_magnitude_ = 0.0, largest_magnitude_ = 0.0;
};

// Checks a CDT exactly: orientation, neighbour symmetry, constraint marks on both half-edges,
// every input segment present as a chain of constrained edges (through vertices exactly on
// it, or through the vertices inserted at crossings and by refinement), every unconstrained
// edge locally Delaunay (incircle_sos), a convex hull, the Euler count f = 2n - 2 - k, every
// input point a vertex or merged onto an equal one, and every domain triangle's neighbour
// across an unconstrained edge in the same region.
Validation validate(const Cdt2& cdt);

}  // namespace tessera
