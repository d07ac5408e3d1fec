// mesh_forces.h: contacts of particles with triangle-mesh bodies (the blade, mesh walls).
//
//   update_kinematics   pose and velocity of every mesh body at the state's time (from its
//                       drive, State::drives, in closed form);
//   compute_mesh_forces per particle of a range of rows: the particle centre is taken into each body's
//                       frame, candidate triangles come from the body's grid, the narrow phase
//                       (mesh/sphere_mesh_contact.h) returns de-duplicated face/edge/vertex
//                       contacts, and the contact law (as for walls: R* = R, m* = m) gives the
//                       force; results go to the particle's own contact slots;
//   sum_body_loads      force and torque (about the body origin) of the particles on each body,
//                       summed serially in particle order (deterministic);
//   integrate_body_energy  the work and FT4 energy of each body over the step.
// step/step.cpp runs compute_mesh_forces on chunks of rows from the team's work queue (each row
// by one thread, its scratch that of the calling thread); the others run on one thread.
// The velocity of the mesh at a contact point p is V + omega a x (p - O), exact for rigid motion.
#pragma once

#include "model/model.h"
#include "state/state.h"

namespace rheo {

void update_kinematics(const Model& m, State& s, double t);
// Rows [begin, end), after compute_wall_forces of the same rows (it raises their
// boundary_max_overlap).
void compute_mesh_forces(const Model& m, State& s, int begin, int end);
// The loads of the particles on each body, its axial force, resisting torque and power.
void sum_body_loads(const Model& m, State& s);
// After sum_body_loads in a step: adds the step's (dt) work and FT4 energy of each body.
void integrate_body_energy(const Model& m, State& s);

}  // namespace rheo
