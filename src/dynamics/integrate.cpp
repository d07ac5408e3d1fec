// integrate.cpp: see integrate.h. Each particle is independent: shared by the team (orphaned
// work-sharing loops, step/step.h), deterministic.
#include "dynamics/integrate.h"

#include "dynamics/rigid_body.h"
#include "state/team_rows.h"

namespace rheo {

void integrate_first_half(const Model& m, State& s) {
    const double h = 0.5 * m.dt, dt = m.dt;
    const Rows rows = team_rows(s);
    for (int i = rows.begin; i < rows.end; ++i) {
        if (s.body[i] >= 0) continue;  // clump members: dynamics/rigid_body.cpp
        const double im = s.inv_mass[i], ii = s.inv_inertia[i];
        s.vx[i] += h * s.fx[i] * im;
        s.vy[i] += h * s.fy[i] * im;
        s.vz[i] += h * s.fz[i] * im;
        s.x[i] += dt * s.vx[i];
        s.y[i] += dt * s.vy[i];
        s.z[i] += dt * s.vz[i];
        s.wx[i] += h * s.tx[i] * ii;
        s.wy[i] += h * s.ty[i] * ii;
        s.wz[i] += h * s.tz[i] * ii;
    }
    if (s.clumps.nb > 0) integrate_clumps_first_half(m, s);
}

void integrate_second_half(const Model& m, State& s) {
    const double h = 0.5 * m.dt;
    const Rows rows = team_rows(s);
    for (int i = rows.begin; i < rows.end; ++i) {
        if (s.body[i] >= 0) continue;  // clump members: dynamics/rigid_body.cpp
        const double im = s.inv_mass[i], ii = s.inv_inertia[i];
        s.vx[i] += h * s.fx[i] * im;
        s.vy[i] += h * s.fy[i] * im;
        s.vz[i] += h * s.fz[i] * im;
        s.wx[i] += h * s.tx[i] * ii;
        s.wy[i] += h * s.ty[i] * ii;
        s.wz[i] += h * s.tz[i] * ii;
    }
    if (s.clumps.nb > 0) integrate_clumps_second_half(m, s);
}

}  // namespace rheo
