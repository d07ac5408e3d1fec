// initial_forces.h: the loads of a new State before its first step.
//
// make_state() (state/state.h) builds a State with zero forces and the mesh bodies unposed;
// step() starts with a half kick by the forces of the previous step, so every State that will be
// stepped goes through compute_initial_forces() once, right after make_state(). A State restored
// from a checkpoint carries its forces and does not.
#pragma once

#include "model/model.h"
#include "state/state.h"

namespace rheo {

// Poses the mesh bodies at the state's time (update_kinematics) and computes the contact forces
// of the current positions (compute_forces) without moving anything.
void compute_initial_forces(const Model& m, State& s);

}  // namespace rheo
