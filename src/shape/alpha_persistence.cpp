// Persistent homology of the alpha filtration over Z/2, without a general matrix reduction
// where duality gives it (Edelsbrunner and Harer, Computational Topology, VII and VIII):
// - H0 by union-find over vertices and edges in filtration order (the elder rule: an edge
//   that joins two components kills the younger one's class);
// - H(d-1) of a d-complex (d = 2, 3) by union-find over its top simplices and one outside
//   node in reverse order: a facet that joins two parts of the complement bounds a new
//   void (or, in the plane, a loop) that the younger part's last top simplex fills;
// - in space, H1 by reducing the columns of the triangles that kill a loop (every triangle
//   that bounds no void), restricted to the edges that create one (clearing and
//   compression: the other rows never hold a pivot).
// The whole triangulation is contractible: one essential class, in H0.
#include <algorithm>
#include <limits>
#include <tuple>

#include "shape/alpha_internal.hpp"
#include "tessera/alpha.hpp"

namespace tessera {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();


}  // namespace

std::vector<PersistencePair> AlphaComplex::persistence(double min_persistence, bool keep_zero_length) const {
  std::vector<PersistencePair> pairs;
  if (dimension_ < 0) return pairs;
  const std::size_t total = filtration_.size();
  std::vector<std::uint32_t> position(total);
  for (std::size_t i = 0; i < total; ++i) position[filtration_[i]] = static_cast<std::uint32_t>(i);
  auto add = [&](int dim, std::uint32_t birth, std::uint32_t death) {
    PersistencePair p;
    p.dimension = dim;
    p.birth_simplex = birth;
    p.death_simplex = death;
    p.birth = reported_[birth];
    p.death = death == kNone ? kInf : reported_[death];
    pairs.push_back(p);
  };

  // H0.
  const std::size_t nv = counts_[0];
  std::vector<std::uint32_t> local(points_.size() / ambient_, kNone);
  for (std::uint32_t v = 0; v < nv; ++v) local[vertices_[0][v]] = v;
  std::vector<std::uint8_t> negative_edge(dimension_ >= 1 ? counts_[1] : 0, 0);
  {
    detail::UnionFind forest(nv);
    for (const std::uint32_t g : filtration_) {
      if (dimension_ < 1 || g < offsets_[1] || g >= offsets_[2]) continue;
      const std::uint32_t e = static_cast<std::uint32_t>(g - offsets_[1]);
      const std::uint32_t a = forest.find(local[vertices_[1][2 * e]]), b = forest.find(local[vertices_[1][2 * e + 1]]);
      if (a == b) continue;
      const bool a_younger = position[a] > position[b];
      const std::uint32_t younger = a_younger ? a : b, elder = a_younger ? b : a;
      add(0, younger, g);
      forest.parent[younger] = elder;  // the elder root stays
      negative_edge[e] = 1;
    }
    if (nv > 0) add(0, forest.find(0), kNone);
  }

  // H(d-1) by duality, d >= 2.
  std::vector<std::uint8_t> void_facet;
  if (dimension_ >= 2) {
    const int d = dimension_;
    const std::size_t nt = counts_[d];
    const std::uint32_t top0 = static_cast<std::uint32_t>(offsets_[d]);
    const std::uint32_t outside = static_cast<std::uint32_t>(nt);
    detail::UnionFind forest(nt + 1);
    auto age = [&](std::uint32_t t) { return t == outside ? total : std::size_t{position[top0 + t]}; };
    void_facet.assign(counts_[d - 1], 0);
    for (std::size_t i = total; i-- > 0;) {
      const std::uint32_t g = filtration_[i];
      if (g < offsets_[d - 1] || g >= offsets_[d]) continue;
      const std::uint32_t f = static_cast<std::uint32_t>(g - offsets_[d - 1]);
      const std::uint32_t t = facet_side_[f] >> 2, side = facet_side_[f] & 3;
      const std::uint32_t n = neighbors_[std::size_t(d + 1) * t + side];
      const std::uint32_t a = forest.find(t), b = forest.find(n == kNone ? outside : n);
      if (a == b) continue;
      const bool a_younger = age(a) < age(b);
      const std::uint32_t younger = a_younger ? a : b, elder = a_younger ? b : a;
      add(d - 1, g, top0 + younger);
      forest.parent[younger] = elder;
      void_facet[f] = 1;
    }
  }

  // H1 in space: the triangles that bound no void, reduced over the edges that create a loop.
  if (dimension_ == 3) {
    std::vector<std::vector<std::uint32_t>> columns;
    std::vector<std::uint32_t> pivot_of(counts_[1], kNone);  // by edge: the column with that low
    std::vector<std::uint32_t> column, other;
    // Edges are listed by their vertices' indices, smaller first: the edges of each vertex
    // (as the smaller) are a run, and a triangle's edges are found in their vertices' runs.
    std::vector<std::uint32_t> first_edge(nv + 1, 0), other_end(counts_[1]);
    for (std::uint32_t e = 0; e < counts_[1]; ++e) {
      ++first_edge[local[vertices_[1][2 * e]] + 1];
      other_end[e] = local[vertices_[1][2 * e + 1]];
    }
    for (std::size_t a = 0; a < nv; ++a) first_edge[a + 1] += first_edge[a];
    for (const std::uint32_t g : filtration_) {
      if (g < offsets_[2] || g >= offsets_[3]) continue;
      const std::uint32_t f = static_cast<std::uint32_t>(g - offsets_[2]);
      if (void_facet[f]) continue;
      const std::uint32_t* v = &vertices_[2][3 * std::size_t{f}];
      column.clear();
      for (int i = 0; i < 3; ++i) {
        const std::uint32_t x = local[v[i]], y = local[v[(i + 1) % 3]];
        const std::uint32_t a = std::min(x, y), b = std::max(x, y);
        std::uint32_t e = first_edge[a];
        while (other_end[e] != b) ++e;
        if (!negative_edge[e]) column.push_back(position[offsets_[1] + e]);
      }
      std::sort(column.begin(), column.end());
      while (!column.empty()) {
        const std::uint32_t e = static_cast<std::uint32_t>(filtration_[column.back()] - offsets_[1]);
        if (pivot_of[e] == kNone) break;
        const std::vector<std::uint32_t>& reducer = columns[pivot_of[e]];
        other.clear();
        std::set_symmetric_difference(column.begin(), column.end(), reducer.begin(), reducer.end(),
                                      std::back_inserter(other));
        column.swap(other);
      }
      if (column.empty()) continue;  // cannot happen for a triangle that bounds no void
      const std::uint32_t low = filtration_[column.back()];
      pivot_of[low - offsets_[1]] = static_cast<std::uint32_t>(columns.size());
      columns.push_back(column);
      add(1, low, g);
    }
  }

  // Leave out zero-length pairs and those below min_persistence.
  std::erase_if(pairs, [&](const PersistencePair& p) {
    if (p.death_simplex == kNone) return false;
    if (!keep_zero_length && compare(p.birth_simplex, p.death_simplex) == 0) return true;
    return !keep_zero_length && !(p.death - p.birth > min_persistence);
  });
  std::sort(pairs.begin(), pairs.end(), [](const PersistencePair& a, const PersistencePair& b) {
    return std::tie(a.dimension, a.birth, a.death, a.birth_simplex) <
           std::tie(b.dimension, b.birth, b.death, b.birth_simplex);
  });
  return pairs;
}

std::array<std::size_t, 3> AlphaComplex::betti(double alpha2) const {
  std::array<std::size_t, 3> b{};
  for (const PersistencePair& p : persistence(0.0, true)) {
    if (p.dimension > 2 || !included(p.birth_simplex, alpha2)) continue;
    if (p.death_simplex == kNone || !included(p.death_simplex, alpha2)) ++b[p.dimension];
  }
  return b;
}

}  // namespace tessera
