// What the 2D and 3D array queries share (arrays.hpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <numeric>
#include <span>
#include <string>
#include <vector>

#include "kernel/huge_pages.hpp"
#include "tessera/error.hpp"
#include "tessera/arrays.hpp"

namespace tessera::detail {

// Sizes an array that is written once, backed by huge pages where it is large.
inline void allocate(IndexArray& a, std::size_t size) {
  a.reserve(size);
  advise_huge_pages(a.data(), size * sizeof(std::uint32_t));
  a.resize(size);
}

// The order to answer queries in: spatial (Hilbert) beyond a few, so that each walk starts
// near the previous answer; as given for a few.
template <class Sort>
std::vector<std::uint32_t> query_order(std::span<const double> q, std::size_t d, Sort&& sort) {
  const std::size_t m = q.size() / d;
  if (m > 16) return sort(q);
  std::vector<std::uint32_t> order(m);
  std::iota(order.begin(), order.end(), std::uint32_t{0});
  return order;
}

// Runs the query of point k; a RangeError is renumbered to count the values of all queries.
template <class F>
void for_query(std::size_t k, std::size_t d, F&& f) {
  try {
    f();
  } catch (const RangeError& e) {
    RangeIssue issue{e.kind(), e.in_weights(), k * d + e.index(), e.issue()};
    throw RangeError(std::move(issue), static_cast<int>(d), "query " + std::to_string(k) + ": " + e.issue());
  }
}

}  // namespace tessera::detail
