// What a closed oriented triangle surface must be, checked from its triangles alone: every
// directed edge once and its reverse once, one fan of triangles around every vertex, and
// per component the Euler characteristic (genus) and the enclosed volume's sign.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <map>
#include <numeric>
#include <set>
#include <span>
#include <vector>

namespace tessera::test {

struct SurfaceFacts {
  bool closed_manifold = false;  // every directed edge once, its reverse once; one fan per vertex
  std::size_t components = 0, vertices = 0, edges = 0, triangles = 0;
  std::vector<int> genus;      // per component (when closed_manifold)
  double volume = 0.0;         // the signed enclosed volume (positive: oriented outward)
};

// `xyz`: three coordinates per vertex index the triangles use.
inline SurfaceFacts surface_facts(std::span<const std::uint32_t> tri, std::span<const double> xyz) {
  SurfaceFacts out;
  out.triangles = tri.size() / 3;
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  bool ok = true;
  for (std::size_t f = 0; f < tri.size(); f += 3)
    for (int k = 0; k < 3; ++k) ok &= ++directed[{tri[f + k], tri[f + (k + 1) % 3]}] == 1;
  for (const auto& [e, count] : directed) ok &= directed.count({e.second, e.first}) == 1;
  out.edges = directed.size() / 2;
  // Fans: around each vertex the triangles linked by shared edges form one cycle.
  std::vector<std::uint32_t> parent(tri.size());
  std::iota(parent.begin(), parent.end(), 0u);
  auto find = [&](std::uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> corner_after;  // (v, next) -> corner
  for (std::uint32_t c = 0; c < tri.size(); ++c) {
    const std::uint32_t f = c / 3, k = c % 3;
    corner_after[{tri[c], tri[3 * f + (k + 1) % 3]}] = c;
  }
  for (std::uint32_t c = 0; c < tri.size(); ++c) {
    const std::uint32_t f = c / 3, k = c % 3;
    // The triangle across edge (prev, v) has the corner at v followed by prev.
    const auto it = corner_after.find({tri[c], tri[3 * f + (k + 2) % 3]});
    if (it != corner_after.end()) parent[find(c)] = find(it->second);
  }
  std::map<std::uint32_t, std::set<std::uint32_t>> fans;
  for (std::uint32_t c = 0; c < tri.size(); ++c) fans[tri[c]].insert(find(c));
  for (const auto& [v, set] : fans) ok &= set.size() == 1;
  out.vertices = fans.size();
  out.closed_manifold = ok && !tri.empty();
  // Components by shared vertices.
  std::vector<std::uint32_t> comp(tri.size() / 3);
  std::iota(comp.begin(), comp.end(), 0u);
  auto root = [&](std::uint32_t x) {
    while (comp[x] != x) x = comp[x] = comp[comp[x]];
    return x;
  };
  std::map<std::uint32_t, std::uint32_t> first_face;
  for (std::uint32_t c = 0; c < tri.size(); ++c) {
    auto [it, fresh] = first_face.emplace(tri[c], c / 3);
    if (!fresh) comp[root(c / 3)] = root(it->second);
  }
  std::map<std::uint32_t, std::array<long, 3>> vef;  // per component: V, E, F
  for (const auto& [v, f] : first_face) ++vef[root(f)][0];
  for (const auto& [e, count] : directed)
    if (e.first < e.second) ++vef[root(corner_after[{e.first, e.second}] / 3)][1];
  for (std::uint32_t f = 0; f < tri.size() / 3; ++f) ++vef[root(f)][2];
  out.components = vef.size();
  if (out.closed_manifold)
    for (const auto& [r, c] : vef) out.genus.push_back(static_cast<int>((2 - (c[0] - c[1] + c[2])) / 2));
  std::sort(out.genus.begin(), out.genus.end());
  for (std::size_t f = 0; f < tri.size(); f += 3) {
    const double* a = &xyz[3 * std::size_t{tri[f]}];
    const double* b = &xyz[3 * std::size_t{tri[f + 1]}];
    const double* c = &xyz[3 * std::size_t{tri[f + 2]}];
    out.volume += (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
                   a[2] * (b[0] * c[1] - b[1] * c[0])) / 6.0;
  }
  return out;
}

}  // namespace tessera::test
