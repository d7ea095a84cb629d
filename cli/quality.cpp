// tessera quality INPUT [--triangles FILE.ele] : the optimality measures of a triangulation
// of the points of INPUT (seed 003; tessera/quality.hpp), ours or another program's.
#include <cmath>
#include <memory>

#include "common.hpp"
#include "tessera/delaunay2.hpp"
#include "tessera/quality.hpp"

namespace tessera::cli {
namespace {

struct QualityOptions {
  InputOptions input;
  std::string triangles;
  std::string stats = "text";
  unsigned threads = 0;
};

// Counts per bin of width `width` from 0 (the last bin takes everything above).
std::vector<double> histogram(const std::vector<double>& values, double width, std::size_t bins) {
  std::vector<double> counts(bins, 0.0);
  for (const double v : values) counts[std::min(bins - 1, static_cast<std::size_t>(std::max(0.0, v / width)))] += 1;
  return counts;
}

int run_quality(const QualityOptions& o) {
  const PointSet points = read_input(o.input);
  const std::vector<double> xy = points.xy();
  std::vector<std::uint32_t> triangles;
  if (o.triangles.empty()) {
    triangles = Delaunay2(xy, Delaunay2Options{.threads = o.threads}).triangles();
  } else {
    triangles = read_ele(o.triangles, points.size()).triangles;
  }
  const TriangulationQuality q = triangulation_quality(xy, triangles);
  Stats stats;
  stats.add("command", "quality").add("input", o.input.path)
      .add("triangulation", o.triangles.empty() ? std::string("Delaunay (tessera)") : o.triangles)
      .add("triangles", q.triangles).add("area", q.area)
      .add("min_angle_degrees", q.min_angle).add("max_angle_degrees", q.max_angle)
      .add("angle_histogram_10_degrees", histogram(q.angles, 10.0, 18))
      .add("max_radius_edge_ratio", q.radius_edge_ratios.empty() ? 0.0 : q.radius_edge_ratios.back())
      .add("radius_edge_histogram_0.25", histogram(q.radius_edge_ratios, 0.25, 12))
      .add("max_circumradius", q.circumradii.empty() ? 0.0 : q.circumradii.back())
      .add("sum_circumradii", q.sum_circumradii).add("sum_inradii", q.sum_inradii)
      .add("harmonic_index", q.harmonic_index).add("rajan", q.rajan)
      .add("voronoi_functional", q.voronoi_functional).add("d_functional", q.d_functional)
      .add("cra_alpha1", q.cra1).add("cra_alpha2", q.cra2).add("max_enclosing_radius", q.max_enclosing_radius);
  if (points.dimension == 3) stats.add("roughness", roughness(xy, triangles, points.z()));
  std::printf("%s", stats.format(o.stats).c_str());
  return exit_ok;
}

}  // namespace

Command add_quality(CLI::App& parent) {
  auto options = std::make_shared<QualityOptions>();
  CLI::App* app = parent.add_subcommand("quality", "Optimality measures of a triangulation of the points of INPUT");
  add_input_options(*app, options->input);
  app->add_option("--triangles", options->triangles,
                  "Measure these triangles (Triangle's .ele, counter-clockwise) instead of tessera's Delaunay "
                  "triangulation");
  add_stats_option(*app, options->stats);
  add_threads_option(*app, options->threads);
  app->footer(std::string("Prints the minimum and maximum angle, the angle and radius-edge histograms, and the "
                          "functionals the Delaunay triangulation optimises (seed 003): sums of circumradii and "
                          "inradii, harmonic index, Rajan's weighted squared edge lengths, Voronoi and D functionals, "
                          "the CircumRadii-Area functional for alpha 1 and 2, the largest enclosing radius; with x y "
                          "z input also Rippa's roughness of the heights.\n\n") +
              kExitCodeHelp);
  return {app, [options] { return run_quality(*options); }};
}

}  // namespace tessera::cli
