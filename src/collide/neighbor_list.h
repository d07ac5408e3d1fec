// neighbor_list.h: broad phase. Cell grid + half Verlet list with a skin.
//
// The list holds every pair (i < j) whose surfaces are closer than skin + interaction_range.
// It is rebuilt when any particle has moved more than skin/2 since the last build (then no pair
// can come into contact unseen). Building is deterministic: particles are binned with a counting
// sort, rows are sorted by partner index, and history is carried from the old list to the new one
// by merging sorted rows, so it follows the pair, whatever the rebuild schedule.
#pragma once

#include "model/model.h"
#include "state/state.h"

namespace rheo {

// Axis-aligned bounds of the particle centres (lo = +inf, hi = -inf for no particle).
void particle_bounds(const State& s, double lo[3], double hi[3]);

// True if some particle has moved more than skin/2 since the last build.
bool neighbor_list_stale(const Model& m, const State& s);

// Rebuilds grid, rows, history carry-over and the transposed index. Never allocates: if the
// list would exceed its capacity, marks s.diag as failed (raise neighbor.capacity_per_particle).
void build_neighbor_list(const Model& m, State& s);

}  // namespace rheo
