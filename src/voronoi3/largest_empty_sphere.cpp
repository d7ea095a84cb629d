// The largest empty sphere centerd in the convex hull.
//
// Inside the hull, the distance to the nearest point is largest at a Voronoi vertex; on the
// hull boundary, at a vertex of some Voronoi cell restricted to a hull triangle. The boundary
// is searched first; then the circumcenters whose radius beats it, largest first, are located
// by the exact visibility walk (orient3d_circumcenter), which ends in a tetrahedron
// containing the circumcenter or leaves the hull: the first one inside is the best. The restricted cells of one
// hull triangle are found by a search from its corners: the cell of a site s in the triangle
// is the triangle clipped by the bisector planes of s and each Delaunay neighbour, and the
// neighbours whose planes cut an edge of it are the next sites to clip for.
#include <algorithm>
#include <cmath>
#include <span>
#include <vector>

#include "proximity/delaunay_graph.hpp"
#include "tessera/voronoi3.hpp"
#include "tessera/predicates.hpp"

namespace tessera {
namespace {

struct Vec {
  double x, y, z;
};
Vec operator-(Vec a, Vec b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
double dot(Vec a, Vec b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

// A vertex of a clipped polygon, and the neighbour whose bisector made the edge from it to
// the next vertex (kNone: an edge of the triangle).
struct Corner {
  Vec at;
  std::uint32_t edge_site;
};

class Search {
public:
  Search(const Delaunay3& dt, EmptySphere& best) : dt_(dt), best_(best) {
    // Coplanar points: every vertex's neighbours are needed, so list them all. In space only
    // those near the hull are, found from a cell per vertex.
    if (dt.dimension() == 2) {
      graph_ = detail::delaunay_graph(dt);
    } else {
      cell_of_ = dt.tds().cell_per_vertex(dt.input_size());
    }
    // Work in coordinates relative to one point and scaled by a power of two to about unit
    // size, so that squares neither overflow nor underflow at 1e+-200.
    const auto xyz = dt.points();
    double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (std::size_t i = 0; i < xyz.size(); i += 3)
      for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], xyz[i + k]), hi[k] = std::max(hi[k], xyz[i + k]);
    double extent = 0;
    for (int k = 0; k < 3; ++k) extent = std::max(extent, hi[k] - lo[k]);
    origin_ = {lo[0], lo[1], lo[2]};
    exponent_ = extent > 0 ? std::ilogb(extent) : 0;
    scaled_.resize(xyz.size() / 3);
    for (std::size_t i = 0; i < scaled_.size(); ++i)
      scaled_[i] = {std::ldexp(xyz[3 * i] - lo[0], -exponent_), std::ldexp(xyz[3 * i + 1] - lo[1], -exponent_),
                    std::ldexp(xyz[3 * i + 2] - lo[2], -exponent_)};
    visited_mark_.assign(scaled_.size(), 0);
  }

  Vec scaled(std::uint32_t v) const { return scaled_[v]; }
  // Whether a radius in the scaled coordinates is larger than the best so far.
  bool beats_best(double radius) const { return std::ldexp(radius, exponent_) > best_.radius; }

  void offer(Vec at, double radius, std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
    const double r = std::ldexp(radius, exponent_);
    if (!(r > best_.radius)) return;
    best_.center[0] = std::ldexp(at.x, exponent_) + origin_.x;
    best_.center[1] = std::ldexp(at.y, exponent_) + origin_.y;
    best_.center[2] = std::ldexp(at.z, exponent_) + origin_.z;
    best_.radius = r;
    const std::uint32_t sites[4] = {a, b, c, d};
    std::copy(sites, sites + 4, best_.sites);
  }

  // The vertices of the Voronoi cells restricted to the triangle (u, v, w).
  void restricted_cells(std::uint32_t u, std::uint32_t v, std::uint32_t w) {
    ++stamp_;
    queue_.assign({u, v, w});
    for (const std::uint32_t s : queue_) visited_mark_[s] = stamp_;
    const Vec corner[3] = {scaled(u), scaled(v), scaled(w)};
    for (std::size_t head = 0; head < queue_.size(); ++head) {
      const std::uint32_t s = queue_[head];
      const Vec ps = scaled(s);
      polygon_.assign({{corner[0], kNone}, {corner[1], kNone}, {corner[2], kNone}});
      for (const std::uint32_t n : neighbors(s)) {
        // The half-space nearer s than n: f(x) = 2 (x - s) . (n - s) - |n - s|^2 <= 0.
        const Vec e = scaled(n) - ps;
        const double limit = dot(e, e);
        clip(ps, e, limit, n);
        if (polygon_.empty()) break;
      }
      for (std::size_t k = 0; k < polygon_.size(); ++k) {
        const Corner& c = polygon_[k];
        const std::uint32_t before = polygon_[(k + polygon_.size() - 1) % polygon_.size()].edge_site;
        const Vec d = c.at - ps;
        offer(c.at, std::sqrt(dot(d, d)), s, before, c.edge_site, kNone);
        if (c.edge_site != kNone && visited_mark_[c.edge_site] != stamp_) {
          visited_mark_[c.edge_site] = stamp_;
          queue_.push_back(c.edge_site);
        }
      }
    }
  }

private:
  // The Delaunay neighbours of v.
  std::span<const std::uint32_t> neighbors(std::uint32_t v) {
    if (cell_of_.empty()) return graph_.neighbors_of(v);
    neighbors_.clear();
    dt_.tds().for_each_vertex_around(v, cell_of_[v], seen_cells_, star_, seen_vertices_,
                                     [&](std::uint32_t u, std::uint32_t) { neighbors_.push_back(u); });
    return neighbors_;
  }

  void clip(Vec s, Vec e, double limit, std::uint32_t site) {
    const std::size_t m = polygon_.size();
    auto value = [&](const Corner& c) { return 2 * dot(c.at - s, e) - limit; };
    bool any_out = false;
    for (const Corner& c : polygon_) any_out |= value(c) > 0;
    if (!any_out) return;
    clipped_.clear();
    for (std::size_t k = 0; k < m; ++k) {
      const Corner& a = polygon_[k];
      const Corner& b = polygon_[(k + 1) % m];
      const double fa = value(a), fb = value(b);
      if (fa <= 0) clipped_.push_back(a);
      if ((fa <= 0) != (fb <= 0)) {
        // Where the edge a -> b crosses the bisector; the part after it keeps a's edge site
        // if we enter, and takes this site's if we leave.
        const double t = fa / (fa - fb);
        const Vec at{a.at.x + t * (b.at.x - a.at.x), a.at.y + t * (b.at.y - a.at.y), a.at.z + t * (b.at.z - a.at.z)};
        if (fa <= 0) {
          clipped_.back().edge_site = a.edge_site;
          clipped_.push_back({at, site});
        } else {
          clipped_.push_back({at, a.edge_site});
        }
      }
    }
    polygon_.swap(clipped_);
  }

  const Delaunay3& dt_;
  EmptySphere& best_;
  detail::DelaunayGraph graph_;
  std::vector<std::uint32_t> cell_of_, star_, neighbors_;
  IdSet seen_cells_, seen_vertices_;
  Vec origin_{};
  int exponent_ = 0;
  std::vector<Vec> scaled_;
  std::vector<std::uint32_t> visited_mark_;
  std::uint32_t stamp_ = 0;
  std::vector<std::uint32_t> queue_;
  std::vector<Corner> polygon_, clipped_;
};

}  // namespace

EmptySphere largest_empty_sphere(const Delaunay3& dt) {
  EmptySphere best;
  if (dt.dimension() < 0) return best;
  auto point = [&](std::uint32_t v) { return dt.point(v); };
  if (dt.dimension() <= 1) {
    const auto chain = dt.chain();
    const double* a = point(chain[0]);
    std::copy(a, a + 3, best.center);
    best.sites[0] = chain[0];
    for (std::size_t k = 0; k + 1 < chain.size(); ++k) {
      const double* p = point(chain[k]);
      const double* q = point(chain[k + 1]);
      // Halved before subtracting: no overflow near the largest doubles.
      const double h[3] = {0.5 * q[0] - 0.5 * p[0], 0.5 * q[1] - 0.5 * p[1], 0.5 * q[2] - 0.5 * p[2]};
      const double r = std::hypot(h[0], h[1], h[2]);
      if (r > best.radius) best = {{p[0] + h[0], p[1] + h[1], p[2] + h[2]}, r, {chain[k], chain[k + 1], kNone, kNone}};
    }
    return best;
  }
  Search search(dt, best);
  if (dt.dimension() == 2) {
    // Every triangle of the plane is part of the hull.
    const auto tri = dt.triangles();
    for (std::size_t t = 0; t < tri.size(); t += 3) search.restricted_cells(tri[t], tri[t + 1], tri[t + 2]);
    return best;
  }
  const auto tet = dt.tds().raw_tetrahedra();
  const std::size_t slots = tet.size() / 4;
  auto infinite = [&](std::size_t t) {
    return tet[4 * t] == kInfinite || tet[4 * t + 1] == kInfinite || tet[4 * t + 2] == kInfinite || tet[4 * t + 3] == kInfinite;
  };
  // The hull triangles: an infinite cell's facet opposite its infinite vertex.
  for (std::size_t t = 0; t < slots; ++t) {
    if (tet[4 * t] == kFree || !infinite(t)) continue;
    const std::uint32_t* v = &tet[4 * t];
    const int i = v[0] == kInfinite ? 0 : v[1] == kInfinite ? 1 : v[2] == kInfinite ? 2 : 3;
    const auto& f = Tds3::kFacetVertex[i];
    search.restricted_cells(v[f[0]], v[f[1]], v[f[2]]);
  }
  // The circumcenters that would beat the boundary's best, largest first (radii in double,
  // as the winner is chosen), until one is in the hull.
  struct Candidate {
    double radius;
    Vec center;
    std::uint32_t cell;
  };
  std::vector<Candidate> candidates;
  for (std::size_t t = 0; t < slots; ++t) {
    if (tet[4 * t] == kFree || infinite(t)) continue;
    const std::uint32_t* v = &tet[4 * t];
    // The circumcenter, relative to v[0] and scaled like the search's coordinates.
    const Vec sp = search.scaled(v[0]);
    const Vec b = search.scaled(v[1]) - sp, c = search.scaled(v[2]) - sp, d = search.scaled(v[3]) - sp;
    const Vec cd{c.y * d.z - c.z * d.y, c.z * d.x - c.x * d.z, c.x * d.y - c.y * d.x};
    const Vec db{d.y * b.z - d.z * b.y, d.z * b.x - d.x * b.z, d.x * b.y - d.y * b.x};
    const Vec bc{b.y * c.z - b.z * c.y, b.z * c.x - b.x * c.z, b.x * c.y - b.y * c.x};
    const double twice_det = 2 * dot(b, cd);
    const double b2 = dot(b, b), c2 = dot(c, c), d2 = dot(d, d);
    const Vec o{(b2 * cd.x + c2 * db.x + d2 * bc.x) / twice_det, (b2 * cd.y + c2 * db.y + d2 * bc.y) / twice_det,
                (b2 * cd.z + c2 * db.z + d2 * bc.z) / twice_det};
    const double radius = std::sqrt(dot(o, o));
    if (search.beats_best(radius)) candidates.push_back({radius, {sp.x + o.x, sp.y + o.y, sp.z + o.z}, std::uint32_t(t)});
  }
  std::sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) {
    return a.radius != b.radius ? a.radius > b.radius : a.cell < b.cell;
  });
  for (const Candidate& candidate : candidates) {
    const std::uint32_t* v = &tet[4 * std::size_t{candidate.cell}];
    const CircumcenterSide3 side(point(v[0]), point(v[1]), point(v[2]), point(v[3]));
    std::size_t at = candidate.cell;
    int entered = -1;  // the facet the walk came in by: the center is not beyond it
    bool inside = true;
    for (bool moved = true; moved && inside;) {
      moved = false;
      for (int i = 0; i < 4; ++i) {
        if (i == entered) continue;
        const std::uint32_t* c = &tet[4 * at];
        const auto& f = Tds3::kFacetVertex[i];
        // Strictly beyond facet i (listed counter-clockwise from outside).
        if (side(point(c[f[0]]), point(c[f[1]]), point(c[f[2]])) >= 0) continue;
        const Facet h = dt.tds().mirror({static_cast<std::uint32_t>(at), static_cast<std::uint32_t>(i)});
        entered = static_cast<int>(h.index());
        at = h.cell();
        inside = !infinite(at);
        moved = true;
        break;
      }
    }
    if (!inside) continue;
    search.offer(candidate.center, candidate.radius, v[0], v[1], v[2], v[3]);
    break;
  }
  return best;
}

}  // namespace tessera
