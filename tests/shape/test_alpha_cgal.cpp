// AlphaComplex against CGAL's Alpha_shape_3 and Alpha_shape_2 (exact kernel: Epeck), a
// test-only dependency like GMP, on the reference scans of ../shared/data, on random and
// weighted points and on a grid: the GENERAL filtration (every simplex and its value), the
// spectrum in both modes, and at sampled values of it the class counts of every dimension
// and the solid components; alpha_solid and the optimal alpha for one component.
#include <gtest/gtest.h>

#include <CGAL/Alpha_shape_2.h>
#include <CGAL/Alpha_shape_3.h>
#include <CGAL/Alpha_shape_cell_base_3.h>
#include <CGAL/Alpha_shape_face_base_2.h>
#include <CGAL/Alpha_shape_vertex_base_2.h>
#include <CGAL/Alpha_shape_vertex_base_3.h>
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Regular_triangulation_3.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <map>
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

using K = CGAL::Exact_predicates_exact_constructions_kernel;
using Info3 = CGAL::Triangulation_vertex_base_with_info_3<std::uint32_t, K>;
using Vb3 = CGAL::Alpha_shape_vertex_base_3<K, Info3>;
using Cb3 = CGAL::Alpha_shape_cell_base_3<K>;
using Dt3 = CGAL::Delaunay_triangulation_3<K, CGAL::Triangulation_data_structure_3<Vb3, Cb3>>;
using As3 = CGAL::Alpha_shape_3<Dt3>;

using RInfo3 = CGAL::Triangulation_vertex_base_with_info_3<std::uint32_t, K, CGAL::Regular_triangulation_vertex_base_3<K>>;
using RVb3 = CGAL::Alpha_shape_vertex_base_3<K, RInfo3>;
using RCb3 = CGAL::Alpha_shape_cell_base_3<K, CGAL::Regular_triangulation_cell_base_3<K>>;
using Rt3 = CGAL::Regular_triangulation_3<K, CGAL::Triangulation_data_structure_3<RVb3, RCb3>>;
using Ras3 = CGAL::Alpha_shape_3<Rt3>;

using Info2 = CGAL::Triangulation_vertex_base_with_info_2<std::uint32_t, K>;
using Vb2 = CGAL::Alpha_shape_vertex_base_2<K, Info2>;
using Fb2 = CGAL::Alpha_shape_face_base_2<K>;
using Dt2 = CGAL::Delaunay_triangulation_2<K, CGAL::Triangulation_data_structure_2<Vb2, Fb2>>;
using As2 = CGAL::Alpha_shape_2<Dt2>;

using Key = std::vector<std::uint32_t>;

AlphaMode ours(bool general) { return general ? AlphaMode::general : AlphaMode::regularized; }

int class_index(AlphaClass c) { return static_cast<int>(c); }
template <class Shape>
int cgal_class_index(typename Shape::Classification_type c) {
  switch (c) {
    case Shape::EXTERIOR: return 0;
    case Shape::SINGULAR: return 1;
    case Shape::REGULAR: return 2;
    default: return 3;
  }
}

// Per dimension and class, how many simplices of the complex at alpha2.
std::array<std::array<std::size_t, 4>, 4> our_counts(const AlphaComplex& ac, double alpha2, AlphaMode mode) {
  std::array<std::array<std::size_t, 4>, 4> n{};
  for (int k = 0; k <= ac.dimension(); ++k)
    for (std::uint32_t i = 0; i < ac.count(k); ++i) ++n[k][class_index(ac.classify(k, i, alpha2, mode))];
  return n;
}

template <class Shape>
std::array<std::array<std::size_t, 4>, 4> cgal_counts3(const Shape& as) {
  std::array<std::array<std::size_t, 4>, 4> n{};
  for (auto v = as.finite_vertices_begin(); v != as.finite_vertices_end(); ++v) ++n[0][cgal_class_index<Shape>(as.classify(v))];
  for (auto e = as.finite_edges_begin(); e != as.finite_edges_end(); ++e) ++n[1][cgal_class_index<Shape>(as.classify(*e))];
  for (auto f = as.finite_facets_begin(); f != as.finite_facets_end(); ++f) ++n[2][cgal_class_index<Shape>(as.classify(*f))];
  for (auto c = as.finite_cells_begin(); c != as.finite_cells_end(); ++c) ++n[3][cgal_class_index<Shape>(as.classify(c))];
  return n;
}

// The comparison, for a CGAL 3D shape built from the same points in `general` mode.
template <class Shape>
void expect_same_3d(Shape& as, const AlphaComplex& ac, bool general) {
  const AlphaMode mode = ours(general);
  // The GENERAL filtration: every simplex with its value.
  if (general) {
    std::map<Key, double> cgal;
    std::vector<CGAL::Object> objects;
    std::vector<typename Shape::FT> alphas;
    as.filtration_with_alpha_values(CGAL::dispatch_output<CGAL::Object, typename Shape::FT>(
        std::back_inserter(objects), std::back_inserter(alphas)));
    for (std::size_t i = 0; i < objects.size(); ++i) {
      Key key;
      typename Shape::Vertex_handle v;
      typename Shape::Edge e;
      typename Shape::Facet f;
      typename Shape::Cell_handle c;
      if (CGAL::assign(v, objects[i])) key = {v->info()};
      else if (CGAL::assign(e, objects[i])) key = {e.first->vertex(e.second)->info(), e.first->vertex(e.third)->info()};
      else if (CGAL::assign(f, objects[i])) {
        for (int j = 0; j < 4; ++j)
          if (j != f.second) key.push_back(f.first->vertex(j)->info());
      } else if (CGAL::assign(c, objects[i])) {
        for (int j = 0; j < 4; ++j) key.push_back(c->vertex(j)->info());
      }
      std::sort(key.begin(), key.end());
      cgal[key] = CGAL::to_double(CGAL::exact(alphas[i]));
    }
    ASSERT_EQ(cgal.size(), ac.size());
    for (int k = 0; k <= 3; ++k)
      for (std::uint32_t i = 0; i < ac.count(k); ++i) {
        Key key(ac.simplices(k).begin() + (k + 1) * i, ac.simplices(k).begin() + (k + 1) * (i + 1));
        std::sort(key.begin(), key.end());
        const auto it = cgal.find(key);
        ASSERT_NE(it, cgal.end()) << "a " << k << "-simplex CGAL does not have";
        EXPECT_NEAR(ac.values(k)[i], it->second, 1e-12 * std::max(1e-12, std::abs(it->second)));
      }
  }
  // The spectrum.
  std::vector<double> spectrum;
  for (auto a = as.alpha_begin(); a != as.alpha_end(); ++a) spectrum.push_back(CGAL::to_double(CGAL::exact(*a)));
  const std::vector<double> mine = ac.spectrum(mode);
  ASSERT_EQ(mine.size(), spectrum.size());
  for (std::size_t j = 0; j < mine.size(); ++j) EXPECT_NEAR(mine[j], spectrum[j], 1e-12 * std::abs(spectrum[j]) + 1e-300);
  // Classes and components at sampled values.
  const std::size_t step = std::max<std::size_t>(1, spectrum.size() / 24);
  for (std::size_t j = 0; j < spectrum.size(); j += step) {
    as.set_alpha(*(as.alpha_begin() + static_cast<std::ptrdiff_t>(j)));
    EXPECT_EQ(our_counts(ac, mine[j], mode), cgal_counts3(as)) << "spectrum value " << j;
    EXPECT_EQ(ac.solid_components(mine[j]), as.number_of_solid_components()) << "spectrum value " << j;
  }
  EXPECT_NEAR(ac.alpha_solid(), CGAL::to_double(CGAL::exact(as.find_alpha_solid())), 1e-12 * ac.alpha_solid());
  // CGAL's search, replayed, gives its answer; the exact minimum is at most that, and CGAL
  // itself counts at most one component there.
  const auto optimal = as.find_optimal_alpha(1);
  ASSERT_NE(optimal, as.alpha_end());
  const double cgal_optimal = CGAL::to_double(CGAL::exact(*optimal));
  EXPECT_NEAR(ac.optimal_alpha_by_bisection(1, mode), cgal_optimal, 1e-12 * cgal_optimal);
  const double minimum = ac.optimal_alpha(1, mode);
  EXPECT_LE(minimum, ac.optimal_alpha_by_bisection(1, mode));
  EXPECT_GE(minimum, ac.alpha_solid());
  as.set_alpha(typename Shape::FT(minimum));
  EXPECT_LE(as.number_of_solid_components(), 1u);
  EXPECT_EQ(ac.solid_components(minimum), as.number_of_solid_components());
}

void compare_3d(const std::vector<double>& p, bool general) {
  std::vector<std::pair<K::Point_3, std::uint32_t>> input;
  for (std::uint32_t i = 0; i < p.size() / 3; ++i) input.push_back({K::Point_3(p[3 * i], p[3 * i + 1], p[3 * i + 2]), i});
  Dt3 dt(input.begin(), input.end());
  As3 as(dt, 0, general ? As3::GENERAL : As3::REGULARIZED);
  const AlphaComplex ac{Delaunay3(p)};
  expect_same_3d(as, ac, general);
}

TEST(AlphaCgal, ScansBothModes) {
  for (const std::string name : {"bunny_1000.txt", "blobby.xyz", "sphere_1k.xyz", "hippo1.ply"}) {
    const auto p = shared_points3(name);
    if (p.empty()) GTEST_SKIP() << "no ../shared/data";
    SCOPED_TRACE(name);
    compare_3d(p, true);
    compare_3d(p, false);
  }
}

TEST(AlphaCgal, RandomAndGrid3d) {
  Random rng(11);
  std::vector<double> p(3 * 800);
  for (double& x : p) x = rng.uniform();
  compare_3d(p, true);
  compare_3d(p, false);
  // Cospherical groups: CGAL splits each cube its own way, but the values and classes of
  // the shape do not depend on the split... except the tetrahedra themselves, so only the
  // spectrum, the counts of vertices and the components are compared.
  std::vector<double> g;
  for (int i = 0; i < 125; ++i) g.insert(g.end(), {double(i % 5), double(i / 5 % 5), double(i / 25)});
  std::vector<std::pair<K::Point_3, std::uint32_t>> input;
  for (std::uint32_t i = 0; i < 125; ++i) input.push_back({K::Point_3(g[3 * i], g[3 * i + 1], g[3 * i + 2]), i});
  Dt3 dt(input.begin(), input.end());
  As3 as(dt, 0, As3::GENERAL);
  const AlphaComplex ac{Delaunay3(g)};
  std::vector<double> spectrum;
  for (auto a = as.alpha_begin(); a != as.alpha_end(); ++a) spectrum.push_back(CGAL::to_double(CGAL::exact(*a)));
  EXPECT_EQ(ac.spectrum(), spectrum);
  for (std::size_t j = 0; j < spectrum.size(); ++j) {
    as.set_alpha(*(as.alpha_begin() + static_cast<std::ptrdiff_t>(j)));
    EXPECT_EQ(our_counts(ac, spectrum[j], AlphaMode::general)[0], cgal_counts3(as)[0]);
    EXPECT_EQ(ac.solid_components(spectrum[j]), as.number_of_solid_components());
  }
}

TEST(AlphaCgal, Weighted3d) {
  Random rng(12);
  const std::size_t n = 600;
  std::vector<double> p(3 * n), w(n);
  for (double& x : p) x = rng.uniform();
  for (double& x : w) x = rng.uniform(0.0, 0.006);
  std::vector<std::pair<Rt3::Weighted_point, std::uint32_t>> input;
  for (std::uint32_t i = 0; i < n; ++i)
    input.push_back({Rt3::Weighted_point(K::Point_3(p[3 * i], p[3 * i + 1], p[3 * i + 2]), w[i]), i});
  for (const bool general : {true, false}) {
    Rt3 rt(input.begin(), input.end());
    const AlphaComplex ac{Regular3(p, w)};
    ASSERT_EQ(ac.count(0), rt.number_of_vertices());
    Ras3 as(rt, 0, general ? Ras3::GENERAL : Ras3::REGULARIZED);  // takes rt's cells
    expect_same_3d(as, ac, general);
  }
}

TEST(AlphaCgal, Plane) {
  Random rng(13);
  const std::size_t n = 1500;
  std::vector<double> p(2 * n);
  for (double& x : p) x = rng.uniform();
  std::vector<std::pair<K::Point_2, std::uint32_t>> input;
  for (std::uint32_t i = 0; i < n; ++i) input.push_back({K::Point_2(p[2 * i], p[2 * i + 1]), i});
  const AlphaComplex ac{Delaunay2(p)};
  for (const bool general : {true, false}) {
    Dt2 dt(input.begin(), input.end());
    As2 as(dt, 0, general ? As2::GENERAL : As2::REGULARIZED);  // takes dt's cells
    // Alpha_shape_2 keeps only positive values in its spectrum, and in both modes it lists
    // the Gabriel edges too: compare with ours in GENERAL mode.
    std::vector<double> spectrum;
    for (auto a = as.alpha_begin(); a != as.alpha_end(); ++a) spectrum.push_back(CGAL::to_double(CGAL::exact(*a)));
    std::vector<double> mine = ac.spectrum(AlphaMode::general);
    std::erase_if(mine, [](double a) { return a <= 0.0; });
    ASSERT_EQ(mine.size(), spectrum.size());
    for (std::size_t j = 0; j < mine.size(); j += std::max<std::size_t>(1, mine.size() / 24)) {
      EXPECT_NEAR(mine[j], spectrum[j], 1e-12 * spectrum[j]);
      as.set_alpha(*(as.alpha_begin() + static_cast<std::ptrdiff_t>(j)));
      std::array<std::size_t, 4> faces{}, edges{};
      for (auto f = as.finite_faces_begin(); f != as.finite_faces_end(); ++f) ++faces[cgal_class_index<As2>(as.classify(f))];
      for (auto e = as.finite_edges_begin(); e != as.finite_edges_end(); ++e) ++edges[cgal_class_index<As2>(as.classify(*e))];
      const auto counts = our_counts(ac, mine[j], ours(general));
      EXPECT_EQ(counts[2], faces) << "spectrum value " << j;
      EXPECT_EQ(counts[1], edges) << "spectrum value " << j;
      EXPECT_EQ(ac.solid_components(mine[j]), as.number_solid_components()) << "spectrum value " << j;
    }
  }
}

}  // namespace
}  // namespace tessera::test
