// tessera alpha INPUT [--alpha A | --optimal] [-o OUT]... : the alpha complex of the points
// (weighted with --weights / --radii), its shape at one alpha, spectrum and persistence.
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <optional>

#include "common.hpp"
#include "tessera/alpha.hpp"
#include "tessera/delaunay2.hpp"
#include "tessera/delaunay3.hpp"
#include "tessera/regular2.hpp"
#include "tessera/regular3.hpp"

namespace tessera::cli {
namespace {

struct AlphaOptions {
  InputOptions input;
  OutputOptions output;
  std::string stats;
  std::optional<double> alpha;
  bool optimal = false;
  std::size_t components = 1;
  std::string mode = "general";
  bool mode_given = false, manifold = false;
  std::string spectrum, persistence, union_of_balls;
  double min_persistence = 0.0;
  unsigned threads = 0;
};

AlphaComplex build_complex(const PointSet& points, unsigned threads) {
  const bool weighted = !points.weights.empty();
  if (points.dimension == 3) {
    const Delaunay3Options build{.threads = threads};
    return weighted ? AlphaComplex(Regular3(points.coordinates, points.weights, build))
                    : AlphaComplex(Delaunay3(points.coordinates, build));
  }
  const Delaunay2Options build{.threads = threads};
  return weighted ? AlphaComplex(Regular2(points.coordinates, points.weights, build))
                  : AlphaComplex(Delaunay2(points.coordinates, build));
}

int run_alpha(const AlphaOptions& o) {
  const std::vector<OutputFormat> formats = output_formats(o.output, {Content::surface, Content::graph},
                                                           "; x y z points write .off .ply .obj .vtu, x y points "
                                                           "the formats of graphs (.svg .geojson .obj ...)");
  if (!o.output.paths.empty() && !o.alpha && !o.optimal)
    throw UsageError("a shape (-o) needs --alpha A or --optimal");
  if (o.alpha && !std::isfinite(*o.alpha)) throw UsageError("--alpha needs a finite number");
  if (!o.union_of_balls.empty() && !o.alpha && !o.optimal && !o.input.weights && !o.input.radii)
    throw UsageError("--union of unweighted points needs --alpha A (the balls' squared radius)");
  if (o.manifold && o.mode_given && o.mode == "general")
    throw UsageError("--manifold is the boundary of the solid part: it goes with --mode regularized, not general");
  const AlphaMode mode = o.manifold || o.mode == "regularized" ? AlphaMode::regularized : AlphaMode::general;
  Progress progress("tessera alpha");
  progress.stage("reading " + o.input.path);
  const Stopwatch read_clock;
  const PointSet points = read_input(o.input);
  const double read_ms = read_clock.ms();
  const bool weighted = !points.weights.empty();
  // Squared radii of unweighted points are never negative: a negative alpha is a mistake.
  if (o.alpha && *o.alpha < 0 && !weighted)
    throw UsageError("--alpha is a squared radius: negative values only make sense with weights");
  if (points.dimension == 3) output_formats(o.output, {Content::surface}, "; x y z points write .off .ply .obj .vtu");
  else output_formats(o.output, {Content::graph});

  progress.stage("building the alpha complex of " + std::to_string(points.size()) + (weighted ? " weighted" : "") +
                 " points");
  const Stopwatch build_clock;
  const AlphaComplex ac = build_complex(points, o.threads);
  const double build_ms = build_clock.ms();

  Stats stats;
  stats.add("command", "alpha").add("input", o.input.path).add("input_points", points.size())
      .add("weighted", weighted ? 1 : 0).add("dimension", ac.dimension()).add("vertices", ac.count(0))
      .add("edges", ac.count(1)).add("triangles", ac.count(2)).add("tetrahedra", ac.count(3))
      .add("mode", mode == AlphaMode::general ? "general" : "regularized");
  const std::vector<double> spectrum = ac.spectrum(mode);
  stats.add("spectrum_size", spectrum.size()).add("alpha_solid", ac.alpha_solid());

  std::optional<double> alpha = o.alpha;
  if (o.optimal) {
    alpha = ac.optimal_alpha(o.components, mode);
    stats.add("optimal_alpha", *alpha).add("components_asked", o.components);
  }
  double write_ms = 0.0;
  if (alpha) {
    const AlphaBoundary boundary = o.manifold ? ac.manifold_boundary(*alpha) : ac.boundary(*alpha, mode);
    const std::size_t width = std::max(1, ac.dimension());
    const std::size_t facets = boundary.facets.size() / width;
    const bool empty = boundary.facets.empty() && boundary.singular_edges.empty() &&
                       boundary.singular_vertices.empty() && boundary.vertices_on_boundary == 0 &&
                       boundary.vertices_inside == 0;
    if (empty)
      std::fprintf(stderr, "tessera alpha: warning: the shape at alpha %.17g is empty (below every critical value)\n",
                   *alpha);
    const auto betti = ac.betti(*alpha);
    stats.add("alpha", *alpha).add("solid_components", ac.solid_components(*alpha))
        .add("boundary_facets", facets).add("regular_facets", boundary.regular_facets)
        .add("singular_facets", facets - boundary.regular_facets)
        .add("singular_edges", boundary.singular_edges.size() / 2)
        .add("singular_vertices", boundary.singular_vertices.size()).add("non_manifold", boundary.non_manifold)
        .add("vertices_on_boundary", boundary.vertices_on_boundary).add("vertices_inside", boundary.vertices_inside)
        .add("betti", std::vector<double>{double(betti[0]), double(betti[1]), double(betti[2])});
    if (o.manifold)
      stats.add("manifold", 1).add("split_edges", boundary.split_edges).add("split_vertices", boundary.split_vertices)
          .add("boundary_vertices", boundary.copies.size());
    const Stopwatch write_clock;
    for (std::size_t k = 0; k < o.output.paths.size(); ++k) {
      progress.stage("writing " + o.output.paths[k]);
      WriteOptions options;
      options.format = formats[k];
      options.first_index = points.first_index;
      write_alpha_shape(o.output.paths[k], ac, boundary, points.coordinates, options);
    }
    write_ms = write_clock.ms();
  }
  std::vector<std::string> written = o.output.paths;
  if (!o.union_of_balls.empty()) {
    progress.stage("measuring the union of balls");
    const Stopwatch clock;
    const UnionOfBalls u = ac.union_of_balls(alpha.value_or(0.0));
    stats.add("union_volume", u.volume).add("union_area", u.area).add_ms("union_ms", clock.ms());
    write_union_of_balls(o.union_of_balls, u, points.first_index);
    written.push_back(o.union_of_balls);
  }
  if (!o.spectrum.empty()) {
    write_alpha_spectrum(o.spectrum, spectrum);
    written.push_back(o.spectrum);
  }
  if (!o.persistence.empty()) {
    progress.stage("computing the persistence of the filtration");
    const Stopwatch clock;
    const std::vector<PersistencePair> pairs = ac.persistence(o.min_persistence);
    stats.add("persistence_pairs", pairs.size()).add_ms("persistence_ms", clock.ms());
    write_persistence(o.persistence, pairs);
    written.push_back(o.persistence);
  }
  stats.add_ms("read_ms", read_ms).add_ms("build_ms", build_ms).add_ms("write_ms", write_ms).add("outputs", written);
  stats.print(o.stats, written);
  return exit_ok;
}

}  // namespace

Command add_alpha(CLI::App& parent) {
  auto options = std::make_shared<AlphaOptions>();
  CLI::App* app = parent.add_subcommand("alpha", "The alpha complex of the points of INPUT: its shape at one alpha, "
                                                 "its spectrum, the persistence of its filtration");
  add_input_options(*app, options->input);
  add_weight_options(*app, options->input);
  add_output_options(*app, options->output, "the boundary of the shape");
  add_stats_option(*app, options->stats);
  auto* alpha = app->add_option("--alpha", options->alpha,
                                "The shape at this alpha, a squared radius (CGAL's and GUDHI's convention)");
  auto* optimal = app->add_flag("--optimal", options->optimal,
                                "The shape at the smallest spectrum value where every point is on the boundary or "
                                "inside and at most --components solid components remain");
  alpha->excludes(optimal);
  app->add_option("--components", options->components, "For --optimal (default 1)")->check(CLI::Range(std::size_t{1}, std::numeric_limits<std::size_t>::max()));
  app->add_option("--mode", options->mode, "general (default: singular simplices count) or regularized (only the "
                                           "solid part)")
      ->check(CLI::IsMember({"general", "regularized"}))
      ->each([options](const std::string&) { options->mode_given = true; });
  app->add_flag("--manifold", options->manifold,
                "The boundary of the solid part as a 2-manifold (2D: disjoint polygons): pinched edges and vertices "
                "are split into copies");
  app->add_option("--spectrum", options->spectrum, "Write the spectrum (the alpha values where the shape changes) "
                                                   "to this file, one per line");
  app->add_option("--persistence", options->persistence, "Write the persistence pairs of the filtration to this "
                                                         "file, \"dimension birth death\" per line");
  app->add_option("--union", options->union_of_balls,
                  "Write the union of the balls (squared radius weight + alpha; alpha 0 without --alpha) to this "
                  "file: per point its exposed area and its volume inside its power cell (in the plane: perimeter "
                  "and area); the totals go to the statistics");
  app->add_option("--min-persistence", options->min_persistence,
                  "Leave out pairs with death - birth at most this (default 0: the zero-length ones)");
  add_threads_option(*app, options->threads);
  app->footer(std::string("Values are squared radii; with weights (w = r^2) they may be negative. Every comparison "
                          "is exact.\nOutputs by extension: x y z points, the boundary triangles as .off .ply .obj "
                          ".vtu (face property \"regular\": 0 for singular ones); x y points, the boundary edges as "
                          ".svg .geojson .obj .vtu .txt .edge.\nWithout -o, prints the statistics.\n\n") +
              kExitCodeHelp);
  return {app, [options] { return run_alpha(*options); }};
}

}  // namespace tessera::cli
