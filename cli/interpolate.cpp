// tessera interpolate INPUT [--at QUERIES | --grid ...] [-o OUT]... : values given at the
// points of INPUT (x y value per line), interpolated at query points or over a raster.
#include <cmath>
#include <memory>

#include "common.hpp"
#include "tessera/delaunay2.hpp"
#include "tessera/interpolate.hpp"

namespace tessera::cli {
namespace {

struct InterpolateOptions {
  InputOptions input;
  OutputOptions output;
  std::string stats;
  std::string method = "natural";
  std::string at;                 // query points file
  std::size_t columns = 512;      // raster width in cells (unless --cell)
  double cell = 0.0;              // raster cell size
  std::vector<double> box;        // xmin ymin xmax ymax of the raster
  unsigned threads = 0;
};

int run_interpolate(const InterpolateOptions& o) {
  const std::vector<OutputFormat> formats =
      o.at.empty() ? output_formats(o.output, {Content::raster}, "; --at writes values at points as .txt")
                   : output_formats(o.output, {Content::values});
  if (!o.box.empty() && (o.box.size() != 4 || !(o.box[0] < o.box[2]) || !(o.box[1] < o.box[3])))
    throw UsageError("--box needs XMIN YMIN XMAX YMAX with XMIN < XMAX and YMIN < YMAX");
  if (o.cell < 0 || !std::isfinite(o.cell)) throw UsageError("--cell must be a positive size");

  Progress progress("tessera interpolate");
  progress.stage("reading " + o.input.path);
  InputOptions with_values = o.input;
  with_values.dimension = 3;
  const PointSet points = read_input(with_values);
  const std::vector<double> values = points.z();
  progress.stage("triangulating " + std::to_string(points.size()) + " points");
  const Stopwatch build_clock;
  const Delaunay2 dt(points.xy(), Delaunay2Options{.threads = o.threads});
  const double build_ms = build_clock.ms();
  const auto method = o.method == "linear" ? InterpolationMethod::linear : InterpolationMethod::natural_neighbor;

  std::vector<double> queries;
  RasterView raster;
  if (!o.at.empty()) {
    InputOptions q;
    q.path = o.at;
    q.dimension = 2;
    queries = read_input(q).xy();
  } else {
    // The raster: the data's bounding box unless --box, cells of --cell or a width of
    // --columns cells, rows to cover the height.
    double xmin = INFINITY, ymin = INFINITY, xmax = -INFINITY, ymax = -INFINITY;
    if (o.box.size() == 4) {
      xmin = o.box[0], ymin = o.box[1], xmax = o.box[2], ymax = o.box[3];
    } else {
      const auto xy = dt.points();
      for (std::size_t i = 0; i + 1 < xy.size(); i += 2)
        xmin = std::min(xmin, xy[i]), xmax = std::max(xmax, xy[i]), ymin = std::min(ymin, xy[i + 1]), ymax = std::max(ymax, xy[i + 1]);
    }
    if (!(xmax > xmin) || !(ymax > ymin)) throw UsageError("the raster's bounds have no area (give --box)");
    raster.cell = o.cell > 0 ? o.cell : (xmax - xmin) / static_cast<double>(o.columns);
    raster.ncols = static_cast<std::size_t>(std::ceil((xmax - xmin) / raster.cell));
    raster.nrows = static_cast<std::size_t>(std::ceil((ymax - ymin) / raster.cell));
    if (raster.ncols * raster.nrows > 100'000'000) throw UsageError("the raster would have over 10^8 cells (give a larger --cell)");
    raster.x = xmin;
    raster.y = ymin;
    queries.reserve(2 * raster.ncols * raster.nrows);
    for (std::size_t r = 0; r < raster.nrows; ++r)  // from the top row, cell centers
      for (std::size_t c = 0; c < raster.ncols; ++c) {
        queries.push_back(raster.x + (static_cast<double>(c) + 0.5) * raster.cell);
        queries.push_back(raster.y + (static_cast<double>(raster.nrows - r) - 0.5) * raster.cell);
      }
  }
  progress.stage("interpolating at " + std::to_string(queries.size() / 2) + " points");
  const Stopwatch clock;
  const std::vector<Interpolated> result = interpolate(dt, values, queries, method);
  const double interpolate_ms = clock.ms();

  std::vector<double> grid(result.size());
  std::size_t inside = 0;
  for (std::size_t k = 0; k < result.size(); ++k) {
    grid[k] = result[k].value;
    inside += !std::isnan(result[k].value);
  }
  raster.values = grid;
  const Stopwatch write_clock;
  for (std::size_t k = 0; k < o.output.paths.size(); ++k) {
    progress.stage("writing " + o.output.paths[k]);
    if (!o.at.empty()) {
      write_interpolated(o.output.paths[k], queries, result);
    } else {
      WriteOptions options;
      options.format = formats[k];
      write_raster(o.output.paths[k], raster, options);
    }
  }
  Stats stats;
  stats.add("command", "interpolate").add("input", o.input.path).add("method", o.method)
      .add("input_points", points.size()).add("vertices", dt.vertex_count()).add("queries", result.size())
      .add("inside_hull", inside).add_ms("build_ms", build_ms).add_ms("interpolate_ms", interpolate_ms)
      .add_ms("write_ms", write_clock.ms()).add("outputs", o.output.paths);
  if (o.at.empty()) stats.add("grid", std::vector<double>{static_cast<double>(raster.ncols), static_cast<double>(raster.nrows), raster.x, raster.y, raster.cell});
  stats.print(o.stats, o.output.paths);
  return exit_ok;
}

}  // namespace

Command add_interpolate(CLI::App& parent) {
  auto options = std::make_shared<InterpolateOptions>();
  CLI::App* app = parent.add_subcommand("interpolate", "Interpolate the values of INPUT (x y value) at points or over a raster");
  add_input_options(*app, options->input);
  add_output_options(*app, options->output, "the values");
  add_stats_option(*app, options->stats);
  add_threads_option(*app, options->threads);
  app->add_option("--method", options->method, "natural (natural neighbour, Sibson: default) or linear (the triangles' planes)")
      ->check(CLI::IsMember({"natural", "linear"}));
  app->add_option("--at", options->at, "Interpolate at the points of this file (written as .txt: x y value dx dy)");
  app->add_option("--columns", options->columns, "Raster width in cells (default 512)")->check(CLI::Range(1, 100000));
  app->add_option("--cell", options->cell, "Raster cell size (instead of --columns)");
  app->add_option("--box", options->box, "Raster extent XMIN YMIN XMAX YMAX (default: the data's bounding box)")
      ->expected(4);
  app->footer(std::string("INPUT lines hold x y value (the third column is the value). Outside the convex hull of the "
                          "data the value is NaN: -9999 (NODATA) in .asc grids, transparent in .png pictures, 'nan' in "
                          ".txt.\nOutputs by extension: .asc (ESRI ASCII grid) and .png (a picture) for a raster, .txt "
                          "for --at.\n\n") +
              kExitCodeHelp);
  return {app, [options] { return run_interpolate(*options); }};
}

}  // namespace tessera::cli
