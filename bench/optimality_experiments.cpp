// The experiments of docs/optimality.md: for each criterion of seed 003, how the Delaunay
// triangulation compares with the triangulations reached from it by random edge flips, and
// the CRA functional on the thesis' quadrilaterals. Prints markdown tables.
// Usage: optimality_experiments [point sets (default 200)] [points per set (default 60)]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

#include "random_flips.hpp"
#include "tessera/delaunay2.hpp"
#include "tessera/quality.hpp"

namespace {

using tessera::test::Random;
using tessera::test::random_flip;

}  // namespace

int main(int argc, char** argv) {
  const int sets = argc > 1 ? std::atoi(argv[1]) : 200;
  const int n = argc > 2 ? std::atoi(argv[2]) : 60;
  using Q = tessera::TriangulationQuality;
  // +1: larger is better at the Delaunay triangulation, -1: smaller.
  struct Criterion {
    const char* name;
    int better;
    std::function<double(const std::vector<double>&, const std::vector<std::uint32_t>&, const Q&)> value;
  };
  std::vector<double> z;
  const std::vector<Criterion> criteria = {
      {"minimum angle", +1, [](auto&, auto&, const Q& q) { return q.min_angle; }},
      {"sum of inradii", +1, [](auto&, auto&, const Q& q) { return q.sum_inradii; }},
      {"Voronoi functional", +1, [](auto&, auto&, const Q& q) { return q.voronoi_functional; }},
      {"sum R (R_a, a = 1)", -1, [](auto&, auto&, const Q& q) { return q.sum_circumradii; }},
      {"sum R^0.5", -1, [](auto& xy, auto& t, const Q&) { return tessera::circumradius_power_sum(xy, t, 0.5); }},
      {"harmonic index", -1, [](auto&, auto&, const Q& q) { return q.harmonic_index; }},
      {"Rajan", -1, [](auto&, auto&, const Q& q) { return q.rajan; }},
      {"CRA, alpha = 0.5", -1, [](auto& xy, auto& t, const Q&) { return tessera::cra_functional(xy, t, 0.5); }},
      {"CRA, alpha = 1", -1, [](auto&, auto&, const Q& q) { return q.cra1; }},
      {"CRA, alpha = 1.5", -1, [](auto& xy, auto& t, const Q&) { return tessera::cra_functional(xy, t, 1.5); }},
      {"CRA, alpha = 2", -1, [](auto&, auto&, const Q& q) { return q.cra2; }},
      {"CRA, alpha = 3", -1, [](auto& xy, auto& t, const Q&) { return tessera::cra_functional(xy, t, 3.0); }},
      {"D functional (conjecture)", -1, [](auto&, auto&, const Q& q) { return q.d_functional; }},
      {"max enclosing radius", -1, [](auto&, auto&, const Q& q) { return q.max_enclosing_radius; }},
      {"roughness (random heights)", -1, [&z](auto& xy, auto& t, const Q&) { return tessera::roughness(xy, t, z); }},
  };
  std::vector<long> worse(criteria.size(), 0), equal(criteria.size(), 0);
  long lex_angles_worse = 0, lex_radii_worse = 0, compared = 0;
  Random rng(2026);
  for (int s = 0; s < sets; ++s) {
    std::vector<double> xy;
    for (int i = 0; i < 2 * n; ++i) xy.push_back(rng.uniform());
    z.assign(static_cast<std::size_t>(n), 0.0);
    for (double& h : z) h = rng.uniform();
    const tessera::Delaunay2 dt(xy);
    const std::vector<std::uint32_t> best_tri = dt.triangles();
    const Q best = tessera::triangulation_quality(xy, best_tri);
    std::vector<double> best_values;
    for (const auto& c : criteria) best_values.push_back(c.value(xy, best_tri, best));
    std::vector<std::uint32_t> tri = best_tri;
    for (int step = 0; step < 20; ++step) {
      if (!random_flip(xy, tri, rng)) break;
      const Q q = tessera::triangulation_quality(xy, tri);
      ++compared;
      for (std::size_t k = 0; k < criteria.size(); ++k) {
        const double v = criteria[k].value(xy, tri, q), b = best_values[k];
        const double tolerance = 1e-12 * std::max(std::abs(v), std::abs(b));
        if (std::abs(v - b) <= tolerance) ++equal[k];
        else if ((v - b) * criteria[k].better > 0) ++worse[k];  // the flipped one is better
      }
      lex_angles_worse += tessera::compare_lexicographic(best.angles, q.angles) < 0;
      lex_radii_worse += tessera::compare_lexicographic(best.circumradii, q.circumradii) > 0;
    }
  }
  std::printf("%d random sets of %d points uniform in the unit square; %ld triangulations reached from their "
              "Delaunay triangulation by 1 to 20 random flips.\n\n",
              sets, n, compared);
  std::printf("| criterion | Delaunay better at | | flipped triangulation better |\n|---|---:|---|---:|\n");
  std::printf("| angle vector, lexicographic (largest) | %ld of %ld | | %ld |\n", compared - lex_angles_worse, compared, lex_angles_worse);
  std::printf("| circumradii, increasing, lexicographic (least) | %ld of %ld | | %ld |\n", compared - lex_radii_worse, compared, lex_radii_worse);
  for (std::size_t k = 0; k < criteria.size(); ++k)
    std::printf("| %s (%s) | %ld of %ld | %ld equal | %ld |\n", criteria[k].name, criteria[k].better > 0 ? "largest" : "smallest",
                compared - worse[k] - equal[k], compared, equal[k], worse[k]);

  // The thesis' quadrilaterals (Chapter IV): a = |AB|, b = |BC|, c = |CD|, d = |DA|, p = |BD|;
  // t_BD = {ABD, BCD} is Delaunay. F(alpha) = CRA(t_AC) - CRA(t_BD) < 0 means the CRA functional
  // prefers the non-Delaunay triangulation.
  std::printf("\nF(alpha) = CRA(t_AC) - CRA(t_BD) on the thesis' examples (t_BD is the Delaunay one):\n\n");
  std::printf("| alpha | Example 1 (a=b=c=d=p=1) | Example 2 (b=2.91, p=1.9369) | Example 3 (b=2.99, p=1.9927) |\n|---:|---:|---:|---:|\n");
  auto quadrilateral = [](double a, double b, double c, double d, double p) {
    const double ax = (a * a - d * d + p * p) / (2 * p), cx = (b * b - c * c + p * p) / (2 * p);
    return std::vector<double>{ax, std::sqrt(a * a - ax * ax), 0, 0, cx, -std::sqrt(b * b - cx * cx), p, 0};
  };
  const std::vector<std::vector<double>> examples = {quadrilateral(1, 1, 1, 1, 1), quadrilateral(1, 2.91, 1, 1, 1.9369),
                                                     quadrilateral(1, 2.99, 1, 1, 1.9927)};
  const std::vector<std::uint32_t> t_bd = {0, 1, 3, 1, 2, 3}, t_ac = {0, 1, 2, 0, 2, 3};
  for (const double alpha : {0.01, 0.05, 0.1, 0.25, 0.5, 0.75, 1.0, 1.5, 2.0, 3.0}) {
    std::printf("| %g |", alpha);
    for (const auto& xy : examples)
      std::printf(" %.6g |", tessera::cra_functional(xy, t_ac, alpha) - tessera::cra_functional(xy, t_bd, alpha));
    std::printf("\n");
  }
}
