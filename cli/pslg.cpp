#include "pslg.hpp"

#include <algorithm>
#include <cstdio>

namespace tessera::cli {
DomainRule default_domain_rule(const Pslg& pslg) {
  if (pslg.polygons) return DomainRule::even_odd;
  return pslg.segments.empty() ? DomainRule::hull : DomainRule::enclosed;
}

Cdt2 build_cdt(const Pslg& pslg, DomainRule rule, bool split_crossings, bool use_holes, bool use_regions,
               bool region_areas) {
  Cdt2 cdt(pslg.xy, pslg.segments, pslg.segment_markers, Cdt2Options{.split_crossings = split_crossings});
  if (pslg.attribute_count != 0) cdt.set_vertex_attributes(pslg.attribute_count, pslg.point_attributes);
  Domain2 domain{rule, {}, {}};
  if (use_holes) domain.holes = pslg.holes;
  if (use_regions)
    for (const PslgRegion& r : pslg.regions) domain.regions.push_back({r.x, r.y, r.attribute, region_areas ? r.max_area : -1.0});
  try {
    cdt.set_domain(domain);
  } catch (const SeedError& e) {
    // The seed's problem belongs to its line of the input.
    const auto& locations = e.kind() == SeedError::Kind::hole ? pslg.hole_locations : pslg.region_locations;
    const Pslg::Location& at = locations.at(e.index());
    throw InputError(std::string(e.kind() == SeedError::Kind::hole ? "hole " : "region ") +
                         std::to_string(e.index() + pslg.first_index) + e.detail(),
                     at.file, at.line, at.column);
  }
  return cdt;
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
      .add("domain", std::string(domain_rule_name(cdt.domain().rule)));
}

void add_mesh_stats(Stats& stats, const MeshReport& report) {
  const MeshQuality& q = report.quality;
  std::vector<double> angles(q.angle_histogram.begin(), q.angle_histogram.end());
  std::vector<double> ratios(q.radius_edge_histogram.begin(), q.radius_edge_histogram.end());
  stats.add("steiner_points", report.steiner_points).add("segment_splits", report.segment_splits)
      .add("circumcenters", report.circumcenters).add("rejected_circumcenters", report.rejected_circumcenters)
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
