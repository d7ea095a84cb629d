// The comb of the small-angle refinement tests: a 10 x 3 rectangle with teeth meeting its
// bottom side at the given angles, and a fan of segments from one vertex near the top, the
// k-th at 200 + k * fan_step degrees.
#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

namespace tessera::test {

struct Pslg2 {
  std::vector<double> xy;
  std::vector<std::uint32_t> segments;
};

inline Pslg2 comb(const std::vector<double>& tooth_degrees, int fan_segments, double fan_step_degrees) {
  Pslg2 g{{0, 0, 10, 0, 10, 3, 0, 3}, {0, 1, 1, 2, 2, 3, 3, 0}};
  for (std::size_t k = 0; k < tooth_degrees.size(); ++k) {
    const double angle = tooth_degrees[k] * std::numbers::pi / 180;
    const auto v = static_cast<std::uint32_t>(g.xy.size() / 2);
    const double x0 = 1 + 1.4 * static_cast<double>(k);
    g.xy.insert(g.xy.end(), {x0, 0.0, x0 + 1.2 * std::cos(angle), 1.2 * std::sin(angle)});
    g.segments.insert(g.segments.end(), {v, v + 1});
  }
  const auto apex = static_cast<std::uint32_t>(g.xy.size() / 2);
  g.xy.insert(g.xy.end(), {5.0, 2.9});
  for (int k = 0; k < fan_segments; ++k) {
    const double a = (200 + fan_step_degrees * k) * std::numbers::pi / 180;
    const auto v = static_cast<std::uint32_t>(g.xy.size() / 2);
    g.xy.insert(g.xy.end(), {5.0 + 1.5 * std::cos(a), 2.9 + 1.5 * std::sin(a)});
    g.segments.insert(g.segments.end(), {apex, v});
  }
  return g;
}

}  // namespace tessera::test
