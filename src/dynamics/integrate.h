// integrate.h: velocity Verlet for spheres (LIGGGHTS fix nve/sphere, contact-models.md 1.7).
//   first half:  v += dt/2 F/m;  x += dt v;  w += dt/2 T/I
//   (forces at the new positions)
//   second half: v += dt/2 F/m;  w += dt/2 T/I
// with I = 0.4 m R^2 for a solid sphere. Sphere orientation is not tracked (not needed for
// spheres). Damping forces therefore see the half-kicked velocity, as in LIGGGHTS/LAMMPS.
#pragma once

#include "model/model.h"
#include "state/state.h"

namespace rheo {

void integrate_first_half(const Model& m, State& s);
void integrate_second_half(const Model& m, State& s);

}  // namespace rheo
