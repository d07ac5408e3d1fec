// step.h: one time step, as a table of contents of named stages (docs/step.md).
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

// Checks the state after a step: NaN/Inf, speed above checks.max_speed, overlap deeper than
// checks.max_overlap. On failure fills s.diag with the particle, step, time and likely cause.
void check_state(const Model& m, State& s);

}  // namespace rheo
