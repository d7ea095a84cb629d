// The pseudo-random steps of the walks (which edge or facet to try first: the stochastic
// walk of Devillers, Pion and Teillaud) and of the workers' retries: Marsaglia's xorshift64.
#pragma once

#include <cstdint>

namespace tessera::detail {

// Advances the state (never 0) and returns it.
inline std::uint64_t xorshift(std::uint64_t& state) noexcept {
  state ^= state << 13;
  state ^= state >> 7;
  state ^= state << 17;
  return state;
}

}  // namespace tessera::detail
