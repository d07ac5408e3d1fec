// step.h: one time step, as a table of contents of named stages (docs/step.md).
//
// Team code: stage functions (integrate_first_half, collide/flag_stale_neighbor_list and
// build_neighbor_list, the clump stages, mark_particles_near_walls) are
// written to be called by every thread of an OpenMP parallel region that step() opens, sharing
// their loops with orphaned work-sharing directives (`omp for`), or by one thread outside any
// region (then each loop runs whole). Each says whether it ends on a barrier; the stages of
// step.cpp (functions of a TeamMember, step/step_context.h) place the barriers the data flow
// needs, in one region per step.
#pragma once

#include <string>
#include <vector>

#include "model/model.h"
#include "state/state.h"

namespace rheo {

// Advances the state by one time step m.dt. Never allocates, never throws; numerical trouble
// is recorded in s.diag (the caller stops the run, see run/run_case.cpp).
void step(const Model& m, State& s);

// Computes contact forces for the current positions without moving anything (used once after
// make_state by compute_initial_forces, step/initial_forces.h, so that the first half kick sees
// real forces).
void compute_forces(const Model& m, State& s);

// The checks after a step, in three parts. scan_rows: the lowest index in rows [begin, end) of
// a particle with a NaN/Inf, a speed above checks.max_speed, a position outside the domain or an
// overlap deeper than checks.max_overlap, and the deepest overlap, folded into `scan` (one
// thread's, started with bad = n). merge_scan folds one thread's scan into the team's (min and
// max: the result does not depend on the split). report_state (one thread, after the region)
// fills s.diag with the particle, step, time and likely cause of the first failure, and the
// deepest overlap of the step; it also keeps the run's peaks that warrant a warning (an overlap
// above half of checks.max_overlap, a spin whose surface speed exceeds checks.max_speed) with the
// particle, step, time and position, searching for the particle only when a peak grows.
struct StateScan {
    int bad = 0;         // lowest failing index; n if none (set it to n before the scan)
    double worst = 0.0;  // deepest overlap / smaller radius
    double spin = 0.0;   // largest (|w| R)^2 [m^2/s^2]
};
void scan_rows(const Model& m, const State& s, int begin, int end, StateScan& scan);
void merge_scan(StateScan& into, const StateScan& part);
void report_state(const Model& m, State& s, const StateScan& scan);

// The warnings the peaks of s.diag call for (none if there are none), one line each, with times
// shifted by `time_offset` (a program run's time before the state's last reload).
std::vector<std::string> state_warnings(const Model& m, const State& s, double time_offset = 0.0);

}  // namespace rheo
