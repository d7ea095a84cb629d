// Lawson's flip algorithm ("Flipping", O(n^2) in the worst case, seed 001's table 27.2.1;
// seed 000, "Algorithm for making a triangulation Delaunay"): any triangulation of the
// points becomes the Delaunay one by flipping, one at a time, edges that are not locally
// Delaunay. With the kernel's perturbation every flip lowers the lifted surface (the
// triangles on the paraboloid z = x^2 + y^2 + eps_i, seed 000) strictly, so no
// triangulation comes back and the loop terminates whatever the order of the flips; when
// no edge is left to flip, the triangulation is locally Delaunay everywhere, hence Delaunay
// (Delaunay's lemma, seed 000), and the perturbed Delaunay triangulation is unique.
//
// The quadratic worst case is real for the sweep below on grids: a lexicographic sweep
// joins each point to a whole column of the grid, and about sqrt(n) flips per point undo
// that (70 per point on a 141 x 141 grid, 9 on uniform points).
//
// Two entry points share the flip loop: the Delaunay2Algorithm::lawson_flip construction,
// whose first triangulation is a lexicographic sweep, and the public lawson_flip(), which
// flips a triangulation the caller gives.
#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include "algorithms.hpp"
#include "tessera/delaunay2.hpp"
#include "tessera/error.hpp"
#include "tessera/predicates.hpp"
#include "tessera/range.hpp"

namespace tessera {
namespace {

// Half-edge h = 3t + i is edge i of triangle t (delaunay2.hpp's picture): opposite vertex
// tri[h], from tri[next_edge(h)] to tri[prev_edge(h)]. twin[h] is the same edge in the
// neighbouring triangle, or kNone on the hull.
inline std::uint32_t next_edge(std::uint32_t h) { return h % 3 == 2 ? h - 2 : h + 1; }
inline std::uint32_t prev_edge(std::uint32_t h) { return h % 3 == 0 ? h + 2 : h - 1; }

struct Mesh {
  std::vector<std::uint32_t> tri;
  std::vector<std::uint32_t> twin;

  void link(std::uint32_t h, std::uint32_t g) {
    twin[h] = g;
    if (g != kNone) twin[g] = h;
  }
  std::uint32_t add(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    const auto t = static_cast<std::uint32_t>(tri.size() / 3);
    tri.insert(tri.end(), {a, b, c});
    twin.insert(twin.end(), {kNone, kNone, kNone});
    return t;
  }
};

// The flip loop. Invariant: every edge that is not locally Delaunay is named by some
// half-edge on the stack. A flip changes the status of the four outer edges of its
// quadrilateral only (the new diagonal is locally Delaunay), and a stale stack entry names
// a half-edge of one of the two flipped triangles, whose edges are exactly those four and
// the diagonal: pushing the four keeps the invariant.
void flip_to_delaunay(const double* xy, Mesh& mesh) {
  const auto P = [xy](std::uint32_t v) { return xy + 2 * std::size_t{v}; };
  std::vector<std::uint32_t>& tri = mesh.tri;
  std::vector<std::uint32_t>& twin = mesh.twin;
  std::vector<std::uint32_t> stack;
  stack.reserve(tri.size());
  for (std::uint32_t h = 0; h < tri.size(); ++h)
    if (twin[h] != kNone && h < twin[h]) stack.push_back(h);
  while (!stack.empty()) {
    const std::uint32_t e = stack.back();
    stack.pop_back();
    const std::uint32_t f = twin[e];
    if (f == kNone) continue;
    //          c                       c
    //        / | \                   /   \          t = (a, b, c) has edge e = b -> c,
    //       /  |  \                 /  t' \         t' = (d, c, b) has its twin f.
    //      a t | t' d     ==>      a ----- d        After the flip t = (a, b, d) and
    //       \  |  /                 \  t  /         t' = (d, c, a); both stay in their
    //        \ | /                   \   /          slots, rotated as on the left.
    //          b                       b
    const std::uint32_t e1 = next_edge(e), e2 = prev_edge(e);
    const std::uint32_t f1 = next_edge(f), f2 = prev_edge(f);
    const std::uint32_t a = tri[e], b = tri[e1], c = tri[e2], d = tri[f];
    // d inside the circle of the counter-clockwise a, b, c: then a, b, d, c is a convex
    // quadrilateral (d lies in the cap beyond the chord bc, or on the circle), so both
    // new triangles are counter-clockwise.
    if (incircle_sos(P(a), P(b), P(c), P(d)) <= 0) continue;
    const std::uint32_t x_bd = twin[f1], x_ca = twin[e1];
    tri[e2] = d;
    tri[f2] = a;
    mesh.link(e, x_bd);   // t's edge b -> d
    mesh.link(f, x_ca);   // t''s edge c -> a
    mesh.link(e1, f1);    // the new diagonal d -> a / a -> d
    stack.insert(stack.end(), {e, f, e2, f2});
  }
}

// A first triangulation by a lexicographic sweep: each point is beyond the hull of the
// earlier ones (the lexicographic maximum of a set is a vertex of its hull), and is joined
// to the hull edges it sees strictly. A point on the line of a hull edge does not see it,
// so points on hull lines become vertices and no triangle is flat.
Mesh sweep_triangulation(const double* xy, std::span<const std::uint32_t> sorted,
                         std::size_t input_size) {
  const auto P = [xy](std::uint32_t v) { return xy + 2 * std::size_t{v}; };
  const std::size_t m = sorted.size();
  std::size_t k = 2;
  while (k < m && orient2d(P(sorted[0]), P(sorted[1]), P(sorted[k])) == 0) ++k;
  if (k == m) throw std::logic_error("delaunay2_lawson_flip: the vertices are collinear");

  Mesh mesh;
  mesh.tri.reserve(6 * m);
  mesh.twin.reserve(6 * m);
  // The collinear run sorted[0..k-1] lies in order along its line: fan it to sorted[k].
  const std::uint32_t apex = sorted[k];
  const bool apex_left = orient2d(P(sorted[0]), P(sorted[1]), P(apex)) > 0;
  for (std::size_t i = 0; i + 1 < k; ++i) {
    if (apex_left) {
      // (s_i, s_i+1, apex): edge 0 is s_i+1 -> apex, edge 1 is apex -> s_i.
      const std::uint32_t t = mesh.add(sorted[i], sorted[i + 1], apex);
      if (i > 0) mesh.link(3 * t + 1, 3 * (t - 1) + 0);
    } else {
      // (s_i+1, s_i, apex): edge 0 is s_i -> apex, edge 1 is apex -> s_i+1.
      const std::uint32_t t = mesh.add(sorted[i + 1], sorted[i], apex);
      if (i > 0) mesh.link(3 * t + 0, 3 * (t - 1) + 1);
    }
  }
  // The hull as a counter-clockwise cycle: next/prev vertex, and the half-edge of the
  // triangle inside each hull edge v -> next[v].
  std::vector<std::uint32_t> next(input_size, kNone), prev(input_size, kNone), inner(input_size, kNone);
  for (std::uint32_t h = 0; h < mesh.tri.size(); ++h)
    if (mesh.twin[h] == kNone) {
      const std::uint32_t from = mesh.tri[next_edge(h)], to = mesh.tri[prev_edge(h)];
      next[from] = to;
      prev[to] = from;
      inner[from] = h;
    }

  const auto sees = [&](std::uint32_t u, std::uint32_t p) {
    return orient2d(P(u), P(next[u]), P(p)) < 0;
  };
  std::uint32_t last = apex;
  for (std::size_t j = k + 1; j < m; ++j) {
    const std::uint32_t p = sorted[j];
    // The previous point is a hull vertex that p sees (the segment between them leaves
    // the old hull at once), so one of its two hull edges is visible from p: the visible
    // chain starts at or before it.
    std::uint32_t first = last;
    while (sees(prev[first], p)) first = prev[first];
    std::uint32_t u = first, first_triangle = kNone, previous = kNone;
    while (sees(u, p)) {
      const std::uint32_t v = next[u];
      // (v, u, p): edge 0 is u -> p, edge 1 is p -> v, edge 2 is v -> u, the hull edge.
      const std::uint32_t t = mesh.add(v, u, p);
      mesh.link(3 * t + 2, inner[u]);
      if (previous != kNone) mesh.link(3 * t + 0, 3 * previous + 1);
      else first_triangle = t;
      previous = t;
      u = v;
    }
    if (previous == kNone) throw std::logic_error("delaunay2_lawson_flip: sweep point sees no hull edge");
    next[first] = p;
    prev[p] = first;
    next[p] = u;
    prev[u] = p;
    inner[first] = 3 * first_triangle + 0;
    inner[p] = 3 * previous + 1;
    last = p;
  }
  return mesh;
}

bool lexicographically_less(const double* a, const double* b) {
  return a[0] != b[0] ? a[0] < b[0] : a[1] < b[1];
}

std::string triangle_name(std::size_t t, const std::uint32_t* c) {
  return "triangle " + std::to_string(t) + " (" + std::to_string(c[0]) + ", " + std::to_string(c[1]) +
         ", " + std::to_string(c[2]) + ")";
}

}  // namespace

namespace detail {

std::vector<std::uint32_t> delaunay2_lawson_flip(std::span<const double> xy,
                                                 std::span<const std::uint32_t> vertices) {
  std::vector<std::uint32_t> sorted(vertices.begin(), vertices.end());
  std::sort(sorted.begin(), sorted.end(), [&](std::uint32_t i, std::uint32_t j) {
    return lexicographically_less(&xy[2 * std::size_t{i}], &xy[2 * std::size_t{j}]);
  });
  Mesh mesh = sweep_triangulation(xy.data(), sorted, xy.size() / 2);
  flip_to_delaunay(xy.data(), mesh);
  return std::move(mesh.tri);
}

}  // namespace detail

std::vector<std::uint32_t> lawson_flip(std::span<const double> xy,
                                       std::span<const std::uint32_t> triangles) {
  if (xy.size() % 2 != 0)
    throw InputError("lawson_flip: 2D points need an even number of coordinates, got " +
                     std::to_string(xy.size()));
  if (triangles.size() % 3 != 0)
    throw InputError("lawson_flip: triangles need three vertex ids each, got " +
                     std::to_string(triangles.size()) + " ids");
  check_range(xy, 2);
  const std::size_t n = xy.size() / 2;
  const std::size_t f = triangles.size() / 3;
  if (triangles.size() >= kNone) throw InputError("lawson_flip: too many triangles");
  const auto P = [&](std::uint32_t v) { return xy.data() + 2 * std::size_t{v}; };
  for (std::size_t t = 0; t < f; ++t) {
    const std::uint32_t* c = &triangles[3 * t];
    for (int i = 0; i < 3; ++i)
      if (c[i] >= n)
        throw InputError("lawson_flip: " + triangle_name(t, c) + " names a vertex beyond the " +
                         std::to_string(n) + " points");
    // A repeated vertex or a flat triangle has orientation zero: not counter-clockwise.
    if (orient2d(P(c[0]), P(c[1]), P(c[2])) <= 0)
      throw InputError("lawson_flip: " + triangle_name(t, c) + " is not counter-clockwise");
  }

  // Neighbours by matching half-edges: the twin of u -> v is v -> u. The same directed
  // edge twice means an edge of more than two triangles, or two triangles that do not
  // agree on its orientation (both ccw triangles on the same side).
  Mesh mesh;
  mesh.tri.assign(triangles.begin(), triangles.end());
  mesh.twin.assign(triangles.size(), kNone);
  struct DirectedEdge {
    std::uint32_t from, to, h;
  };
  std::vector<DirectedEdge> edges(triangles.size());
  for (std::uint32_t h = 0; h < triangles.size(); ++h)
    edges[h] = {mesh.tri[next_edge(h)], mesh.tri[prev_edge(h)], h};
  const auto less = [](const DirectedEdge& a, const DirectedEdge& b) {
    return a.from != b.from ? a.from < b.from : a.to < b.to;
  };
  std::sort(edges.begin(), edges.end(), less);
  for (std::size_t i = 0; i + 1 < edges.size(); ++i)
    if (edges[i].from == edges[i + 1].from && edges[i].to == edges[i + 1].to)
      throw InputError("lawson_flip: edge (" + std::to_string(edges[i].from) + ", " +
                       std::to_string(edges[i].to) + ") of triangles " + std::to_string(edges[i].h / 3) +
                       " and " + std::to_string(edges[i + 1].h / 3) +
                       " is shared by more than two triangles or inconsistently oriented");
  std::vector<std::uint32_t> boundary_out(n, kNone);  // boundary half-edge leaving a vertex
  std::vector<std::uint8_t> used(n, 0);
  std::size_t boundary = 0;
  for (const DirectedEdge& e : edges) {
    used[e.from] = 1;
    const auto it = std::lower_bound(edges.begin(), edges.end(), DirectedEdge{e.to, e.from, 0}, less);
    if (it != edges.end() && it->from == e.to && it->to == e.from) {
      mesh.twin[e.h] = it->h;
    } else {
      if (boundary_out[e.from] != kNone)
        throw InputError("lawson_flip: the boundary passes twice through vertex " +
                         std::to_string(e.from) + ": the triangles do not form a disk");
      boundary_out[e.from] = e.h;
      ++boundary;
    }
  }

  // The flips never move the boundary, so it must already be the convex hull: one cycle,
  // turning left or going straight on at each vertex, winding once (a closed polygon that
  // only turns left and winds k times has k lexicographic local minima), and the
  // triangles must form a disk (Euler characteristic v - e + f = 1). A locally consistent,
  // counter-clockwise disk whose boundary goes once around a convex polygon covers it
  // exactly once: it is a triangulation.
  if (f > 0) {
    std::uint32_t start = 0;
    while (boundary_out[start] == kNone) ++start;
    // Each triangle at a vertex brings one half-edge in and one out, and interior ones
    // pair up by twins: a vertex has as many boundary edges in as out, so at most one.
    const auto to_of = [&](std::uint32_t v) { return mesh.tri[prev_edge(boundary_out[v])]; };
    std::size_t length = 0, minima = 0;
    std::uint32_t u = start, v = to_of(start);
    do {  // the corners u -> v -> w of the cycle through start
      const std::uint32_t w = to_of(v);
      const int o = orient2d(P(u), P(v), P(w));
      const int k = P(u)[0] != P(w)[0] ? 0 : 1;
      const bool between = (P(u)[k] < P(v)[k] && P(v)[k] < P(w)[k]) ||
                           (P(w)[k] < P(v)[k] && P(v)[k] < P(u)[k]);
      if (o < 0 || (o == 0 && !between))
        throw InputError("lawson_flip: the boundary is not convex at vertex " + std::to_string(v) +
                         ": the triangles do not cover the convex hull of their points");
      minima += lexicographically_less(P(v), P(u)) && lexicographically_less(P(v), P(w));
      ++length;
      u = v;
      v = w;
    } while (u != start);
    std::size_t vertices = 0;
    for (std::size_t i = 0; i < n; ++i) vertices += used[i];
    const std::size_t edge_count = (3 * f + boundary) / 2;
    if (length != boundary || minima != 1 || vertices + f != edge_count + 1)
      throw InputError("lawson_flip: the triangles do not form a triangulation of a convex polygon (" +
                       std::to_string(boundary) + " boundary edges, " + std::to_string(length) +
                       " of them in one cycle that winds " + std::to_string(minima) +
                       " times; v - e + f = " +
                       std::to_string(static_cast<long long>(vertices + f) - static_cast<long long>(edge_count)) +
                       ")");
  }

  flip_to_delaunay(xy.data(), mesh);
  return std::move(mesh.tri);
}

}  // namespace tessera
