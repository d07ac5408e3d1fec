// integrate.cpp: see integrate.h. Each particle is independent: shared by the team (orphaned
// work-sharing loops, step/step.h), deterministic.
#include "dynamics/integrate.h"

#include "dynamics/rigid_body.h"
#include "state/team_rows.h"

namespace rheo {

namespace {

// One array of v (or w) kicked by h F/m (or h T/I) over rows [b, e), skipping clump members
// when `body` is given (their motion comes from dynamics/rigid_body.cpp). Unaliased pointers:
// with s.vx[i] += ... every store made the compiler reload the other arrays' data pointers, and
// without a branch the loop vectorises. The arithmetic is that of the plain loop: the same bits.
void kick(double* __restrict v, const double* __restrict f, const double* __restrict inv,
          const int* __restrict body, double h, int b, int e) {
    if (!body) {
        for (int i = b; i < e; ++i) v[i] += h * f[i] * inv[i];
        return;
    }
    for (int i = b; i < e; ++i)
        if (body[i] < 0) v[i] += h * f[i] * inv[i];
}

// x += dt v over rows [b, e), members skipped as above.
void drift(double* __restrict x, const double* __restrict v, const int* __restrict body,
           double dt, int b, int e) {
    if (!body) {
        for (int i = b; i < e; ++i) x[i] += dt * v[i];
        return;
    }
    for (int i = b; i < e; ++i)
        if (body[i] < 0) x[i] += dt * v[i];
}

// v += h F/m and w += h T/I for the rows.
void kick_all(State& s, double h, const int* body, const Rows& r) {
    kick(s.vx.data(), s.fx.data(), s.inv_mass.data(), body, h, r.begin, r.end);
    kick(s.vy.data(), s.fy.data(), s.inv_mass.data(), body, h, r.begin, r.end);
    kick(s.vz.data(), s.fz.data(), s.inv_mass.data(), body, h, r.begin, r.end);
    kick(s.wx.data(), s.tx.data(), s.inv_inertia.data(), body, h, r.begin, r.end);
    kick(s.wy.data(), s.ty.data(), s.inv_inertia.data(), body, h, r.begin, r.end);
    kick(s.wz.data(), s.tz.data(), s.inv_inertia.data(), body, h, r.begin, r.end);
}

// Every particle a clump member (a bed of clumps only): the per-particle kick and drift would
// skip every row, so they are not run at all (the same bits; in a bed of 64-member cubes the
// nine masked loops over all rows were about 13 % of the step).
bool only_members(const State& s) {
    return s.clumps.nb > 0 && s.clumps.member_start[static_cast<std::size_t>(s.clumps.nb)] == s.n;
}

}  // namespace

void integrate_first_half(const Model& m, State& s) {
    const double h = 0.5 * m.dt, dt = m.dt;
    if (!only_members(s)) {
        const Rows rows = team_rows(s);
        const int* body = s.clumps.nb > 0 ? s.body.data() : nullptr;  // no clumps: no members
        kick_all(s, h, body, rows);
        drift(s.x.data(), s.vx.data(), body, dt, rows.begin, rows.end);
        drift(s.y.data(), s.vy.data(), body, dt, rows.begin, rows.end);
        drift(s.z.data(), s.vz.data(), body, dt, rows.begin, rows.end);
    }
    if (s.clumps.nb > 0) integrate_clumps_first_half(m, s);
}

void kick_second_half(const Model& m, State& s, int begin, int end) {
    if (only_members(s)) return;
    kick_all(s, 0.5 * m.dt, s.clumps.nb > 0 ? s.body.data() : nullptr, Rows{begin, end});
}

}  // namespace rheo
