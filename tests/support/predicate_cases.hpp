// Generators of predicate inputs (uniform, tiny grids, exactly degenerate, a few ulps off
// degenerate, tiny and huge magnitudes) and the harness that checks a predicate against the
// GMP oracle on them. Shared by the default tests and the long run.
#pragma once

#include <cmath>
#include <cstdint>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "gmp_oracle.hpp"
#include "random.hpp"
#include "tessera/predicates.hpp"
#include "tessera/range.hpp"

namespace tessera::test {

enum class Family {
  uniform,      // coordinates uniform in [-1, 1]
  tiny_grid,    // 1 + k / 4, k in 0..3: duplicates and degeneracies everywhere
  degenerate,   // exactly collinear / coplanar / cocircular / cospherical / co-orthogonal
  near,         // degenerate, then each coordinate moved by 0 to 4 ulps
  tiny,         // degenerate or near, times 2^-996 (about 1e-300; 2^-500 with weights)
  huge,         // degenerate or near, times 2^+996 (about 1e+300; 2^+500 with weights)
  scaled_tiny,  // uniform times 1e-300 (rounded: not a power of two)
  scaled_huge,  // uniform times 1e+300
};
inline const char* family_name(Family f) {
  switch (f) {
    case Family::uniform: return "uniform";
    case Family::tiny_grid: return "tiny_grid";
    case Family::degenerate: return "degenerate";
    case Family::near: return "near";
    case Family::tiny: return "tiny";
    case Family::huge: return "huge";
    case Family::scaled_tiny: return "scaled_tiny";
    case Family::scaled_huge: return "scaled_huge";
  }
  return "?";
}
inline const std::vector<Family>& all_families() {
  static const std::vector<Family> families = {
      Family::uniform, Family::tiny_grid, Family::degenerate,  Family::near,
      Family::tiny,    Family::huge,      Family::scaled_tiny, Family::scaled_huge};
  return families;
}

enum class Kind { orient, insphere, power };
inline const char* kind_name(Kind k) {
  return k == Kind::orient ? "orient" : k == Kind::insphere ? "insphere" : "power";
}

// One predicate input: `count` points of dimension d, with weights for power tests.
struct Case {
  int d = 0;
  std::vector<std::vector<double>> points;
  std::vector<double> weights;
  std::vector<std::uint32_t> ids;
  std::vector<const double*> pointers() const {
    std::vector<const double*> p;
    for (const auto& q : points) p.push_back(q.data());
    return p;
  }
  std::string describe() const {
    std::ostringstream out;
    out.precision(17);
    for (std::size_t i = 0; i < points.size(); ++i) {
      out << "(";
      for (int k = 0; k < d; ++k) out << (k ? ", " : "") << points[i][k];
      out << ")";
      if (!weights.empty()) out << " w=" << weights[i];
      out << " id=" << ids[i] << "; ";
    }
    return out.str();
  }
};

// Integer points of |v|^2 = radius2 in dimension d, for exactly cospherical sets.
inline const std::vector<std::vector<int>>& lattice_sphere(int d) {
  static std::vector<std::vector<std::vector<int>>> cache(kMaxDimension + 1);
  auto& points = cache[d];
  if (points.empty()) {
    const int radius2 = d == 1 ? 49 : d == 2 ? 50 : d == 3 ? 27 : 12;
    const int r = static_cast<int>(std::sqrt(radius2));
    std::vector<int> v(d, -r);
    while (true) {
      int s = 0;
      for (int x : v) s += x * x;
      if (s == radius2) points.push_back(v);
      int k = 0;
      while (k < d && ++v[k] > r) v[k++] = -r;
      if (k == d) break;
    }
  }
  return points;
}

inline double move_ulps(double x, int ulps) {
  for (int i = 0; i < ulps; ++i) x = std::nextafter(x, INFINITY);
  for (int i = 0; i > ulps; --i) x = std::nextafter(x, -INFINITY);
  return x;
}

// Exactly degenerate input for the kind: points on a common hyperplane (orient), on a
// common sphere (insphere), or orthogonal to a common sphere (power), all in integers.
inline void make_degenerate(Case& c, Kind kind, Random& rng) {
  const int d = c.d;
  const std::size_t n = c.points.size();
  if (kind == Kind::orient) {
    // p = base + sum_j t_j u_j over d - 1 integer directions: on one hyperplane.
    std::vector<std::vector<int>> u(d - 1, std::vector<int>(d));
    std::vector<int> base(d);
    for (auto& x : base) x = rng.integer(-50, 50);
    for (auto& dir : u)
      for (auto& x : dir) x = rng.integer(-5, 5);
    for (auto& p : c.points) {
      for (int k = 0; k < d; ++k) p[k] = base[k];
      for (auto& dir : u) {
        const int t = rng.integer(-20, 20);
        for (int k = 0; k < d; ++k) p[k] += t * dir[k];
      }
    }
    return;
  }
  if (kind == Kind::power) {
    // w_i = |p_i - c|^2 - R: every weighted point is orthogonal to the sphere (c, R), so
    // the lifted points |p|^2 - w = 2 p.c - |c|^2 + R lie on one hyperplane.
    std::vector<int> center(d);
    for (auto& x : center) x = rng.integer(-60, 60);
    const int radius2 = rng.integer(0, 400);
    for (std::size_t i = 0; i < n; ++i) {
      double s = 0;
      for (int k = 0; k < d; ++k) {
        c.points[i][k] = rng.integer(-50, 50);
        s += (c.points[i][k] - center[k]) * (c.points[i][k] - center[k]);
      }
      c.weights[i] = s - radius2;
    }
    return;
  }
  const auto& sphere = lattice_sphere(d);
  std::vector<int> center(d);
  for (auto& x : center) x = rng.integer(-50, 50);
  for (auto& p : c.points) {
    const auto& v = sphere[rng.next() % sphere.size()];
    for (int k = 0; k < d; ++k) p[k] = center[k] + v[k];
  }
}

inline Case make_case(Kind kind, int d, Family family, Random& rng) {
  Case c;
  c.d = d;
  const std::size_t n = static_cast<std::size_t>(kind == Kind::orient ? d + 1 : d + 2);
  c.points.assign(n, std::vector<double>(static_cast<std::size_t>(d)));
  if (kind == Kind::power) c.weights.assign(n, 0.0);
  // Distinct ids in a random order, so perturbation priorities are exercised.
  for (std::size_t i = 0; i < n; ++i) c.ids.push_back(static_cast<std::uint32_t>(rng.next() % 1000000));
  switch (family) {
    case Family::uniform:
    case Family::scaled_tiny:
    case Family::scaled_huge: {
      const double big = kind == Kind::power ? 1e150 : 1e300;
      const double scale = family == Family::scaled_tiny   ? 1 / big
                           : family == Family::scaled_huge ? big
                                                           : 1.0;
      for (auto& p : c.points)
        for (auto& x : p) x = rng.uniform(-1.0, 1.0) * scale;
      for (auto& w : c.weights) w = rng.uniform(0.0, 0.5) * scale * scale;
      break;
    }
    case Family::tiny_grid:
      for (auto& p : c.points)
        for (auto& x : p) x = 1.0 + rng.integer(0, 3) * 0.25;
      for (auto& w : c.weights) w = rng.integer(0, 2) * 0.0625;
      break;
    case Family::degenerate:
    case Family::near:
    case Family::tiny:
    case Family::huge: {
      make_degenerate(c, kind, rng);
      const bool nudge = family == Family::near || ((family == Family::tiny || family == Family::huge) && rng.integer(0, 1));
      if (nudge)
        for (auto& p : c.points)
          for (auto& x : p)
            if (x != 0 && rng.integer(0, 2) == 0) x = move_ulps(x, rng.integer(-4, 4));
      if (family == Family::tiny || family == Family::huge) {
        // Weights are squared lengths: with them, stay where their squares are doubles.
        const int magnitude = kind == Kind::power ? 500 : 996;
        const int e = family == Family::tiny ? -magnitude : magnitude;
        for (auto& p : c.points)
          for (auto& x : p) x = std::ldexp(x, e);
        for (auto& w : c.weights) w = std::ldexp(w, 2 * e);
      }
      break;
    }
  }
  return c;
}

struct Agreement {
  std::size_t cases = 0;
  std::size_t zeros = 0;       // exact zeros met (degenerate inputs)
  std::size_t mismatches = 0;  // any disagreement with the oracle
  std::string first_mismatch;
};

// Checks the named 2D/3D predicates (d = 2, 3), the d-dimensional ones, and their
// perturbed forms, against the oracle on `count` cases.
inline Agreement check_agreement(Kind kind, int d, Family family, std::size_t count,
                                 std::uint64_t seed) {
  Random rng(seed * 1000003u + static_cast<std::uint64_t>(d) * 31u +
             static_cast<std::uint64_t>(family) * 7u + static_cast<std::uint64_t>(kind));
  Agreement result;
  for (std::size_t t = 0; t < count; ++t) {
    const Case c = make_case(kind, d, family, rng);
    const auto p = c.pointers();
    std::vector<double> flat;
    for (const auto& q : c.points) flat.insert(flat.end(), q.begin(), q.end());
    if (auto issue = find_range_issue(flat, d, c.weights)) {
      ++result.mismatches;
      result.first_mismatch = "generator left the documented range: " + issue->message;
      return result;
    }
    const auto& w = c.weights;
    const auto& id = c.ids;
    int expected = 0, expected_sos = 0, expected_lex = 0;
    std::vector<std::pair<const char*, int>> got, got_sos, got_lex;
    if (kind == Kind::orient) {
      expected = oracle_orient(p, d);
      got.push_back({"orient_d", orient_d(p)});
      if (d == 2) got.push_back({"orient2d", orient2d(p[0], p[1], p[2])});
      if (d == 3) got.push_back({"orient3d", orient3d(p[0], p[1], p[2], p[3])});
    } else {
      expected = oracle_lifted(p, d, w);
      if (kind == Kind::insphere) {
        got.push_back({"insphere_d", insphere_d(p)});
        got_sos.push_back({"insphere_d_sos", insphere_d_sos(p, id)});
        if (d == 2) {
          got_lex.push_back({"incircle_sos(lex)", incircle_sos(p[0], p[1], p[2], p[3])});
          got.push_back({"incircle", incircle(p[0], p[1], p[2], p[3])});
          got_sos.push_back({"incircle_sos", incircle_sos(p[0], p[1], p[2], p[3], id[0], id[1], id[2], id[3])});
        }
        if (d == 3) {
          got_lex.push_back({"insphere_sos(lex)", insphere_sos(p[0], p[1], p[2], p[3], p[4])});
          got.push_back({"insphere", insphere(p[0], p[1], p[2], p[3], p[4])});
          got_sos.push_back({"insphere_sos", insphere_sos(p[0], p[1], p[2], p[3], p[4], id[0], id[1], id[2], id[3], id[4])});
        }
      } else {
        got.push_back({"power_test_d", power_test_d(p, w)});
        got_sos.push_back({"power_test_d_sos", power_test_d_sos(p, w, id)});
        if (d == 2) {
          got_lex.push_back({"power_test2d_sos(lex)", power_test2d_sos(p[0], w[0], p[1], w[1], p[2], w[2], p[3], w[3])});
          got.push_back({"power_test2d", power_test2d(p[0], w[0], p[1], w[1], p[2], w[2], p[3], w[3])});
          got_sos.push_back({"power_test2d_sos", power_test2d_sos(p[0], w[0], p[1], w[1], p[2], w[2], p[3], w[3], id[0], id[1], id[2], id[3])});
        }
        if (d == 3) {
          got_lex.push_back({"power_test3d_sos(lex)", power_test3d_sos(p[0], w[0], p[1], w[1], p[2], w[2], p[3], w[3], p[4], w[4])});
          got.push_back({"power_test3d", power_test3d(p[0], w[0], p[1], w[1], p[2], w[2], p[3], w[3], p[4], w[4])});
          got_sos.push_back({"power_test3d_sos", power_test3d_sos(p[0], w[0], p[1], w[1], p[2], w[2], p[3], w[3], p[4], w[4], id[0], id[1], id[2], id[3], id[4])});
        }
      }
      // The perturbed oracle is slow: consult it only where the perturbation matters. It
      // is zero only for affinely dependent points, where the library must say zero too.
      expected_sos = expected != 0 ? expected : oracle_lifted_perturbed(p, d, w, id);
      if (expected != 0) {
        expected_lex = expected;
      } else if (!got_lex.empty()) {
        // Lexicographic priorities as ids: rank of the point, ties to the earlier argument.
        std::vector<std::uint32_t> lex(p.size(), 0);
        for (std::size_t i = 0; i < p.size(); ++i)
          for (std::size_t j = 0; j < p.size(); ++j)
            if (c.points[j] < c.points[i] || (j > i && c.points[j] == c.points[i])) ++lex[i];
        expected_lex = oracle_lifted_perturbed(p, d, w, lex);
      }
    }
    ++result.cases;
    if (expected == 0) ++result.zeros;
    auto compare = [&](const char* name, int value, int exact) {
      if (value != exact) {
        if (result.mismatches++ == 0) {
          std::ostringstream out;
          out << name << " on " << family_name(family) << " d=" << d << ": got " << value
              << ", exact " << expected << " (perturbed " << expected_sos << "): " << c.describe();
          result.first_mismatch = out.str();
        }
      }
    };
    for (const auto& [name, value] : got) compare(name, value, expected);
    for (const auto& [name, value] : got_sos) compare(name, value, expected_sos);
    for (const auto& [name, value] : got_lex) compare(name, value, expected_lex);
  }
  return result;
}

}  // namespace tessera::test
