#include "tessera/range.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "range_limits.hpp"
#include "tessera/error.hpp"
#include "tessera/predicates.hpp"

namespace tessera {
namespace {

// The highest-degree predicate of dimension d is its power test: d + 2.
int spread_limit(int dimension) {
  if (dimension < 1 || dimension > kMaxDimension)
    throw std::invalid_argument("range check: dimension " + std::to_string(dimension) +
                                " outside 1.." + std::to_string(kMaxDimension));
  // Two exponents of slack: ilogb rounds down, and weights count as halved exponents.
  return detail::max_spread_exponent(dimension + 2) - 2;
}

std::string describe(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.17g", value);
  return buffer;
}

}  // namespace

int max_spread_exponent(int dimension) { return spread_limit(dimension); }

std::optional<RangeIssue> find_range_issue(std::span<const double> coordinates, int dimension,
                                           std::span<const double> weights) {
  const int limit = spread_limit(dimension);
  struct Extreme {
    int exponent;
    std::size_t index;
    bool weight;
    double value;
  };
  std::optional<Extreme> lowest, highest;
  auto visit = [&](double value, std::size_t index, bool weight) -> std::optional<RangeIssue> {
    if (!std::isfinite(value))
      return RangeIssue{RangeIssue::Kind::not_finite, weight, index,
                        std::string(weight ? "weight " : "coordinate ") + describe(value) +
                            " is not a finite number"};
    if (value == 0.0) return std::nullopt;
    // A weight has the dimension of a squared length.
    const int exponent = weight ? std::ilogb(value) / 2 : std::ilogb(value);
    if (!lowest || exponent < lowest->exponent) lowest = Extreme{exponent, index, weight, value};
    if (!highest || exponent > highest->exponent) highest = Extreme{exponent, index, weight, value};
    return std::nullopt;
  };
  for (std::size_t i = 0; i < coordinates.size(); ++i)
    if (auto issue = visit(coordinates[i], i, false)) return issue;
  for (std::size_t i = 0; i < weights.size(); ++i)
    if (auto issue = visit(weights[i], i, true)) return issue;
  if (lowest && highest->exponent - lowest->exponent > limit) {
    const Extreme& small = *lowest;
    return RangeIssue{RangeIssue::Kind::spread, small.weight, small.index,
                      std::string(small.weight ? "weight " : "coordinate ") +
                          describe(small.value) + " is too small next to " +
                          (highest->weight ? "weight " : "coordinate ") +
                          describe(highest->value) + ": nonzero magnitudes may span at most 2^" +
                          std::to_string(limit) + " in dimension " + std::to_string(dimension) +
                          " (round tiny values to 0)"};
  }
  return std::nullopt;
}

void check_range(std::span<const double> coordinates, int dimension,
                 std::span<const double> weights) {
  if (auto issue = find_range_issue(coordinates, dimension, weights))
    throw RangeError(*issue, dimension, issue->message + " (" + (issue->in_weights ? "weight" : "value") +
                                            " index " + std::to_string(issue->index) + ")");
}

}  // namespace tessera
