// Tests for the Hilbert and BRIO insertion orders (src/kernel/spatial_sort.cpp).

#include "tessera/spatial_sort.hpp"

#include <gtest/gtest.h>

#include "random.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace tessera {
namespace {

using Order = std::vector<std::uint32_t>;
using SortFn = std::function<Order(std::span<const double>)>;

// test::Random (splitmix64), not <random> distributions, whose output differs between
// standard libraries: the pinned orders below must not depend on the platform.
using TestRandom = test::Random;

std::vector<double> uniform_points(std::size_t n, int dim, std::uint64_t seed, double lo = 0.0,
                                   double hi = 1.0) {
  TestRandom random(seed);
  std::vector<double> p(n * dim);
  for (double& v : p) v = lo + (hi - lo) * random.uniform();
  return p;
}

// side^dim grid points scaled by `step`, x varying fastest.
std::vector<double> grid_points(int side, int dim, double step = 1.0, double offset = 0.0) {
  std::vector<double> p;
  int total = 1;
  for (int k = 0; k < dim; ++k) total *= side;
  for (int i = 0; i < total; ++i) {
    int rest = i;
    for (int k = 0; k < dim; ++k) {
      p.push_back(offset + step * (rest % side));
      rest /= side;
    }
  }
  return p;
}

void expect_permutation(const Order& order, std::size_t n) {
  ASSERT_EQ(order.size(), n);
  std::vector<bool> seen(n, false);
  for (std::uint32_t i : order) {
    ASSERT_LT(i, n);
    EXPECT_FALSE(seen[i]) << "index " << i << " appears twice";
    seen[i] = true;
  }
}

double path_length(std::span<const double> p, int dim, const Order& order) {
  double length = 0.0;
  for (std::size_t i = 1; i < order.size(); ++i) {
    double squared = 0.0;
    for (int k = 0; k < dim; ++k) {
      const double d = p[dim * order[i] + k] - p[dim * order[i - 1] + k];
      squared += d * d;
    }
    length += std::sqrt(squared);
  }
  return length;
}

Order identity(std::size_t n) {
  Order order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = static_cast<std::uint32_t>(i);
  return order;
}

std::uint64_t fnv1a(const Order& order) {
  std::uint64_t h = 0xCBF29CE484222325ull;
  for (std::uint32_t v : order) {
    for (int byte = 0; byte < 4; ++byte) {
      h ^= (v >> (8 * byte)) & 0xFFu;
      h *= 0x100000001B3ull;
    }
  }
  return h;
}

struct Sorter {
  std::string name;
  int dim;
  SortFn sort;
};

std::vector<Sorter> all_sorters() {
  return {
      {"hilbert_2d", 2, [](std::span<const double> p) { return hilbert_order_2d(p); }},
      {"hilbert_3d", 3, [](std::span<const double> p) { return hilbert_order_3d(p); }},
      {"brio_2d", 2, [](std::span<const double> p) { return brio_order_2d(p, 12345); }},
      {"brio_3d", 3, [](std::span<const double> p) { return brio_order_3d(p, 12345); }},
  };
}

class EverySorter : public ::testing::TestWithParam<Sorter> {};

INSTANTIATE_TEST_SUITE_P(SpatialSort, EverySorter, ::testing::ValuesIn(all_sorters()),
                         [](const auto& param_info) { return param_info.param.name; });

// ---------------------------------------------------------------------------------------
// Every order is a permutation, whatever the input.

TEST_P(EverySorter, SmallCounts) {
  const Sorter& s = GetParam();
  for (std::size_t n : {0u, 1u, 2u, 3u, 7u}) {
    const std::vector<double> p = uniform_points(n, s.dim, n + 1);
    expect_permutation(s.sort(p), n);
  }
  EXPECT_TRUE(s.sort({}).empty());
}

TEST_P(EverySorter, UniformRandom) {
  const Sorter& s = GetParam();
  for (std::size_t n : {100u, 511u, 512u, 5000u, 100000u}) {
    const std::vector<double> p = uniform_points(n, s.dim, 7 * n, -3.0, 5.0);
    expect_permutation(s.sort(p), n);
  }
}

TEST_P(EverySorter, Grid) {
  const Sorter& s = GetParam();
  expect_permutation(s.sort(grid_points(s.dim == 2 ? 100 : 20, s.dim)), s.dim == 2 ? 10000 : 8000);
}

TEST_P(EverySorter, AllPointsEqualKeepInputOrderForHilbert) {
  const Sorter& s = GetParam();
  for (std::size_t n : {2u, 1000u}) {
    const std::vector<double> p(n * s.dim, -2.5);
    const Order order = s.sort(p);
    expect_permutation(order, n);
    if (s.name.starts_with("hilbert")) {
      EXPECT_EQ(order, identity(n));
    }
  }
}

TEST_P(EverySorter, FewDistinctPointsManyDuplicates) {
  const Sorter& s = GetParam();
  TestRandom random(99);
  const std::vector<double> distinct = uniform_points(5, s.dim, 3);
  std::vector<double> p;
  for (int i = 0; i < 3000; ++i) {
    const std::size_t which = random.next() % 5;
    for (int k = 0; k < s.dim; ++k) p.push_back(distinct[s.dim * which + k]);
  }
  const Order order = s.sort(p);
  expect_permutation(order, 3000);
  if (s.name.starts_with("hilbert")) {
    // Copies of one point are contiguous and keep their input order.
    for (std::size_t i = 1; i < order.size(); ++i) {
      const bool same = std::equal(p.begin() + s.dim * order[i], p.begin() + s.dim * (order[i] + 1),
                                   p.begin() + s.dim * order[i - 1]);
      if (same) {
        EXPECT_LT(order[i - 1], order[i]);
      }
    }
    std::size_t groups = 1;
    for (std::size_t i = 1; i < order.size(); ++i)
      groups += !std::equal(p.begin() + s.dim * order[i], p.begin() + s.dim * (order[i] + 1),
                            p.begin() + s.dim * order[i - 1]);
    EXPECT_EQ(groups, 5u);
  }
}

TEST_P(EverySorter, Collinear) {
  const Sorter& s = GetParam();
  TestRandom random(5);
  std::vector<double> p;
  for (int i = 0; i < 2000; ++i) {
    const double t = random.uniform();
    p.push_back(1.0 + 2.0 * t);
    p.push_back(-3.0 + 0.5 * t);
    if (s.dim == 3) p.push_back(7.0 - t);
  }
  expect_permutation(s.sort(p), 2000);
  // Axis-parallel: one extent is zero.
  for (std::size_t i = 1; i < p.size(); i += s.dim) p[i] = 4.0;
  expect_permutation(s.sort(p), 2000);
}

TEST_P(EverySorter, HugeAndTinyMagnitudes) {
  const Sorter& s = GetParam();
  const double max = std::numeric_limits<double>::max();
  const double denorm = std::numeric_limits<double>::denorm_min();
  for (double scale : {1e300, 1e-300, 1e-310, max}) {
    std::vector<double> p = uniform_points(3000, s.dim, 11, -1.0, 1.0);
    for (double& v : p) v *= scale;  // with `max`, max - min overflows
    expect_permutation(s.sort(p), 3000);
  }
  // Opposite extremes and the smallest subnormals together.
  std::vector<double> p = uniform_points(600, s.dim, 12, -1.0, 1.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    switch (i % 5) {
      case 0:
        p[i] = max;
        break;
      case 1:
        p[i] = -max;
        break;
      case 2:
        p[i] = denorm * static_cast<double>(i % 3);
        break;
      case 3:
        p[i] *= 1e-300;
        break;
      default:
        break;
    }
  }
  expect_permutation(s.sort(p), 600);
  // Points one subnormal apart.
  std::vector<double> q;
  for (int i = 0; i < 100; ++i)
    for (int k = 0; k < s.dim; ++k) q.push_back(denorm * ((i >> k) & 1));
  expect_permutation(s.sort(q), 100);
}

TEST_P(EverySorter, ClusterAndOutlier) {
  const Sorter& s = GetParam();
  std::vector<double> p = uniform_points(20000, s.dim, 21, 0.25, 0.25 + 1e-13);
  for (int k = 0; k < s.dim; ++k) p[k] = 1e9;
  expect_permutation(s.sort(p), 20000);
}

TEST_P(EverySorter, NonFiniteInputStillGivesAPermutation) {
  // Outside the contract (the caller validates), but must not crash, hang or hit undefined
  // float-to-integer conversions.
  const Sorter& s = GetParam();
  std::vector<double> p = uniform_points(1000, s.dim, 13);
  p[0] = std::numeric_limits<double>::infinity();
  p[7] = -std::numeric_limits<double>::infinity();
  p[20] = std::numeric_limits<double>::quiet_NaN();
  expect_permutation(s.sort(p), 1000);
  for (std::size_t i = 0; i < p.size(); i += 3) p[i] = std::numeric_limits<double>::quiet_NaN();
  expect_permutation(s.sort(p), 1000);
}

TEST(SpatialSort, RejectsIncompleteCoordinates) {
  const std::vector<double> p(7, 1.0);
  EXPECT_THROW(hilbert_order_2d(p), std::invalid_argument);
  EXPECT_THROW(brio_order_2d(p), std::invalid_argument);
  EXPECT_THROW(hilbert_order_3d(std::span(p).first(4)), std::invalid_argument);
  EXPECT_THROW(brio_order_3d(std::span(p).first(5)), std::invalid_argument);
  EXPECT_NO_THROW(hilbert_order_3d(std::span(p).first(6)));
}

// ---------------------------------------------------------------------------------------
// Locality: the reason the order exists.

TEST(HilbertOrder, ShortensThePathThroughUniformPoints) {
  for (int dim : {2, 3}) {
    const std::vector<double> p = uniform_points(10000, dim, 2024);
    const Order order = dim == 2 ? hilbert_order_2d(p) : hilbert_order_3d(p);
    const double ratio = path_length(p, dim, order) / path_length(p, dim, identity(10000));
    // Measured 0.019 (2D) and 0.072 (3D); a random order of the same points gives 1.
    EXPECT_LT(ratio, dim == 2 ? 0.05 : 0.1) << "dim " << dim;
  }
}

// On a 2^k grid every grid point has its own cell of the top k levels of the curve, so the
// order is the discrete Hilbert curve, whose steps are unit steps. The last grid line maps to
// the far face of the cube, which the quantiser clamps into the last cell.
void expect_unit_steps(const Order& order, int side, int dim, bool from_origin = true) {
  ASSERT_EQ(order.size(), static_cast<std::size_t>(std::pow(side, dim)));
  if (from_origin) {
    EXPECT_EQ(order.front(), 0u) << "the curve starts at the lower corner";
  }
  for (std::size_t i = 1; i < order.size(); ++i) {
    int distance = 0;
    std::uint32_t a = order[i - 1];
    std::uint32_t b = order[i];
    for (int k = 0; k < dim; ++k) {
      distance += std::abs(static_cast<int>(a % side) - static_cast<int>(b % side));
      a /= side;
      b /= side;
    }
    ASSERT_EQ(distance, 1) << "step " << i;
  }
}

TEST(HilbertOrder, PowerOfTwoGridIsTheDiscreteCurve2d) {
  for (int side : {2, 4, 16, 64, 256})
    expect_unit_steps(hilbert_order_2d(grid_points(side, 2)), side, 2);
}

TEST(HilbertOrder, PowerOfTwoGridIsTheDiscreteCurve3d) {
  // Small grids are sorted by std::sort, larger ones by the radix sort: both must agree.
  for (int side : {2, 4, 16, 32})
    expect_unit_steps(hilbert_order_3d(grid_points(side, 3)), side, 3);
}

TEST(HilbertOrder, RefinementContinuesTheCurve) {
  // A far point makes the key's cells wider than the grid spacing, so the grid points share
  // cells that only the refinement orders. Unit steps across the cell boundaries show that
  // each refined curve starts in the transform its cell has in the coarse curve. The key's
  // resolution depends on n; over this range of distances some make the grid span 2^dim
  // cells, others many or one.
  for (int dim : {2, 3}) {
    const int side = dim == 2 ? 128 : 32;
    for (int exponent = 6; exponent <= 30; exponent += 2) {
      std::vector<double> p = grid_points(side, dim);
      for (int k = 0; k < dim; ++k) p.push_back(std::ldexp(side / 2.0, exponent));
      const auto outlier = static_cast<std::uint32_t>(p.size() / dim - 1);
      Order order = dim == 2 ? hilbert_order_2d(p) : hilbert_order_3d(p);
      expect_permutation(order, outlier + 1u);
      EXPECT_EQ(order.back(), outlier);
      order.pop_back();
      expect_unit_steps(order, side, dim, false);
    }
  }
}

TEST(HilbertOrder, ExactScalingByPowersOfTwoChangesNothing) {
  const Order reference2 = hilbert_order_2d(grid_points(64, 2));
  const Order reference3 = hilbert_order_3d(grid_points(16, 3));
  const Order random2 = hilbert_order_2d(uniform_points(3000, 2, 5));
  const Order random3 = hilbert_order_3d(uniform_points(3000, 3, 5));
  for (int exponent : {-1060, -1000, -1, 1, 1000}) {
    const double step = std::ldexp(1.0, exponent);
    EXPECT_EQ(hilbert_order_2d(grid_points(64, 2, step)), reference2) << exponent;
    EXPECT_EQ(hilbert_order_3d(grid_points(16, 3, step)), reference3) << exponent;
    if (exponent < -900) continue;  // the random coordinates would turn subnormal and round
    std::vector<double> p2 = uniform_points(3000, 2, 5);
    std::vector<double> p3 = uniform_points(3000, 3, 5);
    for (double& v : p2) v = std::ldexp(v, exponent);
    for (double& v : p3) v = std::ldexp(v, exponent);
    EXPECT_EQ(hilbert_order_2d(p2), random2) << exponent;
    EXPECT_EQ(hilbert_order_3d(p3), random3) << exponent;
  }
}

TEST(HilbertOrder, GridSpanningTheWholeDoubleRange) {
  // x = (2i + 1) 2^1018, i = -32..31: max - min is 63 * 2^1019, above DBL_MAX, yet the halved
  // differences are exact and the grid is the 64 x 64 curve again.
  std::vector<double> p;
  for (int y = -32; y < 32; ++y)
    for (int x = -32; x < 32; ++x) {
      p.push_back(std::ldexp(2.0 * x + 1.0, 1018));
      p.push_back(std::ldexp(2.0 * y + 1.0, 1018));
    }
  EXPECT_EQ(hilbert_order_2d(p), hilbert_order_2d(grid_points(64, 2)));
}

TEST(HilbertOrder, NonPowerOfTwoScalesKeepUnitSteps) {
  for (double step : {1e300, 1e-300, 0.1, 3.0}) {
    expect_unit_steps(hilbert_order_2d(grid_points(64, 2, step, step * 7)), 64, 2);
    expect_unit_steps(hilbert_order_3d(grid_points(16, 3, step, -step * 5)), 16, 3);
  }
}

TEST(HilbertOrder, DependsOnThePointsNotOnTheirInputOrder) {
  // With distinct points, only equal points tie, so shuffling the input permutes the result
  // accordingly. Sizes on both sides of the radix threshold.
  for (int dim : {2, 3}) {
    for (std::size_t n : {300u, 20000u}) {
      const std::vector<double> p = uniform_points(n, dim, 77 + n);
      TestRandom random(n);
      Order shuffle = identity(n);
      for (std::size_t i = n; i > 1; --i) std::swap(shuffle[i - 1], shuffle[random.next() % i]);
      std::vector<double> q(p.size());
      for (std::size_t i = 0; i < n; ++i)
        for (int k = 0; k < dim; ++k) q[dim * i + k] = p[dim * shuffle[i] + k];
      const Order a = dim == 2 ? hilbert_order_2d(p) : hilbert_order_3d(p);
      Order b = dim == 2 ? hilbert_order_2d(q) : hilbert_order_3d(q);
      for (std::uint32_t& i : b) i = shuffle[i];
      EXPECT_EQ(a, b) << "dim " << dim << " n " << n;
    }
  }
}

TEST(HilbertOrder, ClusterBelowTheKeyResolutionStaysLocal) {
  // 2000 points within 1e-12 of each other plus 2000 spread over the unit square: the
  // cluster shares one cell of the key and is ordered by the refinement, so it is visited in
  // one contiguous, short stretch.
  for (int dim : {2, 3}) {
    std::vector<double> p = uniform_points(2000, dim, 8, 0.0, 1.0);
    const std::vector<double> cluster = uniform_points(2000, dim, 9, 0.3, 0.3 + 1e-12);
    p.insert(p.end(), cluster.begin(), cluster.end());
    const Order order = dim == 2 ? hilbert_order_2d(p) : hilbert_order_3d(p);
    Order cluster_order;
    std::size_t stretches = 0;
    for (std::size_t i = 0; i < order.size(); ++i) {
      if (order[i] < 2000) continue;
      cluster_order.push_back(order[i] - 2000);
      stretches += i == 0 || order[i - 1] < 2000;
    }
    EXPECT_EQ(stretches, 1u);
    const double ratio =
        path_length(cluster, dim, cluster_order) / path_length(cluster, dim, identity(2000));
    EXPECT_LT(ratio, dim == 2 ? 0.1 : 0.2) << "dim " << dim;
  }
}

// ---------------------------------------------------------------------------------------
// BRIO

TEST(BrioOrder, SameSeedSameOrderOtherSeedOtherOrder) {
  for (std::size_t n : {100u, 1000u, 20000u}) {
    const std::vector<double> p2 = uniform_points(n, 2, n);
    const std::vector<double> p3 = uniform_points(n, 3, n);
    EXPECT_EQ(brio_order_2d(p2, 1), brio_order_2d(p2, 1));
    EXPECT_EQ(brio_order_3d(p3, 1), brio_order_3d(p3, 1));
    EXPECT_NE(brio_order_2d(p2, 1), brio_order_2d(p2, 2));
    EXPECT_NE(brio_order_3d(p3, 1), brio_order_3d(p3, 2));
    EXPECT_NE(brio_order_2d(p2), brio_order_2d(p2, 0xFFFFFFFFFFFFFFFFull));
  }
}

TEST(BrioOrder, ThreadsChangeNothing) {
  // Above 2^16 points the rounds are sorted on several threads at once.
  for (std::size_t n : {70000u, 200000u}) {
    const std::vector<double> p2 = uniform_points(n, 2, n);
    const std::vector<double> p3 = uniform_points(n, 3, n);
    const Order sequential2 = brio_order_2d(p2, 7, 1);
    const Order sequential3 = brio_order_3d(p3, 7, 1);
    for (unsigned threads : {2u, 3u, 8u}) {
      EXPECT_EQ(brio_order_2d(p2, 7, threads), sequential2) << n << " points, " << threads << " threads";
      EXPECT_EQ(brio_order_3d(p3, 7, threads), sequential3) << n << " points, " << threads << " threads";
    }
  }
}

TEST(BrioOrder, PinnedOrders) {
  // The order is part of the library's reproducibility promise: these values hold on every
  // platform. Changing the generator, the shuffle or the curve changes them on purpose only.
  const std::vector<double> p2 = uniform_points(1000, 2, 42);
  const std::vector<double> p3 = uniform_points(1000, 3, 42);
  EXPECT_EQ(fnv1a(hilbert_order_2d(p2)), 13191965111623059929ull);
  EXPECT_EQ(fnv1a(hilbert_order_3d(p3)), 11294852412088947629ull);
  EXPECT_EQ(fnv1a(brio_order_2d(p2, 42)), 17907652120681782205ull);
  EXPECT_EQ(fnv1a(brio_order_3d(p3, 42)), 17992277268419576293ull);
}

TEST(BrioOrder, RoundOffsets) {
  EXPECT_TRUE(brio_round_offsets(0).empty());
  EXPECT_EQ(brio_round_offsets(1), (Order{0, 1}));
  EXPECT_EQ(brio_round_offsets(64), (Order{0, 64}));
  EXPECT_EQ(brio_round_offsets(65), (Order{0, 32, 65}));
  EXPECT_EQ(brio_round_offsets(1000), (Order{0, 62, 125, 250, 500, 1000}));
  for (std::size_t n : {2u, 63u, 129u, 1000u, 4097u, 1000000u, 4294967295u}) {
    const Order r = brio_round_offsets(n);
    ASSERT_GE(r.size(), 2u);
    EXPECT_EQ(r.front(), 0u);
    EXPECT_EQ(r.back(), n);
    EXPECT_LE(r[1], 64u) << "first round";
    if (n > 64) {
      EXPECT_GT(r[1], 32u);
      EXPECT_EQ(r.back() - r[r.size() - 2], n - n / 2) << "the last round holds half";
    } else {
      EXPECT_EQ(r.size(), 2u) << "one round";
    }
    for (std::size_t i = 1; i + 1 < r.size(); ++i) {
      EXPECT_LT(r[i], r[i + 1]);
      const std::uint32_t size = r[i + 1] - r[i];
      const std::uint32_t before = r[i] - r[i - 1];
      // Sizes double (the first round is what is left, about the size of the second).
      if (i == 1) {
        EXPECT_TRUE(size == before || size == before + 1) << n;
      } else {
        EXPECT_TRUE(size + 1 >= 2 * before && size <= 2 * before + 1) << n << " round " << i;
      }
    }
  }
  EXPECT_THROW(brio_round_offsets(std::size_t{1} << 32), std::invalid_argument);
}

// Each round, as a set, is hilbert-ordered exactly as hilbert_order_* orders its points alone.
void expect_rounds_are_hilbert_ordered(std::span<const double> p, int dim, const Order& order) {
  const std::size_t n = p.size() / dim;
  expect_permutation(order, n);
  const Order rounds = brio_round_offsets(n);
  for (std::size_t r = 0; r + 1 < rounds.size(); ++r) {
    Order members(order.begin() + rounds[r], order.begin() + rounds[r + 1]);
    std::sort(members.begin(), members.end());
    std::vector<double> q;
    for (std::uint32_t i : members)
      q.insert(q.end(), p.begin() + dim * i, p.begin() + dim * (i + 1));
    Order expected = dim == 2 ? hilbert_order_2d(q) : hilbert_order_3d(q);
    for (std::uint32_t& i : expected) i = members[i];
    EXPECT_TRUE(std::equal(expected.begin(), expected.end(), order.begin() + rounds[r]))
        << "round " << r;
  }
}

TEST(BrioOrder, EachRoundFollowsTheHilbertCurve) {
  for (std::size_t n : {50u, 5000u, 70000u}) {
    const std::vector<double> p2 = uniform_points(n, 2, 3 * n);
    const std::vector<double> p3 = uniform_points(n, 3, 3 * n);
    expect_rounds_are_hilbert_ordered(p2, 2, brio_order_2d(p2, n));
    expect_rounds_are_hilbert_ordered(p3, 3, brio_order_3d(p3, n));
  }
  // Duplicates and a cluster, where ties and refinement decide.
  std::vector<double> p = grid_points(30, 2);
  p.insert(p.end(), p.begin(), p.begin() + 600);
  const std::vector<double> cluster = uniform_points(500, 2, 4, 10.0, 10.0 + 1e-11);
  p.insert(p.end(), cluster.begin(), cluster.end());
  expect_rounds_are_hilbert_ordered(p, 2, brio_order_2d(p, 5));
}

TEST(BrioOrder, RoundsAreRandomSamples) {
  // The last round of a random half should hold about half of each quadrant: a sorted (not
  // shuffled) split would put whole regions into one round.
  const std::size_t n = 40000;
  const std::vector<double> p = uniform_points(n, 2, 31);
  const Order order = brio_order_2d(p, 8);
  const Order rounds = brio_round_offsets(n);
  std::size_t lower_left = 0;
  std::size_t lower_left_last = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const bool ll = p[2 * order[i]] < 0.5 && p[2 * order[i] + 1] < 0.5;
    lower_left += ll;
    lower_left_last += ll && i >= rounds[rounds.size() - 2];
  }
  EXPECT_NEAR(static_cast<double>(lower_left_last) / static_cast<double>(lower_left), 0.5, 0.03);
  // Within the last round, the order is local.
  const Order last(order.begin() + rounds[rounds.size() - 2], order.end());
  EXPECT_LT(path_length(p, 2, last) / path_length(p, 2, identity(n)), 0.05);
}

}  // namespace
}  // namespace tessera
