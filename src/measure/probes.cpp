// probes.cpp: see probes.h.
#include "measure/probes.h"

#include <cmath>

namespace rheo {

EnergySample kinetic_energy(const State& s) {
    EnergySample e;
    for (int i = 0; i < s.n; ++i) {
        if (s.body[i] >= 0) continue;  // clump members: their clump counts below
        e.translational += 0.5 * s.mass[i] * (s.vx[i] * s.vx[i] + s.vy[i] * s.vy[i] + s.vz[i] * s.vz[i]);
        e.rotational += 0.5 / s.inv_inertia[i] * (s.wx[i] * s.wx[i] + s.wy[i] * s.wy[i] + s.wz[i] * s.wz[i]);
    }
    const Clumps& c = s.clumps;
    for (int b = 0; b < c.nb; ++b) {
        e.translational += 0.5 * c.mass[b] * (c.vx[b] * c.vx[b] + c.vy[b] * c.vy[b] + c.vz[b] * c.vz[b]);
        e.rotational += 0.5 * (c.wx[b] * c.lx[b] + c.wy[b] * c.ly[b] + c.wz[b] * c.lz[b]);
    }
    return e;
}

double total_mass(const State& s) {
    double mass = 0;
    for (int i = 0; i < s.n; ++i)
        if (s.body[i] < 0) mass += s.mass[i];
    for (int b = 0; b < s.clumps.nb; ++b) mass += s.clumps.mass[b];
    return mass;
}

std::int64_t pair_contacts(const State& s) {
    std::int64_t c = 0;
    const std::int64_t total = s.n ? s.nbr.start[s.n] : 0;
    for (std::int64_t k = 0; k < total; ++k) c += s.nbr.touching[k];
    return c;
}

std::int64_t wall_contacts(const State& s) {
    std::int64_t c = 0;
    for (char t : s.wall_touch) c += t;
    return c;
}

void wall_loads(const State& s, std::vector<Vec3>& out) {
    out.assign(s.n_walls, Vec3{});
    for (int i = 0; i < s.n; ++i)
        for (int w = 0; w < s.n_walls; ++w) {
            const std::size_t slot = static_cast<std::size_t>(i) * s.n_walls + w;
            if (!s.wall_touch[slot]) continue;  // results only where touching
            out[w] -= Vec3{s.wall_fx[slot], s.wall_fy[slot], s.wall_fz[slot]};
        }
}

Vec3 linear_momentum(const State& s) {
    Vec3 p;
    for (int i = 0; i < s.n; ++i)
        if (s.body[i] < 0) p += s.mass[i] * Vec3{s.vx[i], s.vy[i], s.vz[i]};
    const Clumps& c = s.clumps;
    for (int b = 0; b < c.nb; ++b) p += c.mass[b] * Vec3{c.vx[b], c.vy[b], c.vz[b]};
    return p;
}

std::vector<double> particle_diameters(const Model& m, const State& s) {
    std::vector<double> d;
    for (int i = 0; i < s.n; ++i)
        if (s.body[i] < 0) d.push_back(2.0 * s.radius[i]);
    for (int b = 0; b < s.clumps.nb; ++b) d.push_back(m.clump_shapes[s.clumps.shape[b]].d_equivalent);
    return d;
}

double bed_top(const State& s) {
    double top = -INFINITY;
    for (int i = 0; i < s.n; ++i) top = std::max(top, s.z[i] + s.radius[i]);
    return top;
}

}  // namespace rheo
