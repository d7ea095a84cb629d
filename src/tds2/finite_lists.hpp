// The finite cells of a Tds2 or Tds3 and their neighbours as flat lists: the one
// implementation of both stores' rank_finite / write_finite (tds2.hpp, tds3.hpp).
#pragma once

#include <cstdint>
#include <span>

#include "tessera/core.hpp"

namespace tessera::detail {

template <class Tds>
std::uint32_t rank_finite(const Tds& tds, std::span<std::uint32_t> rank) {
  std::uint32_t count = 0;
  for (std::uint32_t t = 0; t < tds.slot_count(); ++t) rank[t] = tds.is_finite(t) ? count++ : kNone;
  return count;
}

template <std::uint32_t Sides, class Tds>
void write_finite(const Tds& tds, std::span<const std::uint32_t> rank, std::span<std::uint32_t> cells,
                  std::span<std::uint32_t> neighbors) {
  for (std::uint32_t t = 0; t < tds.slot_count(); ++t) {
    const std::size_t f = rank[t];
    if (f == kNone) continue;
    for (std::uint32_t i = 0; i < Sides; ++i) {
      if (!cells.empty()) cells[Sides * f + i] = tds.vertex(t, i);
      if (!neighbors.empty()) neighbors[Sides * f + i] = rank[tds.neighbor(t, i)];
    }
  }
}

}  // namespace tessera::detail
