// Regular2 and Regular3 against CGAL's Regular_triangulation_2/3 (Epick, range insertion),
// a test-only dependency like GMP: on 10^4 weighted points of several kinds, the same
// triangles or tetrahedra (as sets of input ids) and the same hidden points (the inputs that
// are not CGAL vertices; CGAL cannot list them itself). The inputs are in general position,
// where the regular triangulation is unique whatever either library's symbolic perturbation;
// on the degenerate grid only the hidden set and the counts are compared (CGAL perturbs
// differently, so the tetrahedra of cospherical groups may be split another way).
#include <gtest/gtest.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Regular_triangulation_2.h>
#include <CGAL/Regular_triangulation_3.h>
#include <CGAL/Regular_triangulation_face_base_2.h>
#include <CGAL/Regular_triangulation_vertex_base_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "random.hpp"
#include "tessera/regular2.hpp"
#include "tessera/regular3.hpp"

namespace tessera::test {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;

using Vb3 = CGAL::Triangulation_vertex_base_with_info_3<std::uint32_t, K, CGAL::Regular_triangulation_vertex_base_3<K>>;
using Cb3 = CGAL::Regular_triangulation_cell_base_3<K>;
using Rt3 = CGAL::Regular_triangulation_3<K, CGAL::Triangulation_data_structure_3<Vb3, Cb3>>;

using Vb2 = CGAL::Triangulation_vertex_base_with_info_2<std::uint32_t, K, CGAL::Regular_triangulation_vertex_base_2<K>>;
using Fb2 = CGAL::Regular_triangulation_face_base_2<K>;
using Rt2 = CGAL::Regular_triangulation_2<K, CGAL::Triangulation_data_structure_2<Vb2, Fb2>>;

struct Input {
  std::string name;
  std::vector<double> coordinates, weights;
  bool general_position = true;
};

template <std::size_t N>
std::set<std::array<std::uint32_t, N>> canonical(std::span<const std::uint32_t> simplices) {
  std::set<std::array<std::uint32_t, N>> out;
  for (std::size_t k = 0; k < simplices.size(); k += N) {
    std::array<std::uint32_t, N> s;
    std::copy_n(simplices.begin() + static_cast<std::ptrdiff_t>(k), N, s.begin());
    std::sort(s.begin(), s.end());
    out.insert(s);
  }
  return out;
}

// 10^4 points of each kind in dimension d.
std::vector<Input> inputs(int d) {
  const std::size_t n = 10000;
  std::vector<Input> out;
  Random rng(d == 2 ? 41 : 43);
  auto uniform = [&](const std::string& name, double lo, double hi) {
    Input in{name, {}, {}};
    for (std::size_t i = 0; i < n; ++i) {
      for (int a = 0; a < d; ++a) in.coordinates.push_back(rng.uniform());
      in.weights.push_back(rng.uniform(lo, hi));
    }
    return in;
  };
  out.push_back(uniform("uniform, light weights", 0.0, 1e-4));    // the benchmark's input: a few hidden
  out.push_back(uniform("uniform, heavy weights", 0.0, 4e-3));    // most of the points hidden
  out.push_back(uniform("uniform, negative weights", -1e-3, 1e-3));
  {
    // Gaussian clusters of very different sizes, radii to match.
    Input in{"clusters", {}, {}};
    for (std::size_t i = 0; i < n; ++i) {
      const double spread = (i % 3 == 0) ? 1e-3 : (i % 3 == 1) ? 1e-2 : 1e-1;
      const double center = 0.25 * static_cast<double>(i % 4);
      for (int a = 0; a < d; ++a) {
        // Box-Muller from two uniforms.
        const double u = std::max(rng.uniform(), 1e-300), v = rng.uniform();
        in.coordinates.push_back(center + spread * std::sqrt(-2 * std::log(u)) * std::cos(6.283185307179586 * v));
      }
      in.weights.push_back(rng.uniform(0.0, spread * spread));
    }
    out.push_back(in);
  }
  {
    // An integer grid with three weight values: degenerate (many cospherical groups).
    Input in{"grid, three weights", {}, {}, false};
    const int side = d == 2 ? 100 : 21;
    const int total = d == 2 ? side * side : side * side * side;
    for (int i = 0; i < total; ++i) {
      in.coordinates.push_back(i % side);
      in.coordinates.push_back((i / side) % side);
      if (d == 3) in.coordinates.push_back(i / (side * side));
      in.weights.push_back(0.25 * static_cast<double>(i % 3));
    }
    out.push_back(in);
  }
  return out;
}

TEST(RegularAgainstCgal, Regular3) {
  for (const Input& in : inputs(3)) {
    SCOPED_TRACE(in.name);
    const std::size_t n = in.weights.size();
    std::vector<std::pair<K::Weighted_point_3, std::uint32_t>> points;
    for (std::uint32_t i = 0; i < n; ++i)
      points.emplace_back(K::Weighted_point_3(K::Point_3(in.coordinates[3 * i], in.coordinates[3 * i + 1],
                                                         in.coordinates[3 * i + 2]),
                                              in.weights[i]),
                          i);
    const Rt3 cgal(points.begin(), points.end());
    ASSERT_TRUE(cgal.is_valid());
    ASSERT_EQ(cgal.dimension(), 3);
    std::vector<std::uint32_t> cgal_tets;
    for (auto c = cgal.finite_cells_begin(); c != cgal.finite_cells_end(); ++c)
      for (int k = 0; k < 4; ++k) cgal_tets.push_back(c->vertex(k)->info());
    std::set<std::uint32_t> cgal_hidden;
    for (std::uint32_t i = 0; i < n; ++i) cgal_hidden.insert(i);
    for (auto v = cgal.finite_vertices_begin(); v != cgal.finite_vertices_end(); ++v) cgal_hidden.erase(v->info());

    const Regular3 rt(in.coordinates, in.weights);
    const std::vector<std::uint32_t> hidden = rt.hidden();
    EXPECT_EQ(std::set<std::uint32_t>(hidden.begin(), hidden.end()), cgal_hidden);
    EXPECT_EQ(rt.tetrahedron_count(), cgal.number_of_finite_cells());
    if (in.general_position) {
      EXPECT_EQ(canonical<4>(rt.tetrahedra()), canonical<4>(cgal_tets));
    }
  }
}

TEST(RegularAgainstCgal, Regular2) {
  for (const Input& in : inputs(2)) {
    SCOPED_TRACE(in.name);
    const std::size_t n = in.weights.size();
    std::vector<std::pair<K::Weighted_point_2, std::uint32_t>> points;
    for (std::uint32_t i = 0; i < n; ++i)
      points.emplace_back(
          K::Weighted_point_2(K::Point_2(in.coordinates[2 * i], in.coordinates[2 * i + 1]), in.weights[i]), i);
    const Rt2 cgal(points.begin(), points.end());
    ASSERT_TRUE(cgal.is_valid());
    std::vector<std::uint32_t> cgal_triangles;
    for (auto f = cgal.finite_faces_begin(); f != cgal.finite_faces_end(); ++f)
      for (int k = 0; k < 3; ++k) cgal_triangles.push_back(f->vertex(k)->info());
    std::set<std::uint32_t> cgal_hidden;
    for (std::uint32_t i = 0; i < n; ++i) cgal_hidden.insert(i);
    for (auto v = cgal.finite_vertices_begin(); v != cgal.finite_vertices_end(); ++v) cgal_hidden.erase(v->info());

    const Regular2 rt(in.coordinates, in.weights);
    const std::vector<std::uint32_t> hidden = rt.hidden();
    EXPECT_EQ(std::set<std::uint32_t>(hidden.begin(), hidden.end()), cgal_hidden);
    EXPECT_EQ(rt.triangle_count(), cgal.number_of_faces());
    if (in.general_position) {
      EXPECT_EQ(canonical<3>(rt.triangles()), canonical<3>(cgal_triangles));
    }
  }
}

}  // namespace
}  // namespace tessera::test
