// Exact validation of a Delaunay2 (see delaunay2.hpp).
#include <sstream>

#include "builder.hpp"
#include "engine.hpp"
#include "tessera/delaunay2.hpp"
#include "tessera/predicates.hpp"

namespace tessera {
namespace {

bool strictly_between(const double* a, const double* b, const double* p) {
  const int k = a[0] != b[0] ? 0 : 1;
  return (a[k] < p[k] && p[k] < b[k]) || (b[k] < p[k] && p[k] < a[k]);
}

}  // namespace

Validation validate(const Delaunay2& dt) { return detail::validate2<InCircle2>(dt); }

namespace detail {

template <ConflictTest2 C>
Validation validate2(const Triangulation2& dt) {
  Validation result;
  auto problem = [&](const std::string& what) {
    if (result.problems.size() < 20) result.problems.push_back(what);
  };
  const std::span<const double> pts = dt.points_;
  const std::size_t n = dt.input_size();
  const auto P = [&](std::size_t v) { return pts.data() + 2 * v; };
  const std::span<const std::uint32_t> vertex_of_input = dt.vertex_of_input_;
  const C conflict(dt.weights_.empty() ? nullptr : dt.weights_.data());
  std::vector<std::uint8_t> hidden(n, 0);
  for (const std::uint32_t h : dt.hidden_) {
    if (h >= n || vertex_of_input[h] != h || hidden[h]) problem("hidden input " + std::to_string(h) + " is no vertex, or hidden twice");
    else hidden[h] = 1;
  }

  // Every input point is a vertex, merged onto an equal vertex that is its own, or removed.
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t r = vertex_of_input[i];
    if (r == kNone) continue;
    if (r >= n || vertex_of_input[r] != r || P(r)[0] != P(i)[0] || P(r)[1] != P(i)[1] ||
        (r != i && r > i))
      problem("input point " + std::to_string(i) + " is merged onto " + std::to_string(r) +
              ", which is not an equal earlier vertex");
  }

  std::vector<std::uint8_t> used(n, 0);
  if (dt.dimension_ < 2) {
    const std::span<const std::uint32_t> chain = dt.chain_;
    for (std::size_t k = 0; k < chain.size(); ++k) {
      used[chain[k]] = 1;
      if (k + 2 < chain.size() && orient2d(P(chain[k]), P(chain[k + 1]), P(chain[k + 2])) != 0)
        problem("chain vertices " + std::to_string(chain[k]) + ".. are not collinear");
      if (k + 2 < chain.size() && !strictly_between(P(chain[k]), P(chain[k + 2]), P(chain[k + 1])))
        problem("chain is not in order at vertex " + std::to_string(chain[k + 1]));
    }
    if (dt.finite_triangles_ != 0) problem("a degenerate triangulation has triangles");
  } else {
    const Tds2& tds = dt.tds_;
    const auto tri = tds.raw_triangles();
    const std::size_t slots = tds.slot_count();
    std::size_t finite = 0, infinite = 0;
    for (std::size_t t = 0; t < slots; ++t) {
      const std::uint32_t* c = &tri[3 * t];
      if (c[0] == kFree) continue;
      const int infinite_count = (c[0] == kInfinite) + (c[1] == kInfinite) + (c[2] == kInfinite);
      const std::string name = "triangle " + std::to_string(t);
      if (infinite_count > 1 || c[0] == c[1] || c[1] == c[2] || c[0] == c[2]) {
        problem(name + " repeats a vertex");
        continue;
      }
      for (int i = 0; i < 3; ++i) {
        if (c[i] != kInfinite) {
          if (c[i] >= n || vertex_of_input[c[i]] != c[i]) problem(name + " uses a merged or unknown vertex");
          else used[c[i]] = 1;
        }
        // Neighbour symmetry: the same edge, reversed.
        if (const char* wrong = tds.check_link({static_cast<std::uint32_t>(t), static_cast<std::uint32_t>(i)}))
          problem(name + ": neighbour across edge " + std::to_string(i) + " " + wrong);
      }
      if (infinite_count == 1) {
        ++infinite;
        // Convexity at the hull vertex v of the hull edge u -> v: the next hull edge v -> x
        // turns right (seen from outside) or goes straight on.
        const int i = c[0] == kInfinite ? 0 : c[1] == kInfinite ? 1 : 2;
        const std::uint32_t u = c[(i + 1) % 3], v = c[(i + 2) % 3];
        // The neighbour across edge v -> infinite is (v, x, infinite) up to rotation: x is
        // its third vertex.
        const std::uint32_t* d = tds.vertices(tds.neighbor(static_cast<std::uint32_t>(t), next3(static_cast<std::uint32_t>(i))));
        std::uint32_t x = kInfinite;
        for (int k = 0; k < 3; ++k)
          if (d[k] != kInfinite && d[k] != v) x = d[k];
        if (x == kInfinite) {
          problem("hull edge at vertex " + std::to_string(v) + " has no successor");
          continue;
        }
        const int o = orient2d(P(u), P(v), P(x));
        if (o > 0 || (o == 0 && !strictly_between(P(u), P(x), P(v))))
          problem("hull is not convex at vertex " + std::to_string(v));
        continue;
      }
      ++finite;
      if (orient2d(P(c[0]), P(c[1]), P(c[2])) <= 0) problem(name + " is not counter-clockwise");
      // Empty circle: the vertex across each edge is outside (perturbed), so every edge is
      // locally Delaunay; by Delaunay's lemma the triangulation is Delaunay. (Weighted:
      // locally regular, hence regular, with the hidden points checked below.)
      for (int i = 0; i < 3; ++i) {
        const HalfEdge h = tds.twin({static_cast<std::uint32_t>(t), static_cast<std::uint32_t>(i)});
        const std::uint32_t q = tds.vertex(h.cell(), h.index());  // opposite the shared edge
        if (q == kInfinite || h.cell() < t) continue;  // each finite edge once
        if (conflict.in_conflict(P(c[0]), P(c[1]), P(c[2]), P(q), c, q))
          problem(name + ": vertex " + std::to_string(q) + " across edge " + std::to_string(i) +
                  " is not outside its circumcircle");
      }
    }
    // Euler counts of a triangulated convex polygon (seed 000): f = 2n - 2 - k finite
    // triangles and e = 3n - 3 - k edges, k hull vertices; e follows from 3f + k = 2e.
    std::size_t vertices = 0;
    for (std::size_t i = 0; i < n; ++i) vertices += vertex_of_input[i] == i && !hidden[i];
    const std::size_t k = infinite;
    if (finite != 2 * vertices - 2 - k) {
      std::ostringstream out;
      out << finite << " triangles, but 2n - 2 - k = " << (2 * vertices - 2 - k) << " (n = " << vertices
          << ", k = " << k << ")";
      problem(out.str());
    }
    if ((3 * finite + k) % 2 != 0 || (3 * finite + k) / 2 != 3 * vertices - 3 - k)
      problem("edge count differs from 3n - 3 - k");
    if (finite != dt.finite_triangles_) problem("triangle_count() disagrees with the storage");
    // Each hidden input is in conflict with no triangle: with none, iff not with the one
    // containing it (conflict.hpp).
    std::uint32_t start = 0;
    while (start < slots && tds.is_free(start)) ++start;
    std::uint64_t random = 1;
    for (const std::uint32_t h : dt.hidden_) {
      if (h >= n || start == slots) break;
      const std::uint32_t t = visibility_walk(tds, pts.data(), P(h), start, random);
      const std::uint32_t* c = tds.vertices(t);
      if (used[h]) problem("hidden input " + std::to_string(h) + " is in a triangle");
      else if (tds.is_infinite(t) || conflict.in_conflict(P(c[0]), P(c[1]), P(c[2]), P(h), c, h))
        problem("hidden input " + std::to_string(h) + " is in conflict with triangle " + std::to_string(t));
    }
  }
  std::size_t own = 0;
  for (std::size_t i = 0; i < n; ++i) {
    own += vertex_of_input[i] == i;
    if (vertex_of_input[i] == i && !used[i] && !hidden[i]) problem("vertex " + std::to_string(i) + " is missing");
  }
  own -= dt.hidden_.size();
  if (own != dt.vertex_count_)
    problem("vertex_count() is " + std::to_string(dt.vertex_count_) + " but " + std::to_string(own) +
            " inputs are their own vertex, not hidden");
  return result;
}

template Validation validate2<InCircle2>(const Triangulation2&);
template Validation validate2<PowerTest2>(const Triangulation2&);

}  // namespace detail

}  // namespace tessera
