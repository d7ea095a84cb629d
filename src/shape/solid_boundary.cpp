// The boundary of a solid (a set of top simplices of a triangulation) as a 2-manifold:
// pinched edges and vertices split into copies. Purely combinatorial: the rotation of the
// top simplices around an edge (3D) or a vertex (2D) pairs the boundary facets of each solid
// wedge. Alpha shapes and the reconstructed surfaces share it.
#include <algorithm>
#include <numeric>

#include "shape/alpha_internal.hpp"
#include "shape/solid_boundary.hpp"
#include "tessera/tds3.hpp"

namespace tessera::detail {
namespace {

int local_index(const std::uint32_t* v, int n, std::uint32_t id) {
  for (int i = 0; i < n; ++i)
    if (v[i] == id) return i;
  return -1;
}

// How many keys occur more than twice (edges of more than two triangles, vertices of more
// than two edges).
std::size_t crowded(std::vector<std::uint64_t> keys) {
  std::sort(keys.begin(), keys.end());
  std::size_t out = 0;
  for (std::size_t i = 0; i < keys.size();) {
    std::size_t j = i;
    while (j < keys.size() && keys[j] == keys[i]) ++j;
    out += j - i > 2;
    i = j;
  }
  return out;
}

}  // namespace

AlphaBoundary manifold_solid_boundary(int K, std::span<const std::uint32_t> top_vertices,
                                      std::span<const std::uint32_t> neighbors, std::span<const char> solid) {
  const std::size_t width = std::size_t(K) + 1;
  const std::size_t n_tops = solid.size();
  const std::uint32_t* tops = top_vertices.data();
  const auto outside = [&](std::uint32_t n) { return n == kNone || !solid[n]; };

  // The boundary facets (t, i): t solid, the simplex across its facet i not.
  std::vector<std::uint32_t> facet_of(width * n_tops, kNone), sides;
  for (std::uint32_t t = 0; t < n_tops; ++t) {
    if (!solid[t]) continue;
    for (std::uint32_t i = 0; i <= std::uint32_t(K); ++i)
      if (outside(neighbors[width * t + i])) {
        facet_of[width * t + i] = static_cast<std::uint32_t>(sides.size());
        sides.push_back(t << 2 | i);
      }
  }
  const std::size_t nf = sides.size();
  AlphaBoundary out;
  // Turning around the K-2 face `pivot` (3D: edge ids pivot[0..1]; 2D: vertex pivot[0]),
  // from top simplex t entered by its facet `from`, through the simplices on t's side
  // (solid or not), the first facet that leads to the other side: the boundary facet there
  // (listed from its solid side), or kNone past the convex hull.
  const auto rotate = [&](std::uint32_t t, int from, const std::uint32_t* pivot) {
    const bool side = solid[t] != 0;
    for (;;) {
      const std::uint32_t* v = tops + width * t;
      int other = -1;  // the local index, neither pivot nor `from`, opposite the facet to cross
      for (int j = 0; j <= K; ++j) {
        if (j == from) continue;
        bool is_pivot = false;
        for (int p = 0; p < K - 1; ++p) is_pivot |= v[j] == pivot[p];
        if (!is_pivot) other = j;
      }
      const std::uint32_t n = neighbors[width * t + other];
      if (n == kNone) return side ? facet_of[width * t + other] : kNone;
      // In n, the facet entered by is opposite its vertex that is not in t.
      const std::uint32_t* w = tops + width * n;
      for (int j = 0; j <= K; ++j)
        if (local_index(v, K + 1, w[j]) < 0) from = j;
      if ((solid[n] != 0) != side) return side ? facet_of[width * t + other] : facet_of[width * n + from];
      t = n;
    }
  };

  // Corners: facet f's j-th vertex is corner K * f + j, in the facet's orientation.
  const int fw = K;  // vertices per facet
  std::vector<std::uint32_t> corner_ids(std::size_t(fw) * nf);
  for (std::size_t f = 0; f < nf; ++f) {
    const std::uint32_t t = sides[f] >> 2, i = sides[f] & 3;
    const std::uint32_t* v = tops + width * t;
    if (K == 3) {
      for (int k = 0; k < 3; ++k) corner_ids[3 * f + k] = v[Tds3::kFacetVertex[i][k]];
    } else {
      corner_ids[2 * f] = v[(i + 1) % 3];
      corner_ids[2 * f + 1] = v[(i + 2) % 3];
    }
  }
  // mate[K f + k]: 3D, the facet glued to f across its edge (k, k + 1); 2D, the edge that
  // follows edge f at its head. First each solid wedge's two facets are glued.
  std::vector<std::uint32_t> mate(std::size_t(fw) * nf);
  for (std::size_t f = 0; f < nf; ++f) {
    const std::uint32_t t = sides[f] >> 2;
    const int i = static_cast<int>(sides[f] & 3);
    for (int k = 0; k < (K == 3 ? 3 : 1); ++k) {
      const std::uint32_t pivot[2] = {corner_ids[fw * f + k + (K == 2)], corner_ids[fw * f + (k + 1) % fw]};
      mate[fw * f + k] = rotate(t, i, pivot);
    }
  }
  std::vector<std::uint32_t> copy_of(mate.size());
  const auto glue = [&] {
    detail::UnionFind fans(mate.size());
    for (std::uint32_t f = 0; f < nf; ++f) {
      if (K == 2) {
        fans.unite(2 * f + 1, 2 * mate[2 * f]);  // the head of f is the tail of its successor
        continue;
      }
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t g = mate[3 * f + k], a = corner_ids[3 * f + k], b = corner_ids[3 * f + (k + 1) % 3];
        fans.unite(3 * f + k, static_cast<std::uint32_t>(3 * g + local_index(&corner_ids[3 * std::size_t{g}], 3, a)));
        fans.unite(3 * f + (k + 1) % 3,
                   static_cast<std::uint32_t>(3 * g + local_index(&corner_ids[3 * std::size_t{g}], 3, b)));
      }
    }
    out.copies.clear();
    std::vector<std::uint32_t> root_copy(mate.size(), kNone);
    for (std::uint32_t c = 0; c < mate.size(); ++c) {
      const std::uint32_t r = fans.find(c);
      if (root_copy[r] == kNone) {
        root_copy[r] = static_cast<std::uint32_t>(out.copies.size());
        out.copies.push_back(corner_ids[r]);
      }
      copy_of[c] = root_copy[r];
    }
  };
  if (K == 3) {
    // The edges of more than two boundary triangles, with their triangles.
    std::vector<std::array<std::uint32_t, 3>> edges;  // (a, b, facet), a < b
    for (std::uint32_t f = 0; f < nf; ++f)
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t a = corner_ids[3 * f + k], b = corner_ids[3 * f + (k + 1) % 3];
        edges.push_back({std::min(a, b), std::max(a, b), f});
      }
    std::sort(edges.begin(), edges.end());
    std::vector<std::pair<std::size_t, std::size_t>> crowded_edges;
    for (std::size_t i = 0; i < edges.size();) {
      std::size_t j = i;
      while (j < edges.size() && edges[j][0] == edges[i][0] && edges[j][1] == edges[i][1]) ++j;
      if (j - i > 2) crowded_edges.emplace_back(i, j);
      i = j;
    }
    out.split_edges = crowded_edges.size();
    // A solid may pinch along an edge whose two ends are each one fan: gluing by solid
    // wedges then gives two triangle pairs on the same two copies. Such an edge is reglued
    // another way: its 2k triangles in their order around it, alternately starting and
    // ending a solid wedge, glued by another non-crossing matching (across the empty
    // wedges first: the boundary of the solid thickened along the edge), the first whose
    // copies are apart. Each edge is reglued once.
    // The edge slot (3 f + k) of facet f on input edge x.
    const auto slot = [&](std::size_t x) {
      const std::uint32_t f = edges[x][2];
      int k = 0;
      while (std::min(corner_ids[3 * f + k], corner_ids[3 * f + (k + 1) % 3]) != edges[x][0] ||
             std::max(corner_ids[3 * f + k], corner_ids[3 * f + (k + 1) % 3]) != edges[x][1])
        ++k;
      return 3 * f + static_cast<std::uint32_t>(k);
    };
    // The fans at one vertex from the current gluing, computed locally (a global glue()
    // per trial would make many pinched edges quadratic): the fan of each of its corners.
    std::vector<std::uint32_t> by_vertex(mate.size());
    std::iota(by_vertex.begin(), by_vertex.end(), 0u);
    std::sort(by_vertex.begin(), by_vertex.end(),
              [&](std::uint32_t x, std::uint32_t y) { return corner_ids[x] < corner_ids[y]; });
    const auto clash = [&](std::size_t e) {
      const std::uint32_t a = edges[crowded_edges[e].first][0], b = edges[crowded_edges[e].first][1];
      const auto fan = [&](std::uint32_t v) {
        // The corners at v, by position in by_vertex.
        auto lo = std::partition_point(by_vertex.begin(), by_vertex.end(), [&](std::uint32_t c) { return corner_ids[c] < v; });
        auto hi = std::partition_point(lo, by_vertex.end(), [&](std::uint32_t c) { return corner_ids[c] == v; });
        std::vector<std::uint32_t> corners(lo, hi);
        std::sort(corners.begin(), corners.end());
        detail::UnionFind local(corners.size());
        const auto at = [&](std::uint32_t c) {
          return static_cast<std::uint32_t>(std::lower_bound(corners.begin(), corners.end(), c) - corners.begin());
        };
        for (const std::uint32_t c : corners) {
          const std::uint32_t f = c / 3, j = c % 3;
          for (const std::uint32_t q : {3 * f + j, 3 * f + (j + 2) % 3}) {  // its two edges at v
            const std::uint32_t g = mate[q];
            local.unite(at(c), at(static_cast<std::uint32_t>(3 * g + local_index(&corner_ids[3 * std::size_t{g}], 3, v))));
          }
        }
        std::vector<std::pair<std::uint32_t, std::uint32_t>> fans;  // (corner, fan)
        for (std::uint32_t i = 0; i < corners.size(); ++i) fans.emplace_back(corners[i], local.find(i));
        return fans;
      };
      const auto fa = fan(a), fb = fan(b);
      const auto fan_of = [](const auto& list, std::uint32_t c) {
        return std::lower_bound(list.begin(), list.end(), std::pair<std::uint32_t, std::uint32_t>{c, 0})->second;
      };
      std::vector<std::pair<std::uint32_t, std::uint32_t>> seen;  // the fans of its ends, per triangle
      for (std::size_t x = crowded_edges[e].first; x < crowded_edges[e].second; ++x) {
        const std::uint32_t f = edges[x][2];
        const std::uint32_t* c = &corner_ids[3 * std::size_t{f}];
        seen.emplace_back(fan_of(fa, 3 * f + static_cast<std::uint32_t>(local_index(c, 3, a))),
                          fan_of(fb, 3 * f + static_cast<std::uint32_t>(local_index(c, 3, b))));
      }
      std::sort(seen.begin(), seen.end());
      for (std::size_t i = 2; i < seen.size(); ++i)
        if (seen[i] == seen[i - 2]) return true;
      return false;
    };
    std::vector<char> reglued(crowded_edges.size());
    for (bool changed = true; changed;) {
      changed = false;
      for (std::size_t e = 0; e < crowded_edges.size(); ++e) {
        if (reglued[e] || !clash(e)) continue;
        reglued[e] = 1;
        changed = true;
        const auto [first, last] = crowded_edges[e];
        const std::uint32_t pivot[2] = {edges[first][0], edges[first][1]};
        // Across the empty wedge behind slot s (3 f + k): the next facet's slot, or kNone
        // past the convex hull.
        std::vector<std::uint32_t> slots;
        for (std::size_t x = first; x < last; ++x) slots.push_back(slot(x));
        const auto slot_of_facet = [&](std::uint32_t g) {
          for (const std::uint32_t q : slots)
            if (q / 3 == g) return q;
          return kNone;
        };
        const auto across_empty = [&](std::uint32_t q) {
          const std::uint32_t f = q / 3, t = sides[f] >> 2, i = sides[f] & 3;
          const std::uint32_t n = neighbors[width * t + i];
          if (n == kNone) return kNone;
          const std::uint32_t* v = tops + width * t;
          const std::uint32_t* w = tops + width * n;
          int from = 0;
          for (int j = 0; j < 4; ++j)
            if (local_index(v, 4, w[j]) < 0) from = j;
          const std::uint32_t g = rotate(n, from, pivot);
          return g == kNone ? kNone : slot_of_facet(g);
        };
        std::vector<std::uint32_t> past_hull;
        for (const std::uint32_t q : slots)
          if (across_empty(q) == kNone) past_hull.push_back(q);
        const auto empty_next = [&](std::uint32_t q) {
          const std::uint32_t g = across_empty(q);
          if (g != kNone) return g;
          return past_hull.size() == 2 ? past_hull[past_hull[0] == q ? 1 : 0] : kNone;
        };
        // The cycle: a solid wedge from order[0] to order[1], an empty one to order[2], ...
        std::vector<std::uint32_t> order = {slots[0]};
        for (;;) {
          const std::uint32_t q = order.back();
          const std::uint32_t next = order.size() % 2 == 1 ? slot_of_facet(rotate(sides[q / 3] >> 2, static_cast<int>(sides[q / 3] & 3), pivot))
                                                           : empty_next(q);
          if (next == kNone || next == order[0] || order.size() > slots.size()) break;
          order.push_back(next);
        }
        if (order.size() != slots.size()) continue;  // not a clean cycle: leave the solid gluing
        // Non-crossing perfect matchings of the cycle's positions 0 .. 2k-1, the empty
        // wedges' (i with i + 1 for odd i) first.
        std::vector<std::vector<std::pair<int, int>>> matchings;
        const auto enumerate = [&](auto&& self, std::vector<int> open, std::vector<std::pair<int, int>> done) -> void {
          if (open.empty()) {
            matchings.push_back(std::move(done));
            return;
          }
          for (std::size_t j = 1; j < open.size(); j += 2) {  // open[0] with open[j]: what lies between pairs up alone
            std::vector<std::pair<int, int>> d = done;
            d.emplace_back(open[0], open[j]);
            std::vector<int> inner(open.begin() + 1, open.begin() + static_cast<std::ptrdiff_t>(j));
            std::vector<int> outer(open.begin() + static_cast<std::ptrdiff_t>(j) + 1, open.end());
            inner.insert(inner.end(), outer.begin(), outer.end());
            self(self, std::move(inner), std::move(d));
          }
        };
        std::vector<int> positions(order.size());
        std::iota(positions.begin(), positions.end(), 0);
        std::rotate(positions.begin(), positions.begin() + 1, positions.end());  // 1 2 ... 2k-1 0: empty wedges first
        enumerate(enumerate, positions, {});
        const std::size_t m = order.size();
        bool apart = false;
        for (const auto& matching : matchings) {
          for (const auto& [a, b] : matching) {
            mate[order[std::size_t(a)]] = order[std::size_t(b)] / 3;
            mate[order[std::size_t(b)]] = order[std::size_t(a)] / 3;
          }
          if (!clash(e)) {
            apart = true;
            break;
          }
        }
        if (!apart)  // back to the solid wedges
          for (std::size_t i = 0; i < m; i += 2) {
            mate[order[i]] = order[i + 1] / 3;
            mate[order[i + 1]] = order[i] / 3;
          }
      }
    }
  }
  glue();
  out.facets.assign(copy_of.begin(), copy_of.end());
  out.regular_facets = nf;
  std::vector<std::uint32_t> inputs = out.copies;
  std::sort(inputs.begin(), inputs.end());
  for (std::size_t i = 0; i < inputs.size();) {
    std::size_t j = i;
    while (j < inputs.size() && inputs[j] == inputs[i]) ++j;
    out.split_vertices += j - i > 1;
    ++out.vertices_on_boundary;
    i = j;
  }
  // What is left non-manifold in the copies (nothing, unless regluing an edge could not
  // separate its wedges).
  std::vector<std::uint64_t> keys;
  for (std::size_t f = 0; f < nf; ++f) {
    const std::uint32_t* v = &out.facets[std::size_t(fw) * f];
    if (K == 3) {
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t a = v[k], b = v[(k + 1) % 3];
        keys.push_back(std::uint64_t{std::min(a, b)} << 32 | std::max(a, b));
      }
    } else {
      keys.push_back(v[0]);
      keys.push_back(v[1]);
    }
  }
  out.non_manifold = crowded(std::move(keys));
  return out;
}

}  // namespace tessera::detail
