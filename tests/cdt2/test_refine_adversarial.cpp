// Full-size refinement stress inputs (label adversarial; seconds in Release, minutes under
// ASan): the unit suite runs small versions of them.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tessera/mesh2.hpp"

namespace tessera::test {
namespace {

TEST(RefineAdversarial, TinyInputAnglesTerminate) {
  // A comb: teeth meeting the spine at 0.01 .. 1 degrees, and a fan of segments 0.01 degrees
  // apart at one vertex.
  std::vector<double> xy = {0, 0, 10, 0, 10, 3, 0, 3};
  std::vector<std::uint32_t> seg = {0, 1, 1, 2, 2, 3, 3, 0};
  for (int k = 0; k < 6; ++k) {
    const double angle = (k == 0 ? 0.01 : 0.2 * k) * std::numbers::pi / 180;
    const std::uint32_t v = static_cast<std::uint32_t>(xy.size() / 2);
    const double x0 = 1 + 1.4 * k;
    xy.insert(xy.end(), {x0, 0.0, x0 + 1.2 * std::cos(angle), 1.2 * std::sin(angle)});
    seg.insert(seg.end(), {v, v + 1});
  }
  const std::uint32_t apex = static_cast<std::uint32_t>(xy.size() / 2);
  xy.insert(xy.end(), {5.0, 2.9});
  for (int k = 0; k < 4; ++k) {
    const double a = (200 + 0.01 * k) * std::numbers::pi / 180;
    const std::uint32_t v = static_cast<std::uint32_t>(xy.size() / 2);
    xy.insert(xy.end(), {5.0 + 1.5 * std::cos(a), 2.9 + 1.5 * std::sin(a)});
    seg.insert(seg.end(), {apex, v});
  }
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
