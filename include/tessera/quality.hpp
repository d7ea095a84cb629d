// The optimality criteria of triangulations (seed 003, Chapter III): the quantities that the
// Delaunay triangulation of a point set optimises among all its triangulations, for any
// triangulation: ours, or another program's read from a file.
//
// Proved optimal at the Delaunay triangulation (seed 003 and its references):
//   largest   the minimum angle; the sorted angle vector, lexicographically (increasing);
//             the sum of inradii (Lambert); the Voronoi functional
//             sum Area * (a^2 + b^2 + c^2 - 4 R^2)
//   smallest  the sorted circumradii, lexicographically (increasing, Theorem 3); the sum of
//             R^a (a > 0); the harmonic index sum (a^2 + b^2 + c^2) / Area (Musin); Rajan's
//             sum (a^2 + b^2 + c^2) * Area (the edge lengths squared, weighted by the areas
//             around them); the CircumRadii-Area functional sum R^alpha * Area for alpha = 1
//             and 2 (conjectured for all alpha >= 1, false below 1); the largest smallest
//             enclosing circle of a triangle (seed 001)
//   smallest, conjectured (Musin): the D functional sum |centroid - circumcenter|^2 * Area
// and Rippa's roughness sum Area * |grad f|^2 of the linear interpolant of given heights,
// smallest at the Delaunay triangulation whatever the heights.
//
// Measures are computed in double from the coordinates (they are constructions, not
// decisions). Triangles are counter-clockwise vertex triples indexing xy (x0, y0, x1, ...).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace tessera {

class Delaunay2;

struct TriangulationQuality {
  std::size_t triangles = 0;
  // Angles in degrees: the smallest, the largest, and all of them increasing.
  double min_angle = 0.0, max_angle = 0.0;
  std::vector<double> angles;
  // Circumradii, increasing; radius-edge ratios R / (shortest edge), increasing.
  std::vector<double> circumradii;
  std::vector<double> radius_edge_ratios;
  double sum_circumradii = 0.0;  // sum R (the functional R_a for a = 1)
  double sum_inradii = 0.0;
  double harmonic_index = 0.0;
  double rajan = 0.0;
  double voronoi_functional = 0.0;
  double d_functional = 0.0;
  double cra1 = 0.0, cra2 = 0.0;         // sum R * Area, sum R^2 * Area
  double max_enclosing_radius = 0.0;     // the largest smallest-enclosing-circle radius
  double area = 0.0;                     // of all triangles
};

// Throws InputError for an index out of range or a triangle that is not counter-clockwise
// (orient2d, exactly).
TriangulationQuality triangulation_quality(std::span<const double> xy, std::span<const std::uint32_t> triangles);
TriangulationQuality triangulation_quality(const Delaunay2& dt);

// sum R^a over the triangles.
double circumradius_power_sum(std::span<const double> xy, std::span<const std::uint32_t> triangles, double a);
// The CircumRadii-Area functional sum R^alpha * Area.
double cra_functional(std::span<const double> xy, std::span<const std::uint32_t> triangles, double alpha);
// Rippa's roughness of the linear interpolant of z (one value per point): sum Area |grad|^2.
double roughness(std::span<const double> xy, std::span<const std::uint32_t> triangles, std::span<const double> z);

// In d dimensions (1 to 12; by default 3): the largest smallest-enclosing-ball radius of the
// simplices (d + 1 point indices each into the coordinates, d per point: x0, y0, z0, x1, ...),
// the measure the Delaunay triangulation minimises in every dimension (Rajan; seed 001).
// Throws InputError for an index out of range or another dimension.
double max_enclosing_radius(std::span<const double> coordinates, std::span<const std::uint32_t> simplices,
                            int dimension = 3);

// Lexicographic comparison of two sequences: -1 if a comes first, 0 if equal, +1 after;
// values closer than `tolerance` (relative) count as equal.
int compare_lexicographic(std::span<const double> a, std::span<const double> b, double tolerance = 1e-12);

}  // namespace tessera
