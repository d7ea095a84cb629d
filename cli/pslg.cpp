#include "pslg.hpp"

#include <algorithm>
#include <cstdio>

namespace tessera::cli {
namespace {
std::string point_text(double x, double y) {
  char text[64];
  std::snprintf(text, sizeof text, "(%.17g, %.17g)", x, y);
  return text;
}
}  // namespace

DomainRule default_domain_rule(const Pslg& pslg) {
  if (pslg.polygons) return DomainRule::even_odd;
  return pslg.segments.empty() ? DomainRule::hull : DomainRule::enclosed;
}

DomainRule domain_rule_named(const std::string& name) {
  if (name == "hull") return DomainRule::hull;
  if (name == "enclosed") return DomainRule::enclosed;
  if (name == "even-odd") return DomainRule::even_odd;
  throw UsageError("--domain must be hull, enclosed or even-odd, not '" + name + "'");
}

std::string domain_rule_name(DomainRule rule) {
  switch (rule) {
    case DomainRule::hull: return "hull";
    case DomainRule::enclosed: return "enclosed";
    case DomainRule::even_odd: return "even-odd";
  }
  return "?";
}

Cdt2 build_cdt(const Pslg& pslg, DomainRule rule, bool split_crossings, bool use_holes, bool use_regions,
               bool region_areas) {
  Cdt2 cdt(pslg.xy, pslg.segments, pslg.segment_markers, Cdt2Options{.split_crossings = split_crossings});
  if (pslg.attribute_count != 0) cdt.set_vertex_attributes(pslg.attribute_count, pslg.point_attributes);
  Domain2 domain{rule, {}, {}};
  if (use_holes) domain.holes = pslg.holes;
  if (use_regions)
    for (const PslgRegion& r : pslg.regions) domain.regions.push_back({r.x, r.y, r.attribute, region_areas ? r.max_area : -1.0});
  if (cdt.dimension() < 2) {
    // Collinear or single points: no triangle holds a seed; the domain is empty anyway.
    if (!domain.holes.empty() || !domain.regions.empty()) {
      const Pslg::Location& at = !domain.holes.empty() ? pslg.hole_locations.at(0) : pslg.region_locations.at(0);
      throw InputError(std::string(!domain.holes.empty() ? "hole" : "region") +
                           " outside the triangulation (the vertices are collinear: there are no triangles)",
                       at.file, at.line, at.column);
    }
    return cdt;
  }
  try {
    cdt.set_domain(domain);
  } catch (const InputError&) {
    // Name the first seed outside, at its line (only on this error path: one pass per seed).
    for (std::size_t k = 0; k < domain.holes.size() / 2; ++k) {
      try {
        cdt.set_domain({rule, {domain.holes[2 * k], domain.holes[2 * k + 1]}, {}});
      } catch (const InputError&) {
        const Pslg::Location& at = pslg.hole_locations.at(k);
        throw InputError("hole " + std::to_string(k + pslg.first_index) + " at " + point_text(domain.holes[2 * k], domain.holes[2 * k + 1]) +
                             " lies outside the triangulation", at.file, at.line, at.column);
      }
    }
    for (std::size_t k = 0; k < domain.regions.size(); ++k) {
      try {
        cdt.set_domain({rule, {}, {domain.regions[k]}});
      } catch (const InputError&) {
        const Pslg::Location& at = pslg.region_locations.at(k);
        throw InputError("region " + std::to_string(k + pslg.first_index) + " at " + point_text(domain.regions[k].x, domain.regions[k].y) +
                             " lies outside the triangulation", at.file, at.line, at.column);
      }
    }
    throw;
  }
  return cdt;
}

MeshReport refine_mesh(Cdt2& cdt, const MeshOptions& options, bool conforming) {
  if (!conforming) return refine(cdt, options);
  MeshOptions gabriel;
  gabriel.conforming = true;
  gabriel.max_steiner = options.max_steiner;
  gabriel.segment_splits = options.segment_splits;
  const bool quality = options.min_angle > 0 || options.max_area > 0 || options.max_area_at ||
                       std::any_of(cdt.domain().regions.begin(), cdt.domain().regions.end(),
                                   [](const Region2& r) { return r.max_area > 0; });
  if (!quality) return refine(cdt, gabriel);
  MeshReport total;
  for (int round = 0; round < 4; ++round) {
    MeshOptions q = options;
    q.max_steiner = options.max_steiner - std::min(options.max_steiner, total.steiner_points);
    const MeshReport a = refine(cdt, q);
    gabriel.max_steiner = options.max_steiner - std::min(options.max_steiner, total.steiner_points + a.steiner_points);
    const MeshReport b = refine(cdt, gabriel);
    total.steiner_points += a.steiner_points + b.steiner_points;
    total.segment_splits += a.segment_splits + b.segment_splits;
    total.circumcentres += a.circumcentres;
    total.rejected_circumcentres += a.rejected_circumcentres;
    total.budget_exhausted = a.budget_exhausted || b.budget_exhausted;
    total.unsplit_subsegments = b.unsplit_subsegments;
    total.remaining = a.remaining;
    total.remaining_count = a.remaining_count;
    total.quality = b.quality;
    if (b.steiner_points == 0 || total.budget_exhausted) break;
  }
  // The bad triangles are those of the last quality round (a conforming split after it may
  // have made a few more); the quality figures are the final mesh's.
  total.quality = mesh_quality(cdt);
  return total;
}

void check_cdt_formats(const OutputOptions& output, const std::vector<OutputFormat>& formats) {
  for (std::size_t k = 0; k < formats.size(); ++k)
    switch (formats[k]) {
      case OutputFormat::txt:
      case OutputFormat::asc:
      case OutputFormat::png:
      case OutputFormat::face:
        throw UsageError(output.paths[k] + ": ." + std::string(output_format_name(formats[k])) +
                         " does not hold a constrained triangulation (write .node .ele .poly .neigh .edge .vtu .mesh .svg "
                         ".off .ply .obj .geojson)");
      default: break;
    }
}

void write_cdt_outputs(const std::vector<std::string>& paths, const std::vector<OutputFormat>& formats,
                       const Cdt2& cdt, const Pslg& pslg, const CdtWriteOptions& base) {
  for (std::size_t k = 0; k < paths.size(); ++k) {
    CdtWriteOptions options = base;
    options.format = formats[k];
    options.point_markers = pslg.point_markers;
    write_cdt(paths[k], cdt, options);
  }
}

void add_cdt_stats(Stats& stats, const Cdt2& cdt) {
  const Cdt2Report& r = cdt.report();
  stats.add("input_points", cdt.input_size()).add("segments", cdt.segment_count()).add("vertices", cdt.point_count())
      .add("triangles", cdt.triangle_count()).add("constrained_edges", cdt.constrained_edges().size() / 2)
      .add("crossings", r.crossings.size()).add("merged_segments", r.merged_segments.size())
      .add("degenerate_segments", r.degenerate_segments.size()).add("dimension", cdt.dimension())
      .add("domain", domain_rule_name(cdt.domain().rule));
}

void add_mesh_stats(Stats& stats, const MeshReport& report) {
  const MeshQuality& q = report.quality;
  std::vector<double> angles(q.angle_histogram.begin(), q.angle_histogram.end());
  std::vector<double> ratios(q.radius_edge_histogram.begin(), q.radius_edge_histogram.end());
  stats.add("steiner_points", report.steiner_points).add("segment_splits", report.segment_splits)
      .add("circumcentres", report.circumcentres).add("rejected_circumcentres", report.rejected_circumcentres)
      .add("budget_exhausted", report.budget_exhausted ? "yes" : "no").add("min_angle", q.min_angle)
      .add("max_angle", q.max_angle).add("max_radius_edge", q.max_radius_edge).add("area", q.area)
      .add("angle_histogram_10deg", angles).add("radius_edge_histogram", ratios)
      .add("bad_triangles", report.remaining_count);
  if (report.unsplit_subsegments != 0) stats.add("unsplit_subsegments", report.unsplit_subsegments);
  std::vector<std::string> why;
  for (std::size_t k = 0; k < report.remaining.size() && k < 20; ++k) {
    const BadTriangle& b = report.remaining[k];
    char head[160];
    std::snprintf(head, sizeof head, "triangle %u %u %u, min angle %.4g deg, area %.4g: ", b.vertices[0], b.vertices[1],
                  b.vertices[2], b.min_angle, b.area);
    why.push_back(head + b.reason);
  }
  stats.add("bad_triangles_why", why);
}

}  // namespace tessera::cli
