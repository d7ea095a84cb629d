// Exact validation of a Delaunay3 (see delaunay3.hpp).
#include <algorithm>
#include <cmath>
#include <sstream>

#include "builder.hpp"
#include "engine.hpp"
#include "points3.hpp"
#include "tessera/delaunay3.hpp"
#include "tessera/predicates.hpp"

namespace tessera {
namespace {

using detail::collinear;
using detail::same_point;

// p strictly inside the segment ab, for p on the line of ab (a != b).
bool strictly_between(const double* a, const double* b, const double* p) {
  const int k = a[0] != b[0] ? 0 : a[1] != b[1] ? 1 : 2;
  return (a[k] < p[k] && p[k] < b[k]) || (b[k] < p[k] && p[k] < a[k]);
}

// Edge (i, j), i < j, of a cell: one bit each.
constexpr std::uint8_t kEdgeIndex[4][4] = {{0, 0, 1, 2}, {0, 0, 3, 4}, {0, 0, 0, 5}, {0, 0, 0, 0}};

}  // namespace

Validation validate(const Delaunay3& dt) { return detail::validate3<InSphere3>(dt); }

namespace detail {

template <ConflictTest3 C>
Validation validate3(const Triangulation3& dt) {
  Validation result;
  auto problem = [&](const std::string& what) {
    if (result.problems.size() < 20) result.problems.push_back(what);
  };
  const std::size_t n = dt.input_size();
  // Data far from unit scale defeat the predicates' floating-point filters (underflow,
  // overflow); a power-of-two scaling is exact and changes no sign, as in the builder.
  double largest = 0.0;
  for (const double x : dt.points_) largest = std::max(largest, std::abs(x));
  for (int k = 0; k < 3; ++k) largest = std::max(largest, std::abs(dt.apex_[k]));
  const int shift = largest == 0.0 || (largest > 0x1p-100 && largest < 0x1p100) ? 0 : -std::ilogb(largest);
  std::vector<double> scaled, weights = dt.weights_;
  double apex[3];
  if (shift != 0) {
    scaled.resize(dt.points_.size());
    for (std::size_t k = 0; k < scaled.size(); ++k) scaled[k] = std::ldexp(dt.points_[k], shift);
    for (int k = 0; k < 3; ++k) apex[k] = std::ldexp(dt.apex_[k], shift);
    for (double& w : weights) w = std::ldexp(w, 2 * shift);  // (squared lengths)
  }
  const C conflict(weights.empty() ? nullptr : weights.data());
  const auto P = [&](std::uint32_t v) {
    if (shift == 0) return dt.point(v);
    return v == kApex ? static_cast<const double*>(apex) : scaled.data() + 3 * std::size_t{v};
  };
  const std::span<const std::uint32_t> vertex_of_input = dt.vertex_of_input_;
  std::vector<std::uint8_t> hidden(n, 0);
  for (const std::uint32_t h : dt.hidden_) {
    if (h >= n || vertex_of_input[h] != h || hidden[h]) problem("hidden input " + std::to_string(h) + " is no vertex, or hidden twice");
    else hidden[h] = 1;
  }

  // Every input point is removed, a vertex, or merged onto an equal earlier vertex that is
  // its own. (A removed vertex in a cell is reported with the cells.)
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t r = vertex_of_input[i];
    if (r == kNone) continue;
    if (r >= n || vertex_of_input[r] != r || !same_point(P(r), P(static_cast<std::uint32_t>(i))) || r > i)
      problem("input point " + std::to_string(i) + " is merged onto " + std::to_string(r) +
              ", which is not an equal earlier vertex");
  }

  std::vector<std::uint8_t> used(n, 0);
  if (dt.dimension_ < 2) {
    const std::span<const std::uint32_t> chain = dt.chain_;
    for (std::size_t k = 0; k < chain.size(); ++k) {
      if (chain[k] >= n || vertex_of_input[chain[k]] != chain[k]) {
        problem("chain holds an unknown, merged or removed vertex");
        continue;
      }
      used[chain[k]] = 1;
      if (k + 2 < chain.size()) {
        const double *a = P(chain[k]), *b = P(chain[k + 1]), *c = P(chain[k + 2]);
        if (!collinear(a, b, c)) problem("chain vertices " + std::to_string(chain[k]) + ".. are not collinear");
        else if (!strictly_between(a, c, b)) problem("chain is not in order at vertex " + std::to_string(chain[k + 1]));
      }
    }
    if (dt.dimension_ == 0 && chain.size() != 1) problem("dimension 0 with other than one vertex");
    if (dt.dimension_ == 1 && chain.size() < 2) problem("dimension 1 with fewer than two vertices");
    if (!dt.tds_.raw_tetrahedra().empty()) problem("a degenerate triangulation has cells");
  } else {
    const Tds3& tds = dt.tds_;
    const auto tet = tds.raw_tetrahedra();
    const std::size_t slots = tds.slot_count();
    const bool planar = dt.dimension_ == 2;
    std::size_t finite = 0, infinite = 0, live = 0, edges = 0;
    std::vector<std::uint8_t> edge_seen(slots, 0);  // per cell, its 6 edges
    const double* plane[3] = {nullptr, nullptr, nullptr};
    for (std::size_t t = 0; t < slots; ++t) {
      const std::uint32_t* c = &tet[4 * t];
      if (c[0] == kFree) continue;
      ++live;
      const std::string name = "cell " + std::to_string(t);
      int infinite_at = -1, apexes = 0;
      bool bad = false;
      for (int i = 0; i < 4; ++i) {
        for (int j = i + 1; j < 4; ++j) bad |= c[i] == c[j];
        if (c[i] == kInfinite) infinite_at = i;
        else if (c[i] == kApex) ++apexes;
        else if (c[i] >= n || vertex_of_input[c[i]] != c[i]) bad = true;
        else used[c[i]] = 1;
      }
      if (bad || (!planar && apexes > 0) || (planar && infinite_at < 0 && apexes != 1)) {
        problem(name + " repeats a vertex, or uses a merged, unknown or misplaced one");
        continue;
      }
      bool linked = true;
      for (std::uint32_t i = 0; i < 4; ++i) {
        // Neighbour symmetry: the same triangle, with the opposite orientation.
        if (const char* wrong = tds.check_link({static_cast<std::uint32_t>(t), i})) {
          problem(name + ": neighbour across facet " + std::to_string(i) + " " + wrong);
          linked = false;
        }
      }
      if (!linked) continue;

      // Edges, each counted once: turning around it from the first cell met marks it in
      // every cell of its ring, and checks that the ring closes.
      for (std::uint32_t i = 0; i < 4; ++i)
        for (std::uint32_t j = i + 1; j < 4; ++j) {
          if (edge_seen[t] & (1u << kEdgeIndex[i][j])) continue;
          ++edges;
          const std::uint32_t a = c[i], b = c[j];
          std::size_t s = t, steps = 0;
          std::uint32_t across = 0;  // a facet of s containing a and b
          while (across == i || across == j) ++across;
          edge_seen[t] |= static_cast<std::uint8_t>(1u << kEdgeIndex[i][j]);
          do {
            const Facet h = tds.mirror({static_cast<std::uint32_t>(s), across});
            if (h.cell() >= slots || tds.is_free(h.cell())) break;
            s = h.cell();
            const std::uint32_t came = h.index();
            // The other facet of s containing a and b: opposite the vertex that is neither.
            std::uint32_t next = 0, pa = 4, pb = 4;
            for (std::uint32_t q = 0; q < 4; ++q) {
              if (tet[4 * s + q] == a) pa = q;
              else if (tet[4 * s + q] == b) pb = q;
              else if (q != came) next = q;
            }
            if (pa == 4 || pb == 4 || next == came) break;
            edge_seen[s] |= static_cast<std::uint8_t>(1u << kEdgeIndex[std::min(pa, pb)][std::max(pa, pb)]);
            across = next;
          } while (s != t && ++steps <= slots);
          if (s != t) problem(name + ": the cells around an edge do not close");
        }

      if (infinite_at >= 0) {
        ++infinite;
        const std::uint32_t i = static_cast<std::uint32_t>(infinite_at);
        const std::uint32_t across = tds.neighbor(static_cast<std::uint32_t>(t), i);
        if (tds.is_infinite(across)) problem(name + ": the cell across its hull triangle is infinite");
        const std::uint32_t* d = tds.vertices(across);
        // Convexity of the hull at each edge of this hull triangle: the third vertex x of
        // the next hull triangle is not strictly beyond this one's plane; in the plane it
        // is outside the circumcircle (perturbed), as the insertion's conflict test says.
        for (std::uint32_t k = 0; k < 4; ++k) {
          if (k == i) continue;
          const Facet g = tds.mirror({static_cast<std::uint32_t>(t), k});
          const std::uint32_t x = tds.vertex(g.cell(), g.index());
          if (x == kInfinite) {
            problem(name + ": two infinite cells share a finite triangle");
            continue;
          }
          const double* r[4];
          for (std::uint32_t q = 0; q < 4; ++q) r[q] = q == i ? P(x) : P(c[q]);
          const int o = orient3d(r[0], r[1], r[2], r[3]);
          if (o > 0 || (o == 0 && conflict.in_conflict(P(d[0]), P(d[1]), P(d[2]), P(d[3]), P(x), d, x)))
            problem("hull is not convex (or not Delaunay in its plane) at the hull triangle of " + name +
                    ", vertex " + std::to_string(x));
        }
        continue;
      }
      ++finite;
      if (orient3d(P(c[0]), P(c[1]), P(c[2]), P(c[3])) <= 0) problem(name + " is not positively oriented");
      if (planar) {
        // Every vertex on the plane of the first triangle.
        const double* q[3];
        int m = 0;
        for (int i = 0; i < 4; ++i)
          if (c[i] != kApex) q[m++] = P(c[i]);
        if (plane[0] == nullptr) std::copy(q, q + 3, plane);
        for (const double* x : q)
          if (orient3d(plane[0], plane[1], plane[2], x) != 0) problem(name + " is off the plane");
      }
      // Empty sphere: the vertex across each facet is outside (perturbed), so every facet
      // is locally Delaunay; by Delaunay's lemma the triangulation is Delaunay. (Weighted:
      // locally regular, hence regular, with the hidden points checked below.)
      for (std::uint32_t i = 0; i < 4; ++i) {
        const Facet h = tds.mirror({static_cast<std::uint32_t>(t), i});
        const std::uint32_t q = tds.vertex(h.cell(), h.index());
        if (q == kInfinite || h.cell() < t) continue;  // each interior facet once
        if (conflict.in_conflict(P(c[0]), P(c[1]), P(c[2]), P(c[3]), P(q), c, q))
          problem(name + ": vertex " + std::to_string(q) + " across facet " + std::to_string(i) +
                  " is not outside its circumsphere");
      }
    }
    // The cells close the space with the infinite vertex into a triangulated 3-sphere:
    // V - E + F - C = 0 with F = 2C (each facet in two cells), so E = V + C.
    std::size_t vertices = 0;
    for (std::size_t i = 0; i < n; ++i) vertices += vertex_of_input[i] == i && !hidden[i];
    const std::size_t v_all = vertices + 1 + (planar ? 1 : 0);
    if (edges != v_all + live) {
      std::ostringstream out;
      out << "Euler: " << edges << " edges, but V + C = " << v_all << " + " << live;
      problem(out.str());
    }
    // The hull (dimension 3) is a triangulated sphere: its triangles number 2k - 4 for k
    // hull vertices, which the Euler relation above implies; the finite count is checked
    // against the object's own.
    if (finite != dt.finite_cells_) problem("the cell count disagrees with the storage");
    if (infinite < 4) problem("fewer than 4 hull triangles");
    // Each hidden input is in conflict with no cell: with none, iff not with the cell
    // containing it (conflict.hpp).
    std::uint32_t start = 0;
    while (start < slots && tds.is_free(start)) ++start;
    std::uint64_t random = 1;
    for (const std::uint32_t h : dt.hidden_) {
      if (h >= n || start == slots) break;
      const std::uint32_t t = visibility_walk3(tet.data(), tds.raw_adjacency().data(), P, P(h), start, random);
      const std::uint32_t* c = tds.vertices(t);
      if (used[h]) problem("hidden input " + std::to_string(h) + " is in a cell");
      else if (Tds3::has_infinite(c) || conflict.in_conflict(P(c[0]), P(c[1]), P(c[2]), P(c[3]), P(h), c, h))
        problem("hidden input " + std::to_string(h) + " is in conflict with cell " + std::to_string(t));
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

template Validation validate3<InSphere3>(const Triangulation3&);
template Validation validate3<PowerTest3>(const Triangulation3&);

}  // namespace detail

}  // namespace tessera
