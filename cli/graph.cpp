// tessera graph INPUT --kind K [-o OUT]... : a proximity graph of the points of INPUT, read
// off their Delaunay triangulation (tessera/proximity.hpp).
#include <cmath>
#include <memory>

#include "common.hpp"
#include "tessera/delaunay2.hpp"
#include "tessera/delaunay3.hpp"
#include "tessera/proximity.hpp"

namespace tessera::cli {
namespace {

struct GraphOptions {
  InputOptions input;
  OutputOptions output;
  std::string stats;
  std::string kind = "emst";
  std::size_t k = 6;
  bool tin = false;  // x y z input: the graph of x and y
  unsigned threads = 0;
};

int run_graph(const GraphOptions& o) {
  const std::vector<OutputFormat> formats = output_formats(o.output, {Content::graph});
  Progress progress("tessera graph");
  progress.stage("reading " + o.input.path);
  const Stopwatch read_clock;
  const PointSet points = read_input(o.input);
  const double read_ms = read_clock.ms();

  // x y z input: the graph in space (Delaunay3), unless --tin.
  const bool space = points.dimension == 3 && !o.tin;
  progress.stage("triangulating " + std::to_string(points.size()) + " points");
  const Stopwatch build_clock;
  std::vector<Edge> edges;
  double build_ms = 0.0, graph_ms = 0.0;
  std::size_t vertices = 0;
  if (space) {
    const Delaunay3 dt(points.coordinates, Delaunay3Options{.threads = o.threads});
    build_ms = build_clock.ms();
    progress.stage("computing the " + o.kind + " graph");
    const Stopwatch graph_clock;
    edges = proximity_graph(dt, *parse_graph_kind(o.kind), o.k);
    graph_ms = graph_clock.ms();
    vertices = dt.vertex_count();
  } else {
    const Delaunay2 dt(points.xy(), Delaunay2Options{.threads = o.threads});
    build_ms = build_clock.ms();
    progress.stage("computing the " + o.kind + " graph");
    const Stopwatch graph_clock;
    edges = proximity_graph(dt, *parse_graph_kind(o.kind), o.k);
    graph_ms = graph_clock.ms();
    vertices = dt.vertex_count();
  }

  std::vector<std::uint32_t> flat;
  flat.reserve(2 * edges.size());
  double length = 0.0;
  const std::vector<double> xy = points.xy(), z = points.z();
  for (const Edge& e : edges) {
    flat.push_back(e.a);
    flat.push_back(e.b);
    const double dz = space ? z[e.a] - z[e.b] : 0.0;
    length += std::hypot(xy[2 * std::size_t{e.a}] - xy[2 * std::size_t{e.b}],
                         xy[2 * std::size_t{e.a} + 1] - xy[2 * std::size_t{e.b} + 1], dz);
  }
  const std::string title = o.kind + (o.kind == "knn" ? " (k = " + std::to_string(o.k) + ")" : "") + " graph of " +
                            std::to_string(points.size()) + " points";
  const Stopwatch write_clock;
  for (std::size_t k = 0; k < o.output.paths.size(); ++k) {
    progress.stage("writing " + o.output.paths[k]);
    WriteOptions options;
    options.format = formats[k];
    options.first_index = points.first_index;
    if (space) options.z = z;
    write_graph(o.output.paths[k], xy, flat, title, options);
  }
  const double write_ms = write_clock.ms();

  Stats stats;
  stats.add("command", "graph").add("input", o.input.path).add("kind", o.kind).add("input_points", points.size())
      .add("vertices", vertices).add("duplicates", points.size() - vertices).add("dimension", space ? 3 : 2)
      .add("edges", edges.size()).add("total_length", length)
      .add_ms("read_ms", read_ms).add_ms("build_ms", build_ms).add_ms("graph_ms", graph_ms)
      .add_ms("write_ms", write_ms).add("outputs", o.output.paths);
  if (o.kind == "knn") stats.add("k", o.k);
  stats.print(o.stats, o.output.paths);
  return exit_ok;
}

}  // namespace

Command add_graph(CLI::App& parent) {
  auto options = std::make_shared<GraphOptions>();
  CLI::App* app = parent.add_subcommand("graph", "A proximity graph of the points of INPUT (from their Delaunay triangulation)");
  add_input_options(*app, options->input);
  add_output_options(*app, options->output, "the graph");
  add_stats_option(*app, options->stats);
  app->add_option("--kind", options->kind,
                  "emst (default: Euclidean minimum spanning tree), rng (relative neighbourhood graph), gabriel, "
                  "nng (nearest neighbour), knn (k nearest neighbours), delaunay (all Delaunay edges)")
      ->check(CLI::IsMember(strings(graph_kind_names())));
  app->add_option("-k", options->k, "Neighbours per point for --kind knn (default 6)")->check(CLI::Range(1, 1000));
  add_threads_option(*app, options->threads);
  app->add_flag("--tin", options->tin, "x y z input: the graph of x and y (default: in space)");
  app->footer(std::string("NNG ⊆ EMST ⊆ RNG ⊆ Gabriel ⊆ Delaunay; every decision is exact, equal lengths are "
                          "ordered by the smaller point index.\nOutputs by extension: .txt (\"a b\" per edge, "
                          "0-based), .edge (Triangle's, numbered as the input .node), .obj, .vtu, .geojson "
                          "(LineStrings), .svg (a picture). x y z input gives the graph in space (the pictures and GeoJSON show x and y; .obj and .vtu keep z); --tin graphs x and y.\nWithout -o, prints "
                          "the statistics.\n\n") +
              kExitCodeHelp);
  return {app, [options] { return run_graph(*options); }};
}

}  // namespace tessera::cli
