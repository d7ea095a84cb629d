// Spatial sorting: insertion orders for incremental Delaunay construction.
//
// Inserting points in an order that follows a space-filling curve keeps each new point close
// to the previous one, so point location walks a few cells instead of O(sqrt n); BRIO adds
// just enough randomness to keep the expected conflict-zone sizes of randomised insertion
// (Amenta, Choi, Rote, "Incremental constructions con BRIO", SoCG 2003).
//
// Every order here is a pure function of the coordinates (and the seed): only IEEE-exact
// double operations and a self-contained generator are used, so the same input gives the same
// order with every compiler and standard library. Input is assumed finite (validated at the
// edge, DESIGN.md "Errors"); non-finite values still give a permutation, in no useful order.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace tessera {

// Permutation of 0..n-1 that orders the points along a Hilbert curve.
// `xy` is interleaved (x0,y0,x1,y1,...), `xyz` likewise with 3 values per point.
//
// The curve covers the cube with the bounding box's lower corner and its largest extent as
// side (not the box itself: square cells keep locality on long thin inputs). Coordinates are
// quantised to a grid of 2^16..2^28 cells per axis in 2D and 2^10..2^20 in 3D (finer for
// smaller n; 2^20 and 2^14 for 10^6 points); points that share a cell are ordered again by a
// curve over their own bounding cube that continues the coarse one, so clustered input stays
// local at any scale. Equal points keep their input order. On a regular grid of 2^k points per
// axis the result is exactly the discrete Hilbert curve, starting at the lower corner.
// Throws std::invalid_argument if the length is not a multiple of the dimension or there are
// more than 2^32 - 1 points.
std::vector<std::uint32_t> hilbert_order_2d(std::span<const double> xy);
std::vector<std::uint32_t> hilbert_order_3d(std::span<const double> xyz);

// Biased randomised insertion order (Amenta, Choi, Rote): a pseudo-random permutation for the
// given seed, cut into rounds whose sizes grow geometrically (the last holds ceil(n/2) points,
// the one before half the rest, and so on down to a first round of at most 64), each round
// sorted along the Hilbert curve of its own points exactly as hilbert_order_* would sort them
// (ties in ascending index). Same seed, same input -> same order, on every platform and
// for any number of threads (which sort different rounds at once).
std::vector<std::uint32_t> brio_order_2d(std::span<const double> xy, std::uint64_t seed = 0,
                                         unsigned threads = 1);
std::vector<std::uint32_t> brio_order_3d(std::span<const double> xyz, std::uint64_t seed = 0,
                                         unsigned threads = 1);

// Where the rounds of brio_order_* begin for n points: {0, b_1, ..., b_k, n}, round i being
// positions [r[i], r[i+1]) of the order. Empty for n == 0.
std::vector<std::uint32_t> brio_round_offsets(std::size_t n);

}  // namespace tessera
