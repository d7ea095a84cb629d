// What the proximity graphs share: a pass over the Delaunay edges straight from the
// triangle storage (no adjacency lists), and a radix sort for their results.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "tessera/delaunay2.hpp"
#include "tessera/proximity.hpp"

namespace tessera::detail {

// Calls f(a, b, left, right) once per edge of the triangulation: its two vertices and the
// third vertices of the triangles on either side (kNone beyond the hull, and both in
// dimension 1). Edges come in triangle storage order, which is spatially coherent.
template <class F>
void for_each_delaunay_edge(const Delaunay2& dt, F&& f) {
  if (dt.dimension() == 1) {
    const std::vector<std::uint32_t> chain = dt.hull();  // the vertices along their line
    for (std::size_t k = 0; k + 1 < chain.size(); ++k) f(chain[k], chain[k + 1], kNone, kNone);
    return;
  }
  if (dt.dimension() < 2) return;
  const Tds2& tds = dt.tds();
  tds.for_each_finite_triangle([&](std::uint32_t t) {
    const std::uint32_t* c = tds.vertices(t);
    for (std::uint32_t i = 0; i < 3; ++i) {
      const HalfEdge twin = tds.twin({t, i});
      const std::uint32_t across = tds.vertex(twin.cell(), twin.index());
      // Each edge once: from the finite triangle of lower index, or from the finite side.
      if (across != kInfinite && twin.cell() < t) continue;
      f(c[next3(i)], c[prev3(i)], c[i], across == kInfinite ? kNone : across);
    }
  });
}

// Sorts keys (and values alongside, if given) by their lowest `bits` bits, 16 at a time.
void radix_sort(std::vector<std::uint64_t>& keys, std::vector<std::uint32_t>* values, int bits);

// Edges as sortable keys and back.
inline std::uint64_t edge_key(std::uint32_t a, std::uint32_t b) {
  return a < b ? std::uint64_t{a} << 32 | b : std::uint64_t{b} << 32 | a;
}
// Sorts the keys and turns them into edges.
std::vector<Edge> sorted_edges(std::vector<std::uint64_t> keys);
// The undirected graph of k neighbours per vertex (from_to[v * k + j], kNone for none):
// every edge once, sorted.
std::vector<Edge> undirected_edges(const std::vector<std::uint32_t>& from_to, std::size_t k);

}  // namespace tessera::detail
