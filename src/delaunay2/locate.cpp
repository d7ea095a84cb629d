// Queries on a Delaunay2: point location, nearest and k nearest vertices, all decided by
// exact predicates (orient2d, compare_distance2d).
#include <algorithm>
#include <cmath>
#include <array>
#include <queue>
#include <unordered_set>

#include "builder.hpp"
#include "kernel/dynamic_inputs.hpp"
#include "tessera/delaunay2.hpp"
#include "tessera/error.hpp"
#include "tessera/range.hpp"

namespace tessera {
namespace {

// Orders vertices by exact distance to p (by power distance |p - v|^2 - w_v with weights),
// ties by id: the order of every nearest query.
struct CloserTo {
  const double* p;
  const double* coords;
  const double* weights = nullptr;
  int compare(std::uint32_t u, std::uint32_t w) const {
    const double* a = coords + 2 * std::size_t{u};
    const double* b = coords + 2 * std::size_t{w};
    return weights != nullptr ? compare_power_distance2d(p, a, weights[u], b, weights[w]) : compare_distance2d(p, a, b);
  }
  bool operator()(std::uint32_t u, std::uint32_t w) const {
    const int s = compare(u, w);
    return s < 0 || (s == 0 && u < w);
  }
};

// The vertices a search has met: a short list scanned linearly (the usual few dozen cost
// less so than hashing and allocating), a hash set once it grows.
class SeenVertices {
public:
  bool insert(std::uint32_t v) {
    if (few_.size() < kFew) {
      if (std::find(few_.begin(), few_.end(), v) != few_.end()) return false;
      few_.push_back(v);
      return true;
    }
    if (many_.empty()) many_.insert(few_.begin(), few_.end());
    return many_.insert(v).second;
  }

private:
  static constexpr std::size_t kFew = 64;
  std::vector<std::uint32_t> few_;
  std::unordered_set<std::uint32_t> many_;
};

}  // namespace

std::uint32_t Delaunay2::walk(const double* p, std::uint32_t hint) const {
  std::uint32_t start = walk_start_;
  if (hint < input_size() && vertex_of_input_[hint] != kNone && dimension_ == 2)
    start = vertex_cell_[vertex_of_input_[hint]];
  if (start >= tds_.tri.size() / 3 || tds_.tri[3 * std::size_t{start}] == kFree) {
    start = 0;
    while (tds_.tri[3 * std::size_t{start}] == kFree) ++start;
  }
  std::uint64_t random = 0x9e3779b97f4a7c15ull;
  return visibility_walk(tds_, points_.data(), p, start, random);
}

void Delaunay2::check_query(double x, double y) const {
  // The query with the smallest and largest magnitudes so far: no allocation per query.
  double probe[4] = {x, y};
  std::size_t count = 2;
  if (smallest_magnitude_ != 0.0) probe[count++] = smallest_magnitude_;
  if (largest_magnitude_ != 0.0) probe[count++] = largest_magnitude_;
  if (auto issue = find_range_issue(std::span<const double>(probe, count), 2)) {
    detail::blame_new_values(*issue, std::span<const double>(probe, 2));
    throw RangeError(*issue, 2, "query point: " + issue->message);
  }
}

std::uint32_t Delaunay2::locate_slot(double x, double y, std::uint32_t start) const {
  check_query(x, y);
  if (dimension_ < 2) return kNone;
  if (start >= tds_.tri.size() / 3 || tds_.tri[3 * std::size_t{start}] == kFree) start = walk_start_;
  if (start >= tds_.tri.size() / 3 || tds_.tri[3 * std::size_t{start}] == kFree) return walk(std::array{x, y}.data(), kNone);
  const double p[2] = {x, y};
  std::uint64_t random = 0x9e3779b97f4a7c15ull;
  return visibility_walk(tds_, points_.data(), p, start, random);
}

Location2 Delaunay2::locate(double x, double y, std::uint32_t hint) const {
  check_query(x, y);
  const double p[2] = {x, y};
  Location2 out;
  auto P = [&](std::uint32_t v) { return &points_[2 * std::size_t{v}]; };
  if (dimension_ < 0) return out;
  if (dimension_ < 2) {
    // Along the chain: a vertex, an edge between consecutive vertices, or off it.
    for (std::size_t k = 0; k < chain_.size(); ++k) {
      if (P(chain_[k])[0] == x && P(chain_[k])[1] == y) {
        out.kind = LocationKind::on_vertex;
        out.vertices[0] = chain_[k];
        return out;
      }
      if (k + 1 < chain_.size() && orient2d(P(chain_[k]), P(chain_[k + 1]), p) == 0) {
        const double* a = P(chain_[k]);
        const double* b = P(chain_[k + 1]);
        const int axis = a[0] != b[0] ? 0 : 1;
        if ((a[axis] < p[axis]) == (p[axis] < b[axis])) {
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
  const std::uint32_t t = walk(p, hint);
  const std::uint32_t* c = &tds_.tri[3 * std::size_t{t}];
  const int inf = c[0] == kInfinite ? 0 : c[1] == kInfinite ? 1 : c[2] == kInfinite ? 2 : -1;
  if (inf >= 0) {
    // Infinite triangle (u, v, inf): the hull edge is v -> u counter-clockwise.
    out.kind = LocationKind::outside_hull;
    out.vertices[0] = c[(inf + 2) % 3];
    out.vertices[1] = c[(inf + 1) % 3];
    return out;
  }
  int zero_edges = 0, zero_edge = -1, nonzero_vertex = -1;
  for (int i = 0; i < 3; ++i)
    if (orient2d(P(c[(i + 1) % 3]), P(c[(i + 2) % 3]), p) == 0) {
      ++zero_edges;
      zero_edge = i;
    } else {
      nonzero_vertex = i;
    }
  if (zero_edges == 2) {
    // On the lines of two edges: their common vertex, the one opposite the third edge.
    out.kind = LocationKind::on_vertex;
    out.vertices[0] = c[nonzero_vertex];
  } else if (zero_edges == 1) {
    out.kind = LocationKind::on_edge;
    out.vertices[0] = c[(zero_edge + 1) % 3];
    out.vertices[1] = c[(zero_edge + 2) % 3];
  } else {
    out.kind = LocationKind::in_triangle;
    std::copy(c, c + 3, out.vertices);
  }
  return out;
}

std::uint32_t Delaunay2::nearest_vertex(double x, double y, std::uint32_t hint) const {
  const double p[2] = {x, y};
  const CloserTo better{p, points_.data(), weighted() ? weights_.data() : nullptr};
  check_query(x, y);
  if (dimension_ < 0) return kNone;
  if (dimension_ < 2) {
    std::uint32_t best = chain_.front();
    for (const std::uint32_t u : chain_)
      if (better(u, best)) best = u;
    return best;
  }
  std::uint32_t s = walk(p, hint);
  const std::uint32_t* c = &tds_.tri[3 * std::size_t{s}];
  std::uint32_t best = kNone;
  for (int i = 0; i < 3; ++i)
    if (c[i] != kInfinite && (best == kNone || better(c[i], best))) best = c[i];
  // Greedy descent on the Delaunay graph: a vertex that is not nearest has a Delaunay
  // neighbour closer to p (the segment to p leaves its Voronoi cell through a neighbour's;
  // the same for power distances and the regular triangulation).
  for (bool moved = true; moved;) {
    moved = false;
    std::uint32_t next = best, next_slot = s;
    tds_.for_each_vertex_around(best, s, [&](std::uint32_t u, std::uint32_t slot) {
      if (better(u, next)) {
        next = u;
        next_slot = slot;
      }
    });
    if (next != best) {
      best = next;
      s = next_slot;
      moved = true;
    }
  }
  // Equidistant nearest vertices lie on an empty circle around p and need not be
  // neighbours of each other, but the polygon they span has Delaunay edges: flood it for
  // the smallest id.
  std::vector<std::pair<std::uint32_t, std::uint32_t>> ties = {{best, s}};
  std::uint32_t smallest = best;
  for (std::size_t q = 0; q < ties.size(); ++q)
    tds_.for_each_vertex_around(ties[q].first, ties[q].second, [&](std::uint32_t u, std::uint32_t slot) {
      if (better.compare(u, best) != 0) return;
      for (const auto& known : ties)
        if (known.first == u) return;
      ties.push_back({u, slot});
      smallest = std::min(smallest, u);
    });
  return smallest;
}

std::vector<std::uint32_t> Delaunay2::nearest_vertices(double x, double y, std::size_t k,
                                                       std::uint32_t hint) const {
  const double p[2] = {x, y};
  auto P = [&](std::uint32_t v) { return &points_[2 * std::size_t{v}]; };
  const CloserTo better{p, points_.data()};
  check_query(x, y);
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
  const std::uint32_t first = nearest_vertex(x, y, hint);
  struct Entry {
    std::uint32_t vertex, slot;
    double distance2;  // in double: decides when clearly apart, else the exact order does
  };
  auto entry = [&](std::uint32_t v, std::uint32_t slot) {
    const double dx = P(v)[0] - x, dy = P(v)[1] - y;
    return Entry{v, slot, dx * dx + dy * dy};
  };
  auto worse = [&](const Entry& a, const Entry& b) {
    // Within 2^-40 relative of each other, or outside [2^-900, 2^900] where the doubles may
    // be inaccurate, the exact comparison decides: the order is the exact one either way.
    const double lo = std::min(a.distance2, b.distance2), hi = std::max(a.distance2, b.distance2);
    if (lo > 0x1p-900 && hi < 0x1p900 && hi - lo > 0x1p-40 * hi) return a.distance2 > b.distance2;
    return better(b.vertex, a.vertex);
  };
  std::priority_queue<Entry, std::vector<Entry>, decltype(worse)> frontier(worse);
  SeenVertices seen;
  seen.insert(first);
  frontier.push(entry(first, vertex_cell_[first]));
  // Vertices come out by distance, but one tied with the k-th may be found after it:
  // go on while the next is as near as the farthest taken, then order ties by id.
  while (!frontier.empty() &&
         (out.size() < k ||
          compare_distance2d(p, P(frontier.top().vertex), P(out.back())) == 0)) {
    const Entry e = frontier.top();
    frontier.pop();
    out.push_back(e.vertex);
    tds_.for_each_vertex_around(e.vertex, e.slot, [&](std::uint32_t u, std::uint32_t slot) {
      if (seen.insert(u)) frontier.push(entry(u, slot));
    });
  }
  std::sort(out.begin(), out.end(), better);
  if (out.size() > k) out.resize(k);
  return out;
}

}  // namespace tessera
