// Surface reconstruction by the cocone (reconstruct.hpp): closed oriented 2-manifolds with
// the right genus on dense samples of a sphere and a torus and on the vertices of the closed
// reference meshes of ../shared/data; poles along the normals; degenerate input.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "tessera/delaunay3.hpp"
#include "tessera/reconstruct.hpp"
#include "tessera/surface_mesh.hpp"

namespace tessera::test {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::vector<double> sphere_points(int n, double radius = 1.0) {
  std::vector<double> xyz;
  const double golden = kPi * (3 - std::sqrt(5.0));
  for (int i = 0; i < n; ++i) {
    const double z = 1 - (2 * i + 1.0) / n, r = std::sqrt(1 - z * z);
    xyz.insert(xyz.end(), {radius * r * std::cos(golden * i), radius * r * std::sin(golden * i), radius * z});
  }
  return xyz;
}

std::vector<double> torus_points(int nu, int nv, double big, double small) {
  std::vector<double> xyz;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const double u = 2 * kPi * (i + jitter(rng)) / nu, v = 2 * kPi * (j + jitter(rng)) / nv;
      xyz.insert(xyz.end(), {(big + small * std::cos(v)) * std::cos(u), (big + small * std::cos(v)) * std::sin(u),
                             small * std::sin(v)});
    }
  return xyz;
}

// The surface as a mesh over its vertex copies, for the checks.
SurfaceMesh mesh_of(const SurfaceReconstruction& s, const Delaunay3& dt) {
  std::vector<double> xyz;
  for (const std::uint32_t v : s.copies) xyz.insert(xyz.end(), &dt.points()[3 * std::size_t{v}], &dt.points()[3 * std::size_t{v}] + 3);
  return SurfaceMesh(std::move(xyz), s.triangles);
}

void expect_closed(const std::vector<double>& xyz, int genus, double min_used, const std::string& what) {
  const Delaunay3 dt(xyz);
  const SurfaceReconstruction s = cocone(dt);
  const SurfaceMesh mesh = mesh_of(s, dt);
  const SurfaceTopology facts = mesh.topology();
  EXPECT_TRUE(facts.watertight()) << what;
  EXPECT_EQ(facts.components, 1u) << what;
  EXPECT_EQ(facts.genus, std::vector<int>{genus}) << what;
  EXPECT_GT(mesh.signed_volume(), 0.0) << what << ": oriented outward";
  EXPECT_EQ(s.non_manifold, 0u) << what;
  EXPECT_GE(static_cast<double>(s.samples_on_surface), min_used * static_cast<double>(s.samples)) << what;
}

TEST(Cocone, SphereAndTorusAreClosedWithTheirGenus) {
  expect_closed(sphere_points(2000), 0, 1.0, "sphere");
  expect_closed(torus_points(120, 40, 1.0, 0.35), 1, 0.99, "torus");
}

TEST(Cocone, ScaledSamplesGiveTheSameSurface) {
  const Delaunay3 reference(sphere_points(800));
  const SurfaceReconstruction expected = cocone(reference);
  for (const double scale : {1e-100, 1e100}) {
    std::vector<double> xyz = sphere_points(800);
    for (double& v : xyz) v *= scale;
    const SurfaceReconstruction s = cocone(Delaunay3(xyz));
    EXPECT_EQ(s.triangles.size(), expected.triangles.size()) << scale;
    EXPECT_EQ(s.samples_on_surface, expected.samples_on_surface) << scale;
  }
}

TEST(Cocone, PolesPointAlongTheSphereNormals) {
  const std::vector<double> xyz = sphere_points(3000);
  const Delaunay3 dt(xyz);
  const Poles p = poles(dt);
  double worst = 1.0;
  for (std::size_t v = 0; v < dt.input_size(); ++v) {
    const double* x = &xyz[3 * v];
    const double* n = &p.normal[3 * v];
    worst = std::min(worst, std::abs(x[0] * n[0] + x[1] * n[1] + x[2] * n[2]));  // |cos| to the radial normal
  }
  EXPECT_GT(worst, std::cos(5 * kPi / 180)) << "within 5 degrees";
}

TEST(Cocone, DegenerateInputGivesAnEmptySurface) {
  EXPECT_TRUE(cocone(Delaunay3(std::vector<double>{})).triangles.empty());
  EXPECT_TRUE(cocone(Delaunay3(std::vector<double>{0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0})).triangles.empty());  // coplanar
  // A grid: cospherical everywhere, no surface to find; whatever is returned is watertight
  // (or nothing).
  std::vector<double> grid;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      for (int k = 0; k < 6; ++k) grid.insert(grid.end(), {double(i), double(j), double(k)});
  const Delaunay3 dt(grid);
  const SurfaceReconstruction s = cocone(dt);
  if (!s.triangles.empty()) {
    EXPECT_TRUE(mesh_of(s, dt).topology().watertight());
  }
}

std::vector<double> off_vertices(const char* name) {
  const auto path = std::filesystem::path(TESSERA_SHARED_DATA) / "meshes" / name;
  std::ifstream in(path);
  std::vector<double> xyz;
  std::string word;
  if (!(in >> word)) return xyz;
  std::size_t nv = 0, nf = 0, ne = 0;
  in >> nv >> nf >> ne;
  for (std::size_t i = 0; i < 3 * nv; ++i) {
    double x;
    in >> x;
    xyz.push_back(x);
  }
  return xyz;
}

TEST(Cocone, ReferenceMeshVerticesGiveTheirGenus) {
  // Dense enough: the whole surface, with its genus. elephant (2,775 vertices) and the double
  // torus (231) leave holes among the cocone triangles, through which the outside floods in
  // (tight cocone is what seals them): there only a valid closed manifold is asked for.
  struct Case {
    const char* name;
    int genus;
    bool dense;
  };
  for (const Case c : {Case{"knot1.off", 1, true}, Case{"bunny00.off", 0, true}, Case{"double-torus-example.off", 2, false},
                       Case{"elephant.off", 3, false}}) {
    const std::vector<double> xyz = off_vertices(c.name);
    if (xyz.empty()) GTEST_SKIP() << "no ../shared/data";
    const Delaunay3 dt(xyz);
    const SurfaceReconstruction s = cocone(dt);
    const SurfaceMesh mesh = mesh_of(s, dt);
    const SurfaceTopology facts = mesh.topology();
    EXPECT_TRUE(facts.watertight()) << c.name;
    EXPECT_EQ(s.non_manifold, 0u) << c.name;
    EXPECT_GT(mesh.signed_volume(), 0.0) << c.name;
    if (c.dense) {
      EXPECT_EQ(facts.components, 1u) << c.name;
      EXPECT_EQ(facts.genus, std::vector<int>{c.genus}) << c.name;
      EXPECT_GE(static_cast<double>(s.samples_on_surface), 0.99 * static_cast<double>(s.samples)) << c.name;
    }
    std::printf("%s: %zu samples, %zu on the surface, %zu triangles (%zu candidates, %zu pruned), %zu components, "
                "genus %d, split %zu edges %zu vertices\n",
                c.name, s.samples, s.samples_on_surface, s.triangles.size() / 3, s.candidates, s.pruned,
                facts.components, facts.genus.empty() ? -1 : facts.genus.back(), s.split_edges, s.split_vertices);
  }
}

}  // namespace
}  // namespace tessera::test
