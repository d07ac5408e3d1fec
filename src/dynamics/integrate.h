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

// First half: team code (step/step.h) on the calling thread's own rows (state/team_rows.h),
// then the clumps' first half (dynamics/rigid_body.h); no barrier at its end.
void integrate_first_half(const Model& m, State& s);
// Second half of the spheres in rows [begin, end) (clump members skipped: their clumps get
// integrate_clumps_second_half once every member force is gathered).
void kick_second_half(const Model& m, State& s, int begin, int end);

}  // namespace rheo
