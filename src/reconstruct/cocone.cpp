// Poles and the cocone surface of a sample in space (reconstruct.hpp).
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "shape/solid_boundary.hpp"
#include "tessera/delaunay3.hpp"
#include "tessera/reconstruct.hpp"
#include "tessera/tds3.hpp"

namespace tessera {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Vec {
  double x, y, z;
  Vec operator-(const Vec& o) const { return {x - o.x, y - o.y, z - o.z}; }
  Vec operator+(const Vec& o) const { return {x + o.x, y + o.y, z + o.z}; }
  Vec operator*(double s) const { return {x * s, y * s, z * s}; }
  double dot(const Vec& o) const { return x * o.x + y * o.y + z * o.z; }
  Vec cross(const Vec& o) const { return {y * o.z - z * o.y, z * o.x - x * o.z, x * o.y - y * o.x}; }
  double norm() const { return std::sqrt(dot(*this)); }
};

// The triangulation's arrays and the circumcentres of its tetrahedra (relative to a vertex,
// then moved: accurate far from the origin).
struct Cells {
  std::vector<std::uint32_t> tets, neighbors;
  std::vector<Vec> centers;
  std::vector<double> radius2;
  std::span<const double> xyz;
  Vec point(std::uint32_t v) const { return {xyz[3 * std::size_t{v}], xyz[3 * std::size_t{v} + 1], xyz[3 * std::size_t{v} + 2]}; }

  explicit Cells(const Delaunay3& dt) : tets(dt.tetrahedra()), neighbors(dt.neighbors()), xyz(dt.points()) {
    const std::size_t n = tets.size() / 4;
    centers.resize(n);
    radius2.resize(n);
    for (std::size_t t = 0; t < n; ++t) {
      const Vec a = point(tets[4 * t]);
      const Vec u = point(tets[4 * t + 1]) - a, v = point(tets[4 * t + 2]) - a, w = point(tets[4 * t + 3]) - a;
      const Vec c = (v.cross(w) * u.dot(u) + w.cross(u) * v.dot(v) + u.cross(v) * w.dot(w)) * (0.5 / u.dot(v.cross(w)));
      centers[t] = a + c;
      radius2[t] = c.dot(c);
    }
  }
};

Poles poles_of(const Delaunay3& dt, const Cells& cells) {
  const std::size_t n = dt.input_size();
  Poles out;
  out.pole.assign(3 * n, kNaN);
  out.normal.assign(3 * n, kNaN);
  out.radius.assign(n, kNaN);
  if (dt.dimension() < 3) return out;
  std::vector<double> best(n, -1.0);
  std::vector<std::uint32_t> at(n, kNone);
  for (std::uint32_t t = 0; t < cells.tets.size() / 4; ++t)
    for (int k = 0; k < 4; ++k) {
      const std::uint32_t v = cells.tets[4 * std::size_t{t} + k];
      if (cells.radius2[t] > best[v]) best[v] = cells.radius2[t], at[v] = t;
    }
  // On the hull the cell is unbounded: the pole is at infinity, along the mean of the
  // outward unit normals of the hull triangles at the sample.
  std::vector<Vec> outward(n, Vec{0, 0, 0});
  std::vector<char> on_hull(n, 0);
  const std::vector<std::uint32_t> hull = dt.hull();
  for (std::size_t f = 0; f < hull.size(); f += 3) {
    const Vec a = cells.point(hull[f]);
    Vec normal = (cells.point(hull[f + 1]) - a).cross(cells.point(hull[f + 2]) - a);
    normal = normal * (1.0 / normal.norm());
    for (int k = 0; k < 3; ++k) outward[hull[f + k]] = outward[hull[f + k]] + normal, on_hull[hull[f + k]] = 1;
  }
  for (std::uint32_t v = 0; v < n; ++v) {
    if (dt.removed(v) || dt.vertex_of_input()[v] != v || at[v] == kNone) continue;
    Vec direction;
    if (on_hull[v]) {
      direction = outward[v];
      out.radius[v] = std::numeric_limits<double>::infinity();
    } else {
      const Vec pole = cells.centers[at[v]];
      direction = pole - cells.point(v);
      out.pole[3 * std::size_t{v}] = pole.x, out.pole[3 * std::size_t{v} + 1] = pole.y, out.pole[3 * std::size_t{v} + 2] = pole.z;
      out.radius[v] = std::sqrt(best[v]);
    }
    const double length = direction.norm();
    if (!(length > 0)) continue;
    direction = direction * (1.0 / length);
    out.normal[3 * std::size_t{v}] = direction.x, out.normal[3 * std::size_t{v} + 1] = direction.y;
    out.normal[3 * std::size_t{v} + 2] = direction.z;
  }
  return out;
}

}  // namespace

Poles poles(const Delaunay3& dt) { return poles_of(dt, Cells(dt)); }

SurfaceReconstruction cocone(const Delaunay3& dt, const SurfaceOptions& options) {
  SurfaceReconstruction out;
  out.samples = dt.vertex_count();
  if (dt.dimension() < 3) return out;
  const Cells cells(dt);
  const Poles pole = poles_of(dt, cells);
  const std::size_t nt = cells.tets.size() / 4;
  const double s = std::sin(options.cocone_angle);
  auto normal = [&](std::uint32_t v) {
    return Vec{pole.normal[3 * std::size_t{v}], pole.normal[3 * std::size_t{v} + 1], pole.normal[3 * std::size_t{v} + 2]};
  };
  // The cosine of the angle between the pole vector of p and y - p (or direction d).
  auto cosine = [&](std::uint32_t p, const Vec& d) {
    const double length = d.norm();
    return length > 0 ? d.dot(normal(p)) / length : 0.0;
  };

  // Every Delaunay triangle once: (t, i) from the finite side of lower index.
  struct TriangleRef {
    std::uint32_t t, i, v[3];
  };
  std::vector<TriangleRef> facets;
  std::vector<std::uint32_t> facet_of(4 * nt, kNone);
  for (std::uint32_t t = 0; t < nt; ++t)
    for (std::uint32_t i = 0; i < 4; ++i) {
      const std::uint32_t n = cells.neighbors[4 * std::size_t{t} + i];
      if (n != kNone && n < t) continue;
      TriangleRef f{t, i, {}};
      for (int k = 0; k < 3; ++k) f.v[k] = cells.tets[4 * std::size_t{t} + Tds3::kFacetVertex[i][k]];
      facet_of[4 * std::size_t{t} + i] = static_cast<std::uint32_t>(facets.size());
      if (n != kNone)
        for (std::uint32_t j = 0; j < 4; ++j)
          if (cells.neighbors[4 * std::size_t{n} + j] == t) facet_of[4 * std::size_t{n} + j] = static_cast<std::uint32_t>(facets.size());
      facets.push_back(f);
    }

  // Cocone triangles: the dual Voronoi edge (between the two circumcentres, or from the one
  // outward along the hull triangle's normal) meets the cocone of each vertex: it does unless
  // both ends lie in the same one of the two cones around the pole axis (convex, so the
  // segment would stay in it).
  std::vector<char> kept(facets.size(), 0);
  for (std::size_t f = 0; f < facets.size(); ++f) {
    const TriangleRef& fa = facets[f];
    const std::uint32_t n = cells.neighbors[4 * std::size_t{fa.t} + fa.i];
    const Vec c1 = cells.centers[fa.t];
    const Vec a = cells.point(fa.v[0]);
    const Vec outward = (cells.point(fa.v[1]) - a).cross(cells.point(fa.v[2]) - a);
    bool all = true;
    for (int k = 0; k < 3 && all; ++k) {
      const std::uint32_t p = fa.v[k];
      const Vec x = cells.point(p);
      const double e1 = cosine(p, c1 - x);
      const double e2 = n != kNone ? cosine(p, cells.centers[n] - x) : cosine(p, outward);
      all = !((e1 > s && e2 > s) || (e1 < -s && e2 < -s));
    }
    kept[f] = all;
    out.candidates += all;
  }

  // Pruning: an edge is sharp when the kept triangles around it leave a gap wider than
  // 3 pi / 2; triangles at sharp edges go, until none is left.
  struct EdgeRef {
    std::uint64_t key;
    std::uint32_t facet;
  };
  std::vector<EdgeRef> refs;
  for (std::uint32_t f = 0; f < facets.size(); ++f) {
    if (!kept[f]) continue;
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = facets[f].v[k], b = facets[f].v[(k + 1) % 3];
      refs.push_back({std::uint64_t{std::min(a, b)} << 32 | std::max(a, b), f});
    }
  }
  std::sort(refs.begin(), refs.end(), [](const EdgeRef& x, const EdgeRef& y) { return x.key < y.key || (x.key == y.key && x.facet < y.facet); });
  std::vector<std::uint32_t> group_start;
  for (std::size_t r = 0; r < refs.size(); ++r)
    if (r == 0 || refs[r].key != refs[r - 1].key) group_start.push_back(static_cast<std::uint32_t>(r));
  group_start.push_back(static_cast<std::uint32_t>(refs.size()));
  std::vector<std::uint32_t> groups_of(3 * facets.size(), kNone);
  for (std::uint32_t g = 0; g + 1 < group_start.size(); ++g)
    for (std::uint32_t r = group_start[g]; r < group_start[g + 1]; ++r) {
      std::uint32_t* slot = &groups_of[3 * std::size_t{refs[r].facet}];
      while (*slot != kNone) ++slot;
      *slot = g;
    }
  std::vector<double> angles;
  auto sharp = [&](std::uint32_t g) {
    const auto key = refs[group_start[g]].key;
    const Vec a = cells.point(static_cast<std::uint32_t>(key >> 32)), b = cells.point(static_cast<std::uint32_t>(key));
    Vec e = b - a;
    e = e * (1.0 / e.norm());
    const Vec helper = std::abs(e.x) < 0.6 ? Vec{1, 0, 0} : Vec{0, 1, 0};
    Vec u = e.cross(helper);
    u = u * (1.0 / u.norm());
    const Vec w = e.cross(u);
    angles.clear();
    for (std::uint32_t r = group_start[g]; r < group_start[g + 1]; ++r) {
      const TriangleRef& f = facets[refs[r].facet];
      if (!kept[refs[r].facet]) continue;
      std::uint32_t c = f.v[0];
      for (const std::uint32_t v : f.v)
        if (v != static_cast<std::uint32_t>(key >> 32) && v != static_cast<std::uint32_t>(key)) c = v;
      const Vec d = cells.point(c) - a;
      angles.push_back(std::atan2(d.dot(w), d.dot(u)));
    }
    if (angles.size() <= 1) return false;  // a free edge: the flood goes round it (pruning it would unravel a hole's rim)
    std::sort(angles.begin(), angles.end());
    constexpr double kTwoPi = 6.283185307179586, kLimit = 1.5 * 3.141592653589793;
    double gap = angles.front() + kTwoPi - angles.back();
    for (std::size_t k = 1; k < angles.size(); ++k) gap = std::max(gap, angles[k] - angles[k - 1]);
    return gap > kLimit;
  };
  std::vector<std::uint32_t> work(group_start.size() - 1);
  std::iota(work.begin(), work.end(), 0u);
  while (!work.empty()) {
    const std::uint32_t g = work.back();
    work.pop_back();
    if (!sharp(g)) continue;
    for (std::uint32_t r = group_start[g]; r < group_start[g + 1]; ++r) {
      const std::uint32_t f = refs[r].facet;
      if (!kept[f]) continue;
      kept[f] = 0;
      ++out.pruned;
      for (int k = 0; k < 3; ++k)
        if (groups_of[3 * std::size_t{f} + k] != g) work.push_back(groups_of[3 * std::size_t{f} + k]);
    }
  }

  // The outside: from beyond the hull, across triangles not kept.
  std::vector<char> solid(nt, 1);
  std::vector<std::uint32_t> stack;
  for (std::uint32_t t = 0; t < nt; ++t)
    for (std::uint32_t i = 0; i < 4; ++i)
      if (cells.neighbors[4 * std::size_t{t} + i] == kNone && !kept[facet_of[4 * std::size_t{t} + i]] && solid[t]) {
        solid[t] = 0;
        stack.push_back(t);
      }
  while (!stack.empty()) {
    const std::uint32_t t = stack.back();
    stack.pop_back();
    for (std::uint32_t i = 0; i < 4; ++i) {
      const std::uint32_t n = cells.neighbors[4 * std::size_t{t} + i];
      if (n == kNone || !solid[n] || kept[facet_of[4 * std::size_t{t} + i]]) continue;
      solid[n] = 0;
      stack.push_back(n);
    }
  }
  const AlphaBoundary boundary = detail::manifold_solid_boundary(3, cells.tets, cells.neighbors, solid);
  out.triangles = boundary.facets;
  out.copies = boundary.copies;
  out.split_edges = boundary.split_edges;
  out.split_vertices = boundary.split_vertices;
  out.non_manifold = boundary.non_manifold;
  out.samples_on_surface = boundary.vertices_on_boundary;
  return out;
}

}  // namespace tessera
