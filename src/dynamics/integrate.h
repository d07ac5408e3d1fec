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

// Team functions (step/step.h): called by every thread of a parallel region, or outside one.
// Neither ends on a barrier; the particle loop is schedule(static) over [0, n), so a later
// static loop over [0, n) in the same region gives each thread the same particles.
void integrate_first_half(const Model& m, State& s);
void integrate_second_half(const Model& m, State& s);

}  // namespace rheo
