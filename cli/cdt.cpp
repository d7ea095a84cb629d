// tessera cdt INPUT [-o OUT]... : the constrained Delaunay triangulation of a planar
// straight-line graph (.poly, .node + .edge, WKT or GeoJSON polygons).
#include <memory>

#include "pslg.hpp"

namespace tessera::cli {
namespace {

struct CdtOptions {
  std::string input;
  OutputOptions output;
  std::string stats;
  std::string domain;
  bool hull = false;
  bool reject_crossings = false;
};

int run_cdt(const CdtOptions& o) {
  const std::vector<OutputFormat> formats = output_formats(o.output, {Content::constrained_triangulation});
  if (o.hull && !o.domain.empty() && o.domain != "hull") throw UsageError("--hull and --domain " + o.domain + " contradict");
  Progress progress("tessera cdt");
  progress.stage("reading " + o.input);
  const Stopwatch read_clock;
  const Pslg pslg = read_pslg(o.input);
  const double read_ms = read_clock.ms();
  const DomainRule rule = o.hull ? DomainRule::hull : !o.domain.empty() ? *parse_domain_rule(o.domain) : default_domain_rule(pslg);
  progress.stage("triangulating " + std::to_string(pslg.size()) + " points, " + std::to_string(pslg.segments.size() / 2) + " segments");
  const Stopwatch build_clock;
  const Cdt2 cdt = build_cdt(pslg, rule, !o.reject_crossings);
  const double build_ms = build_clock.ms();
  const Stopwatch write_clock;
  CdtWriteOptions options;
  options.first_index = pslg.first_index;
  options.attributes = !pslg.regions.empty();
  write_cdt_outputs(o.output.paths, formats, cdt, pslg, options);
  const double write_ms = write_clock.ms();
  Stats stats;
  stats.add("command", "cdt").add("input", o.input);
  add_cdt_stats(stats, cdt);
  stats.add_ms("read_ms", read_ms).add_ms("build_ms", build_ms).add_ms("write_ms", write_ms).add("outputs", o.output.paths);
  stats.print(o.stats, o.output.paths);
  return exit_ok;
}

}  // namespace

void add_pslg_input(CLI::App& app, std::string& input) {
  app.add_option("INPUT", input,
                 "A planar straight-line graph: .poly (Triangle), .node (+ the .edge beside it), .wkt or .geojson "
                 "polygons (closed rings; inner rings are holes)")
      ->required();
}

void add_domain_options(CLI::App& app, std::string& domain, bool& hull) {
  app.add_option("--domain", domain,
                 "Which triangles to keep: enclosed (by the segments, default for .poly and .node + .edge), "
                 "even-odd (default for polygons: nested rings alternate), hull (the whole convex hull)")
      ->check(CLI::IsMember(strings(domain_rule_names())));
  app.add_flag("--hull", hull, "The same as --domain hull (Triangle's -c)");
}

Command add_cdt(CLI::App& parent) {
  auto options = std::make_shared<CdtOptions>();
  CLI::App* app = parent.add_subcommand("cdt", "Constrained Delaunay triangulation of a planar straight-line graph");
  add_pslg_input(*app, options->input);
  add_output_options(*app, options->output, "the triangulation");
  add_stats_option(*app, options->stats);
  add_domain_options(*app, options->domain, options->hull);
  app->add_flag("--reject-crossings", options->reject_crossings,
                "Crossing segments are an input error naming both (default: split at the crossing)");
  app->footer(std::string("Outputs by extension: .node .ele .poly .neigh .edge (Triangle's files, with boundary markers; "
                          "numbered as the input), .vtu, .mesh (medit), .svg (constrained edges bold), .off .ply .obj "
                          ".geojson.\nWithout -o, prints the statistics.\n\n") +
              kExitCodeHelp);
  return {app, [options] { return run_cdt(*options); }};
}

}  // namespace tessera::cli
