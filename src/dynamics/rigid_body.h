// rigid_body.h: integration of multisphere clumps (state/clumps.h) as rigid bodies.
//
// Translation: velocity Verlet, like the spheres. Rotation: the angular momentum L (world frame)
// is kicked by the torque for half a step, then the body turns for a full step by the symmetric
// splitting of the free-body Hamiltonian into rotations about its principal axes,
//     R1(dt/2) R2(dt/2) R3(dt) R2(dt/2) R1(dt/2),
// each one exact (Dullweber, Leimkuhler & McLachlan 1997; the NO_SQUISH scheme of Miller et al.
// 2002 in quaternion form). Each sub-rotation turns the body-frame momentum and the orientation by
// opposite exact rotations, so a torque-free body keeps L exactly (it is not changed at all) and its
// kinetic energy to O(dt^2) without drift; the scheme is symplectic and time-reversible.
// Then the second half kick of V and L with the new loads. See docs/physics.md §7.
#pragma once

#include "model/model.h"
#include "state/state.h"

namespace rheo {

// The three stages below are team functions (step/step.h). reduce_clump_loads ends on the
// team's barrier (its results feed every thread's second half); the two halves do not.

// After the force gather: clump force = sum of member forces + M g; torque about the centre of
// mass = sum of (x_i - X) x f_i + t_i. Members' own forces exclude gravity (gather_forces).
void reduce_clump_loads(const Model& m, State& s);

// Kick (V, L) by dt/2, drift X by dt, rotate by dt; place the members (positions, velocities,
// angular velocities) from the new pose.
void integrate_clumps_first_half(const Model& m, State& s);

// Kick (V, L) by dt/2 with the new loads; update the members' velocities.
void integrate_clumps_second_half(const Model& m, State& s);

// Orientation after a free rotation of dt with world angular momentum L (principal moments I).
Quat free_rotation(const Quat& q, const Vec3& L, const Vec3& I, double dt);

}  // namespace rheo
