// test_pair_law_lanes.cpp: the lane kernel (contact/pair_law_lanes.h, pairs and walls) at four and
// at eight lanes against the scalar contact law, bit for bit, on random contacts that reach every
// branch: apart but in reach, sticking and sliding springs, rolling spring within and at its
// limit, limit_force, tangential_damping off, tangential_reduce on, and lanes of different
// material pairs. Exact equality is the tolerance: the kernel promises the scalar bits
// (docs/performance.md). The four lanes run as compiled for this file (SSE2 on plain x86-64), the
// eight in a function compiled for AVX-512 as the pair stage's (skipped where the CPU lacks it).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include "contact/cohesion_sjkr2.h"
#include "contact/pair_law_lanes.h"

using namespace rheo;

namespace {

using Law = ContactLaw<TangentialHistory, CohesionSjkr, RollingEpsd2>;
using X = PairLawLanes<Law>;

struct Lane {
    PairParams p;
    Vec3 d, v_rel, w_i, w_j;
    double r_i = 0, r_j = 0, m_i = 0, m_j = 0;
    double hist[6] = {};
};

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// A random lane: radii 0.3-1.5 mm, glass-like or soft moduli, centre distance from 0.97 to
// 1.01 of R_i + R_j (touching or apart), speeds up to 0.5 m/s, spins up to 300 rad/s, stored
// spring and rolling torque from zero to well past their limits.
Lane random_lane(std::mt19937_64& rng) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const auto sym = [&](double s) { return s * (2.0 * u(rng) - 1.0); };
    Lane l;
    l.r_i = 3e-4 + 1.2e-3 * u(rng);
    l.r_j = 3e-4 + 1.2e-3 * u(rng);
    l.m_i = 2500.0 * 4.18879 * l.r_i * l.r_i * l.r_i;
    l.m_j = 2500.0 * 4.18879 * l.r_j * l.r_j * l.r_j;
    const Vec3 dir = normalized(Vec3{sym(1), sym(1), sym(1)} + Vec3{0, 0, 1e-3});
    const double dist = (l.r_i + l.r_j) * (0.97 + 0.04 * u(rng));
    l.d = dist * dir;
    l.v_rel = Vec3{sym(0.5), sym(0.5), sym(0.5)};
    l.w_i = Vec3{sym(300), sym(300), sym(300)};
    l.w_j = Vec3{sym(300), sym(300), sym(300)};
    const double spring = u(rng) < 0.5 ? 1e-7 : 2e-5;  // small: sticks; large: slides
    for (int k = 0; k < 3; ++k) l.hist[k] = sym(spring);
    const double torque = u(rng) < 0.5 ? 1e-9 : 1e-4;
    for (int k = 3; k < 6; ++k) l.hist[k] = sym(torque);
    const double young = u(rng) < 0.5 ? 2e7 : 6e10;
    l.p.y_eff = young / (2.0 * (1.0 - 0.04));
    l.p.g_eff = young / (4.0 * (2.0 - 0.2) * (1.0 + 0.2));
    l.p.restitution = 0.3 + 0.65 * u(rng);
    const double le = std::log(l.p.restitution);
    l.p.beta = le / std::sqrt(le * le + M_PI * M_PI);
    l.p.friction = 0.5 * u(rng);
    l.p.rolling_friction = 0.45 * u(rng);
    l.p.cohesion_energy_density = u(rng) < 0.5 ? 1e5 : 3e6 * u(rng);
    l.p.limit_force = u(rng) < 0.3;
    l.p.tangential_damping = u(rng) < 0.8;
    l.p.tangential_reduce = u(rng) < 0.3;
    return l;
}

// The scalar reference: the geometry exactly as contact_batches.h pair_batch builds it.
bool scalar(const Lane& l, double dt, double* hist, ContactResult& res) {
    const double r2 = l.d.x * l.d.x + l.d.y * l.d.y + l.d.z * l.d.z;
    const double r = std::sqrt(r2);
    const double rsum = l.r_i + l.r_j;
    ContactGeometry g;
    g.n = l.d / r;
    g.overlap = rsum - r;
    g.r_i = l.r_i;
    g.r_j = l.r_j;
    g.r_eff = l.r_i * l.r_j / rsum;
    g.m_i = l.m_i;
    g.m_j = l.m_j;
    g.m_eff = g.m_i * g.m_j / (g.m_i + g.m_j);
    g.v_rel = l.v_rel;
    g.w_i = l.w_i;
    g.w_j = l.w_j;
    g.wall = false;
    return Law::evaluate(l.p, g, dt, hist, res);
}

struct Branches {
    bool slides = false, rolls_to_limit = false;
};

Branches branches(const Lane& l, double dt) {
    const double r = std::sqrt(norm2(l.d));
    ContactGeometry g;
    g.n = l.d / r;
    g.overlap = l.r_i + l.r_j - r;
    g.r_i = l.r_i;
    g.r_j = l.r_j;
    g.r_eff = l.r_i * l.r_j / (l.r_i + l.r_j);
    g.m_i = l.m_i;
    g.m_j = l.m_j;
    g.m_eff = l.m_i * l.m_j / (l.m_i + l.m_j);
    NormalState ns;
    CohesionSjkr::normal(l.p, g, dot(l.v_rel, g.n), nullptr, ns);
    const double f_limit = l.p.tangential_reduce ? ns.f_normal + ns.f_cohesion : ns.f_normal;
    const double c_i = l.r_i - 0.5 * g.overlap, c_j = l.r_j - 0.5 * g.overlap;
    const Vec3 v_tr = reject(l.v_rel, g.n) - cross(c_i * l.w_i + c_j * l.w_j, g.n);
    const Vec3 xi = reject(Vec3{l.hist[0], l.hist[1], l.hist[2]} + dt * v_tr, g.n);
    const Vec3 m = Vec3{l.hist[3], l.hist[4], l.hist[5]} +
                   (ns.k_t * g.r_eff * g.r_eff * dt) * reject(l.w_i - l.w_j, g.n);
    const double f_max = l.p.friction * std::fabs(f_limit);
    const double m_max = l.p.rolling_friction * g.r_eff * std::fabs(f_limit);
    return {ns.k_t * norm(xi) > f_max, norm(m) > m_max};
}

// Lane l's start history into the lane kernel's history values.
template <int W>
void set_history(VecLanes<W>& ht, VecLanes<W>& hr, int l, const double* hist) {
    set_lane(ht, l, hist[0], hist[1], hist[2]);
    set_lane(hr, l, hist[3], hist[4], hist[5]);
}

// Lane l of the lane kernel's output (`out`, histories `ht` and `hr`) against the scalar law,
// `scalar(hist, res)` -> touching, run on a copy of the lane's start history `hist0`: the same
// touching (returned in `touching`), history and bits of the first `results` values of force,
// torque_i, torque_j (6 for a wall lane: no torque on j).
template <int W, class Scalar>
::testing::AssertionResult same_lane(const PairOutputLanes<W>& out, const VecLanes<W>& ht, const VecLanes<W>& hr, int l,
                                     const double* hist0,
                                     int results, Scalar scalar, bool& touching) {
    double hist[6];
    std::memcpy(hist, hist0, sizeof hist);
    ContactResult res;
    touching = scalar(hist, res);
    if ((out.touching[l] != 0) != touching) return ::testing::AssertionFailure() << "touching differs";
    double got_hist[6];
    get_lane(ht, l, got_hist);
    get_lane(hr, l, got_hist + 3);
    for (int k = 0; k < 6; ++k)
        if (!same_bits(got_hist[k], hist[k]))
            return ::testing::AssertionFailure() << "history " << k << ": " << got_hist[k] << " vs " << hist[k];
    if (!touching) return ::testing::AssertionSuccess();
    const double want[9] = {res.force.x,    res.force.y,    res.force.z,
                            res.torque_i.x, res.torque_i.y, res.torque_i.z,
                            res.torque_j.x, res.torque_j.y, res.torque_j.z};
    const double got[9] = {out.force.x[l],    out.force.y[l],    out.force.z[l],
                           out.torque_i.x[l], out.torque_i.y[l], out.torque_i.z[l],
                           out.torque_j.x[l], out.torque_j.y[l], out.torque_j.z[l]};
    for (int k = 0; k < results; ++k)
        if (!same_bits(got[k], want[k]))
            return ::testing::AssertionFailure() << "result " << k << ": " << got[k] << " vs " << want[k];
    return ::testing::AssertionSuccess();
}

// One group of W lanes: the kernel's inputs, histories (in and out) and outputs.
template <int W>
struct PairGroup {
    PairParamsLanes<W> p;
    PairInputLanes<W> in;
    VecLanes<W> ht, hr;
    PairOutputLanes<W> out;
};
template <int W>
struct WallGroup {
    PairParamsLanes<W> p;
    LawInputLanes<W> g;
    VecLanes<W> ht, hr;
    PairOutputLanes<W> out;
};

constexpr double kDt = 1e-5;

// The kernel on one group, compiled as this file (four lanes) or for AVX-512 as the pair stage's
// eight-lane entry points (contact_batches.h).
void evaluate(PairGroup<4>& q) { X::evaluate(q.p, q.in, kDt, q.ht, q.hr, q.out); }
void evaluate(WallGroup<4>& q) { X::evaluate_wall(q.p, q.g, kDt, q.ht, q.hr, q.out); }
#if RHEO_HAVE_AVX512_KERNELS
__attribute__((target(RHEO_AVX512_TARGET))) void evaluate(PairGroup<8>& q) {
    X::evaluate(q.p, q.in, kDt, q.ht, q.hr, q.out);
}
__attribute__((target(RHEO_AVX512_TARGET))) void evaluate(WallGroup<8>& q) {
    X::evaluate_wall(q.p, q.g, kDt, q.ht, q.hr, q.out);
}
#endif

// Why the eight-lane kernel cannot run here, or null where it can.
const char* no_avx512() {
    if (!RHEO_HAVE_AVX512_KERNELS) return "this build has no AVX-512 kernels (not GCC on x86-64)";
    if (!__builtin_cpu_supports("avx512f") || !__builtin_cpu_supports("avx512dq") ||
        !__builtin_cpu_supports("avx512vl"))
        return "the CPU lacks AVX-512 F, DQ or VL: the eight-lane kernel is not used here";
    return nullptr;
}

template <int W>
void check_pair_lanes(int groups) {
    std::mt19937_64 rng(20261217);
    int touching = 0, apart = 0, slid = 0, rolled_to_limit = 0;
    for (int trial = 0; trial < groups; ++trial) {
        Lane lanes[W];
        const PairParams* pp[W];
        const bool shared = trial % 2 == 0;  // half the groups: one material pair in all lanes
        for (int l = 0; l < W; ++l) {
            lanes[l] = random_lane(rng);
            if (shared && l > 0) lanes[l].p = lanes[0].p;
            pp[l] = &lanes[l].p;
        }
        PairGroup<W> q;
        PairInputLanes<W>& in = q.in;
        for (int l = 0; l < W; ++l) {
            const Lane& a = lanes[l];
            set_lane(in.d, l, a.d.x, a.d.y, a.d.z);
            in.r2[l] = a.d.x * a.d.x + a.d.y * a.d.y + a.d.z * a.d.z;
            in.r_i[l] = a.r_i;
            in.r_j[l] = a.r_j;
            in.m_i[l] = a.m_i;
            in.m_j[l] = a.m_j;
            set_lane(in.v_rel, l, a.v_rel.x, a.v_rel.y, a.v_rel.z);
            set_lane(in.w_i, l, a.w_i.x, a.w_i.y, a.w_i.z);
            set_lane(in.w_j, l, a.w_j.x, a.w_j.y, a.w_j.z);
            set_history(q.ht, q.hr, l, a.hist);
        }
        q.p = PairParamsLanes<W>::from(pp);
        evaluate(q);
        for (int l = 0; l < W; ++l) {
            bool t = false;
            const auto law = [&](double* hist, ContactResult& res) { return scalar(lanes[l], kDt, hist, res); };
            ASSERT_TRUE(same_lane(q.out, q.ht, q.hr, l, lanes[l].hist, 9, law, t)) << "trial " << trial << " lane " << l;
            if (!t) {
                ++apart;
                continue;
            }
            ++touching;
            // Which branches this lane took, from the trial values of contact_law.h (counted
            // so that the test shows it reached them).
            const Branches br = branches(lanes[l], kDt);
            slid += br.slides;
            rolled_to_limit += br.rolls_to_limit;
        }
    }
    EXPECT_GT(touching, 10000);
    EXPECT_GT(apart, 10000);
    EXPECT_GT(slid, 1000);
    EXPECT_GT(rolled_to_limit, 1000);
}

// The wall form (analytic planes and cylinders): lanes built as contact_batches.h wall_batch
// builds ContactGeometry (r_j = 0, R* = R_i, m* = m_i, w_j = 0), against the scalar law.
template <int W>
void check_wall_lanes(int groups) {
    std::mt19937_64 rng(17122026);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    int touching = 0, apart = 0;
    for (int trial = 0; trial < groups; ++trial) {
        Lane lanes[W];
        ContactGeometry geo[W];
        const PairParams* pp[W];
        WallGroup<W> q;
        LawInputLanes<W>& g = q.g;
        for (int l = 0; l < W; ++l) {
            lanes[l] = random_lane(rng);
            const Lane& a = lanes[l];
            pp[l] = &a.p;
            ContactGeometry& c = geo[l];
            c.n = normalized(a.d);
            c.overlap = a.r_i * (0.04 * u(rng) - 0.02);
            c.r_i = a.r_i;
            c.r_eff = a.r_i;
            c.m_i = a.m_i;
            c.m_eff = a.m_i;
            c.v_rel = a.v_rel;
            c.w_i = a.w_i;
            c.wall = true;
            set_lane(g.n, l, c.n.x, c.n.y, c.n.z);
            g.overlap[l] = c.overlap;
            g.r_i[l] = c.r_i;
            g.r_j[l] = 0.0;
            g.r_eff[l] = c.r_eff;
            g.m_eff[l] = c.m_eff;
            set_lane(g.v_rel, l, c.v_rel.x, c.v_rel.y, c.v_rel.z);
            set_lane(g.w_i, l, c.w_i.x, c.w_i.y, c.w_i.z);
            set_lane(g.w_j, l, 0.0, 0.0, 0.0);
            set_history(q.ht, q.hr, l, a.hist);
        }
        q.p = PairParamsLanes<W>::from(pp);
        evaluate(q);
        for (int l = 0; l < W; ++l) {
            bool t = false;
            const auto law = [&](double* hist, ContactResult& res) { return Law::evaluate(lanes[l].p, geo[l], kDt, hist, res); };
            ASSERT_TRUE(same_lane(q.out, q.ht, q.hr, l, lanes[l].hist, 6, law, t)) << "trial " << trial << " lane " << l;
            if (!t) {
                ++apart;
                continue;
            }
            ++touching;
        }
    }
    EXPECT_GT(touching, 20000);
    EXPECT_GT(apart, 20000);
}

}  // namespace

TEST(PairLawLanes, EveryLaneOfFourGivesTheScalarBits) {
    static_assert(X::kAvailable);
    static_assert(!PairLawLanes<ContactLaw<TangentialHistory, CohesionSjkr2, RollingEpsd2>>::kAvailable);
    check_pair_lanes<4>(20000);
}

TEST(PairLawLanes, EveryWallLaneOfFourGivesTheScalarBits) { check_wall_lanes<4>(20000); }

// Eight lanes, pairs and walls: half the groups, the same number of lanes.
TEST(PairLawLanes, EveryLaneOfEightGivesTheScalarBits) {
#if RHEO_HAVE_AVX512_KERNELS
    if (const char* why = no_avx512()) GTEST_SKIP() << why;
    check_pair_lanes<8>(10000);
    check_wall_lanes<8>(10000);
#else
    GTEST_SKIP() << no_avx512();
#endif
}
