// What tessera cdt, mesh and triangle share: the PSLG as a Cdt2 with its domain (seeds
// outside the triangulation reported at their line in the input), the outputs, the
// refinement statistics.
#pragma once

#include <string>
#include <vector>

#include "common.hpp"
#include "tessera/cdt2.hpp"
#include "tessera/mesh2.hpp"

namespace tessera::cli {

// INPUT and the --domain/--hull options of cdt and mesh.
void add_pslg_input(CLI::App& app, std::string& input);
void add_domain_options(CLI::App& app, std::string& domain, bool& hull);

// The default domain rule of an input: even-odd for polygons, enclosed by the segments for a
// .poly or .node + .edge, the convex hull without segments.
DomainRule default_domain_rule(const Pslg& pslg);

// The CDT of the PSLG with its domain: holes, and regions (with their area limits when
// `region_areas`; attributes always). InputError at the hole's or region's own line when its
// seed lies outside the triangulation.
Cdt2 build_cdt(const Pslg& pslg, DomainRule rule, bool split_crossings, bool use_holes = true,
               bool use_regions = true, bool region_areas = true);

void write_cdt_outputs(const std::vector<std::string>& paths, const std::vector<OutputFormat>& formats,
                       const Cdt2& cdt, const Pslg& pslg, const CdtWriteOptions& base);

// The CDT's counts; the mesh's quality, histograms and the triangles left bad with why.
void add_cdt_stats(Stats& stats, const Cdt2& cdt);
void add_mesh_stats(Stats& stats, const MeshReport& report);

}  // namespace tessera::cli
