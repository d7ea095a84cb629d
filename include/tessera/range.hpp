// The input range in which every predicate of a dimension is exact, and the check that
// every parser and every entry point calls on its input before building anything.
//
// Documented range: every coordinate is a finite double, and within one data set the
// nonzero magnitudes (coordinates, and square roots of weights) span at most a factor of
// 2^max_spread_exponent(d): 2^459 (about 1e138) in 2D, 2^355 (1e106) in 3D, 2^200 (1e60)
// in 6D. Absolute magnitudes are otherwise free: data scaled by 1e-300 or 1e+300 is fine.
// Zeros are always allowed.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>

#include "tessera/error.hpp"

namespace tessera {

// Largest allowed log2 of (largest / smallest nonzero magnitude) in dimension d (1..6).
int max_spread_exponent(int dimension);

// The first value that puts the data outside the documented range, if any. `coordinates`
// holds n * dimension values; `weights` is empty or holds n values.
std::optional<RangeIssue> find_range_issue(std::span<const double> coordinates, int dimension,
                                           std::span<const double> weights = {});

// Throws RangeError (error.hpp: the issue, and a message naming the value and its index) if
// find_range_issue finds one.
void check_range(std::span<const double> coordinates, int dimension,
                 std::span<const double> weights = {});

}  // namespace tessera
