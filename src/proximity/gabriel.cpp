// Gabriel graph: a Delaunay edge ab whose closed diametral disk holds no other point. Of
// all points only the two opposite ab in the triangulation need testing (Matula and Sokal):
// if the disk holds a point, it holds one of them.
#include "edges.hpp"
#include "tessera/predicates.hpp"

namespace tessera {

std::vector<Edge> gabriel_graph(const Delaunay2& dt) {
  const auto xy = dt.points();
  auto point = [&](std::uint32_t v) { return &xy[2 * std::size_t{v}]; };
  std::vector<std::uint64_t> kept;
  kept.reserve(2 * dt.vertex_count());
  detail::for_each_delaunay_edge(dt, [&](std::uint32_t a, std::uint32_t b, std::uint32_t left, std::uint32_t right) {
    for (const std::uint32_t c : {left, right})
      if (c != kNone && dot_sign2d(point(a), point(b), point(c)) <= 0) return;
    kept.push_back(detail::edge_key(a, b));
  });
  return detail::sorted_edges(std::move(kept));
}

}  // namespace tessera
