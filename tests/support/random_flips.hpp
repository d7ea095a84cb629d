// Walks away from a triangulation by random edge flips: the other triangulations of the same
// points that the optimality experiments compare with the Delaunay one (tests/quality and
// bench/optimality_experiments).
#pragma once

#include <cstdint>
#include <map>
#include <span>
#include <utility>
#include <vector>

#include "random.hpp"
#include "tessera/predicates.hpp"

namespace tessera::test {

// Flips a random interior edge whose quadrilateral is strictly convex (counter-clockwise
// triangles stay so); false if none was found in 100 tries.
inline bool random_flip(std::span<const double> xy, std::vector<std::uint32_t>& tri, Random& rng) {
  auto p = [&](std::uint32_t v) { return &xy[2 * std::size_t{v}]; };
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::pair<std::size_t, int>> half_edges;
  for (std::size_t t = 0; t < tri.size() / 3; ++t)
    for (int i = 0; i < 3; ++i) half_edges[{tri[3 * t + (i + 1) % 3], tri[3 * t + (i + 2) % 3]}] = {t, i};
  std::vector<std::pair<std::size_t, int>> interior;
  for (const auto& [edge, where] : half_edges)
    if (edge.first < edge.second && half_edges.count({edge.second, edge.first})) interior.push_back(where);
  for (int attempt = 0; attempt < 100 && !interior.empty(); ++attempt) {
    const auto [t, i] = interior[rng.next() % interior.size()];
    const std::uint32_t a = tri[3 * t + i], b = tri[3 * t + (i + 1) % 3], c = tri[3 * t + (i + 2) % 3];
    const auto [u, j] = half_edges.at({c, b});
    const std::uint32_t w = tri[3 * u + j];
    // Triangles (a, b, c) and (w, c, b): the quadrilateral a b w c; flip bc to aw.
    if (orient2d(p(a), p(b), p(w)) <= 0 || orient2d(p(a), p(w), p(c)) <= 0) continue;
    tri[3 * t] = a, tri[3 * t + 1] = b, tri[3 * t + 2] = w;
    tri[3 * u] = a, tri[3 * u + 1] = w, tri[3 * u + 2] = c;
    return true;
  }
  return false;
}

}  // namespace tessera::test
