// Checks somebody else's triangles of a Delaunay2's points exactly (delaunay2.hpp:
// validate_triangles): the properties, since a valid answer need not equal ours triangle
// for triangle where points are cocircular.
#include <algorithm>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "tessera/delaunay2.hpp"
#include "tessera/error.hpp"
#include "tessera/predicates.hpp"

namespace tessera {

// The properties that make counter-clockwise triangles over the points their Delaunay
// triangulation: each triangle strictly counter-clockwise; no directed edge twice (no
// overlap along an edge); the boundary edges are exactly the convex hull's (with its
// collinear points), so the triangles, all positively oriented, cover the hull exactly once
// (the degree of the map is the boundary's winding number, 1); every distinct point a
// vertex; and no edge with its opposite vertex strictly inside the other triangle's
// circumcircle (local Delaunay everywhere implies global, Delaunay's lemma). Indices of
// merged duplicates stand for the point they were merged onto.
Validation validate_triangles(const Delaunay2& dt, std::span<const std::uint32_t> given) {
  std::vector<std::string> problems;
  auto problem = [&](std::string what) {
    if (problems.size() < 50) problems.push_back(std::move(what));
  };
  if (given.size() % 3 != 0)
    throw InputError("triangles need three vertex indices each, got " + std::to_string(given.size()));
  for (std::size_t k = 0; k < given.size(); ++k)
    if (given[k] >= dt.input_size() || dt.vertex_of_input()[given[k]] == kNone)
      throw InputError("triangle " + std::to_string(k / 3) + ": point " + std::to_string(given[k]) +
                       " is not in the triangulation (" + std::to_string(dt.input_size()) + " points)");
  const auto vertex_of = dt.vertex_of_input();
  const auto xy = dt.points();
  const auto P = [&](std::uint32_t v) { return xy.data() + 2 * std::size_t{v}; };
  const std::size_t count = given.size() / 3;
  std::vector<std::uint32_t> tri(given.size());
  for (std::size_t k = 0; k < given.size(); ++k) tri[k] = vertex_of[given[k]];

  auto key = [](std::uint32_t a, std::uint32_t b) { return std::uint64_t{a} << 32 | b; };
  std::vector<std::uint8_t> used(dt.input_size(), 0);
  std::vector<std::uint8_t> good(count, 1);
  for (std::size_t t = 0; t < count; ++t) {
    const std::uint32_t* c = &tri[3 * t];
    const std::string name = "triangle " + std::to_string(t);
    if (c[0] == c[1] || c[1] == c[2] || c[0] == c[2]) {
      problem(name + " repeats a point");
      good[t] = 0;
      continue;
    }
    const int turn = orient2d(P(c[0]), P(c[1]), P(c[2]));
    if (turn <= 0) problem(name + (turn < 0 ? " is clockwise" : " is flat (its corners are collinear)"));
    for (std::uint32_t i = 0; i < 3; ++i) used[c[i]] = 1;
  }

  // The directed edges (a -> b, triangle side 3t + i) grouped by a and sorted by b: a
  // repeated edge is a neighbour in its group, and the twin b -> a a binary search away.
  struct Side {
    std::uint32_t to, at;
    bool operator<(const Side& o) const { return to < o.to || (to == o.to && at < o.at); }
  };
  const std::size_t n = dt.input_size();
  std::vector<std::size_t> start(n + 1, 0);
  for (std::size_t t = 0; t < count; ++t)
    if (good[t])
      for (std::size_t i = 0; i < 3; ++i) ++start[tri[3 * t + (i + 1) % 3] + 1];
  for (std::size_t v = 0; v < n; ++v) start[v + 1] += start[v];
  std::vector<Side> sides(start[n]);
  {
    std::vector<std::size_t> fill(start.begin(), start.end() - 1);
    for (std::size_t t = 0; t < count; ++t)
      if (good[t])
        for (std::size_t i = 0; i < 3; ++i)
          sides[fill[tri[3 * t + (i + 1) % 3]]++] = {tri[3 * t + (i + 2) % 3], static_cast<std::uint32_t>(3 * t + i)};
  }
  for (std::size_t v = 0; v < n; ++v) std::sort(sides.begin() + start[v], sides.begin() + start[v + 1]);
  auto find_side = [&](std::uint32_t a, std::uint32_t b) -> const Side* {
    const auto first = sides.begin() + start[a], last = sides.begin() + start[a + 1];
    const auto it = std::lower_bound(first, last, Side{b, 0});
    return it != last && it->to == b ? &*it : nullptr;
  };

  // The hull, counter-clockwise, collinear points included: its edges in that direction.
  std::unordered_map<std::uint64_t, bool> hull_edge;  // -> seen as a boundary edge
  const auto hull = dt.hull();
  if (dt.dimension() == 2)
    for (std::size_t k = 0; k < hull.size(); ++k) hull_edge.emplace(key(hull[k], hull[(k + 1) % hull.size()]), false);

  for (std::uint32_t a = 0; a < n; ++a) {
    for (std::size_t s = start[a]; s < start[a + 1]; ++s) {
      const std::uint32_t b = sides[s].to, at = sides[s].at;
      if (s > start[a] && sides[s - 1].to == b) {
        problem("triangle " + std::to_string(at / 3) + " and triangle " + std::to_string(sides[s - 1].at / 3) +
                " overlap along the edge " + std::to_string(a) + "-" + std::to_string(b));
        continue;
      }
      const Side* twin = find_side(b, a);
      if (!twin) {
        const auto h = hull_edge.find(key(a, b));
        if (h == hull_edge.end())
          problem("the boundary edge " + std::to_string(a) + "-" + std::to_string(b) + " (triangle " +
                  std::to_string(at / 3) + ") is not on the convex hull: the triangles leave a hole or a gap");
        else
          h->second = true;
        continue;
      }
      if (a > b) continue;  // each interior edge once
      const std::uint32_t c = tri[at], d = tri[twin->at];
      // d strictly inside the circle of (a, b, c), counter-clockwise, breaks the empty circle;
      // on it (cocircular points) is a tie that either diagonal may take.
      if (incircle(P(a), P(b), P(c), P(d)) > 0)
        problem("edge " + std::to_string(a) + "-" + std::to_string(b) + " is not Delaunay: point " +
                std::to_string(d) + " is inside the circumcircle of triangle " + std::to_string(at / 3));
    }
  }
  for (const auto& [edge, seen] : hull_edge)
    if (!seen)
      problem("the hull edge " + std::to_string(edge >> 32) + "-" + std::to_string(edge & 0xFFFFFFFFu) +
              " is not the edge of any triangle");
  for (std::size_t i = 0; i < dt.input_size(); ++i)
    if (vertex_of[i] == i && !used[i] && dt.dimension() == 2)
      problem("point " + std::to_string(i) + " is not a vertex of any triangle");
  if (dt.dimension() < 2 && count > 0) problem("the points are collinear: no triangle can be valid");
  return {std::move(problems)};
}

}  // namespace tessera
