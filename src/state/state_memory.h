// state_memory.h: bytes held by a State (every array's capacity), for the memory-per-particle
// figure of `rheodem bench` and the check that a run never grows its state.
#pragma once

#include <cstddef>

#include "state/state.h"

namespace rheo {

// Sum over every std::vector in the state of capacity() * sizeof(element), scratch included.
std::size_t state_bytes(const State& s);

}  // namespace rheo
