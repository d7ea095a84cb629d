// tessera empty INPUT : the largest empty circle (x y input, or --tin) or sphere (x y z)
// centerd in the convex hull of the points (voronoi2.hpp, voronoi3.hpp).
#include <memory>

#include "common.hpp"
#include "tessera/delaunay2.hpp"
#include "tessera/delaunay3.hpp"
#include "tessera/voronoi3.hpp"
#include "tessera/voronoi2.hpp"

namespace tessera::cli {
namespace {

struct EmptyOptions {
  InputOptions input;
  std::string stats;
  bool tin = false;
  unsigned threads = 0;
};

int run_empty(const EmptyOptions& o) {
  Progress progress("tessera empty");
  progress.stage("reading " + o.input.path);
  const PointSet points = read_input(o.input);
  const bool space = points.dimension == 3 && !o.tin;
  progress.stage("triangulating " + std::to_string(points.size()) + " points");
  const Stopwatch clock;
  std::vector<double> center, sites;
  double radius = 0.0;
  auto add_sites = [&](const std::uint32_t* ids, int count) {
    for (int k = 0; k < count; ++k)
      if (ids[k] != kNone) sites.push_back(double(ids[k]) + points.first_index);
  };
  if (space) {
    const Delaunay3 dt(points.coordinates, Delaunay3Options{.threads = o.threads});
    progress.stage("searching the Voronoi diagram");
    const EmptySphere s = largest_empty_sphere(dt);
    center.assign(s.center, s.center + 3);
    radius = s.radius;
    add_sites(s.sites, 4);
  } else {
    const Delaunay2 dt(points.xy(), Delaunay2Options{.threads = o.threads});
    progress.stage("searching the Voronoi diagram");
    const EmptyCircle c = largest_empty_circle(dt);
    center.assign(c.center, c.center + 2);
    radius = c.radius;
    add_sites(c.sites, 3);
  }
  Stats stats;
  stats.add("command", "empty").add("input", o.input.path).add("input_points", points.size())
      .add("dimension", space ? 3 : 2).add("center", center).add("radius", radius).add("sites", sites)
      .add_ms("time_ms", clock.ms());
  stats.print(o.stats.empty() ? "text" : o.stats, {});
  return exit_ok;
}

}  // namespace

Command add_empty(CLI::App& parent) {
  auto options = std::make_shared<EmptyOptions>();
  CLI::App* app = parent.add_subcommand(
      "empty", "The largest empty circle (2D) or sphere (x y z input) centerd in the convex hull of INPUT's points");
  add_input_options(*app, options->input);
  add_stats_option(*app, options->stats);
  add_threads_option(*app, options->threads);
  app->add_flag("--tin", options->tin, "x y z input: the largest empty circle of x and y (default: a sphere in space)");
  app->footer(std::string("Prints the center, the radius and the input points on the circle or sphere (numbered as in "
                          "the input). Which Voronoi vertices lie in the hull is decided exactly.\n\n") +
              kExitCodeHelp);
  return {app, [options] { return run_empty(*options); }};
}

}  // namespace tessera::cli
