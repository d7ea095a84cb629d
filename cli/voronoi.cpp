// tessera voronoi INPUT [-o OUT]... : the Voronoi cells of the points, clipped to a box or a
// convex polygon.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <variant>

#include "common.hpp"
#include "tessera/delaunay2.hpp"
#include "tessera/regular2.hpp"
#include "tessera/regular3.hpp"
#include "tessera/voronoi2.hpp"
#include "tessera/voronoi3.hpp"

namespace tessera::cli {
namespace {

struct VoronoiOptions {
  InputOptions input;
  OutputOptions output;
  std::string stats;
  std::vector<double> box;
  std::string clip;
  std::string cell_format = "%i %v %n";  // 3D: each line of a .txt output (--format is the output format)
  unsigned threads = 0;                   // 0 = one per core
};

// x y z points: the 3D cells (Voronoi3) clipped to a box.
int run_voronoi3(const VoronoiOptions& o, const std::vector<OutputFormat>& formats, const PointSet& points,
                 double read_ms, Progress& progress) {
  output_formats(o.output, {Content::cells3}, "; .txt writes one --cell-format line per point");
  if (!o.clip.empty()) throw UsageError("--clip takes a polygon: 2D points only (3D: --box)");
  if (!o.box.empty() && o.box.size() != 6) throw UsageError("--box needs XMIN YMIN ZMIN XMAX YMAX ZMAX for x y z points");
  bool geometry = false;
  for (const OutputFormat f : formats) geometry = geometry || f != OutputFormat::txt;
  geometry = geometry || cell_format_needs_geometry(o.cell_format);
  try {
    check_cell_format(o.cell_format, true, !points.weights.empty());
  } catch (const InputError& e) {
    throw UsageError("--cell-format: " + e.reason());
  }
  const ClipRegion3 box = o.box.empty() ? default_clip_region(points.coordinates)
                                        : ClipRegion3::box(o.box[0], o.box[1], o.box[2], o.box[3], o.box[4], o.box[5]);
  const bool weighted = !points.weights.empty();
  progress.stage("tetrahedralizing " + std::to_string(points.size()) + (weighted ? " weighted" : "") + " points");
  const Stopwatch build_clock;
  const Delaunay3Options build{.seed = 0, .threads = o.threads};
  // Weighted: the regular triangulation and its power cells.
  using Triangulation = std::variant<Delaunay3, Regular3>;
  const Triangulation triangulation =
      weighted ? Triangulation(std::in_place_type<Regular3>, points.coordinates, points.weights, build)
               : Triangulation(std::in_place_type<Delaunay3>, points.coordinates, build);
  const double build_ms = build_clock.ms();
  progress.stage(weighted ? "clipping the power cells" : "clipping the Voronoi cells");
  const Stopwatch cells_clock;
  Voronoi3Options options;
  options.geometry = geometry;
  options.threads = o.threads;
  const Voronoi3 cells = std::visit([&](const auto& t) { return Voronoi3(t, box, options); }, triangulation);
  const double cells_ms = cells_clock.ms();
  const Stopwatch write_clock;
  for (std::size_t k = 0; k < o.output.paths.size(); ++k) {
    progress.stage("writing " + o.output.paths[k]);
    WriteOptions write;
    write.format = formats[k];
    write_cells3(o.output.paths[k], cells, points.coordinates, o.cell_format, write, points.weights);
  }
  const double write_ms = write_clock.ms();
  std::size_t nonempty = 0, empty = 0;
  double volume = 0;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (cells.representative()[i] != i) continue;
    if (cells.neighbors(i).empty()) ++empty;
    else ++nonempty;
    volume += cells.volume(i);
  }
  Stats stats;
  stats.add("command", "voronoi").add("input", o.input.path).add("input_points", points.size());
  std::visit([&](const auto& t) {
    add_vertex_counts(stats, t, points.size()).add("tetrahedra", t.tetrahedron_count()).add("dimension", t.dimension());
  }, triangulation);
  stats.add("input_dimension", 3)
      .add("cells", nonempty).add("empty_cells", empty).add("cell_volume", volume)
      .add("box", std::vector<double>{box.lo[0], box.lo[1], box.lo[2], box.hi[0], box.hi[1], box.hi[2]})
      .add_ms("read_ms", read_ms).add_ms("build_ms", build_ms).add_ms("cells_ms", cells_ms).add_ms("write_ms", write_ms)
      .add("outputs", o.output.paths);
  stats.print(o.stats, o.output.paths);
  return exit_ok;
}

int run_voronoi(const VoronoiOptions& o) {
  const std::vector<OutputFormat> formats = output_formats(o.output, {Content::cells, Content::cells3});
  if (!o.box.empty() && !std::all_of(o.box.begin(), o.box.end(), [](double v) { return std::isfinite(v); }))
    throw UsageError("--box needs finite bounds");
  if (o.box.size() == 6 && !(o.box[0] < o.box[3] && o.box[1] < o.box[4] && o.box[2] < o.box[5]))
    throw UsageError("--box needs XMIN YMIN ZMIN XMAX YMAX ZMAX with each minimum below its maximum");
  if (o.box.size() != 0 && o.box.size() != 4 && o.box.size() != 6)
    throw UsageError("--box needs 4 values (x y points) or 6 (x y z points)");
  Progress progress("tessera voronoi");
  progress.stage("reading " + o.input.path);
  const Stopwatch read_clock;
  const PointSet points = read_input(o.input);
  if (points.dimension == 3) return run_voronoi3(o, formats, points, read_clock.ms(), progress);
  output_formats(o.output, {Content::cells});
  if (!o.box.empty() && (o.box.size() != 4 || !(o.box[0] < o.box[2]) || !(o.box[1] < o.box[3])))
    throw UsageError("--box needs finite XMIN YMIN XMAX YMAX with XMIN < XMAX and YMIN < YMAX");
  std::vector<double> polygon;
  if (!o.clip.empty()) {
    ReadOptions clip_options;
    clip_options.dimension = 2;
    polygon = read_points(o.clip, clip_options).coordinates;
  }
  const double read_ms = read_clock.ms();

  const bool weighted = !points.weights.empty();
  progress.stage("triangulating " + std::to_string(points.size()) + (weighted ? " weighted" : "") + " points");
  const std::vector<double> xy = points.xy();
  const Stopwatch build_clock;
  const Delaunay2Options build{.threads = o.threads};
  // Weighted: the regular triangulation and its power cells.
  using Triangulation = std::variant<Delaunay2, Regular2>;
  const Triangulation triangulation = weighted ? Triangulation(std::in_place_type<Regular2>, xy, points.weights, build)
                                               : Triangulation(std::in_place_type<Delaunay2>, xy, build);
  const double build_ms = build_clock.ms();

  progress.stage(weighted ? "clipping the power cells" : "clipping the Voronoi cells");
  const Stopwatch cells_clock;
  std::optional<std::array<double, 4>> box;
  ClippedCells2 cells;
  if (!polygon.empty()) {
    try {
      cells = std::visit([&](const auto& t) { return clip_cells(t, polygon); }, triangulation);
    } catch (const InputError& e) {
      // The polygon's problem belongs to its file.
      throw InputError("clip polygon: " + e.reason(), o.clip, 1, 1);
    }
  } else {
    box = o.box.empty() ? default_clip_box(xy) : std::array<double, 4>{o.box[0], o.box[1], o.box[2], o.box[3]};
    cells = std::visit([&](const auto& t) { return clip_cells(t, (*box)[0], (*box)[1], (*box)[2], (*box)[3]); },
                       triangulation);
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
  stats.add("command", "voronoi").add("input", o.input.path).add("input_points", points.size());
  std::visit([&](const auto& t) {
    add_vertex_counts(stats, t, points.size()).add("triangles", t.triangle_count()).add("hull_size", t.hull().size())
        .add("dimension", t.dimension());
  }, triangulation);
  stats.add("input_dimension", points.dimension).add("cells", nonempty).add("empty_cells", empty)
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
  add_weight_options(*app, options->input);
  add_output_options(*app, options->output, "the cells");
  add_stats_option(*app, options->stats);
  auto* box = app->add_option("--box", options->box,
                              "Clip the cells to XMIN YMIN XMAX YMAX, or XMIN YMIN ZMIN XMAX YMAX ZMAX for x y z points "
                              "(default: the points' bounding box grown by 10% of its larger side on every side)")
                  ->expected(4, 6)
                  ->allow_extra_args(true);
  add_threads_option(*app, options->threads, "the triangulation and, x y z points, the cells");
  app->add_option("--cell-format", options->cell_format,
                  "x y z points, .txt outputs: one line per point from this voro++-style format (default "
                  "\"%i %v %n\"): %i id, %x %y %z %q position, %r radius (weighted), %v volume, %F area, %c %C centroid (relative, "
                  "global), %w vertices, %p %P their coordinates, %s faces, %n face neighbours (-1..-6: box "
                  "walls), %a face orders, %f face areas, %t face loops, %% a percent");
  app->add_option("--clip", options->clip,
                  "Clip the cells to the convex polygon whose vertices (counter-clockwise) this points file lists")
      ->excludes(box);
  app->footer(std::string("Outputs by extension: .svg (a picture), .geojson (one Polygon per input point, property "
                          "\"site\"; a duplicate repeats its cell, an empty cell is a null geometry), .off .ply .obj "
                          ".vtu (one polygon per distinct cell).\nx y z points (or --dimension 3) give 3D cells: .txt (one --cell-format line per "
                          "input point), .vtu (VTK polyhedra), .off .ply .obj (every face of every cell).\n"
                          "With --weights or --radii, the power (radical) cells of the weighted points: a hidden "
                          "point's cell is empty.\n"
                          "Without -o, prints the statistics.\n\n") +
              kExitCodeHelp);
  return {app, [options] { return run_voronoi(*options); }};
}

}  // namespace tessera::cli
