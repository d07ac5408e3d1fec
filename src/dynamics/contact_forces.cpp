// contact_forces.cpp: see contact_forces.h. The batch loops are templates over the contact law;
// a table built from contact/registry.h picks the instantiation for the case's models.
#include "dynamics/contact_forces.h"

#include <omp.h>

#include <algorithm>
#include <cmath>

#include "contact/pair_law_x4.h"
#include "contact/registry.h"
#include "state/team_rows.h"

namespace rheo {

namespace {

// Rows [begin, end) of the half list.
// Starts particle i's row sum (State::pair_sum): its weight, as the gather would start it (a
// clump member's weight goes to its clump, rigid_body.cpp), and no torque.
inline double* start_row_sum(const Model& m, State& s, int i) {
    const double mi = s.body[i] < 0 ? s.mass[i] : 0.0;
    double* sum = s.pair_sum.data() + 6 * static_cast<std::size_t>(i);
    sum[0] = mi * m.gravity.x;
    sum[1] = mi * m.gravity.y;
    sum[2] = mi * m.gravity.z;
    sum[3] = sum[4] = sum[5] = 0.0;
    return sum;
}

// Adds a touching entry of i's row to i's row sum (in entry order: the gather's order).
inline void add_to_row_sum(double* sum, const Vec3& force, const Vec3& torque_i) {
    sum[0] += force.x;
    sum[1] += force.y;
    sum[2] += force.z;
    sum[3] += torque_i.x;
    sum[4] += torque_i.y;
    sum[5] += torque_i.z;
}

template <class Law>
void pair_batch(const Model& m, State& s, int begin, int end) {
    NeighborList& nl = s.nbr;
    const int stride = Law::kHistorySlots;
    const double range = m.interaction_range;
    const double dt = m.dt;
    for (int i = begin; i < end; ++i) {
        const double xi = s.x[i], yi = s.y[i], zi = s.z[i], ri = s.radius[i];
        double worst = 0.0;
        double* sum = start_row_sum(m, s, i);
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
            nl.set_result(k, res.force, res.torque_i, res.torque_j);
            add_to_row_sum(sum, res.force, res.torque_i);
        }
        s.row_max_overlap[i] = worst;
    }
}

// Reach test of particle (x, r) against analytic wall `wall`: false when out of reach (the
// common case), else the normal, the overlap and the wall velocity at the contact.
inline bool wall_reach(const Model& m, const Wall& wall, const Vec3& x, double ri, Vec3& n,
                       double& overlap, Vec3& v_wall) {
    if (wall.kind == WallKind::plane) {
        const double d = dot(x - wall.point, wall.normal);
        n = wall.normal;
        overlap = ri - d;
        v_wall = wall.velocity;
        return overlap > -m.interaction_range;
    }
    if (!(x.z >= wall.z_min && x.z <= wall.z_max)) return false;
    const double ex = x.x - wall.center_x, ey = x.y - wall.center_y;
    const double q = ex * ex + ey * ey;
    // Far inside the cylinder (rho below the reach `inner` by a millionth of it, and inner not
    // tiny, so the margin dwarfs any rounding of the test below): out of reach without the
    // square root; near the reach the test below decides exactly.
    const double inner = wall.radius - ri - m.interaction_range;
    if (inner > 1e-6 * wall.radius && q < 0.999998 * (inner * inner)) return false;
    const double rho = std::sqrt(q);
    if (!(rho > 0.0)) return false;
    overlap = ri + rho - wall.radius;
    if (!(overlap > -m.interaction_range)) return false;
    n = Vec3{-ex / rho, -ey / rho, 0.0};  // towards the axis
    v_wall = Vec3{};
    return true;
}

// Analytic walls for particles [begin, end).
template <class Law>
void wall_batch(const Model& m, State& s, int begin, int end) {
    const int stride = Law::kHistorySlots;
    const int nw = s.n_walls;
    const double dt = m.dt;
    for (int i = begin; i < end; ++i) {
        if (!s.wall_near[i]) continue;  // every slot clear, every wall out of reach
        const Vec3 x{s.x[i], s.y[i], s.z[i]};
        const double ri = s.radius[i];
        double worst = s.boundary_max_overlap[i];
        for (int w = 0; w < nw; ++w) {
            const Wall& wall = m.walls[w];
            const std::int64_t slot = static_cast<std::int64_t>(i) * nw + w;
            double* hist = s.wall_hist.data() + slot * stride;
            Vec3 n, v_wall;
            double overlap = 0.0;
            if (!wall_reach(m, wall, x, ri, n, overlap, v_wall)) {
                for (int h = 0; h < stride; ++h) hist[h] = 0.0;
                s.wall_touch[slot] = 0;  // results are not read (gather)
                continue;
            }
            ContactGeometry g;
            g.n = n;
            g.overlap = overlap;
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
            ContactResult res;
            const bool touching =
                Law::evaluate(m.pair(s.material[i], wall.material), g, dt, hist, res);
            if (g.overlap > 0.0) worst = std::max(worst, g.overlap / ri);
            s.wall_touch[slot] = touching ? 1 : 0;
            if (!touching) continue;
            s.wall_fx[slot] = res.force.x;
            s.wall_fy[slot] = res.force.y;
            s.wall_fz[slot] = res.force.z;
            s.wall_tx[slot] = res.torque_i.x;
            s.wall_ty[slot] = res.torque_i.y;
            s.wall_tz[slot] = res.torque_i.z;
        }
        s.boundary_max_overlap[i] = worst;
    }
}

// The material-pair parameters of four lanes. All four lanes share one material pair in the
// common case: its lane form is then kept between calls.
struct ParamsCache {
    const PairParams* cached = nullptr;
    PairParamsX4 cached_lanes;
    PairParamsX4 mixed;

    RHEO_SIMD_INLINE const PairParamsX4& lanes(const PairParams* const pp[kLanes]) {
        if (pp[0] == pp[1] && pp[0] == pp[2] && pp[0] == pp[3]) {
            if (pp[0] != cached) {
                cached_lanes = PairParamsX4::from(pp);
                cached = pp[0];
            }
            return cached_lanes;
        }
        mixed = PairParamsX4::from(pp);
        return mixed;
    }
};

// Rows [begin, end) of the half list, four contacts at a time (contact/pair_law_x4.h): the
// reach test as pair_batch, then the in-reach entries are queued across rows and evaluated in
// groups of four lanes; each entry gets exactly pair_batch's results. Forced inline into the
// AVX2 entry point below (on plain SSE2 the four lanes are slower than the scalar kernel).
template <class Law>
RHEO_SIMD_INLINE void pair_batch_x4(const Model& m, State& s, int begin, int end) {
    using X4 = PairLawX4<Law>;
    static_assert(X4::kHistorySlots == Law::kHistorySlots);
    constexpr int stride = Law::kHistorySlots;
    NeighborList& nl = s.nbr;
    const double range = m.interaction_range;
    const double dt = m.dt;
    std::int64_t lane_k[kLanes];
    int lane_i[kLanes], lane_j[kLanes];
    double lane_dx[kLanes], lane_dy[kLanes], lane_dz[kLanes], lane_r2[kLanes];
    int queued = 0;
    ParamsCache params;

    // Evaluates the `count` queued entries (idle lanes repeat lane 0 and are not stored).
    const auto evaluate_queued = [&](int count) __attribute__((always_inline)) {
        PairInputX4 in;
        const PairParams* pp[kLanes];
        V4 hist_t, hist_r;
        for (int l = 0; l < kLanes; ++l) {
            const int q = l < count ? l : 0;
            const int i = lane_i[q], j = lane_j[q];
            set_lane(in.d, l, lane_dx[q], lane_dy[q], lane_dz[q]);
            in.r2[l] = lane_r2[q];
            in.r_i[l] = s.radius[i];
            in.r_j[l] = s.radius[j];
            in.m_i[l] = s.mass[i];
            in.m_j[l] = s.mass[j];
            set_lane(in.v_rel, l, s.vx[i] - s.vx[j], s.vy[i] - s.vy[j], s.vz[i] - s.vz[j]);
            set_lane(in.w_i, l, s.wx[i], s.wy[i], s.wz[i]);
            set_lane(in.w_j, l, s.wx[j], s.wy[j], s.wz[j]);
            const double* h = nl.hist.data() + lane_k[q] * stride;
            set_lane(hist_t, l, h[0], h[1], h[2]);
            set_lane(hist_r, l, h[3], h[4], h[5]);
            pp[l] = &m.pair(s.material[i], s.material[j]);
        }
        PairOutputX4 out;
        X4::evaluate(params.lanes(pp), in, dt, hist_t, hist_r, out);
        for (int l = 0; l < count; ++l) {
            const std::int64_t k = lane_k[l];
            double* h = nl.hist.data() + k * stride;
            get_lane(hist_t, l, h);
            get_lane(hist_r, l, h + 3);
            const bool touching = out.touching[l] != 0;
            nl.touching[k] = touching ? 1 : 0;
            if (!touching) continue;
            const int i = lane_i[l];
            const double worst = out.overlap[l] / std::min(in.r_i[l], in.r_j[l]);
            s.row_max_overlap[i] = std::max(s.row_max_overlap[i], worst);
            const Vec3 force{out.force.x[l], out.force.y[l], out.force.z[l]};
            const Vec3 torque_i{out.torque_i.x[l], out.torque_i.y[l], out.torque_i.z[l]};
            nl.set_result(k, force, torque_i, {out.torque_j.x[l], out.torque_j.y[l], out.torque_j.z[l]});
            // Queued in entry order, evaluated in lane order: row i's sum in entry order.
            add_to_row_sum(s.pair_sum.data() + 6 * static_cast<std::size_t>(i), force, torque_i);
        }
    };

    for (int i = begin; i < end; ++i) {
        const double xi = s.x[i], yi = s.y[i], zi = s.z[i], ri = s.radius[i];
        s.row_max_overlap[i] = 0.0;
        start_row_sum(m, s, i);
        for (std::int64_t k = nl.start[i]; k < nl.start[i + 1]; ++k) {
            const int j = nl.j[k];
            const double dx = xi - s.x[j], dy = yi - s.y[j], dz = zi - s.z[j];
            const double r2 = dx * dx + dy * dy + dz * dz;
            const double rsum = ri + s.radius[j];
            const double reach = rsum + range;
            if (!(r2 < reach * reach && r2 > 0.0)) {  // the common case: out of reach
                double* hist = nl.hist.data() + k * stride;
                for (int h = 0; h < stride; ++h) hist[h] = 0.0;
                nl.touching[k] = 0;
                continue;
            }
            lane_k[queued] = k;
            lane_i[queued] = i;
            lane_j[queued] = j;
            lane_dx[queued] = dx;
            lane_dy[queued] = dy;
            lane_dz[queued] = dz;
            lane_r2[queued] = r2;
            if (++queued == kLanes) {
                evaluate_queued(kLanes);
                queued = 0;
            }
        }
    }
    if (queued > 0) evaluate_queued(queued);
}

// Analytic walls for particles [begin, end), four contacts at a time (contact/pair_law_x4.h):
// the reach test as wall_batch, the candidates queued and evaluated in groups of four lanes;
// each (particle, wall) slot gets exactly wall_batch's results.
template <class Law>
RHEO_SIMD_INLINE void wall_batch_x4(const Model& m, State& s, int begin, int end) {
    using X4 = PairLawX4<Law>;
    constexpr int stride = Law::kHistorySlots;
    const int nw = s.n_walls;
    const double dt = m.dt;
    std::int64_t lane_slot[kLanes];
    int lane_i[kLanes], lane_w[kLanes];
    Vec3 lane_n[kLanes], lane_v_wall[kLanes];
    double lane_overlap[kLanes];
    int queued = 0;
    ParamsCache params;

    const auto evaluate_queued = [&](int count) __attribute__((always_inline)) {
        LawInputX4 g;
        const PairParams* pp[kLanes];
        V4 hist_t, hist_r;
        for (int l = 0; l < kLanes; ++l) {
            const int q = l < count ? l : 0;  // idle lanes repeat lane 0 and are not stored
            const int i = lane_i[q];
            set_lane(g.n, l, lane_n[q].x, lane_n[q].y, lane_n[q].z);
            g.overlap[l] = lane_overlap[q];
            g.r_i[l] = s.radius[i];
            g.r_j[l] = 0.0;
            g.r_eff[l] = s.radius[i];
            g.m_eff[l] = s.mass[i];
            const Vec3& vw = lane_v_wall[q];
            set_lane(g.v_rel, l, s.vx[i] - vw.x, s.vy[i] - vw.y, s.vz[i] - vw.z);
            set_lane(g.w_i, l, s.wx[i], s.wy[i], s.wz[i]);
            set_lane(g.w_j, l, 0.0, 0.0, 0.0);
            const double* h = s.wall_hist.data() + lane_slot[q] * stride;
            set_lane(hist_t, l, h[0], h[1], h[2]);
            set_lane(hist_r, l, h[3], h[4], h[5]);
            pp[l] = &m.pair(s.material[i], m.walls[lane_w[q]].material);
        }
        PairOutputX4 out;
        X4::evaluate_wall(params.lanes(pp), g, dt, hist_t, hist_r, out);
        for (int l = 0; l < count; ++l) {
            const std::int64_t slot = lane_slot[l];
            double* h = s.wall_hist.data() + slot * stride;
            get_lane(hist_t, l, h);
            get_lane(hist_r, l, h + 3);
            const bool touching = out.touching[l] != 0;
            s.wall_touch[slot] = touching ? 1 : 0;
            if (!touching) continue;
            const int i = lane_i[l];
            s.boundary_max_overlap[i] = std::max(s.boundary_max_overlap[i], out.overlap[l] / g.r_i[l]);
            s.wall_fx[slot] = out.force.x[l];
            s.wall_fy[slot] = out.force.y[l];
            s.wall_fz[slot] = out.force.z[l];
            s.wall_tx[slot] = out.torque_i.x[l];
            s.wall_ty[slot] = out.torque_i.y[l];
            s.wall_tz[slot] = out.torque_i.z[l];
        }
    };

    for (int i = begin; i < end; ++i) {
        if (!s.wall_near[i]) continue;  // every slot clear, every wall out of reach
        const Vec3 x{s.x[i], s.y[i], s.z[i]};
        const double ri = s.radius[i];
        for (int w = 0; w < nw; ++w) {
            const std::int64_t slot = static_cast<std::int64_t>(i) * nw + w;
            Vec3 n, v_wall;
            double overlap = 0.0;
            if (!wall_reach(m, m.walls[w], x, ri, n, overlap, v_wall)) {
                double* hist = s.wall_hist.data() + slot * stride;
                for (int h = 0; h < stride; ++h) hist[h] = 0.0;
                s.wall_touch[slot] = 0;
                continue;
            }
            lane_slot[queued] = slot;
            lane_i[queued] = i;
            lane_w[queued] = w;
            lane_n[queued] = n;
            lane_v_wall[queued] = v_wall;
            lane_overlap[queued] = overlap;
            if (++queued == kLanes) {
                evaluate_queued(kLanes);
                queued = 0;
            }
        }
    }
    if (queued > 0) evaluate_queued(queued);
}

// The AVX2 entry points: the four-lane batches compiled for AVX2, chosen at run time.
template <class Law>
__attribute__((target("avx2"))) void pair_batch_avx2(const Model& m, State& s, int begin, int end) {
    pair_batch_x4<Law>(m, s, begin, end);
}

template <class Law>
__attribute__((target("avx2"))) void wall_batch_avx2(const Model& m, State& s, int begin, int end) {
    wall_batch_x4<Law>(m, s, begin, end);
}

bool cpu_has_avx2() {
    static const bool has = __builtin_cpu_supports("avx2");
    return has;
}

using RowFn = void (*)(const Model&, State&, int, int);

struct KernelPair {
    RowFn pair = nullptr;
    RowFn wall = nullptr;
};

KernelPair select(const Model& m) {
    KernelPair k;
    dispatch_law(m.models, [&](auto tag) {
        using Law = typename decltype(tag)::type;
        k.pair = &pair_batch<Law>;
        k.wall = &wall_batch<Law>;
        if constexpr (PairLawX4<Law>::kAvailable) {
            if (m.simd && cpu_has_avx2()) {
                k.pair = &pair_batch_avx2<Law>;
                k.wall = &wall_batch_avx2<Law>;
            }
        }
    });
    return k;
}


}  // namespace

void compute_pair_forces(const Model& m, State& s, int begin, int end) {
    // Each row is evaluated by one thread, whatever the split: the same bits for any thread count.
    select(m).pair(m, s, begin, end);
}

const char* pair_kernel_name(const Model& m) {
    const RowFn fn = select(m).pair;
    const char* name = "scalar";
    dispatch_law(m.models, [&](auto tag) {
        using Law = typename decltype(tag)::type;
        if constexpr (PairLawX4<Law>::kAvailable) {
            if (fn == &pair_batch_avx2<Law>) name = "avx2 x4";
        }
    });
    return name;
}

void compute_wall_forces(const Model& m, State& s, int begin, int end) {
    std::fill(s.boundary_max_overlap.begin() + begin, s.boundary_max_overlap.begin() + end, 0.0);
    if (s.n_walls == 0) return;
    select(m).wall(m, s, begin, end);
}

void mark_particles_near_walls(const Model& m, State& s) {
    const int nw = s.n_walls;
    const int stride = m.history_stride;
    // A particle moves at most skin/2 between builds (flag_stale_neighbor_list), and the walls
    // do not move: beyond reach + skin now, a wall stays out of reach until the next build.
    const double margin = m.interaction_range + m.skin;
#pragma omp for schedule(static)
    for (int i = 0; i < s.n; ++i) {
        const Vec3 x{s.x[i], s.y[i], s.z[i]};
        const double r = s.radius[i] + margin;
        bool near = false;
        for (int w = 0; w < nw && !near; ++w) {
            const Wall& wall = m.walls[w];
            if (wall.kind == WallKind::plane) {
                near = dot(x - wall.point, wall.normal) < r;
            } else {
                const double ex = x.x - wall.center_x, ey = x.y - wall.center_y;
                const double inner = wall.radius - r;
                near = x.z >= wall.z_min - margin && x.z <= wall.z_max + margin &&
                       (inner <= 0.0 || ex * ex + ey * ey > inner * inner);
            }
        }
        if (!near && s.wall_near[i]) {  // clear its slots, as the wall pass would each step
            const std::size_t first = static_cast<std::size_t>(i) * nw;
            std::fill_n(s.wall_hist.begin() + static_cast<std::ptrdiff_t>(first * stride), nw * stride, 0.0);
            std::fill_n(s.wall_touch.begin() + static_cast<std::ptrdiff_t>(first), nw, 0);
        }
        s.wall_near[i] = near ? 1 : 0;
    }
}

void gather_forces(State& s, int begin, int end) {
    const NeighborList& nl = s.nbr;
    const int nw = s.n_walls;
    for (int i = begin; i < end; ++i) {
        // Weight and own row, summed by the pair pass in entry order (only touching entries
        // carry results: skipping the others leaves every sum as it would be with their zeros
        // added), then the transposed entries, mesh contacts and walls.
        const double* own = s.pair_sum.data() + 6 * static_cast<std::size_t>(i);
        double fx = own[0], fy = own[1], fz = own[2];
        double tx = own[3], ty = own[4], tz = own[5];
        for (std::int64_t r = nl.rev_start[i]; r < nl.rev_start[i + 1]; ++r) {
            const std::int64_t k = nl.rev_entry[r];
            if (!nl.touching[k]) continue;
            const double* f = nl.result_of(k) + NeighborList::kForce;
            const double* t = nl.result_of(k) + NeighborList::kTorqueJ;
            fx -= f[0];
            fy -= f[1];
            fz -= f[2];
            tx += t[0];
            ty += t[1];
            tz += t[2];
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
        for (int w = 0; w < nw && s.wall_near[i]; ++w) {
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
