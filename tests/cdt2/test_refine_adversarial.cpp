// Full-size refinement stress inputs (label adversarial; under a second in Release): the unit
// suite runs small versions of them.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "comb.hpp"
#include "tessera/mesh2.hpp"

namespace tessera::test {
namespace {

TEST(RefineAdversarial, TinyInputAnglesTerminate) {
  // A comb: teeth meeting the spine at 0.01 .. 1 degrees, and a fan of segments 0.01 degrees
  // apart at one vertex.
  const auto [xy, seg] = comb({0.01, 0.2, 0.4, 0.6, 0.8, 1.0}, 4, 0.01);
  for (const double bound : {20.0, 30.0}) {
    Cdt2 cdt(xy, seg);
    cdt.set_domain({DomainRule::enclosed, {}, {}});
    MeshOptions options;
    options.min_angle = bound;
    options.max_steiner = bound == 20.0 ? 200000 : 20000;
    const MeshReport r = refine(cdt, options);
    const Validation v = validate(cdt);
    EXPECT_TRUE(v.ok()) << (v.problems.empty() ? "" : v.problems.front());
    EXPECT_NEAR(mesh_quality(cdt).area, 30.0, 1e-9);
    // At 20 degrees the shells and the seditious rule end it; at 30 the budget does.
    if (bound == 20.0) {
      EXPECT_FALSE(r.budget_exhausted);
    }
    for (const BadTriangle& b : r.remaining) EXPECT_FALSE(b.reason.empty());
    EXPECT_GT(r.remaining_count, 0u);
  }
}

}  // namespace
}  // namespace tessera::test
