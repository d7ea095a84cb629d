// SurfaceMesh::topology on surfaces with known answers, and on the closed reference meshes
// of ../shared/data with their stated genus.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "tessera/surface_mesh.hpp"

namespace tessera::test {
namespace {

const std::vector<double> kTetPoints = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
// Outward: counter-clockwise seen from outside.
const std::vector<std::uint32_t> kTet = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};

std::vector<std::uint32_t> shifted(std::vector<std::uint32_t> t, std::uint32_t by) {
  for (auto& v : t) v += by;
  return t;
}

TEST(SurfaceMesh, TetrahedronIsWatertightGenusZero) {
  const SurfaceMesh m(kTetPoints, kTet);
  const SurfaceTopology t = m.topology();
  EXPECT_TRUE(t.watertight());
  EXPECT_EQ(t.vertices, 4u);
  EXPECT_EQ(t.edges, 6u);
  EXPECT_EQ(t.euler_characteristic, 2);
  EXPECT_EQ(t.genus, std::vector<int>{0});
  EXPECT_NEAR(m.signed_volume(), 1.0 / 6, 1e-15);
}

TEST(SurfaceMesh, TorusGridHasGenusOne) {
  const int nu = 8, nv = 5;
  std::vector<double> xyz;
  std::vector<std::uint32_t> tri;
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const double u = 2 * M_PI * i / nu, v = 2 * M_PI * j / nv;
      xyz.insert(xyz.end(), {(2 + std::cos(v)) * std::cos(u), (2 + std::cos(v)) * std::sin(u), std::sin(v)});
    }
  auto id = [&](int i, int j) { return static_cast<std::uint32_t>((i % nu) * nv + (j % nv)); };
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) tri.insert(tri.end(), {id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j), id(i + 1, j + 1), id(i, j + 1)});
  const SurfaceTopology t = SurfaceMesh(xyz, tri).topology();
  EXPECT_TRUE(t.watertight());
  EXPECT_EQ(t.euler_characteristic, 0);
  EXPECT_EQ(t.genus, std::vector<int>{1});
}

TEST(SurfaceMesh, TwoComponentsEachCounted) {
  std::vector<double> xyz = kTetPoints;
  for (std::size_t i = 0; i < kTetPoints.size(); ++i) xyz.push_back(kTetPoints[i] + 5);
  std::vector<std::uint32_t> tri = kTet, other = shifted(kTet, 4);
  tri.insert(tri.end(), other.begin(), other.end());
  const SurfaceTopology t = SurfaceMesh(xyz, tri).topology();
  EXPECT_EQ(t.components, 2u);
  EXPECT_EQ(t.genus, (std::vector<int>{0, 0}));
  EXPECT_EQ(t.euler_characteristic, 4);
}

TEST(SurfaceMesh, OpenSquareHasOneBoundaryLoop) {
  const SurfaceTopology t = SurfaceMesh({0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0}, {0, 1, 2, 0, 2, 3}).topology();
  EXPECT_FALSE(t.closed());
  EXPECT_TRUE(t.manifold());
  EXPECT_EQ(t.boundary_edges, 4u);
  EXPECT_EQ(t.boundary_loops, 1u);
  EXPECT_TRUE(t.genus.empty());
}

TEST(SurfaceMesh, FlippedTriangleIsMisoriented) {
  std::vector<std::uint32_t> tri = kTet;
  std::swap(tri[0], tri[1]);
  const SurfaceTopology t = SurfaceMesh(kTetPoints, tri).topology();
  EXPECT_TRUE(t.closed());
  EXPECT_TRUE(t.manifold());
  EXPECT_EQ(t.misoriented_edges, 3u);
  EXPECT_FALSE(t.watertight());
}

TEST(SurfaceMesh, PinchesAreNonManifold) {
  // Two tetrahedra sharing vertex 0: one non-manifold vertex.
  std::vector<double> xyz = kTetPoints;
  xyz.insert(xyz.end(), {-1, 0, 0, 0, -1, 0, 0, 0, -1});
  std::vector<std::uint32_t> tri = kTet;
  const std::vector<std::uint32_t> mirror = {0, 4, 5, 0, 6, 4, 0, 5, 6, 4, 6, 5};
  tri.insert(tri.end(), mirror.begin(), mirror.end());
  SurfaceTopology t = SurfaceMesh(xyz, tri).topology();
  EXPECT_EQ(t.non_manifold_vertices, 1u);
  EXPECT_EQ(t.non_manifold_edges, 0u);
  EXPECT_EQ(t.components, 2u);  // connected through edges only
  EXPECT_FALSE(t.watertight());
  // Three triangles on edge 0-1.
  t = SurfaceMesh({0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, -1, 0}, {0, 1, 2, 1, 0, 3, 0, 1, 4}).topology();
  EXPECT_EQ(t.non_manifold_edges, 1u);
}

TEST(SurfaceMesh, DegenerateTrianglesAreLeftOut) {
  std::vector<std::uint32_t> tri = kTet;
  tri.insert(tri.end(), {1, 1, 2});
  const SurfaceTopology t = SurfaceMesh(kTetPoints, tri).topology();
  EXPECT_EQ(t.degenerate_triangles, 1u);
  EXPECT_TRUE(t.watertight());
  EXPECT_THROW(SurfaceMesh(kTetPoints, {0, 1, 9}), std::invalid_argument);
}

TEST(SurfaceMesh, OctahedronWithAHoleHasOneLoop) {
  const std::vector<double> xyz = {1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1};
  const std::vector<std::uint32_t> octa = {0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5};
  EXPECT_EQ(SurfaceMesh(xyz, octa).topology().genus, std::vector<int>{0});
  const std::vector<std::uint32_t> holed(octa.begin() + 3, octa.end());
  const SurfaceTopology t = SurfaceMesh(xyz, holed).topology();
  EXPECT_EQ(t.boundary_loops, 1u);
  EXPECT_EQ(t.boundary_edges, 3u);
  EXPECT_EQ(t.euler_characteristic, 1);
}

SurfaceMesh read_off(const char* name) {
  std::ifstream in(std::filesystem::path(TESSERA_SHARED_DATA) / "meshes" / name);
  std::string word;
  std::size_t nv = 0, nf = 0, ne = 0;
  if (!(in >> word >> nv >> nf >> ne)) return {};
  std::vector<double> xyz(3 * nv);
  for (double& x : xyz) in >> x;
  std::vector<std::uint32_t> tri;
  for (std::size_t f = 0; f < nf; ++f) {
    std::size_t k = 0;
    in >> k;
    std::vector<std::uint32_t> poly(k);
    for (auto& v : poly) in >> v;
    for (std::size_t j = 1; j + 1 < k; ++j) tri.insert(tri.end(), {poly[0], poly[j], poly[j + 1]});  // fan
  }
  return SurfaceMesh(std::move(xyz), std::move(tri));
}

TEST(SurfaceMesh, ReferenceMeshesHaveTheirGenus) {
  struct Case {
    const char* name;
    int genus;
  };
  for (const Case c : {Case{"bunny00.off", 0}, Case{"knot1.off", 1}, Case{"elephant.off", 3},
                       Case{"double-torus-example.off", 2}}) {
    const SurfaceMesh m = read_off(c.name);
    if (m.triangle_count() == 0) GTEST_SKIP() << "no ../shared/data";
    const SurfaceTopology t = m.topology();
    EXPECT_TRUE(t.watertight()) << c.name;
    EXPECT_EQ(t.genus, std::vector<int>{c.genus}) << c.name;
  }
}

}  // namespace
}  // namespace tessera::test
