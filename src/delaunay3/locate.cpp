// Queries on a Delaunay3: point location, nearest and k nearest vertices, all decided by
// exact predicates (orient3d, orient2d on the plane's projection, compare_distance3d).
#include <algorithm>
#include <cmath>
#include <queue>
#include <unordered_set>

#include "builder.hpp"
#include "kernel/dynamic_inputs.hpp"
#include "tessera/delaunay3.hpp"
#include "points3.hpp"
#include "tessera/error.hpp"
#include "tessera/range.hpp"

namespace tessera {
namespace {

using detail::same_point;

bool real_vertex(std::uint32_t v) { return v < kApex; }

// Orders vertices by exact distance to p, ties by id: the order of every nearest query.
// The order of vertices by distance to p, or by power distance |p - v|^2 - w_v with weights.
struct CloserTo {
  const double* p;
  const Delaunay3* dt;
  const double* weights = nullptr;
  int compare(std::uint32_t u, std::uint32_t w) const {
    return weights != nullptr ? compare_power_distance3d(p, dt->point(u), weights[u], dt->point(w), weights[w])
                              : compare_distance3d(p, dt->point(u), dt->point(w));
  }
  bool operator()(std::uint32_t u, std::uint32_t w) const {
    const int s = compare(u, w);
    return s < 0 || (s == 0 && u < w);
  }
};

// Scratch of the walks around vertices (Tds3::for_each_vertex_around).
struct AroundScratch {
  IdSet cells, vertices;
  std::vector<std::uint32_t> queue;
};

}  // namespace

std::uint32_t Delaunay3::walk(const double* p, std::uint32_t hint) const {
  auto live = [&](std::uint32_t t) { return t < tds_.tet.size() / 4 && tds_.tet[4 * std::size_t{t}] != kFree; };
  // Near the hint's vertex if the map is kept, else near the last query.
  std::uint32_t start = hint < vertex_cell_.size() ? vertex_cell_[hint] : kNone;
  if (!live(start)) start = last_query_.cell.load(std::memory_order_relaxed);
  if (!live(start)) start = walk_start_;
  if (!live(start)) {
    start = 0;
    while (tds_.tet[4 * std::size_t{start}] == kFree) ++start;
  }
  std::uint64_t random = 0x9e3779b97f4a7c15ull;
  const std::uint32_t end = visibility_walk3(
      tds_.tet.data(), tds_.adj.data(), [this](std::uint32_t v) { return point(v); }, p, start, random);
  last_query_.cell.store(end, std::memory_order_relaxed);
  return end;
}

void Delaunay3::check_query(const double* p) const {
  // The query with the smallest and largest magnitudes so far: no allocation per query.
  double probe[5] = {p[0], p[1], p[2]};
  std::size_t count = 3;
  if (smallest_magnitude_ != 0.0) probe[count++] = smallest_magnitude_;
  if (largest_magnitude_ != 0.0) probe[count++] = largest_magnitude_;
  if (auto issue = find_range_issue(std::span<const double>(probe, count), 3)) {
    detail::blame_new_values(*issue, std::span<const double>(probe, 3));
    throw RangeError(*issue, 3, "query point: " + issue->message);
  }
}

bool Delaunay3::on_plane(const double* p) const {
  std::size_t t = 0;
  while (tds_.tet[4 * t] == kFree || std::find(&tds_.tet[4 * t], &tds_.tet[4 * t] + 4, kInfinite) != &tds_.tet[4 * t] + 4) ++t;
  const double* q[3];
  int m = 0;
  for (int i = 0; i < 4; ++i)
    if (tds_.tet[4 * t + i] != kApex) q[m++] = point(tds_.tet[4 * t + i]);
  return orient3d(q[0], q[1], q[2], p) == 0;
}

std::uint32_t Delaunay3::locate_slot(double x, double y, double z, std::uint32_t start) const {
  const double p[3] = {x, y, z};
  check_query(p);
  if (dimension_ < 2 || (dimension_ == 2 && !on_plane(p))) return kNone;
  if (start >= tds_.tet.size() / 4 || tds_.tet[4 * std::size_t{start}] == kFree) return walk(p, kNone);
  std::uint64_t random = 0x9e3779b97f4a7c15ull;
  const std::uint32_t end = visibility_walk3(
      tds_.tet.data(), tds_.adj.data(), [this](std::uint32_t v) { return point(v); }, p, start, random);
  last_query_.cell.store(end, std::memory_order_relaxed);
  return end;
}

std::uint32_t Delaunay3::cell_of(std::uint32_t v) const {
  if (dimension_ < 2 || v >= input_size() || vertex_of_input_[v] != v) return kNone;
  return find_cell(v);
}

std::uint32_t Delaunay3::find_cell(std::uint32_t v) const {
  if (v < vertex_cell_.size()) {
    const std::uint32_t t = vertex_cell_[v];
    if (t < tds_.tet.size() / 4 && tds_.tet[4 * std::size_t{t}] != kFree) {
      const std::uint32_t* c = &tds_.tet[4 * std::size_t{t}];
      if (c[0] == v || c[1] == v || c[2] == v || c[3] == v) return t;
    }
  }
  // The walk towards v's own position ends in a closed cell containing it: one of the
  // cells having v as a vertex.
  const std::uint32_t s = walk(point(v), kNone);
  const std::uint32_t* c = &tds_.tet[4 * std::size_t{s}];
  if (c[0] == v || c[1] == v || c[2] == v || c[3] == v) return s;
  for (std::uint32_t t = 0; t < tds_.tet.size() / 4; ++t)
    for (int i = 0; i < 4; ++i)
      if (tds_.tet[4 * std::size_t{t} + static_cast<std::size_t>(i)] == v) return t;
  return kNone;
}

Location3 Delaunay3::locate(double x, double y, double z, std::uint32_t hint) const {
  const double p[3] = {x, y, z};
  check_query(p);
  Location3 out;
  if (dimension_ < 0) return out;
  if (dimension_ < 2) {
    // Along the chain: a vertex, an edge between consecutive vertices, or off it.
    for (std::size_t k = 0; k < chain_.size(); ++k) {
      const double* a = point(chain_[k]);
      if (same_point(a, p)) {
        out.kind = LocationKind::on_vertex;
        out.vertices[0] = chain_[k];
        return out;
      }
      if (k + 1 < chain_.size()) {
        const double* b = point(chain_[k + 1]);
        bool on_line = true;
        for (int axis = 0; axis < 3 && on_line; ++axis) {
          const int u = (axis + 1) % 3, w = (axis + 2) % 3;
          const double pa[2] = {a[u], a[w]}, pb[2] = {b[u], b[w]}, pp[2] = {p[u], p[w]};
          on_line = orient2d(pa, pb, pp) == 0;
        }
        const int axis = a[0] != b[0] ? 0 : a[1] != b[1] ? 1 : 2;
        if (on_line && (a[axis] < p[axis]) == (p[axis] < b[axis])) {
          out.kind = LocationKind::on_edge;
          out.vertices[0] = chain_[k];
          out.vertices[1] = chain_[k + 1];
          return out;
        }
      }
    }
    out.kind = LocationKind::outside_hull;
    out.vertices[0] = chain_.front();
    out.vertices[1] = chain_.back();
    return out;
  }
  if (dimension_ == 2 && !on_plane(p)) {
    out.kind = LocationKind::outside_hull;
    return out;
  }
  const std::uint32_t t = walk(p, hint);
  const std::uint32_t* c = &tds_.tet[4 * std::size_t{t}];
  const int inf = Tds3::infinite_index(c);
  if (inf >= 0) {
    // The hull triangle as the finite cell across lists it: outward.
    const Facet h = tds_.mirror({t, static_cast<std::uint32_t>(inf)});
    out.kind = LocationKind::outside_hull;
    if (dimension_ == 3) {
      for (int k = 0; k < 3; ++k) out.vertices[k] = tds_.facet_vertex(h, k);
      return out;
    }
    // Dimension 2: a side triangle (a, b, apex) of the cone. The planar hull edge is the
    // edge of the planar triangle inside opposite its third vertex, in that triangle's
    // counter-clockwise order (as triangles() lists it).
    const std::uint32_t opposite = tds_.vertex(h.cell(), h.index());
    std::uint32_t inside[3];
    const auto corners = planar_corners(h.cell());
    for (int k = 0; k < 3; ++k) inside[k] = tds_.vertex(h.cell(), corners[k]);
    int m = 0;
    while (inside[m] != opposite) ++m;
    out.vertices[0] = inside[(m + 1) % 3];
    out.vertices[1] = inside[(m + 2) % 3];
    return out;
  }
  if (dimension_ == 2) {
    const auto corners = planar_corners(t);
    const std::uint32_t tri[3] = {c[corners[0]], c[corners[1]], c[corners[2]]};
    // Counter-clockwise in the projection normal to plane_axis_, which preserves planar
    // orientation exactly (the plane is a graph over that coordinate plane).
    const int u = (plane_axis_ + 1) % 3, w = (plane_axis_ + 2) % 3;
    auto proj = [&](const double* r, double* o) {
      o[0] = r[u];
      o[1] = r[w];
    };
    double pr[2], a2[2], b2[2];
    proj(p, pr);
    int zero = 0, zero_at = -1, nonzero_at = -1;
    for (int i = 0; i < 3; ++i) {
      proj(point(tri[(i + 1) % 3]), a2);
      proj(point(tri[(i + 2) % 3]), b2);
      if (orient2d(a2, b2, pr) == 0) {
        ++zero;
        zero_at = i;
      } else {
        nonzero_at = i;
      }
    }
    if (zero == 2) {
      out.kind = LocationKind::on_vertex;
      out.vertices[0] = tri[nonzero_at];
    } else if (zero == 1) {
      out.kind = LocationKind::on_edge;
      out.vertices[0] = tri[(zero_at + 1) % 3];
      out.vertices[1] = tri[(zero_at + 2) % 3];
    } else {
      out.kind = LocationKind::on_facet;
      std::copy(tri, tri + 3, out.vertices);
    }
    return out;
  }
  int zero = 0, nonzero = 0, zeros[4], nonzeros[4];
  for (int i = 0; i < 4; ++i) {
    const double* r[4] = {point(c[0]), point(c[1]), point(c[2]), point(c[3])};
    r[i] = p;
    if (orient3d(r[0], r[1], r[2], r[3]) == 0) zeros[zero++] = i;
    else nonzeros[nonzero++] = i;
  }
  if (zero == 3) {
    out.kind = LocationKind::on_vertex;  // on three facet planes: their common vertex
    out.vertices[0] = c[nonzeros[0]];
  } else if (zero == 2) {
    out.kind = LocationKind::on_edge;  // on two facet planes: their common edge
    out.vertices[0] = c[nonzeros[0]];
    out.vertices[1] = c[nonzeros[1]];
  } else if (zero == 1) {
    out.kind = LocationKind::on_facet;
    const std::uint8_t* f = Tds3::kFacetVertex[zeros[0]];
    for (int k = 0; k < 3; ++k) out.vertices[k] = c[f[k]];
  } else {
    out.kind = LocationKind::in_cell;
    std::copy(c, c + 4, out.vertices);
  }
  return out;
}

std::uint32_t Delaunay3::nearest_vertex(double x, double y, double z, std::uint32_t hint) const {
  const double p[3] = {x, y, z};
  check_query(p);
  const CloserTo better{p, this, weighted() ? weights_.data() : nullptr};
  if (dimension_ < 0) return kNone;
  if (dimension_ < 2) {
    std::uint32_t best = chain_.front();
    for (const std::uint32_t u : chain_)
      if (better(u, best)) best = u;
    return best;
  }
  std::uint32_t s = walk(p, hint);
  const std::uint32_t* c = &tds_.tet[4 * std::size_t{s}];
  std::uint32_t best = kNone;
  for (int i = 0; i < 4; ++i)
    if (real_vertex(c[i]) && (best == kNone || better(c[i], best))) best = c[i];
  AroundScratch scratch;
  auto for_each_neighbour = [&](std::uint32_t w, std::uint32_t cell, auto&& f) {
    tds_.for_each_vertex_around(w, cell, scratch.cells, scratch.queue, scratch.vertices, f);
  };
  // Greedy descent on the Delaunay graph: a vertex that is not nearest has a Delaunay
  // neighbour closer to p (the segment to p leaves its Voronoi cell through a neighbour's).
  // The same holds for power distances and the regular triangulation (the difference of two
  // power distances is affine along the segment). In dimension 2 distances to p order the
  // vertices as distances to p's projection onto the plane, so the planar graph serves
  // off-plane queries too.
  for (bool moved = true; moved;) {
    moved = false;
    std::uint32_t next = best, next_cell = s;
    for_each_neighbour(best, s, [&](std::uint32_t u, std::uint32_t cell) {
      if (better(u, next)) {
        next = u;
        next_cell = cell;
      }
    });
    if (next != best) {
      best = next;
      s = next_cell;
      moved = true;
    }
  }
  // Equidistant nearest vertices lie on an empty sphere around p; the polytope they span
  // is made of Delaunay cells, so its edges connect them: flood it for the smallest id.
  std::vector<std::pair<std::uint32_t, std::uint32_t>> ties = {{best, s}};
  std::uint32_t smallest = best;
  for (std::size_t q = 0; q < ties.size(); ++q)
    for_each_neighbour(ties[q].first, ties[q].second, [&](std::uint32_t u, std::uint32_t cell) {
                         if (better.compare(u, best) != 0) return;
                         for (const auto& known : ties)
                           if (known.first == u) return;
                         ties.push_back({u, cell});
                         smallest = std::min(smallest, u);
                       });
  return smallest;
}

std::vector<std::uint32_t> Delaunay3::nearest_vertices(double x, double y, double z,
                                                       std::size_t k) const {
  const double p[3] = {x, y, z};
  check_query(p);
  const CloserTo better{p, this};
  std::vector<std::uint32_t> out;
  if (dimension_ < 0 || k == 0) return out;
  if (dimension_ < 2) {
    out = chain_;
    std::sort(out.begin(), out.end(), better);
    if (out.size() > k) out.resize(k);
    return out;
  }
  // Best-first search over the Delaunay graph from the nearest vertex: the k nearest
  // vertices of a point span a connected subgraph of the Delaunay triangulation.
  const std::uint32_t first = nearest_vertex(x, y, z);
  struct Entry {
    std::uint32_t vertex, cell;
  };
  auto worse = [&](const Entry& a, const Entry& b) { return better(b.vertex, a.vertex); };
  std::priority_queue<Entry, std::vector<Entry>, decltype(worse)> frontier(worse);
  std::unordered_set<std::uint32_t> seen = {first};
  frontier.push({first, cell_of(first)});
  AroundScratch scratch;
  // Vertices come out by distance, but one tied with the k-th may be found after it:
  // go on while the next is as near as the farthest taken, then order ties by id.
  while (!frontier.empty() &&
         (out.size() < k || compare_distance3d(p, point(frontier.top().vertex), point(out.back())) == 0)) {
    const Entry e = frontier.top();
    frontier.pop();
    out.push_back(e.vertex);
    tds_.for_each_vertex_around(e.vertex, e.cell, scratch.cells, scratch.queue, scratch.vertices,
                                [&](std::uint32_t u, std::uint32_t cell) {
      if (seen.insert(u).second) frontier.push({u, cell});
    });
  }
  std::sort(out.begin(), out.end(), better);
  if (out.size() > k) out.resize(k);
  return out;
}

}  // namespace tessera
