// The manifold boundary of alpha shapes, checked from its output alone: every edge of the
// copies has two triangles, oppositely oriented; every copy has one fan (2D: one edge in,
// one out); the triangles are the regularized boundary's; and the volume they enclose
// (divergence theorem, exact rationals) is the solid tetrahedra's, so the orientation is
// outward everywhere. Over a sweep of 20 alpha values on the scans of ../shared/data, on
// random, weighted and grid points.
#include <gmpxx.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <numeric>
#include <set>
#include <string>
#include <vector>

#include "random.hpp"
#include "shared_data.hpp"
#include "tessera/alpha.hpp"
#include "tessera/delaunay2.hpp"
#include "tessera/delaunay3.hpp"
#include "tessera/io.hpp"
#include "tessera/regular3.hpp"

namespace tessera::test {
namespace {

mpq_class det3(const double* a, const double* b, const double* c) {
  const mpq_class ax(a[0]), ay(a[1]), az(a[2]), bx(b[0]), by(b[1]), bz(b[2]), cx(c[0]), cy(c[1]), cz(c[2]);
  return ax * (by * cz - bz * cy) - ay * (bx * cz - bz * cx) + az * (bx * cy - by * cx);
}

mpq_class cross2(const double* a, const double* b) { return mpq_class(a[0]) * b[1] - mpq_class(a[1]) * b[0]; }

struct Sweep {
  std::size_t split_edges = 0, split_vertices = 0;
};

// Checks the manifold boundary at alpha2; returns what was split.
Sweep check_3d(const AlphaComplex& ac, std::span<const double> p, double alpha2) {
  const AlphaBoundary m = ac.manifold_boundary(alpha2);
  const std::size_t nf = m.facets.size() / 3;
  EXPECT_EQ(m.regular_facets, nf);
  EXPECT_EQ(m.non_manifold, 0u);
  // Each directed edge once, and its reverse once.
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> directed;
  for (std::size_t f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) ++directed[{m.facets[3 * f + k], m.facets[3 * f + (k + 1) % 3]}];
  for (const auto& [e, count] : directed) {
    EXPECT_EQ(count, 1u);
    const auto back = directed.find({e.second, e.first});
    EXPECT_TRUE(back != directed.end() && back->second == 1u) << "edge " << e.first << "-" << e.second;
  }
  // One fan per copy: its triangles, linked across their edges at it, are connected.
  std::vector<std::vector<std::uint32_t>> around(m.copies.size());
  for (std::uint32_t f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) around[m.facets[3 * f + k]].push_back(f);
  for (std::uint32_t v = 0; v < m.copies.size(); ++v) {
    const auto& fs = around[v];
    EXPECT_GE(fs.size(), 3u);
    // Walk: from a triangle, the edge v -> next leads to the triangle with next -> v.
    std::map<std::uint32_t, std::uint32_t> by_incoming;  // the vertex before v -> the triangle
    for (const std::uint32_t f : fs)
      for (int k = 0; k < 3; ++k)
        if (m.facets[3 * f + k] == v) by_incoming[m.facets[3 * f + (k + 2) % 3]] = f;
    std::uint32_t f = fs[0];
    std::size_t steps = 0;
    do {
      std::uint32_t next = 0;
      for (int k = 0; k < 3; ++k)
        if (m.facets[3 * f + k] == v) next = m.facets[3 * f + (k + 1) % 3];
      f = by_incoming.at(next);
      ++steps;
    } while (f != fs[0] && steps <= fs.size());
    EXPECT_EQ(steps, fs.size()) << "copy " << v << " of point " << m.copies[v] << " has more than one fan";
  }
  // The same triangles as the regularized boundary, in the same orientation.
  const AlphaBoundary r = ac.boundary(alpha2, AlphaMode::regularized);
  std::multiset<std::array<std::uint32_t, 3>> a, b;
  const auto canonical = [](std::array<std::uint32_t, 3> t) {
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    return t;
  };
  for (std::size_t f = 0; f < nf; ++f)
    a.insert(canonical({m.copies[m.facets[3 * f]], m.copies[m.facets[3 * f + 1]], m.copies[m.facets[3 * f + 2]]}));
  for (std::size_t f = 0; f < r.regular_facets; ++f) b.insert(canonical({r.facets[3 * f], r.facets[3 * f + 1], r.facets[3 * f + 2]}));
  EXPECT_TRUE(a == b);
  EXPECT_EQ(m.split_edges, r.non_manifold);
  // Enclosed volume (times 6) = the solid tetrahedra's, exactly.
  mpq_class enclosed = 0, solid = 0;
  for (std::size_t f = 0; f < nf; ++f)
    enclosed += det3(&p[3 * m.copies[m.facets[3 * f]]], &p[3 * m.copies[m.facets[3 * f + 1]]],
                     &p[3 * m.copies[m.facets[3 * f + 2]]]);
  const auto tets = ac.simplices(3);
  for (std::uint32_t t = 0; t < ac.count(3); ++t) {
    if (ac.classify(3, t, alpha2, AlphaMode::regularized) != AlphaClass::interior) continue;
    const double* q[4];
    for (int k = 0; k < 4; ++k) q[k] = &p[3 * tets[4 * t + k]];
    // Positively oriented in the kernel's (Shewchuk's) sense: det(q1 - q0, q2 - q0, q3 - q0) < 0.
    // That determinant is det(q1,q2,q3) - det(q0,q2,q3) + det(q0,q1,q3) - det(q0,q1,q2).
    solid -= det3(q[1], q[2], q[3]) - det3(q[0], q[2], q[3]) + det3(q[0], q[1], q[3]) - det3(q[0], q[1], q[2]);
  }
  EXPECT_GE(solid, 0);
  EXPECT_EQ(enclosed, solid);
  return {m.split_edges, m.split_vertices};
}

Sweep check_2d(const AlphaComplex& ac, std::span<const double> p, double alpha2) {
  const AlphaBoundary m = ac.manifold_boundary(alpha2);
  const std::size_t ne = m.facets.size() / 2;
  EXPECT_EQ(m.non_manifold, 0u);
  std::vector<int> in(m.copies.size()), out(m.copies.size());
  for (std::size_t e = 0; e < ne; ++e) ++out[m.facets[2 * e]], ++in[m.facets[2 * e + 1]];
  for (std::size_t v = 0; v < m.copies.size(); ++v) {
    EXPECT_EQ(in[v], 1);
    EXPECT_EQ(out[v], 1);
  }
  mpq_class enclosed = 0, solid = 0;
  for (std::size_t e = 0; e < ne; ++e)
    enclosed += cross2(&p[2 * m.copies[m.facets[2 * e]]], &p[2 * m.copies[m.facets[2 * e + 1]]]);
  const auto tris = ac.simplices(2);
  for (std::uint32_t t = 0; t < ac.count(2); ++t) {
    if (ac.classify(2, t, alpha2, AlphaMode::regularized) != AlphaClass::interior) continue;
    const double *a = &p[2 * tris[3 * t]], *b = &p[2 * tris[3 * t + 1]], *c = &p[2 * tris[3 * t + 2]];
    solid += cross2(a, b) + cross2(b, c) + cross2(c, a);
  }
  EXPECT_EQ(enclosed, solid);
  return {0, m.split_vertices};
}

// 20 alpha values spread over the regularized spectrum, from its small end (where the
// solid pinches most) to past alpha_solid.
std::vector<double> sweep(const AlphaComplex& ac) {
  const std::vector<double> s = ac.spectrum(AlphaMode::regularized);
  std::vector<double> out;
  for (int i = 0; i < 20; ++i) out.push_back(s[std::min(s.size() - 1, (s.size() - 1) * i * i / 361)]);
  return out;
}

Sweep sweep_3d(std::span<const double> p, const AlphaComplex& ac) {
  Sweep total;
  for (const double a : sweep(ac)) {
    const Sweep s = check_3d(ac, p, a);
    total.split_edges += s.split_edges;
    total.split_vertices += s.split_vertices;
  }
  return total;
}

TEST(AlphaManifold, ScansOverASweep) {
  for (const std::string name : {"bunny_1000.txt", "bunny_5000.txt", "blobby.xyz", "sphere_1k.xyz", "hippo1.ply"}) {
    const auto p = shared_points3(name);
    if (p.empty()) GTEST_SKIP() << "no ../shared/data";
    SCOPED_TRACE(name);
    const AlphaComplex ac{Delaunay3(p)};
    const Sweep s = sweep_3d(p, ac);
    // The scans pinch at small alpha: the splitting is exercised, not only the easy case.
    EXPECT_GT(s.split_edges, 0u);
    EXPECT_GT(s.split_vertices, 0u);
  }
}

TEST(AlphaManifold, RandomWeightedAndGrid3d) {
  Random rng(5);
  std::vector<double> p(3 * 1500), w(1500);
  for (double& x : p) x = rng.uniform();
  for (double& x : w) x = 0.002 * rng.uniform();
  sweep_3d(p, AlphaComplex{Delaunay3(p)});
  sweep_3d(p, AlphaComplex{Regular3(p, w)});
  // A grid: every value is tied, cubes of cospherical points.
  std::vector<double> g;
  for (int i = 0; i < 216; ++i) g.insert(g.end(), {double(i % 6), double(i / 6 % 6), double(i / 36)});
  const AlphaComplex grid{Delaunay3(g)};
  for (const double a : grid.spectrum(AlphaMode::regularized)) check_3d(grid, g, a);
}

TEST(AlphaManifold, TwoTetrahedraOnAnEdgeAreSplit) {
  // Two regular-ish tetrahedra meeting at the edge (0,0,0)-(0,0,1), far from each other
  // elsewhere: at their alpha the solid pinches along that edge.
  const std::vector<double> p = {0, 0, 0,  0, 0, 1,  1, 0, 0.5,  0.5, 0.87, 0.5,
                                 -1, 0, 0.5,  -0.5, -0.87, 0.5};
  const AlphaComplex ac{Delaunay3(p)};
  bool pinched = false;
  for (const double a : ac.spectrum(AlphaMode::regularized)) {
    const Sweep s = check_3d(ac, p, a);
    if (s.split_edges > 0) {
      pinched = true;
      EXPECT_EQ(s.split_vertices, 2u);
    }
  }
  EXPECT_TRUE(pinched);
}

TEST(AlphaManifold, Polygons2d) {
  Random rng(9);
  std::vector<double> p(2 * 3000);
  for (double& x : p) x = rng.uniform();
  const AlphaComplex ac{Delaunay2(p)};
  std::size_t split = 0;
  for (const double a : sweep(ac)) split += check_2d(ac, p, a).split_vertices;
  EXPECT_GT(split, 0u);
  std::vector<double> g;
  for (int i = 0; i < 400; ++i) g.insert(g.end(), {double(i % 20), double(i / 20)});
  const AlphaComplex grid{Delaunay2(g)};
  for (const double a : grid.spectrum(AlphaMode::regularized)) check_2d(grid, g, a);
}

TEST(AlphaManifold, EmptyAndFull) {
  Random rng(2);
  std::vector<double> p(3 * 200);
  for (double& x : p) x = rng.uniform();
  const AlphaComplex ac{Delaunay3(p)};
  const AlphaBoundary none = ac.manifold_boundary(0.0);
  EXPECT_TRUE(none.facets.empty());
  EXPECT_TRUE(none.copies.empty());
  // Past every value: the convex hull, no copies.
  const AlphaBoundary hull = ac.manifold_boundary(1e9);
  EXPECT_EQ(hull.split_vertices, 0u);
  EXPECT_EQ(hull.split_edges, 0u);
  check_3d(ac, p, 1e9);
}

}  // namespace
}  // namespace tessera::test
