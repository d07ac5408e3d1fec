// contact_forces.cpp: see contact_forces.h. The batch loops are templates over the contact law;
// a table built from contact/registry.h picks the instantiation for the case's models.
#include "dynamics/contact_forces.h"

#include <algorithm>
#include <cmath>

#include "contact/registry.h"

namespace rheo {

namespace {

// Rows [begin, end) of the half list.
template <class Law>
void pair_batch(const Model& m, State& s, int begin, int end) {
    NeighborList& nl = s.nbr;
    const int stride = Law::kHistorySlots;
    const double range = m.interaction_range;
    const double dt = m.dt;
    for (int i = begin; i < end; ++i) {
        const double xi = s.x[i], yi = s.y[i], zi = s.z[i], ri = s.radius[i];
        double worst = 0.0;
        for (std::int64_t k = nl.start[i]; k < nl.start[i + 1]; ++k) {
            const int j = nl.j[k];
            double* hist = nl.hist.data() + k * stride;
            const double dx = xi - s.x[j], dy = yi - s.y[j], dz = zi - s.z[j];
            const double r2 = dx * dx + dy * dy + dz * dz;
            const double rsum = ri + s.radius[j];
            const double reach = rsum + range;
            if (!(r2 < reach * reach && r2 > 0.0)) {  // the common case: out of reach
                for (int h = 0; h < stride; ++h) hist[h] = 0.0;
                nl.touching[k] = 0;  // results of this entry are not read (gather skips it)
                continue;
            }
            bool touching = false;
            ContactResult res;
            {
                const double r = std::sqrt(r2);
                ContactGeometry g;
                g.n = Vec3{dx, dy, dz} / r;
                g.overlap = rsum - r;
                g.r_i = ri;
                g.r_j = s.radius[j];
                g.r_eff = ri * g.r_j / rsum;
                g.m_i = s.mass[i];
                g.m_j = s.mass[j];
                g.m_eff = g.m_i * g.m_j / (g.m_i + g.m_j);
                g.v_rel = {s.vx[i] - s.vx[j], s.vy[i] - s.vy[j], s.vz[i] - s.vz[j]};
                g.w_i = {s.wx[i], s.wy[i], s.wz[i]};
                g.w_j = {s.wx[j], s.wy[j], s.wz[j]};
                g.wall = false;
                const PairParams& p = m.pair(s.material[i], s.material[j]);
                touching = Law::evaluate(p, g, dt, hist, res);
                if (g.overlap > 0.0) worst = std::max(worst, g.overlap / std::min(ri, g.r_j));
            }
            nl.touching[k] = touching ? 1 : 0;
            if (!touching) continue;
            nl.fx[k] = res.force.x;
            nl.fy[k] = res.force.y;
            nl.fz[k] = res.force.z;
            nl.ti_x[k] = res.torque_i.x;
            nl.ti_y[k] = res.torque_i.y;
            nl.ti_z[k] = res.torque_i.z;
            nl.tj_x[k] = res.torque_j.x;
            nl.tj_y[k] = res.torque_j.y;
            nl.tj_z[k] = res.torque_j.z;
        }
        s.row_max_overlap[i] = worst;
    }
}

// Analytic walls for particles [begin, end).
template <class Law>
void wall_batch(const Model& m, State& s, int begin, int end) {
    const int stride = Law::kHistorySlots;
    const int nw = s.n_walls;
    const double dt = m.dt;
    for (int i = begin; i < end; ++i) {
        const Vec3 x{s.x[i], s.y[i], s.z[i]};
        const double ri = s.radius[i];
        double worst = s.row_max_overlap[i];
        for (int w = 0; w < nw; ++w) {
            const Wall& wall = m.walls[w];
            const std::int64_t slot = static_cast<std::int64_t>(i) * nw + w;
            double* hist = s.wall_hist.data() + slot * stride;
            ContactGeometry g;
            Vec3 v_wall;
            bool candidate = false;
            if (wall.kind == WallKind::plane) {
                const double d = dot(x - wall.point, wall.normal);
                g.n = wall.normal;
                g.overlap = ri - d;
                v_wall = wall.velocity;
                candidate = g.overlap > -m.interaction_range;
            } else if (x.z >= wall.z_min && x.z <= wall.z_max) {
                const double ex = x.x - wall.center_x, ey = x.y - wall.center_y;
                const double rho = std::sqrt(ex * ex + ey * ey);
                if (rho > 0.0) {
                    g.overlap = ri + rho - wall.radius;
                    candidate = g.overlap > -m.interaction_range;
                    if (candidate) g.n = Vec3{-ex / rho, -ey / rho, 0.0};  // towards the axis
                }
            }
            if (!candidate) {  // the common case: out of reach; results are not read (gather)
                for (int h = 0; h < stride; ++h) hist[h] = 0.0;
                s.wall_touch[slot] = 0;
                continue;
            }
            ContactResult res;
            bool touching = false;
            {
                g.r_i = ri;
                g.r_j = 0.0;
                g.r_eff = ri;
                g.m_i = s.mass[i];
                g.m_j = 0.0;
                g.m_eff = g.m_i;
                g.v_rel = Vec3{s.vx[i], s.vy[i], s.vz[i]} - v_wall;
                g.w_i = {s.wx[i], s.wy[i], s.wz[i]};
                g.w_j = {};
                g.wall = true;
                touching = Law::evaluate(m.pair(s.material[i], wall.material), g, dt, hist, res);
                if (g.overlap > 0.0) worst = std::max(worst, g.overlap / ri);
            }
            s.wall_touch[slot] = touching ? 1 : 0;
            if (!touching) continue;
            s.wall_fx[slot] = res.force.x;
            s.wall_fy[slot] = res.force.y;
            s.wall_fz[slot] = res.force.z;
            s.wall_tx[slot] = res.torque_i.x;
            s.wall_ty[slot] = res.torque_i.y;
            s.wall_tz[slot] = res.torque_i.z;
        }
        s.row_max_overlap[i] = worst;
    }
}

using RowFn = void (*)(const Model&, State&, int, int);

struct KernelPair {
    RowFn pair = nullptr;
    RowFn wall = nullptr;
};

KernelPair select(const ContactModels& models) {
    KernelPair k;
    dispatch_law(models, [&](auto tag) {
        using Law = typename decltype(tag)::type;
        k.pair = &pair_batch<Law>;
        k.wall = &wall_batch<Law>;
    });
    return k;
}

// Rows per parallel chunk: fixed, so the work split never changes a result (each row is
// independent anyway) and threads get cache-friendly contiguous rows.
constexpr int kChunk = 64;

}  // namespace

void compute_pair_forces(const Model& m, State& s) {
    const RowFn fn = select(m.models).pair;
    const int chunks = (s.n + kChunk - 1) / kChunk;
#pragma omp parallel for schedule(static) if (s.n >= kParallelMinParticles)
    for (int c = 0; c < chunks; ++c) fn(m, s, c * kChunk, std::min(s.n, (c + 1) * kChunk));
}

void compute_wall_forces(const Model& m, State& s) {
    if (s.n_walls == 0) return;
    const RowFn fn = select(m.models).wall;
    const int chunks = (s.n + kChunk - 1) / kChunk;
#pragma omp parallel for schedule(static) if (s.n >= kParallelMinParticles)
    for (int c = 0; c < chunks; ++c) fn(m, s, c * kChunk, std::min(s.n, (c + 1) * kChunk));
}

void gather_forces(const Model& m, State& s) {
    const NeighborList& nl = s.nbr;
    const int nw = s.n_walls;
#pragma omp parallel for schedule(static) if (s.n >= kParallelMinParticles)
    for (int i = 0; i < s.n; ++i) {
        const double mi = s.body[i] < 0 ? s.mass[i] : 0.0;  // a clump gets M g (rigid_body.cpp)
        double fx = mi * m.gravity.x, fy = mi * m.gravity.y, fz = mi * m.gravity.z;
        double tx = 0, ty = 0, tz = 0;
        // Only touching entries carry results (contact_forces.h); skipping the others leaves
        // every sum as it would be with their zeros added.
        for (std::int64_t k = nl.start[i]; k < nl.start[i + 1]; ++k) {
            if (!nl.touching[k]) continue;
            fx += nl.fx[k];
            fy += nl.fy[k];
            fz += nl.fz[k];
            tx += nl.ti_x[k];
            ty += nl.ti_y[k];
            tz += nl.ti_z[k];
        }
        for (std::int64_t r = nl.rev_start[i]; r < nl.rev_start[i + 1]; ++r) {
            const std::int64_t k = nl.rev_entry[r];
            if (!nl.touching[k]) continue;
            fx -= nl.fx[k];
            fy -= nl.fy[k];
            fz -= nl.fz[k];
            tx += nl.tj_x[k];
            ty += nl.tj_y[k];
            tz += nl.tj_z[k];
        }
        const MeshContacts& mc = s.mesh;
        for (int c = 0; c < mc.count[i]; ++c) {
            const std::size_t slot = static_cast<std::size_t>(i) * mc.slots + c;
            fx += mc.fx[slot];
            fy += mc.fy[slot];
            fz += mc.fz[slot];
            tx += mc.tx[slot];
            ty += mc.ty[slot];
            tz += mc.tz[slot];
        }
        for (int w = 0; w < nw; ++w) {
            const std::int64_t slot = static_cast<std::int64_t>(i) * nw + w;
            if (!s.wall_touch[slot]) continue;
            fx += s.wall_fx[slot];
            fy += s.wall_fy[slot];
            fz += s.wall_fz[slot];
            tx += s.wall_tx[slot];
            ty += s.wall_ty[slot];
            tz += s.wall_tz[slot];
        }
        s.fx[i] = fx;
        s.fy[i] = fy;
        s.fz[i] = fz;
        s.tx[i] = tx;
        s.ty[i] = ty;
        s.tz[i] = tz;
    }
}

}  // namespace rheo
