// step.h: one time step, as a table of contents of named stages (docs/step.md).
//
// Team code: the stage functions (dynamics/, collide/flag_stale_neighbor_list, scan_state) are
// written to be called by every thread of an OpenMP parallel region that step() opens, sharing
// their loops with orphaned work-sharing directives (`omp for`), or by one thread outside any
// region (then each loop runs whole). Each says whether it ends on a barrier; step() places the
// barriers the data flow needs, two regions and one or two barriers per step.
#pragma once

#include "model/model.h"
#include "state/state.h"

namespace rheo {

// Advances the state by one time step m.dt. Never allocates, never throws; numerical trouble
// is recorded in s.diag (the caller stops the run, see run/run_case.cpp).
void step(const Model& m, State& s);

// Computes contact forces for the current positions without moving anything (used once after
// make_state, so that the first half kick sees real forces).
void compute_forces(const Model& m, State& s);

// The checks after a step, in two parts. scan_state is team code (every thread of a region
// calls it, or one thread outside one): the lowest index of a particle with a NaN/Inf, a speed
// above checks.max_speed, a position outside the domain or an overlap deeper than
// checks.max_overlap in this thread's static share of [0, n), and the deepest overlap, merged
// into `scan` (shared by the team; min and max, so the result does not depend on the split).
// report_state (one thread, after the region) fills s.diag with the particle, step, time and
// likely cause of the first failure, and the deepest overlap of the step.
struct StateScan {
    int bad = 0;         // lowest failing index; n if none (set it to n before the scan)
    double worst = 0.0;  // deepest overlap / smaller radius
};
void scan_state(const Model& m, const State& s, StateScan& scan);
void report_state(const Model& m, State& s, const StateScan& scan);

}  // namespace rheo
