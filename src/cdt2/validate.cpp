// Exact validation of a Cdt2 (see cdt2.hpp).
#include <algorithm>
#include <cmath>
#include <string>

#include "kernel.hpp"

namespace tessera {
Validation validate(const Cdt2& cdt) {
  Validation result;
  auto problem = [&](const std::string& what) {
    if (result.problems.size() < 20) result.problems.push_back(what);
  };
  const auto pts = cdt.points();
  const auto P = [&](std::uint32_t v) { return pts.data() + 2 * std::size_t{v}; };
  const std::size_t n = cdt.point_count();
  const auto voi = cdt.vertex_of_input();
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t r = voi[i];
    if (r >= n || voi[r] != r || r > i || P(r)[0] != P(static_cast<std::uint32_t>(i))[0] ||
        P(r)[1] != P(static_cast<std::uint32_t>(i))[1])
      problem("point " + std::to_string(i) + " is merged onto " + std::to_string(r) + ", not an equal earlier vertex");
  }
  if (cdt.dimension() < 2) {
    if (cdt.triangle_count() != 0) problem("a degenerate CDT has triangles");
    return result;
  }
  const Tds2& tds = cdt.tds();
  const auto tri = tds.raw_triangles();
  const auto con = cdt.raw_constraints();
  const auto reg = cdt.raw_regions();
  const std::size_t slots = tri.size() / 3;
  std::vector<std::uint8_t> used(n, 0);
  std::size_t finite = 0, hull = 0;
  for (std::size_t t = 0; t < slots; ++t) {
    const std::uint32_t* c = &tri[3 * t];
    if (c[0] == kFree) continue;
    const std::string name = "triangle " + std::to_string(t);
    const int inf = (c[0] == kInfinite) + (c[1] == kInfinite) + (c[2] == kInfinite);
    if (inf > 1 || c[0] == c[1] || c[1] == c[2] || c[0] == c[2]) {
      problem(name + " repeats a vertex");
      continue;
    }
    bool bad_vertex = false;
    for (int i = 0; i < 3; ++i)
      if (c[i] != kInfinite && (c[i] >= n || voi[c[i]] != c[i])) bad_vertex = true;
    if (bad_vertex) {
      problem(name + " uses a merged or unknown vertex");
      continue;
    }
    for (int i = 0; i < 3; ++i)
      if (c[i] != kInfinite) used[c[i]] = 1;
    if (inf == 0) {
      ++finite;
      if (orient2d(P(c[0]), P(c[1]), P(c[2])) <= 0) problem(name + " is not counter-clockwise");
    } else {
      ++hull;
      if (reg[t] >= 0) problem(name + " is infinite but in the domain");
    }
    for (std::uint32_t i = 0; i < 3; ++i) {
      const HalfEdge here(static_cast<std::uint32_t>(t), i);
      if (const char* wrong = tds.check_link(here)) {
        problem(name + ": neighbour across edge " + std::to_string(i) + " " + wrong);
        continue;
      }
      const HalfEdge h = tds.twin(here);
      const std::uint32_t u = h.cell(), j = h.index();
      const std::uint32_t* d = tds.vertices(u);
      const std::uint32_t a = c[next3(i)], b = c[prev3(i)];
      if (con[3 * t + i] != con[3 * std::size_t{u} + j]) problem(name + ": constraint mark differs across edge " + std::to_string(i));
      const std::uint32_t q = d[j];
      if (con[3 * t + i] != kNone) {
        if (a == kInfinite || b == kInfinite) problem(name + ": an edge to the infinite vertex is constrained");
        continue;
      }
      if (inf == 0 && reg[u] != reg[t] && q != kInfinite) problem(name + ": an unconstrained edge separates two regions");
      // Outside the domain refinement may leave slivers against bent boundaries: only the
      // domain's edges (and all of them before refinement, where the domain is the hull) count.
      if (inf == 0 && q != kInfinite && (reg[t] >= 0 || reg[u] >= 0) && incircle_sos(P(c[0]), P(c[1]), P(c[2]), P(q)) > 0)
        problem(name + ": unconstrained edge " + std::to_string(a) + "-" + std::to_string(b) + " is not locally Delaunay");
      // Around the infinite vertex, consecutive hull edges turn left (a convex hull).
      if (c[i] != kInfinite && (a == kInfinite || b == kInfinite)) {
        const std::uint32_t w = a == kInfinite ? b : a;  // shared finite vertex of two hull edges
        const std::uint32_t x = c[i];
        // Constrained hull edges (boundaries split at rounded points) may bend.
        const bool bounded = con[3 * t + prev3(i)] != kNone || con[3 * t + next3(i)] != kNone ||
                             con[3 * std::size_t{u} + next3(j)] != kNone || con[3 * std::size_t{u} + prev3(j)] != kNone;
        if (!bounded && q != kInfinite && orient2d(P(x), P(w), P(q)) * (a == kInfinite ? 1 : -1) < 0)
          problem("the hull is not convex at vertex " + std::to_string(w));
      }
    }
  }
  std::size_t vertices = 0;
  for (std::size_t v = 0; v < n; ++v)
    if (voi[v] == v) {
      ++vertices;
      if (!used[v]) problem("vertex " + std::to_string(v) + " is in no triangle");
    }
  // Euler (seed 000): f = 2n - 2 - k for n vertices of which k are on the hull.
  if (finite + 2 + hull != 2 * vertices) problem("Euler count: " + std::to_string(finite) + " triangles, " +
                                                  std::to_string(vertices) + " vertices, " + std::to_string(hull) +
                                                  " hull edges");

  // Every input segment is a chain of constrained edges from a to b, through vertices exactly on
  // it or through vertices added later (crossings, refinement: not exactly on it), advancing
  // along b - a at every step.
  Cdt2Kernel kernel(const_cast<Cdt2&>(cdt));  // read-only use: edge lookups
  const auto seg = cdt.input_segments();
  std::vector<std::uint32_t> seen(n, kNone), stack;
  for (std::size_t s = 0; s < seg.size() / 2; ++s) {
    const std::uint32_t a = voi[seg[2 * s]], b = voi[seg[2 * s + 1]];
    if (a == b) continue;
    const double len = std::hypot(P(b)[0] - P(a)[0], P(b)[1] - P(a)[1]);
    bool found = false;
    stack.assign({a});
    seen[a] = static_cast<std::uint32_t>(s);
    while (!stack.empty() && !found) {
      const std::uint32_t v = stack.back();
      stack.pop_back();
      // Constrained edges out of v.
      std::uint32_t t = kernel.vertex_triangle(v);
      if (t == kNone) continue;
      const std::uint32_t first = t;
      do {
        const std::uint32_t* c = &tri[3 * std::size_t{t}];
        const std::uint32_t k = c[0] == v ? 0 : c[1] == v ? 1 : 2;
        const std::uint32_t x = c[next3(k)];
        if (x != kInfinite && con[3 * std::size_t{t} + prev3(k)] != kNone && seen[x] != s &&
            dot_sign2d(P(v), P(x), P(a), P(b)) > 0) {
          bool on = x == b;
          if (!on) {
            if (x < cdt.input_size()) {
              on = orient2d(P(a), P(b), P(x)) == 0;
            } else {
              // A later vertex: near the line (its rounding), not exactly on it.
              const double cross = (P(b)[0] - P(a)[0]) * (P(x)[1] - P(a)[1]) - (P(b)[1] - P(a)[1]) * (P(x)[0] - P(a)[0]);
              on = std::abs(cross) <= 1e-6 * len * len;
            }
          }
          if (on) {
            if (x == b) found = true;
            seen[x] = static_cast<std::uint32_t>(s);
            stack.push_back(x);
          }
        }
        t = tds.neighbor(static_cast<std::uint32_t>(t), next3(k));
      } while (t != first && t < slots);
    }
    if (!found) problem("input segment " + std::to_string(s) + " (" + std::to_string(a) + "-" + std::to_string(b) +
                        ") is not a chain of constrained edges");
  }
  return result;
}

}  // namespace tessera
