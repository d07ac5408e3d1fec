// integrate.cpp: see integrate.h. Each particle is independent: parallel, deterministic.
#include "dynamics/integrate.h"

namespace rheo {

void integrate_first_half(const Model& m, State& s) {
    const double h = 0.5 * m.dt, dt = m.dt;
#pragma omp parallel for schedule(static) if (s.n >= kParallelMinParticles)
    for (int i = 0; i < s.n; ++i) {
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
}

void integrate_second_half(const Model& m, State& s) {
    const double h = 0.5 * m.dt;
#pragma omp parallel for schedule(static) if (s.n >= kParallelMinParticles)
    for (int i = 0; i < s.n; ++i) {
        const double im = s.inv_mass[i], ii = s.inv_inertia[i];
        s.vx[i] += h * s.fx[i] * im;
        s.vy[i] += h * s.fy[i] * im;
        s.vz[i] += h * s.fz[i] * im;
        s.wx[i] += h * s.tx[i] * ii;
        s.wy[i] += h * s.ty[i] * ii;
        s.wz[i] += h * s.tz[i] * ii;
    }
}

}  // namespace rheo
