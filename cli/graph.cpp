// tessera graph INPUT --kind K [-o OUT]... : a proximity graph of the points of INPUT, read
// off their Delaunay triangulation (tessera/proximity.hpp).
#include <cmath>
#include <memory>

#include "common.hpp"
#include "tessera/delaunay2.hpp"
#include "tessera/proximity.hpp"

namespace tessera::cli {
namespace {

struct GraphOptions {
  InputOptions input;
  OutputOptions output;
  std::string stats;
  std::string kind = "emst";
  std::size_t k = 6;
};

std::vector<Edge> graph_of(const Delaunay2& dt, const GraphOptions& o) {
  if (o.kind == "delaunay") return delaunay_edges(dt);
  if (o.kind == "gabriel") return gabriel_graph(dt);
  if (o.kind == "rng") return relative_neighborhood_graph(dt);
  if (o.kind == "nng") return nearest_neighbor_graph(dt);
  if (o.kind == "knn") return k_nearest_neighbor_graph(dt, o.k);
  return euclidean_mst(dt);
}

int run_graph(const GraphOptions& o) {
  const std::vector<OutputFormat> formats = output_formats(o.output);
  for (std::size_t k = 0; k < formats.size(); ++k)
    if (formats[k] != OutputFormat::txt && formats[k] != OutputFormat::edge && formats[k] != OutputFormat::obj &&
        formats[k] != OutputFormat::vtu && formats[k] != OutputFormat::geojson && formats[k] != OutputFormat::svg)
      throw UsageError(o.output.paths[k] + ": " + std::string(output_format_name(formats[k])) +
                       " does not hold graphs (use .txt .edge .obj .vtu .geojson .svg)");
  Progress progress("tessera graph");
  progress.stage("reading " + o.input.path);
  const Stopwatch read_clock;
  const PointSet points = read_input(o.input);
  const double read_ms = read_clock.ms();

  progress.stage("triangulating " + std::to_string(points.size()) + " points");
  const Stopwatch build_clock;
  const Delaunay2 dt(points.xy());
  const double build_ms = build_clock.ms();
  progress.stage("computing the " + o.kind + " graph");
  const Stopwatch graph_clock;
  const std::vector<Edge> edges = graph_of(dt, o);
  const double graph_ms = graph_clock.ms();

  std::vector<std::uint32_t> flat;
  flat.reserve(2 * edges.size());
  double length = 0.0;
  const auto xy = dt.points();
  for (const Edge& e : edges) {
    flat.push_back(e.a);
    flat.push_back(e.b);
    length += std::hypot(xy[2 * std::size_t{e.a}] - xy[2 * std::size_t{e.b}],
                         xy[2 * std::size_t{e.a} + 1] - xy[2 * std::size_t{e.b} + 1]);
  }
  const std::string title = o.kind + (o.kind == "knn" ? " (k = " + std::to_string(o.k) + ")" : "") + " graph of " +
                            std::to_string(points.size()) + " points";
  const Stopwatch write_clock;
  for (std::size_t k = 0; k < o.output.paths.size(); ++k) {
    progress.stage("writing " + o.output.paths[k]);
    WriteOptions options;
    options.format = formats[k];
    options.first_index = points.first_index;
    write_graph(o.output.paths[k], xy, flat, title, options);
  }
  const double write_ms = write_clock.ms();

  Stats stats;
  stats.add("command", "graph").add("input", o.input.path).add("kind", o.kind).add("input_points", points.size())
      .add("vertices", dt.vertex_count()).add("duplicates", points.size() - dt.vertex_count())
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
      ->check(CLI::IsMember({"emst", "rng", "gabriel", "nng", "knn", "delaunay"}));
  app->add_option("-k", options->k, "Neighbours per point for --kind knn (default 6)")->check(CLI::Range(1, 1000));
  app->footer(std::string("NNG ⊆ EMST ⊆ RNG ⊆ Gabriel ⊆ Delaunay; every decision is exact, equal lengths are "
                          "ordered by the smaller point index.\nOutputs by extension: .txt (\"a b\" per edge, "
                          "0-based), .edge (Triangle's, numbered as the input .node), .obj, .vtu, .geojson "
                          "(LineStrings), .svg (a picture). 3D input is graphed by x and y.\nWithout -o, prints "
                          "the statistics.\n\n") +
              kExitCodeHelp);
  return {app, [options] { return run_graph(*options); }};
}

}  // namespace tessera::cli
