// tessera voronoi INPUT [-o OUT]... : the Voronoi cells of the points, clipped to a box or a
// convex polygon.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include "common.hpp"
#include "tessera/delaunay2.hpp"
#include "tessera/voronoi2.hpp"

namespace tessera::cli {
namespace {

struct VoronoiOptions {
  InputOptions input;
  OutputOptions output;
  std::string stats;
  std::vector<double> box;
  std::string clip;
};

// The points' bounding box grown on every side by 10% of its larger side, so that the
// outer cells show some of their unbounded extent, and collinear points still get an area.
std::array<double, 4> default_box(std::span<const double> xy) {
  double xmin = xy[0], xmax = xy[0], ymin = xy[1], ymax = xy[1];
  for (std::size_t i = 0; i < xy.size(); i += 2) {
    xmin = std::min(xmin, xy[i]), xmax = std::max(xmax, xy[i]);
    ymin = std::min(ymin, xy[i + 1]), ymax = std::max(ymax, xy[i + 1]);
  }
  double margin = 0.1 * std::max(xmax - xmin, ymax - ymin);
  if (!(margin > 0)) margin = std::max({std::fabs(xmin), std::fabs(ymin), 1.0}) * 0.1;  // a single point
  if (!std::isfinite(margin)) margin = std::max(xmax - xmin, ymax - ymin);  // spans beyond the double range
  return {xmin - margin, ymin - margin, xmax + margin, ymax + margin};
}

int run_voronoi(const VoronoiOptions& o) {
  const std::vector<OutputFormat> formats = output_formats(o.output);
  for (std::size_t k = 0; k < formats.size(); ++k)
    if (formats[k] == OutputFormat::node || formats[k] == OutputFormat::ele || formats[k] == OutputFormat::neigh ||
        formats[k] == OutputFormat::edge || formats[k] == OutputFormat::txt)
      throw UsageError(o.output.paths[k] + ": ." + std::string(output_format_name(formats[k])) +
                       " files hold triangulations or graphs; write Voronoi cells as .svg .geojson .off .ply .obj or .vtu");
  if (!o.box.empty() &&
      (!std::all_of(o.box.begin(), o.box.end(), [](double v) { return std::isfinite(v); }) || !(o.box[0] < o.box[2]) ||
       !(o.box[1] < o.box[3])))
    throw UsageError("--box needs finite XMIN YMIN XMAX YMAX with XMIN < XMAX and YMIN < YMAX");

  Progress progress("tessera voronoi");
  progress.stage("reading " + o.input.path);
  const Stopwatch read_clock;
  const PointSet points = read_input(o.input);
  std::vector<double> polygon;
  if (!o.clip.empty()) {
    ReadOptions clip_options;
    clip_options.dimension = 2;
    polygon = read_points(o.clip, clip_options).coordinates;
  }
  const double read_ms = read_clock.ms();

  progress.stage("triangulating " + std::to_string(points.size()) + " points");
  const std::vector<double> xy = points.xy();
  const Stopwatch build_clock;
  const Delaunay2 dt(xy);
  const double build_ms = build_clock.ms();

  progress.stage("clipping the Voronoi cells");
  const Stopwatch cells_clock;
  std::optional<std::array<double, 4>> box;
  ClippedCells2 cells;
  if (!polygon.empty()) {
    try {
      cells = clip_cells(dt, polygon);
    } catch (const InputError& e) {
      // The polygon's problem belongs to its file.
      throw InputError("clip polygon: " + e.reason(), o.clip, 1, 1);
    }
  } else {
    box = o.box.empty() ? default_box(xy) : std::array<double, 4>{o.box[0], o.box[1], o.box[2], o.box[3]};
    cells = clip_cells(dt, (*box)[0], (*box)[1], (*box)[2], (*box)[3]);
  }
  const double cells_ms = cells_clock.ms();

  CellsView view;
  view.xy = cells.xy;
  view.offsets = cells.offsets;
  view.representative = cells.representative;
  view.sites = xy;
  view.box = box;
  view.clip_polygon = polygon;
  const Stopwatch write_clock;
  for (std::size_t k = 0; k < o.output.paths.size(); ++k) {
    progress.stage("writing " + o.output.paths[k]);
    WriteOptions options;
    options.format = formats[k];
    write_cells(o.output.paths[k], view, options);
  }
  const double write_ms = write_clock.ms();

  std::size_t nonempty = 0, empty = 0;
  double area = 0;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (cells.representative[i] != i) continue;
    if (cells.offsets[i + 1] - cells.offsets[i] >= 3) ++nonempty;
    else ++empty;
    area += cells.area[i];
  }
  Stats stats;
  stats.add("command", "voronoi").add("input", o.input.path).add("input_points", points.size())
      .add("vertices", dt.vertex_count()).add("duplicates", points.size() - dt.vertex_count())
      .add("triangles", dt.triangle_count()).add("hull_size", dt.hull().size()).add("dimension", dt.dimension())
      .add("input_dimension", points.dimension).add("cells", nonempty).add("empty_cells", empty)
      .add("cell_area", area);
  if (box) stats.add("box", std::vector<double>(box->begin(), box->end()));
  else stats.add("clip", o.clip);
  stats.add_ms("read_ms", read_ms).add_ms("build_ms", build_ms).add_ms("cells_ms", cells_ms).add_ms("write_ms", write_ms)
      .add("outputs", o.output.paths);
  stats.print(o.stats, o.output.paths);
  return exit_ok;
}

}  // namespace

Command add_voronoi(CLI::App& parent) {
  auto options = std::make_shared<VoronoiOptions>();
  CLI::App* app = parent.add_subcommand("voronoi", "Voronoi cells of the points of INPUT, clipped to a box or polygon");
  add_input_options(*app, options->input);
  add_output_options(*app, options->output, "the cells");
  add_stats_option(*app, options->stats);
  auto* box = app->add_option("--box", options->box,
                              "Clip the cells to XMIN YMIN XMAX YMAX (default: the points' bounding box grown by "
                              "10% of its larger side on every side)")
                  ->expected(4)
                  ->allow_extra_args(true);
  app->add_option("--clip", options->clip,
                  "Clip the cells to the convex polygon whose vertices (counter-clockwise) this points file lists")
      ->excludes(box);
  app->footer(std::string("Outputs by extension: .svg (a picture), .geojson (one Polygon per input point, property "
                          "\"site\"; a duplicate repeats its cell, an empty cell is a null geometry), .off .ply .obj "
                          ".vtu (one polygon per distinct cell).\nWithout -o, prints the statistics.\n\n") +
              kExitCodeHelp);
  return {app, [options] { return run_voronoi(*options); }};
}

}  // namespace tessera::cli
