// tessera check INPUT [--triangles FILE.ele]: is this a valid Delaunay triangulation?
//
// Without --triangles it builds Tessera's triangulation and runs the library's exact
// validator. With --triangles it checks somebody else's triangles (Triangle's, say) exactly:
// the points' Delaunay triangulation is unique only up to cocircular ties, so a valid answer
// need not equal ours triangle for triangle, and the check is of the properties instead.
#include <cstdio>
#include <memory>

#include "common.hpp"
#include "tessera/delaunay2.hpp"
#include "tessera/delaunay3.hpp"

namespace tessera::cli {
namespace {

struct CheckOptions {
  InputOptions input;
  std::string triangles;
  bool tin = false;
  unsigned threads = 0;
};

int run_check(const CheckOptions& o) {
  Progress progress("tessera check");
  progress.stage("reading " + o.input.path);
  const PointSet points = read_input(o.input);
  if (points.dimension == 3 && !o.tin) {
    if (!o.triangles.empty()) throw UsageError("--triangles checks 2D triangles (x y input, or --tin)");
    progress.stage("tetrahedralizing " + std::to_string(points.size()) + " points");
    const Delaunay3 dt3(points.coordinates, Delaunay3Options{.threads = o.threads});
    progress.stage("validating");
    const std::vector<std::string> problems = validate(dt3).problems;
    const std::string what = std::to_string(points.size()) + " points (" + std::to_string(dt3.vertex_count()) +
                             " distinct), " + std::to_string(dt3.tetrahedron_count()) + " tetrahedra";
    if (problems.empty()) {
      std::printf("OK: %s: a valid Delaunay tetrahedralization\n", what.c_str());
      return exit_ok;
    }
    std::printf("INVALID: %s: %zu problem%s\n", what.c_str(), problems.size(), problems.size() == 1 ? "" : "s");
    for (const std::string& p : problems) std::printf("  %s\n", p.c_str());
    return exit_invalid;
  }
  progress.stage("triangulating " + std::to_string(points.size()) + " points");
  const Delaunay2 dt(points.xy(), Delaunay2Options{.threads = o.threads});

  std::vector<std::string> problems;
  std::string what;
  if (o.triangles.empty()) {
    progress.stage("validating");
    problems = validate(dt).problems;
    what = std::to_string(dt.triangle_count()) + " triangles";
  } else {
    progress.stage("reading " + o.triangles);
    const TriangleSet given = read_ele(o.triangles, points.size());
    progress.stage("checking " + o.triangles);
    problems = validate_triangles(dt, given.triangles).problems;
    what = std::to_string(given.triangles.size() / 3) + " triangles of " + o.triangles;
  }
  progress.stage("done");
  const std::string points_text = std::to_string(points.size()) + " points (" + std::to_string(dt.vertex_count()) +
                                  " distinct)";
  if (problems.empty()) {
    std::printf("OK: %s, %s: a valid Delaunay triangulation\n", points_text.c_str(), what.c_str());
    return exit_ok;
  }
  std::printf("INVALID: %s, %s: %zu problem%s%s\n", points_text.c_str(), what.c_str(), problems.size(),
              problems.size() == 1 ? "" : "s", problems.size() >= 20 ? " (the first ones)" : "");
  for (const std::string& p : problems) std::printf("  %s\n", p.c_str());
  return exit_invalid;
}

}  // namespace

Command add_check(CLI::App& parent) {
  auto options = std::make_shared<CheckOptions>();
  CLI::App* app = parent.add_subcommand("check", "Check exactly that a Delaunay triangulation of INPUT is valid");
  add_input_options(*app, options->input);
  app->add_option("--triangles", options->triangles,
                  "Check the triangles of this Triangle .ele file (node numbers from the file's first "
                  "triangle number) instead of Tessera's own triangulation");
  add_threads_option(*app, options->threads);
  app->add_flag("--tin", options->tin, "x y z input: check the triangulation by x and y instead of the tetrahedralization");
  app->footer(std::string("Prints OK, or INVALID and the problems found (orientation, overlaps, holes, "
                          "unused points, empty circles; for x y z input empty spheres).\n\n") +
              kExitCodeHelp);
  return {app, [options] { return run_check(*options); }};
}

}  // namespace tessera::cli
