// tessera reconstruct INPUT --method M [-o OUT]... : the curve through a sample of points
// in the plane (tessera/reconstruct.hpp).
#include <cmath>
#include <memory>

#include "common.hpp"
#include "tessera/delaunay2.hpp"
#include "tessera/reconstruct.hpp"

namespace tessera::cli {
namespace {

struct ReconstructOptions {
  InputOptions input;
  OutputOptions output;
  std::string stats, curves;
  std::string method = "crust";
  unsigned threads = 0;
};

int run_reconstruct(const ReconstructOptions& o) {
  const std::vector<OutputFormat> formats = output_formats(o.output, {Content::graph});
  Progress progress("tessera reconstruct");
  progress.stage("reading " + o.input.path);
  const Stopwatch read_clock;
  const PointSet points = read_input(o.input);
  const double read_ms = read_clock.ms();
  if (points.dimension != 2)
    throw UsageError(o.input.path + ": " + std::to_string(points.dimension) +
                     "D points: only curves in the plane (x y input) are reconstructed so far");

  progress.stage("triangulating " + std::to_string(points.size()) + " points");
  const Stopwatch build_clock;
  const Delaunay2 dt(points.xy(), Delaunay2Options{.threads = o.threads});
  const double build_ms = build_clock.ms();
  progress.stage("computing the " + o.method);
  const Stopwatch curve_clock;
  const CurveReconstruction result = reconstruct_curve(dt, *parse_curve_method(o.method));
  const double curve_ms = curve_clock.ms();

  std::vector<std::uint32_t> flat;
  flat.reserve(2 * result.edges.size());
  const auto xy = dt.points();
  double length = 0.0;
  for (const Edge& e : result.edges) {
    flat.push_back(e.a);
    flat.push_back(e.b);
    length += std::hypot(xy[2 * std::size_t{e.a}] - xy[2 * std::size_t{e.b}],
                         xy[2 * std::size_t{e.a} + 1] - xy[2 * std::size_t{e.b} + 1]);
  }
  std::size_t closed = 0;
  for (const Polyline& c : result.curves) closed += c.closed;
  const std::string title = o.method + " of " + std::to_string(points.size()) + " points: " +
                            std::to_string(result.curves.size()) + " curves";
  const Stopwatch write_clock;
  for (std::size_t k = 0; k < o.output.paths.size(); ++k) {
    progress.stage("writing " + o.output.paths[k]);
    WriteOptions options;
    options.format = formats[k];
    options.first_index = points.first_index;
    write_graph(o.output.paths[k], xy, flat, title, options);
  }
  if (!o.curves.empty()) {
    progress.stage("writing " + o.curves);
    write_curves(o.curves, result.curves, points.first_index);
  }
  const double write_ms = write_clock.ms();

  Stats stats;
  stats.add("command", "reconstruct").add("input", o.input.path).add("method", o.method)
      .add("input_points", points.size()).add("vertices", dt.vertex_count())
      .add("duplicates", points.size() - dt.vertex_count()).add("edges", result.edges.size())
      .add("curves", result.curves.size()).add("closed_curves", closed)
      .add("open_curves", result.curves.size() - closed).add("isolated_vertices", result.isolated_vertices)
      .add("end_vertices", result.end_vertices).add("branch_vertices", result.branch_vertices)
      .add("total_length", length).add_ms("read_ms", read_ms).add_ms("build_ms", build_ms)
      .add_ms("reconstruct_ms", curve_ms).add_ms("write_ms", write_ms);
  std::vector<std::string> outputs = o.output.paths;
  if (!o.curves.empty()) outputs.push_back(o.curves);
  stats.add("outputs", outputs);
  stats.print(o.stats, outputs);
  return exit_ok;
}

}  // namespace

Command add_reconstruct(CLI::App& parent) {
  auto options = std::make_shared<ReconstructOptions>();
  CLI::App* app = parent.add_subcommand("reconstruct", "The curves through a sample of points in the plane (crust, nn-crust)");
  add_input_options(*app, options->input);
  add_output_options(*app, options->output, "the kept edges");
  add_stats_option(*app, options->stats);
  app->add_option("--method", options->method,
                  "crust (default: Amenta, Bern and Eppstein), nn-crust (Dey and Kumar)")
      ->check(CLI::IsMember(std::vector<std::string>{"crust", "nn-crust"}));
  app->add_option("--curves", options->curves,
                  "Write the curves, one per line: \"closed\" or \"open\", then its point numbers in order");
  add_threads_option(*app, options->threads);
  app->footer(std::string("Every decision is exact. On a dense enough sample of closed smooth curves (epsilon < 0.25 "
                          "for the crust, < 1/3 for the nn-crust) the curves are exactly the polygons through the "
                          "samples in their order; the statistics count the vertices where that fails (ends, "
                          "branches).\nOutputs by extension: .txt (\"a b\" per edge, 0-based), .edge (Triangle's, "
                          "numbered as the input .node), .obj, .vtu, .geojson (LineStrings), .svg (a picture).\n"
                          "Without -o or --curves, prints the statistics.\n\n") +
              kExitCodeHelp);
  return {app, [options] { return run_reconstruct(*options); }};
}

}  // namespace tessera::cli
