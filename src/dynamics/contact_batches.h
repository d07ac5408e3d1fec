// contact_batches.h: the batch functions of the pair and wall force stages, templates over the
// contact law (contact/contact_law.h).
//
//   pair_batch<Law>, wall_batch<Law>            scalar: each in-reach candidate through
//                                               Law::evaluate at once;
//   pair_batch_avx2<Law>, wall_batch_avx2<Law>  four lanes (contact/pair_law_lanes.h, where
//                                               PairLawLanes<Law>::kAvailable), compiled for AVX2;
//   pair_batch_avx512_x8<Law>, wall_...         eight lanes, compiled for AVX-512 (GCC builds);
//   pair_batch_avx512_x4<Law>, wall_...         four lanes compiled for AVX-512 (measured in
//                                               docs/performance.md, not chosen by default);
// each over rows [begin, end) with the signature of LawKernels (dynamics/law_kernels.h).
// dynamics/contact_forces.cpp instantiates them for the built-in combinations and picks one per
// call; dynamics/register_contact_law.h for a law registered at run time. Same bits either way.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include "contact/pair_law_lanes.h"
#include "core/vec3_columns.h"
#include "dynamics/law_kernels.h"
#include "model/model.h"
#include "state/state.h"

namespace rheo::batches {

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

// ---- The walk that the batches (pair and wall, scalar and lanes) share.
//
// A Source is what the rows meet: the entries of their half-list rows (PairSource) or the
// analytic walls (WallSource). For each row start_row says whether anything can be in reach
// (and starts the row's sums), the candidates c are [first(i), last(i)), reach tests one and
// fills its Candidate, clear(i, c) zeroes the history of one out of reach (the common case) and marks
// it not touching (its results are not read: the gather skips it). The in-reach candidates go,
// in row and candidate order, to an evaluator: a scalar one evaluates each at once, a lane
// one (LaneQueue) queues them across rows and evaluates them four or eight at a time; each entry or slot
// gets the same results either way.
template <class Source, class Eval>
RHEO_SIMD_INLINE void walk_rows(Source& src, Eval& eval, int begin, int end) {
    for (int i = begin; i < end; ++i) {
        if (!src.start_row(i)) continue;
        const auto last = src.last(i);
        for (auto c = src.first(i); c < last; ++c) {
            typename Source::Candidate cand;
            if (src.reach(i, c, cand)) {
                eval.add(cand);
            } else {
                src.clear(i, c);
            }
        }
    }
    eval.finish();
}

// The pair entries of rows of the half list. A row starts its sum (start_row_sum) and its
// deepest overlap at zero.
struct PairSource {
    struct Candidate {
        std::int64_t k;
        int i, j;
        double dx, dy, dz, r2;
    };
    const Model& m;
    State& s;
    const int stride;
    // Locals, not loads through s: the char stores of clear() may alias any memory, so the
    // columns' addresses would be read again after each of them.
    const double range = m.interaction_range;
    const double* const x = s.x.data();
    const double* const y = s.y.data();
    const double* const z = s.z.data();
    const double* const radius = s.radius.data();
    const int* const partner = s.nbr.j.data();
    double* const hist = s.nbr.hist.data();
    char* const touching = s.nbr.touching.data();
    double xi = 0, yi = 0, zi = 0, ri = 0;

    RHEO_SIMD_INLINE bool start_row(int i) {
        xi = x[i], yi = y[i], zi = z[i], ri = radius[i];
        s.row_max_overlap[i] = 0.0;
        start_row_sum(m, s, i);
        return true;
    }
    RHEO_SIMD_INLINE std::int64_t first(int i) const { return s.nbr.start[i]; }
    RHEO_SIMD_INLINE std::int64_t last(int i) const { return s.nbr.start[i + 1]; }
    RHEO_SIMD_INLINE bool reach(int i, std::int64_t k, Candidate& c) const {
        const int j = partner[k];
        const double dx = xi - x[j], dy = yi - y[j], dz = zi - z[j];
        const double r2 = dx * dx + dy * dy + dz * dz;
        const double reach = ri + radius[j] + range;
        if (!(r2 < reach * reach && r2 > 0.0)) return false;
        c = Candidate{k, i, j, dx, dy, dz, r2};
        return true;
    }
    RHEO_SIMD_INLINE void clear(int, std::int64_t k) const {
        double* h = hist + k * stride;
        for (int q = 0; q < stride; ++q) h[q] = 0.0;
        touching[k] = 0;
    }
};

// The analytic walls of the rows near one (State::wall_near; the others have every slot clear
// and every wall out of reach). A candidate is a (particle, wall) slot.
struct WallSource {
    struct Candidate {
        std::int64_t slot;
        int i, w;
        Vec3 n, v_wall;
        double overlap;
    };
    const Model& m;
    State& s;
    const int stride;
    Vec3 x{};
    double ri = 0;

    RHEO_SIMD_INLINE bool start_row(int i) {
        if (!s.wall_near[i]) return false;
        x = Vec3{s.x[i], s.y[i], s.z[i]};
        ri = s.radius[i];
        return true;
    }
    RHEO_SIMD_INLINE int first(int) const { return 0; }
    RHEO_SIMD_INLINE int last(int) const { return s.n_walls; }
    RHEO_SIMD_INLINE bool reach(int i, int w, Candidate& c) const {
        c.slot = static_cast<std::int64_t>(i) * s.n_walls + w;
        c.i = i;
        c.w = w;
        c.overlap = 0.0;
        return wall_reach(m, m.walls[w], x, ri, c.n, c.overlap, c.v_wall);
    }
    RHEO_SIMD_INLINE void clear(int i, int w) const {
        const std::int64_t slot = static_cast<std::int64_t>(i) * s.n_walls + w;
        double* hist = s.wall_hist.data() + slot * stride;
        for (int h = 0; h < stride; ++h) hist[h] = 0.0;
        s.wall_touch[slot] = 0;
    }
};

// A touching pair entry's results: the entry's record and row i's sum (in entry order).
RHEO_SIMD_INLINE void store_pair_result(State& s, std::int64_t k, int i, const Vec3& force, const Vec3& torque_i,
                                        const Vec3& torque_j) {
    s.nbr.set_result(k, force, torque_i, torque_j);
    add_to_row_sum(s.pair_sum.data() + 6 * static_cast<std::size_t>(i), force, torque_i);
}

// A touching wall slot's results.
RHEO_SIMD_INLINE void store_wall_result(State& s, std::int64_t slot, const Vec3& force, const Vec3& torque_i) {
    set_vec3(s.wall_fx, s.wall_fy, s.wall_fz, slot, force);
    set_vec3(s.wall_tx, s.wall_ty, s.wall_tz, slot, torque_i);
}

// Scalar evaluators: each in-reach candidate through Law::evaluate at once.
template <class Law>
struct ScalarPairEval {
    const Model& m;
    State& s;
    void add(const PairSource::Candidate& c) {
        const int i = c.i, j = c.j;
        const double r = std::sqrt(c.r2);
        ContactGeometry g;
        g.n = Vec3{c.dx, c.dy, c.dz} / r;
        g.r_i = s.radius[i];
        g.r_j = s.radius[j];
        const double rsum = g.r_i + g.r_j;
        g.overlap = rsum - r;
        g.r_eff = g.r_i * g.r_j / rsum;
        g.m_i = s.mass[i];
        g.m_j = s.mass[j];
        g.m_eff = g.m_i * g.m_j / (g.m_i + g.m_j);
        g.v_rel = {s.vx[i] - s.vx[j], s.vy[i] - s.vy[j], s.vz[i] - s.vz[j]};
        g.w_i = {s.wx[i], s.wy[i], s.wz[i]};
        g.w_j = {s.wx[j], s.wy[j], s.wz[j]};
        g.wall = false;
        double* hist = s.nbr.hist.data() + c.k * Law::kHistorySlots;
        ContactResult res;
        const bool touching = Law::evaluate(m.pair(s.material[i], s.material[j]), g, m.dt, hist, res);
        if (g.overlap > 0.0)
            s.row_max_overlap[i] = std::max(s.row_max_overlap[i], g.overlap / std::min(g.r_i, g.r_j));
        s.nbr.touching[c.k] = touching ? 1 : 0;
        if (touching) store_pair_result(s, c.k, i, res.force, res.torque_i, res.torque_j);
    }
    void finish() {}
};

template <class Law>
struct ScalarWallEval {
    const Model& m;
    State& s;
    void add(const WallSource::Candidate& c) {
        const int i = c.i;
        ContactGeometry g;
        g.n = c.n;
        g.overlap = c.overlap;
        g.r_i = s.radius[i];
        g.r_j = 0.0;
        g.r_eff = g.r_i;
        g.m_i = s.mass[i];
        g.m_j = 0.0;
        g.m_eff = g.m_i;
        g.v_rel = Vec3{s.vx[i], s.vy[i], s.vz[i]} - c.v_wall;
        g.w_i = {s.wx[i], s.wy[i], s.wz[i]};
        g.w_j = {};
        g.wall = true;
        double* hist = s.wall_hist.data() + c.slot * Law::kHistorySlots;
        ContactResult res;
        const bool touching = Law::evaluate(m.pair(s.material[i], m.walls[c.w].material), g, m.dt, hist, res);
        if (g.overlap > 0.0) s.boundary_max_overlap[i] = std::max(s.boundary_max_overlap[i], g.overlap / g.r_i);
        s.wall_touch[c.slot] = touching ? 1 : 0;
        if (touching) store_wall_result(s, c.slot, res.force, res.torque_i);
    }
    void finish() {}
};

template <class Law>
void pair_batch(const Model& m, State& s, int begin, int end) {
    PairSource src{m, s, Law::kHistorySlots};
    ScalarPairEval<Law> eval{m, s};
    walk_rows(src, eval, begin, end);
}

template <class Law>
void wall_batch(const Model& m, State& s, int begin, int end) {
    WallSource src{m, s, Law::kHistorySlots};
    ScalarWallEval<Law> eval{m, s};
    walk_rows(src, eval, begin, end);
}

// The material-pair parameters of W lanes. All lanes share one material pair in the common
// case: its lane form is then kept between calls.
template <int W>
struct ParamsCache {
    const PairParams* cached = nullptr;
    PairParamsLanes<W> cached_lanes;
    PairParamsLanes<W> mixed;

    RHEO_SIMD_INLINE const PairParamsLanes<W>& lanes(const PairParams* const pp[W]) {
        bool shared = true;
        for (int l = 1; l < W; ++l) shared = shared && pp[l] == pp[0];
        if (shared) {
            if (pp[0] != cached) {
                cached_lanes = PairParamsLanes<W>::from(pp);
                cached = pp[0];
            }
            return cached_lanes;
        }
        mixed = PairParamsLanes<W>::from(pp);
        return mixed;
    }
};

// A lane's tangential and rolling history out (in: gather_rows of the lanes' slots).
template <int W>
RHEO_SIMD_INLINE void store_history(const VecLanes<W>& hist_t, const VecLanes<W>& hist_r, int l, double* h) {
    get_lane(hist_t, l, h);
    get_lane(hist_r, l, h + 3);
}

template <int W>
RHEO_SIMD_INLINE Vec3 lane_of(const VecLanes<W>& v, int l) {
    return Vec3{v.x[l], v.y[l], v.z[l]};
}

// The instruction set a lane kernel is compiled for (its entry points' target).
enum class LaneIsa { avx2, avx512 };

// The lane evaluator (contact/pair_law_lanes.h): the in-reach candidates are queued across rows
// and evaluated in groups of W = Lanes::kWidth lanes (idle lanes of the last group repeat lane 0
// and are not stored). Lanes says what a candidate is: its Queue holds W candidates as a
// structure of arrays (put(l, c) and get(l) write and read lane l), so that the kernel's inputs
// are read as whole lane values (load(q, in), with gather for the particles' columns);
// history(q, l) and touch(q, l) are lane l's history and touching flag, pair(q, l) its material
// pair, evaluate(params, in, hist_t, hist_r, out) is the kernel and store(q, l, in, out) keeps the
// results of a touching lane. add and finish are forced inline into the AVX2 / AVX-512 entry
// points below (on plain SSE2 the four lanes are slower than the scalar kernel); evaluate, the
// kernel and its loads and stores, is one direct call per group, itself compiled for the
// entry point's target Isa (LaneQueue is only used there): inline, the kernel's use of every
// vector register pushed the row walk's own values (the row's centre and radius, the columns'
// addresses) to the stack, reloaded at every entry of the row (docs/performance.md, 2026-12-25:
// -8 % instructions in the pair batch).
template <class Lanes, LaneIsa Isa>
struct LaneQueue {
    static constexpr int W = Lanes::kWidth;
    Lanes lanes;
    ParamsCache<W> params{};
    typename Lanes::Queue queue{};
    int queued = 0;

    RHEO_SIMD_INLINE void add(const typename Lanes::Candidate& c) {
        queue.put(queued, c);
        if (++queued == W) {
            evaluate(W);
            queued = 0;
        }
    }
    RHEO_SIMD_INLINE void finish() {
        if (queued == 0) return;
        const auto first = queue.get(0);
        for (int l = queued; l < W; ++l) queue.put(l, first);
        evaluate(queued);
    }
    RHEO_SIMD_INLINE void evaluate(int count) {
        if constexpr (Isa == LaneIsa::avx2) evaluate_avx2(count);
#if RHEO_HAVE_AVX512_KERNELS
        else evaluate_avx512(count);
#endif
    }
    __attribute__((noinline, target("avx2"))) void evaluate_avx2(int count) { evaluate_group(count); }
#if RHEO_HAVE_AVX512_KERNELS
    __attribute__((noinline, target(RHEO_AVX512_TARGET))) void evaluate_avx512(int count) { evaluate_group(count); }
#endif
    RHEO_SIMD_INLINE void evaluate_group(int count) {  // see above
        double* hist[W];
        const PairParams* pp[W];
        for (int l = 0; l < W; ++l) {
            hist[l] = lanes.history(queue, l);
            pp[l] = &lanes.pair(queue, l);
        }
        typename Lanes::Input in;
        lanes.load(queue, in);
        VecLanes<W> hist_t = gather_rows<W>(hist, 0), hist_r = gather_rows<W>(hist, 3);
        PairOutputLanes<W> out;
        lanes.evaluate(params.lanes(pp), in, hist_t, hist_r, out);
        for (int l = 0; l < count; ++l) {
            store_history(hist_t, hist_r, l, hist[l]);
            const bool touching = out.touching[l] != 0;
            lanes.touch(queue, l) = touching ? 1 : 0;
            if (touching) lanes.store(queue, l, in, out);
        }
    }
};

// The indices of W queued candidates, lane by lane: the particle, what it meets (a particle or
// a wall) and the list entry or wall slot. The last member of each lane type's Queue, after the
// vectors: with the indices first GCC spent two more address computations per queued candidate
// (the layout decides; docs/performance.md).
template <int W>
struct LaneIds {
    int i[W], other[W];
    std::int64_t slot[W];

    RHEO_SIMD_INLINE void put(int l, std::int64_t slot_l, int i_l, int other_l) {
        slot[l] = slot_l;
        i[l] = i_l;
        other[l] = other_l;
    }
};

template <class Law, int Width>
struct PairLanes {
    static constexpr int kWidth = Width;
    using X = PairLawLanes<Law>;
    using Candidate = PairSource::Candidate;
    using Input = PairInputLanes<Width>;
    using D = DoubleLanes<Width>;
    using V = VecLanes<Width>;
    static_assert(X::kHistorySlots == Law::kHistorySlots);
    const Model& m;
    State& s;

    struct Queue {
        D dx, dy, dz, r2;
        LaneIds<Width> ids;  // entry k, particles i and j

        RHEO_SIMD_INLINE void put(int l, const Candidate& c) {
            dx[l] = c.dx;
            dy[l] = c.dy;
            dz[l] = c.dz;
            r2[l] = c.r2;
            ids.put(l, c.k, c.i, c.j);
        }
        RHEO_SIMD_INLINE Candidate get(int l) const {
            return {ids.slot[l], ids.i[l], ids.other[l], dx[l], dy[l], dz[l], r2[l]};
        }
    };

    RHEO_SIMD_INLINE void load(const Queue& q, Input& in) const {
        constexpr int W = Width;
        in.d = V{q.dx, q.dy, q.dz};
        in.r2 = q.r2;
        in.r_i = gather<W>(s.radius.data(), q.ids.i);
        in.r_j = gather<W>(s.radius.data(), q.ids.other);
        in.m_i = gather<W>(s.mass.data(), q.ids.i);
        in.m_j = gather<W>(s.mass.data(), q.ids.other);
        // Lane by lane the scalar kernels' v_i - v_j.
        in.v_rel = gather<W>(s.vx.data(), s.vy.data(), s.vz.data(), q.ids.i) -
                   gather<W>(s.vx.data(), s.vy.data(), s.vz.data(), q.ids.other);
        in.w_i = gather<W>(s.wx.data(), s.wy.data(), s.wz.data(), q.ids.i);
        in.w_j = gather<W>(s.wx.data(), s.wy.data(), s.wz.data(), q.ids.other);
    }
    RHEO_SIMD_INLINE double* history(const Queue& q, int l) const {
        return s.nbr.hist.data() + q.ids.slot[l] * Law::kHistorySlots;
    }
    RHEO_SIMD_INLINE auto& touch(const Queue& q, int l) const { return s.nbr.touching[q.ids.slot[l]]; }
    RHEO_SIMD_INLINE const PairParams& pair(const Queue& q, int l) const {
        return m.pair(s.material[q.ids.i[l]], s.material[q.ids.other[l]]);
    }
    RHEO_SIMD_INLINE void evaluate(const PairParamsLanes<Width>& p, const Input& in, V& hist_t, V& hist_r,
                                   PairOutputLanes<Width>& out) const {
        X::evaluate(p, in, m.dt, hist_t, hist_r, out);
    }
    RHEO_SIMD_INLINE void store(const Queue& q, int l, const Input& in, const PairOutputLanes<Width>& out) const {
        const int i = q.ids.i[l];
        const double worst = out.overlap[l] / std::min(in.r_i[l], in.r_j[l]);
        s.row_max_overlap[i] = std::max(s.row_max_overlap[i], worst);
        store_pair_result(s, q.ids.slot[l], i, lane_of(out.force, l), lane_of(out.torque_i, l), lane_of(out.torque_j, l));
    }
};

template <class Law, int Width>
struct WallLanes {
    static constexpr int kWidth = Width;
    using X = PairLawLanes<Law>;
    using Candidate = WallSource::Candidate;
    using Input = LawInputLanes<Width>;
    using D = DoubleLanes<Width>;
    using V = VecLanes<Width>;
    const Model& m;
    State& s;

    struct Queue {
        V n, v_wall;
        D overlap;
        LaneIds<Width> ids;  // slot, particle i, wall w

        RHEO_SIMD_INLINE void put(int l, const Candidate& c) {
            ids.put(l, c.slot, c.i, c.w);
            set_lane(n, l, c.n.x, c.n.y, c.n.z);
            set_lane(v_wall, l, c.v_wall.x, c.v_wall.y, c.v_wall.z);
            overlap[l] = c.overlap;
        }
        RHEO_SIMD_INLINE Candidate get(int l) const {
            return {ids.slot[l], ids.i[l], ids.other[l], lane_of(n, l), lane_of(v_wall, l), overlap[l]};
        }
    };

    RHEO_SIMD_INLINE void load(const Queue& q, Input& g) const {
        constexpr int W = Width;
        g.n = q.n;
        g.overlap = q.overlap;
        g.r_i = gather<W>(s.radius.data(), q.ids.i);
        g.r_j = splat<W>(0.0);
        g.r_eff = g.r_i;
        g.m_eff = gather<W>(s.mass.data(), q.ids.i);
        // Lane by lane the scalar wall stage's v_i - v_wall.
        g.v_rel = gather<W>(s.vx.data(), s.vy.data(), s.vz.data(), q.ids.i) - q.v_wall;
        g.w_i = gather<W>(s.wx.data(), s.wy.data(), s.wz.data(), q.ids.i);
        g.w_j = zero_lanes<W>();
    }
    RHEO_SIMD_INLINE double* history(const Queue& q, int l) const {
        return s.wall_hist.data() + q.ids.slot[l] * Law::kHistorySlots;
    }
    RHEO_SIMD_INLINE auto& touch(const Queue& q, int l) const { return s.wall_touch[q.ids.slot[l]]; }
    RHEO_SIMD_INLINE const PairParams& pair(const Queue& q, int l) const {
        return m.pair(s.material[q.ids.i[l]], m.walls[q.ids.other[l]].material);
    }
    RHEO_SIMD_INLINE void evaluate(const PairParamsLanes<Width>& p, const Input& g, V& hist_t, V& hist_r,
                                   PairOutputLanes<Width>& out) const {
        X::evaluate_wall(p, g, m.dt, hist_t, hist_r, out);
    }
    RHEO_SIMD_INLINE void store(const Queue& q, int l, const Input& g, const PairOutputLanes<Width>& out) const {
        const int i = q.ids.i[l];
        s.boundary_max_overlap[i] = std::max(s.boundary_max_overlap[i], out.overlap[l] / g.r_i[l]);
        store_wall_result(s, q.ids.slot[l], lane_of(out.force, l), lane_of(out.torque_i, l));
    }
};

template <class Law, int W, LaneIsa Isa>
RHEO_SIMD_INLINE void pair_batch_lanes(const Model& m, State& s, int begin, int end) {
    PairSource src{m, s, Law::kHistorySlots};
    LaneQueue<PairLanes<Law, W>, Isa> eval{{m, s}};
    walk_rows(src, eval, begin, end);
}

template <class Law, int W, LaneIsa Isa>
RHEO_SIMD_INLINE void wall_batch_lanes(const Model& m, State& s, int begin, int end) {
    WallSource src{m, s, Law::kHistorySlots};
    LaneQueue<WallLanes<Law, W>, Isa> eval{{m, s}};
    walk_rows(src, eval, begin, end);
}

// The AVX2 entry points: the four-lane batches compiled for AVX2, chosen at run time.
template <class Law>
__attribute__((target("avx2"))) void pair_batch_avx2(const Model& m, State& s, int begin, int end) {
    pair_batch_lanes<Law, 4, LaneIsa::avx2>(m, s, begin, end);
}

template <class Law>
__attribute__((target("avx2"))) void wall_batch_avx2(const Model& m, State& s, int begin, int end) {
    wall_batch_lanes<Law, 4, LaneIsa::avx2>(m, s, begin, end);
}

#if RHEO_HAVE_AVX512_KERNELS
// The AVX-512 entry points (RHEO_AVX512_TARGET: F, DQ and VL), chosen at run time where the CPU
// has all three: eight lanes in 512-bit registers (x8), and for comparison the four lanes of the
// AVX2 form compiled for AVX-512 (x4: 256-bit registers, EVEX encoding, mask registers).
template <class Law>
__attribute__((target(RHEO_AVX512_TARGET))) void pair_batch_avx512_x8(const Model& m, State& s, int begin, int end) {
    pair_batch_lanes<Law, 8, LaneIsa::avx512>(m, s, begin, end);
}

template <class Law>
__attribute__((target(RHEO_AVX512_TARGET))) void wall_batch_avx512_x8(const Model& m, State& s, int begin, int end) {
    wall_batch_lanes<Law, 8, LaneIsa::avx512>(m, s, begin, end);
}

template <class Law>
__attribute__((target(RHEO_AVX512_TARGET))) void pair_batch_avx512_x4(const Model& m, State& s, int begin, int end) {
    pair_batch_lanes<Law, 4, LaneIsa::avx512>(m, s, begin, end);
}

template <class Law>
__attribute__((target(RHEO_AVX512_TARGET))) void wall_batch_avx512_x4(const Model& m, State& s, int begin, int end) {
    wall_batch_lanes<Law, 4, LaneIsa::avx512>(m, s, begin, end);
}
#endif

// The lane forms of Law's batches, indexed by LaneKernel (all null where PairLawLanes<Law> has
// none; the AVX-512 ones null in builds without them).
template <class Law>
std::array<LaneBatches, kLaneKernels> lane_batches() {
    std::array<LaneBatches, kLaneKernels> b{};
    if constexpr (PairLawLanes<Law>::kAvailable) {
        b[static_cast<int>(LaneKernel::avx2_x4)] = {&pair_batch_avx2<Law>, &wall_batch_avx2<Law>};
#if RHEO_HAVE_AVX512_KERNELS
        b[static_cast<int>(LaneKernel::avx512_x4)] = {&pair_batch_avx512_x4<Law>, &wall_batch_avx512_x4<Law>};
        b[static_cast<int>(LaneKernel::avx512_x8)] = {&pair_batch_avx512_x8<Law>, &wall_batch_avx512_x8<Law>};
#endif
    }
    return b;
}

}  // namespace rheo::batches
