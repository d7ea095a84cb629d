// Relative neighbourhood graph: a Delaunay edge ab stays unless a point c lies in its open
// lune, |ac| < |ab| and |bc| < |ab| (ball_search.hpp). The vertices opposite ab are tried
// first, as they decide most edges (ab is the longest edge of a triangle abc with c in the
// lune: Urquhart's test).
#include "ball_search.hpp"

namespace tessera {

std::vector<Edge> relative_neighborhood_graph(const Delaunay2& dt) {
  const auto xy = dt.points();
  return detail::relative_neighborhood<2>(detail::delaunay_graph(dt), dt.input_size(),
                                          [&](std::uint32_t v) { return &xy[2 * std::size_t{v}]; });
}

}  // namespace tessera
