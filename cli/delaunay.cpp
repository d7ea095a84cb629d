// tessera delaunay INPUT [-o OUT]... : the Delaunay triangulation of the points of INPUT.
#include <algorithm>
#include <cstdio>
#include <memory>
#include <thread>

#include "common.hpp"
#include "tessera/delaunay2.hpp"
#include "tessera/delaunay3.hpp"
#include "tessera/regular2.hpp"
#include "tessera/regular3.hpp"

namespace tessera::cli {
namespace {

struct DelaunayOptions {
  InputOptions input;
  OutputOptions output;
  std::string stats;
  std::uint64_t seed = 0;
  unsigned threads = 0;  // 0 = one per core
  std::string algorithm = "incremental";
  bool tin = false;  // x y z input: triangulate by x and y, keep z (a TIN)
};

template <class Triangulation3>
int report_delaunay3(const DelaunayOptions& o, const std::vector<OutputFormat>& formats, const PointSet& points,
                     const Triangulation3& dt, double read_ms, double build_ms, Progress& progress) {
  const Stopwatch write_clock;
  for (std::size_t k = 0; k < o.output.paths.size(); ++k) {
    progress.stage("writing " + o.output.paths[k]);
    WriteOptions options;
    options.format = formats[k];
    options.first_index = points.first_index;
    write_tetrahedralization(o.output.paths[k], dt, options);
  }
  const double write_ms = write_clock.ms();
  Stats stats;
  stats.add("command", "delaunay").add("input", o.input.path).add("input_points", points.size());
  add_vertex_counts(stats, dt, points.size())
      .add("tetrahedra", dt.tetrahedron_count()).add("hull_triangles", dt.dimension() == 3 ? dt.hull().size() / 3 : 0)
      .add("triangles", dt.triangle_count()).add("dimension", dt.dimension()).add("input_dimension", 3)
      .add("threads", static_cast<std::size_t>(o.threads != 0 ? o.threads : std::max(1u, std::thread::hardware_concurrency())))
      .add("parallel_insertions", dt.parallel_insertions())
      .add_ms("read_ms", read_ms).add_ms("build_ms", build_ms).add_ms("write_ms", write_ms).add("outputs", o.output.paths);
  stats.print(o.stats, o.output.paths);
  return exit_ok;
}

template <class Triangulation2>
int report_delaunay2(const DelaunayOptions& o, const std::vector<OutputFormat>& formats, const PointSet& points,
                     const Triangulation2& dt, double read_ms, double build_ms, Progress& progress) {
  const Stopwatch write_clock;
  const std::vector<double> z = points.z();
  for (std::size_t k = 0; k < o.output.paths.size(); ++k) {
    progress.stage("writing " + o.output.paths[k]);
    WriteOptions options;
    options.format = formats[k];
    options.first_index = points.first_index;  // Triangle's rule: number as the input .node does
    options.z = z;
    write_triangulation(o.output.paths[k], dt, options);
  }
  const double write_ms = write_clock.ms();

  const std::size_t hull = dt.hull().size();
  const std::size_t triangles = dt.triangle_count();
  const std::size_t edges = dt.dimension() == 2 ? (3 * triangles + hull) / 2
                            : dt.dimension() == 1 ? dt.vertex_count() - 1 : 0;
  Stats stats;
  stats.add("command", "delaunay").add("input", o.input.path).add("input_points", points.size());
  add_vertex_counts(stats, dt, points.size())
      .add("triangles", triangles).add("edges", edges).add("hull_size", hull).add("dimension", dt.dimension())
      .add("input_dimension", points.dimension).add("algorithm", o.algorithm)
      .add_ms("read_ms", read_ms).add_ms("build_ms", build_ms).add_ms("write_ms", write_ms).add("outputs", o.output.paths);
  stats.print(o.stats, o.output.paths);
  return exit_ok;
}

// x y z points, unless --tin: the Delaunay tetrahedralization (weighted: the regular one).
int run_delaunay3(const DelaunayOptions& o, const std::vector<OutputFormat>& formats, const PointSet& points,
                  double read_ms, Progress& progress) {
  output_formats(o.output, {Content::tetrahedralization}, "; or --tin for a triangulation by x and y");
  if (o.algorithm != "incremental") throw UsageError("--algorithm applies to 2D points (3D: incremental only)");
  progress.stage("tetrahedralizing " + std::to_string(points.size()) + (points.weights.empty() ? "" : " weighted") +
                 " points");
  const Stopwatch build_clock;
  const Delaunay3Options build{.seed = o.seed, .threads = o.threads};
  if (points.weights.empty()) {
    const Delaunay3 dt(points.coordinates, build);
    return report_delaunay3(o, formats, points, dt, read_ms, build_clock.ms(), progress);
  }
  const Regular3 rt(points.coordinates, points.weights, build);
  return report_delaunay3(o, formats, points, rt, read_ms, build_clock.ms(), progress);
}

int run_delaunay(const DelaunayOptions& o) {
  const std::vector<OutputFormat> formats = output_formats(o.output, {Content::triangulation, Content::tetrahedralization});
  Progress progress("tessera delaunay");
  progress.stage("reading " + o.input.path);
  const Stopwatch read_clock;
  const PointSet points = read_input(o.input);
  const double read_ms = read_clock.ms();
  if (points.dimension == 3 && !o.tin) return run_delaunay3(o, formats, points, read_ms, progress);
  output_formats(o.output, {Content::triangulation}, "; .face and .mesh need x y z input without --tin");

  progress.stage("triangulating " + std::to_string(points.size()) + (points.weights.empty() ? "" : " weighted") +
                 " points");
  const std::vector<double> xy = points.xy();
  const Stopwatch build_clock;
  const Delaunay2Options build{.seed = o.seed, .algorithm = *parse_delaunay2_algorithm(o.algorithm), .threads = o.threads};
  if (points.weights.empty()) {
    const Delaunay2 dt(xy, build);
    return report_delaunay2(o, formats, points, dt, read_ms, build_clock.ms(), progress);
  }
  if (o.algorithm != "incremental") throw UsageError("--algorithm: weighted points are triangulated incrementally only");
  const Regular2 rt(xy, points.weights, build);
  return report_delaunay2(o, formats, points, rt, read_ms, build_clock.ms(), progress);
}

}  // namespace

Command add_delaunay(CLI::App& parent) {
  auto options = std::make_shared<DelaunayOptions>();
  CLI::App* app = parent.add_subcommand("delaunay", "Delaunay triangulation of the points of INPUT");
  add_input_options(*app, options->input);
  add_weight_options(*app, options->input);
  add_output_options(*app, options->output, "the triangulation");
  add_stats_option(*app, options->stats);
  app->add_option("--seed", options->seed, "Seed of the randomised insertion order (the result is the same)");
  add_threads_option(*app, options->threads, "the triangulation (2D: the incremental algorithm)");
  app->add_flag("--tin", options->tin, "x y z input: triangulate by x and y and keep z as heights (a TIN) instead of "
                                       "tetrahedralizing");
  app->add_option("--algorithm", options->algorithm,
                  "incremental (default), lawson_flip, divide_and_conquer or lifting_map: all give the same "
                  "triangles")
      ->check(CLI::IsMember(strings(delaunay2_algorithm_names())));
  app->footer(std::string(
                  "Outputs by extension: .node .ele .neigh .edge (Triangle's files, numbered from 0, or as the "
                  "input .node), .off, .ply (--format ply-binary for binary), .obj, .vtu, .svg (a picture), "
                  ".geojson (one polygon per triangle).\nx y z input is tetrahedralized: .node .ele .neigh .face "
                  "(TetGen's), .vtu, .mesh (medit), and .off .ply .obj of the hull; with --tin it is "
                  "triangulated by x and y and keeps z in the outputs.\nWith --weights or --radii, the regular "
                  "(weighted Delaunay) triangulation: hidden points are unused vertices of the outputs.\n"
                  "Without -o, prints the statistics.\n\n") +
              kExitCodeHelp);
  return {app, [options] { return run_delaunay(*options); }};
}

}  // namespace tessera::cli
