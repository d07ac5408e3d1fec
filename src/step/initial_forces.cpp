// initial_forces.cpp: see initial_forces.h.
#include "step/initial_forces.h"

#include "dynamics/mesh_forces.h"
#include "step/step.h"

namespace rheo {

void compute_initial_forces(const Model& m, State& s) {
    update_kinematics(m, s, s.time);
    compute_forces(m, s);
}

}  // namespace rheo
