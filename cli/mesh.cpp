// tessera mesh INPUT [-o OUT]... : a quality mesh (Delaunay refinement) of a planar
// straight-line graph, with the quality histograms and the triangles left bad, and why.
#include <cmath>
#include <memory>

#include "pslg.hpp"

namespace tessera::cli {
namespace {

struct MeshCliOptions {
  std::string input;
  OutputOptions output;
  std::string stats;
  std::string domain;
  bool hull = false;
  bool reject_crossings = false;
  double min_angle = 20.0;
  double max_area = -1.0;
  std::size_t max_steiner = 0;  // 0: no budget
  bool conforming = false;
  std::string no_steiner_on;  // "", boundary, segments
};

int run_mesh(const MeshCliOptions& o) {
  const std::vector<OutputFormat> formats = output_formats(o.output, {Content::constrained_triangulation});
  if (o.hull && !o.domain.empty() && o.domain != "hull") throw UsageError("--hull and --domain " + o.domain + " contradict");
  if (!(o.min_angle >= 0 && o.min_angle <= 60)) throw UsageError("--min-angle must be in [0, 60] degrees");
  if (std::isnan(o.max_area)) throw UsageError("--max-area must be a number");
  Progress progress("tessera mesh");
  progress.stage("reading " + o.input);
  const Stopwatch read_clock;
  const Pslg pslg = read_pslg(o.input);
  const double read_ms = read_clock.ms();
  const DomainRule rule = o.hull ? DomainRule::hull : !o.domain.empty() ? *parse_domain_rule(o.domain) : default_domain_rule(pslg);
  progress.stage("triangulating");
  const Stopwatch build_clock;
  Cdt2 cdt = build_cdt(pslg, rule, !o.reject_crossings);
  const double build_ms = build_clock.ms();
  progress.stage("refining");
  MeshOptions mesh;
  mesh.min_angle = o.min_angle;
  mesh.max_area = o.max_area;
  if (o.max_steiner != 0) mesh.max_steiner = o.max_steiner;
  mesh.segment_splits = o.no_steiner_on == "boundary"   ? MeshOptions::SegmentSplits::interior_only
                        : o.no_steiner_on == "segments" ? MeshOptions::SegmentSplits::none
                                                        : MeshOptions::SegmentSplits::all;
  const Stopwatch refine_clock;
  // --conforming alone (--min-angle 0, no area limit): conforming Delaunay; with a bound: both.
  const MeshReport report = o.conforming ? refine_conforming(cdt, mesh) : refine(cdt, mesh);
  const double refine_ms = refine_clock.ms();
  const Stopwatch write_clock;
  CdtWriteOptions options;
  options.first_index = pslg.first_index;
  options.attributes = !pslg.regions.empty();
  options.title = "quality mesh";
  write_cdt_outputs(o.output.paths, formats, cdt, pslg, options);
  const double write_ms = write_clock.ms();
  Stats stats;
  stats.add("command", "mesh").add("input", o.input);
  add_cdt_stats(stats, cdt);
  add_mesh_stats(stats, report);
  stats.add_ms("read_ms", read_ms).add_ms("build_ms", build_ms).add_ms("refine_ms", refine_ms).add_ms("write_ms", write_ms)
      .add("outputs", o.output.paths);
  stats.print(o.stats, o.output.paths);
  return exit_ok;
}

}  // namespace

Command add_mesh(CLI::App& parent) {
  auto options = std::make_shared<MeshCliOptions>();
  CLI::App* app = parent.add_subcommand("mesh", "Quality triangle mesh (Delaunay refinement) of a planar straight-line graph");
  add_pslg_input(*app, options->input);
  add_output_options(*app, options->output, "the mesh");
  app->add_option("--stats", options->stats,
                  "Print counts, the angle and radius-edge histograms, the triangles left bad (and why) and times "
                  "in ms on stdout: json or text")
      ->check(CLI::IsMember({"json", "text"}));
  add_domain_options(*app, options->domain, options->hull);
  app->add_flag("--reject-crossings", options->reject_crossings, "Crossing segments are an input error");
  app->add_option("--min-angle", options->min_angle, "Smallest angle wanted, in degrees, at most 60 (default 20; 0: none; above 34 what can be reached is reported)");
  app->add_option("--max-area", options->max_area,
                  "Largest triangle area (default: none; regions of a .poly add their own limits)");
  app->add_option("--max-steiner", options->max_steiner, "At most this many Steiner points (default: no limit)")
      ->check(CLI::PositiveNumber);
  app->add_option("--no-steiner-on", options->no_steiner_on,
                  "Keep segments whole: 'boundary' (those with the domain on one side, Triangle's -Y) or "
                  "'segments' (all of them, -YY); triangles this leaves bad are reported")
      ->check(CLI::IsMember({"boundary", "segments"}));
  app->add_flag("--conforming", options->conforming,
                "Conforming Delaunay: every edge Delaunay, not only constrained Delaunay (with the quality bounds "
                "unless --min-angle 0)");
  app->footer(std::string("Outputs as for 'tessera cdt'. Triangles that cannot meet the bound (small input angles, "
                          "the budget) are kept and reported with the reason.\nWithout -o, prints the statistics.\n\n") +
              kExitCodeHelp);
  return {app, [options] { return run_mesh(*options); }};
}

}  // namespace tessera::cli
