// tessera reconstruct INPUT --method M [-o OUT]... : the curves through a sample of points
// in the plane, or the surface through a sample in space (tessera/reconstruct.hpp).
#include <cmath>
#include <memory>

#include "common.hpp"
#include "tessera/delaunay2.hpp"
#include "tessera/delaunay3.hpp"
#include "tessera/reconstruct.hpp"

namespace tessera::cli {
namespace {

struct ReconstructOptions {
  InputOptions input;
  OutputOptions output;
  std::string stats, curves;
  std::string method;  // crust in the plane, cocone in space
  unsigned threads = 0;
};

bool surface_method(const std::string& method) { return method == "cocone"; }

int run_surface(const ReconstructOptions& o, const PointSet& points, double read_ms, Progress& progress) {
  const std::vector<OutputFormat> formats = output_formats(o.output, {Content::surface});
  if (!o.curves.empty()) throw UsageError("--curves: points in space give a surface, not curves");
  progress.stage("triangulating " + std::to_string(points.size()) + " points");
  const Stopwatch build_clock;
  const Delaunay3 dt(points.coordinates, Delaunay3Options{.threads = o.threads});
  const double build_ms = build_clock.ms();
  if (dt.dimension() < 3)
    throw UsageError(o.input.path + ": the points are " + (dt.dimension() == 2 ? "coplanar" : "collinear or fewer") +
                     ": no surface in space (give x y for the curves of a plane)");
  progress.stage("computing the cocone");
  const Stopwatch surface_clock;
  const SurfaceReconstruction s = cocone(dt);
  const double surface_ms = surface_clock.ms();
  std::vector<double> xyz;
  xyz.reserve(3 * s.copies.size());
  for (const std::uint32_t v : s.copies) xyz.insert(xyz.end(), &dt.points()[3 * std::size_t{v}], &dt.points()[3 * std::size_t{v}] + 3);
  const std::string description = "cocone surface of " + std::to_string(points.size()) + " points: " +
                                  std::to_string(s.triangles.size() / 3) + " triangles, a closed 2-manifold";
  const Stopwatch write_clock;
  for (std::size_t k = 0; k < o.output.paths.size(); ++k) {
    progress.stage("writing " + o.output.paths[k]);
    WriteOptions options;
    options.format = formats[k];
    write_surface(o.output.paths[k], xyz, s.triangles, description, options);
  }
  const double write_ms = write_clock.ms();
  Stats stats;
  stats.add("command", "reconstruct").add("input", o.input.path).add("method", o.method)
      .add("input_points", points.size()).add("vertices", dt.vertex_count())
      .add("duplicates", points.size() - dt.vertex_count()).add("triangles", s.triangles.size() / 3)
      .add("surface_vertices", s.copies.size()).add("samples_on_surface", s.samples_on_surface)
      .add("cocone_triangles", s.candidates).add("pruned_triangles", s.pruned).add("split_edges", s.split_edges)
      .add("split_vertices", s.split_vertices).add("non_manifold", s.non_manifold)
      .add_ms("read_ms", read_ms).add_ms("build_ms", build_ms).add_ms("reconstruct_ms", surface_ms)
      .add_ms("write_ms", write_ms).add("outputs", o.output.paths);
  stats.print(o.stats, o.output.paths);
  return exit_ok;
}

int run_reconstruct(ReconstructOptions o) {
  Progress progress("tessera reconstruct");
  progress.stage("reading " + o.input.path);
  const Stopwatch read_clock;
  const PointSet points = read_input(o.input);
  const double read_ms = read_clock.ms();
  if (o.method.empty()) o.method = points.dimension == 3 ? "cocone" : "crust";
  if (points.dimension == 3) {
    if (!surface_method(o.method))
      throw UsageError("--method " + o.method + " reconstructs curves: give x y points (in space: --method cocone)");
    return run_surface(o, points, read_ms, progress);
  }
  if (surface_method(o.method))
    throw UsageError("--method " + o.method + " reconstructs surfaces: give x y z points");
  const std::vector<OutputFormat> formats = output_formats(o.output, {Content::graph});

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
  CLI::App* app = parent.add_subcommand("reconstruct",
                                        "The curves through a sample of points in the plane (crust, nn-crust), or the "
                                        "surface through a sample in space (cocone)");
  add_input_options(*app, options->input);
  add_output_options(*app, options->output, "the kept edges (curves) or the surface");
  add_stats_option(*app, options->stats);
  app->add_option("--method", options->method,
                  "Curves (x y input): crust (the default; Amenta, Bern and Eppstein), nn-crust (Dey and Kumar). "
                  "Surfaces (x y z input): cocone (the default; Amenta, Choi, Dey and Leekha)")
      ->check(CLI::IsMember(std::vector<std::string>{"crust", "nn-crust", "cocone"}));
  app->add_option("--curves", options->curves,
                  "Write the curves, one per line: \"closed\" or \"open\", then its point numbers in order");
  add_threads_option(*app, options->threads);
  app->footer(std::string("Curves: every decision is exact. On a dense enough sample of closed smooth curves (epsilon < 0.25 "
                          "for the crust, < 1/3 for the nn-crust) the curves are exactly the polygons through the "
                          "samples in their order; the statistics count the vertices where that fails (ends, "
                          "branches).\nOutputs by extension: .txt (\"a b\" per edge, 0-based), .edge (Triangle's, "
                          "numbered as the input .node), .obj, .vtu, .geojson (LineStrings), .svg (a picture). A surface: .off, "
                          ".ply, .obj, .vtu; always a closed oriented 2-manifold (pinched edges and vertices split), whose "
                          "candidates are chosen with circumcentres and angles in double; where the sample leaves "
                          "holes among them, that part of the surface is lost (tight cocone is not built yet).\n"
                          "Without -o or --curves, prints the statistics.\n\n") +
              kExitCodeHelp);
  return {app, [options] { return run_reconstruct(*options); }};
}

}  // namespace tessera::cli
