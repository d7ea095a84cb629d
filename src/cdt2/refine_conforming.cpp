// Quality and conforming Delaunay refinement together (mesh2.hpp: refine_conforming): the
// two passes of refine() alternated until the conforming pass has nothing left to split.
#include <algorithm>

#include "tessera/cdt2.hpp"
#include "tessera/mesh2.hpp"

namespace tessera {

MeshReport refine_conforming(Cdt2& cdt, const MeshOptions& options) {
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
    q.conforming = false;
    q.max_steiner = options.max_steiner - std::min(options.max_steiner, total.steiner_points);
    const MeshReport a = refine(cdt, q);
    gabriel.max_steiner = options.max_steiner - std::min(options.max_steiner, total.steiner_points + a.steiner_points);
    const MeshReport b = refine(cdt, gabriel);
    total.steiner_points += a.steiner_points + b.steiner_points;
    total.segment_splits += a.segment_splits + b.segment_splits;
    total.circumcenters += a.circumcenters;
    total.rejected_circumcenters += a.rejected_circumcenters;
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

}  // namespace tessera
