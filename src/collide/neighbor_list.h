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

// Team function (step/step.h), no barrier at its end: sets `stale` (shared by the team) to 1,
// never to 0, if a particle of this thread's static share of [0, n) has moved more than skin/2
// since the last build, or if the list was never built.
void flag_stale_neighbor_list(const Model& m, const State& s, int& stale);

// Rebuilds grid, rows, history carry-over and the transposed index. Never allocates: if the
// list would exceed its capacity, marks s.diag as failed (raise neighbor.capacity_per_particle)
// and keeps the old list. Team code (step/step.h): every thread of a region calls it; it ends
// on a barrier; the serial parts (binning, prefix sums, transposition) run on one thread.
void build_neighbor_list(const Model& m, State& s);

}  // namespace rheo
