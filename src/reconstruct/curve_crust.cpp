// The crust and the nn-crust of a curve sample (reconstruct.hpp), and the curves through
// the kept edges.
#include <algorithm>
#include <stdexcept>

#include "../proximity/delaunay_graph.hpp"
#include "../proximity/edges.hpp"
#include "tessera/delaunay2.hpp"
#include "tessera/predicates.hpp"
#include "tessera/reconstruct.hpp"

namespace tessera {

std::optional<CurveMethod> parse_curve_method(std::string_view name) {
  if (name == "crust") return CurveMethod::crust;
  if (name == "nn-crust") return CurveMethod::nn_crust;
  return std::nullopt;
}

std::string_view curve_method_name(CurveMethod method) {
  return method == CurveMethod::crust ? "crust" : "nn-crust";
}

namespace {

std::vector<std::uint64_t> crust_edges(const Delaunay2& dt) {
  const auto xy = dt.points();
  auto point = [&](std::uint32_t v) { return &xy[2 * std::size_t{v}]; };
  std::vector<std::uint64_t> kept;
  kept.reserve(2 * dt.vertex_count());
  detail::for_each_delaunay_edge(dt, [&](std::uint32_t p, std::uint32_t q, std::uint32_t r, std::uint32_t s) {
    bool keep = true;  // collinear samples: no Voronoi vertex, every edge of the chain
    if (r != kNone && s != kNone) keep = crust_edge_sign(point(p), point(q), point(r), point(s)) >= 0;
    // On the hull the Voronoi edge runs from u away from r: a circle avoids u exactly when
    // u lies on r's side of pq, that is when the angle at r is acute.
    else if (r != kNone || s != kNone) keep = dot_sign2d(point(p), point(q), point(r != kNone ? r : s)) > 0;
    if (keep) kept.push_back(detail::edge_key(p, q));
  });
  return kept;
}

// Per vertex the edge to its nearest neighbour, and to its nearest neighbour at an angle of
// at least 90 degrees from that one (ties: the smaller id), among its Delaunay neighbours.
std::vector<std::uint64_t> nn_crust_edges(const Delaunay2& dt) {
  const auto xy = dt.points();
  auto point = [&](std::uint32_t v) { return &xy[2 * std::size_t{v}]; };
  const detail::DelaunayGraph graph = detail::delaunay_graph(dt);
  // Whether a is nearer to p than b (exact; equidistant: the smaller id).
  auto nearer = [&](std::uint32_t p, std::uint32_t a, std::uint32_t b) {
    const int c = compare_distance2d(point(p), point(a), point(b));
    return c < 0 || (c == 0 && a < b);
  };
  std::vector<std::uint64_t> kept;
  kept.reserve(2 * dt.vertex_count());
  for (std::uint32_t p = 0; p < dt.input_size(); ++p) {
    const auto around = graph.neighbors_of(p);
    if (around.empty()) continue;
    std::uint32_t q = around[0];
    for (const std::uint32_t r : around)
      if (nearer(p, r, q)) q = r;
    kept.push_back(detail::edge_key(p, q));
    std::uint32_t half = kNone;
    for (const std::uint32_t r : around)
      if (r != q && dot_sign2d(point(q), point(r), point(p)) <= 0 && (half == kNone || nearer(p, r, half))) half = r;
    if (half != kNone) kept.push_back(detail::edge_key(p, half));
  }
  return kept;
}

}  // namespace

std::vector<Polyline> assemble_curves(std::span<const Edge> edges, std::span<const double> points) {
  std::uint32_t bound = 0;
  for (const Edge& e : edges) bound = std::max({bound, e.a + 1, e.b + 1});
  // Per vertex its slots start[v] .. start[v + 1]: the other end of an edge at slot k, and
  // which edge it is.
  std::vector<std::uint32_t> start(std::size_t{bound} + 1, 0), other(2 * edges.size());
  for (const Edge& e : edges) {
    ++start[e.a + 1];
    ++start[e.b + 1];
  }
  for (std::uint32_t v = 0; v < bound; ++v) start[v + 1] += start[v];
  std::vector<std::uint32_t> slot_edge(2 * edges.size());
  {
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (std::uint32_t i = 0; i < edges.size(); ++i) {
      slot_edge[fill[edges[i].a]] = i, other[fill[edges[i].a]++] = edges[i].b;
      slot_edge[fill[edges[i].b]] = i, other[fill[edges[i].b]++] = edges[i].a;
    }
  }
  std::vector<char> used(edges.size(), 0);
  auto degree = [&](std::uint32_t v) { return start[v + 1] - start[v]; };
  // From v along the unused edge at slot k, to the next vertex whose degree is not two (or
  // back to the start of a cycle).
  auto walk = [&](std::uint32_t v, std::uint32_t k) {
    Polyline line;
    line.vertices.push_back(v);
    for (;;) {
      used[slot_edge[k]] = 1;
      const std::uint32_t w = other[k];
      if (w == line.vertices.front()) {
        line.closed = true;
        return line;
      }
      line.vertices.push_back(w);
      if (degree(w) != 2) return line;
      k = start[w];
      if (used[slot_edge[k]]) ++k;
      v = w;
    }
  };
  std::vector<Polyline> open, closed;
  for (std::uint32_t v = 0; v < bound; ++v) {
    if (degree(v) == 2 || degree(v) == 0) continue;
    for (std::uint32_t k = start[v]; k < start[v + 1]; ++k)
      if (!used[slot_edge[k]]) open.push_back(walk(v, k));
  }
  for (std::uint32_t v = 0; v < bound; ++v)
    if (degree(v) == 2 && !used[slot_edge[start[v]]]) closed.push_back(walk(v, start[v]));
  // Cycles counter-clockwise: at the lexicographically smallest vertex (a convex corner of
  // the polygon), the turn of its two neighbours decides, exactly.
  for (Polyline& c : closed) {
    auto& vs = c.vertices;
    auto xy = [&](std::uint32_t v) { return &points[2 * std::size_t{v}]; };
    std::size_t low = 0;
    for (std::size_t i = 1; i < vs.size(); ++i) {
      const double *a = xy(vs[i]), *b = xy(vs[low]);
      if (a[0] < b[0] || (a[0] == b[0] && a[1] < b[1])) low = i;
    }
    const std::size_t m = vs.size();
    if (m >= 3 && orient2d(xy(vs[(low + m - 1) % m]), xy(vs[low]), xy(vs[(low + 1) % m])) < 0)
      std::reverse(vs.begin(), vs.end());
    std::rotate(vs.begin(), std::min_element(vs.begin(), vs.end()), vs.end());
  }
  for (Polyline& l : open)
    if (l.vertices.back() < l.vertices.front()) std::reverse(l.vertices.begin(), l.vertices.end());
  auto by_first = [](const Polyline& a, const Polyline& b) { return a.vertices < b.vertices; };
  std::sort(closed.begin(), closed.end(), by_first);
  std::sort(open.begin(), open.end(), by_first);
  closed.insert(closed.end(), std::make_move_iterator(open.begin()), std::make_move_iterator(open.end()));
  return closed;
}

CurveReconstruction reconstruct_curve(const Delaunay2& dt, CurveMethod method) {
  CurveReconstruction out;
  out.edges = detail::sorted_edges(method == CurveMethod::crust ? crust_edges(dt) : nn_crust_edges(dt));
  out.edges.erase(std::unique(out.edges.begin(), out.edges.end()), out.edges.end());
  out.curves = assemble_curves(out.edges, dt.points());
  std::vector<std::uint32_t> degree(dt.input_size(), 0);
  for (const Edge& e : out.edges) ++degree[e.a], ++degree[e.b];
  for (std::uint32_t v = 0; v < dt.input_size(); ++v) {
    if (dt.removed(v) || dt.vertex_of_input()[v] != v) continue;
    out.isolated_vertices += degree[v] == 0;
    out.end_vertices += degree[v] == 1;
    out.branch_vertices += degree[v] > 2;
  }
  return out;
}

}  // namespace tessera
