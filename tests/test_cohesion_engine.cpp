// test_cohesion_engine.cpp: engine-level tests of the cohesion models (sjkr, jkr) and of the
// cohesion/rolling input checks, through the full engine: TOML case -> compile -> make_state ->
// velocity-Verlet steps with the neighbour list (history carry-over across rebuilds) and the
// analytic plane wall. tests/test_kernels_cohesion.cpp tests the kernels themselves.
//
// Closed forms: /work/shared/reference/benchmarks.md sections 4.2 (SJKR + Hertz) and 4.3 (JKR);
// equations: contact-models.md section 1.4 and docs/physics-cohesion-rolling.md, whose section
// "Engine-level checks" tabulates every number printed here as "ENGINE | ...".
//
// Set-up: spheres of R = 5 mm (JKR: 5 mm and 2.5 mm), rho = 2500 kg/m^3, E = 10 MPa, nu = 0.25
// on both materials, so Y* = E/(2(1 - nu^2)) = 5.33 MPa for every pair; e = 0.5; dt = 2e-5 s.
// Pairs lie on the x axis, sphere 0 on the left: the contact normal (from 1 to 0) is -x, and a
// negative normal force F.n on 0 is attractive.
//
// Quasi-static pulls prescribe the kinematics exactly: before each step the velocity is set to
// v_target - (dt/2) F/m (F: the force of the previous step, which the first half kick adds) and
// the spin to -(dt/2) T/I, so the drift moves each sphere by exactly v_target dt and the contact
// law sees v_target and zero spin. The restitution dashpot then adds gamma_n v_n to the measured
// force; the pull speeds are chosen to keep that below 0.2 % of the pull-off force.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <sstream>
#include <string>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "config/load_config.h"
#include "core/error.h"
#include "model/model.h"
#include "run/simulation.h"
#include "step/step.h"
#include "support/ball_plate.h"

namespace rheo {
namespace {

using namespace rheo::test::ball_plate;

// The ball/plate case (tests/support/ball_plate.h) with the cohesion parameters: no gravity and
// no plane unless a test asks.
struct Case : test::ball_plate::Case {
    Case() {
        gravity = {0.0, 0.0, 0.0};
        cohesion = "sjkr";
        tangential = "history";
        tangential_reduce = false;
        friction = 0.5;
        cohesion_energy_density = 1e5;
        surface_energy = 0.0;
        plane = false;
    }
};

// Sets particle i up so that the next step moves it with exactly velocity v and no spin.
void prescribe(State& s, int i, const Vec3& v) {
    const double h = 0.5 * kDt;
    s.vx[i] = v.x - h * s.fx[i] * s.inv_mass[i];
    s.vy[i] = v.y - h * s.fy[i] * s.inv_mass[i];
    s.vz[i] = v.z - h * s.fz[i] * s.inv_mass[i];
    s.wx[i] = -h * s.tx[i] * s.inv_inertia[i];
    s.wy[i] = -h * s.ty[i] * s.inv_inertia[i];
    s.wz[i] = -h * s.tz[i] * s.inv_inertia[i];
}

std::int64_t pair_entry(const State& s, int i, int j) {
    for (std::int64_t k = s.nbr.start[i]; k < s.nbr.start[i + 1]; ++k)
        if (s.nbr.j[k] == j) return k;
    return -1;
}

// Bisection for the root of f on [lo, hi] (f(lo) < 0 < f(hi)).
template <class F>
double bisect(F&& f, double lo, double hi) {
    for (int k = 0; k < 200; ++k) {
        const double mid = 0.5 * (lo + hi);
        (f(mid) < 0.0 ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

// ---------------------------------------------------------------------------------------------
// SJKR + Hertz, closed forms with the small-overlap area A = 2 pi R* delta (benchmarks.md 4.2):
//   delta_eq = (9/4) pi^2 k^2 R* / Y*^2,  F_po = (2/3) pi^3 k^3 R*^2 / Y*^2 at pi^2 k^2 R*/Y*^2.
// k = 1e5 J/m^3. Pair (R* = 2.5 mm): delta_eq = 19.5 um, F_po = 4.54 mN at delta* = 8.68 um;
// sphere on the plate (R* = R = 5 mm): delta_eq = 39.0 um. delta/R < 1 % so the exact lens
// area the engine uses differs from 2 pi R* delta by < 0.4 %.

constexpr double kCohesion = 1e5;

double sjkr_delta_eq(double r_eff) {
    return 2.25 * kPi * kPi * kCohesion * kCohesion * r_eff / (kYStar * kYStar);
}

double sjkr_pull_off(double r_eff) {
    return (2.0 / 3.0) * std::pow(kPi, 3) * std::pow(kCohesion, 3) * r_eff * r_eff /
           (kYStar * kYStar);
}

// Zero-load overlap of the equal-sphere pair with the exact lens area (pi/4) d (4R - d).
double sjkr_pair_equilibrium_exact() {
    return bisect(
        [](double d) {
            return (4.0 / 3.0) * kYStar * std::sqrt(0.5 * kRadius) * std::pow(d, 1.5) -
                   kCohesion * 0.25 * kPi * d * (4.0 * kRadius - d);
        },
        1e-9, 1e-3);
}

Case sjkr_pair(double gap, double v_each) {
    Case c;
    c.cohesion = "sjkr";
    const double half = kRadius + 0.5 * gap;  // gap < 0: overlap
    c.spheres.push_back(Sphere{{-half, 0.0, 0.0}, {v_each, 0.0, 0.0}, {}, kRadius});
    c.spheres.push_back(Sphere{{half, 0.0, 0.0}, {-v_each, 0.0, 0.0}, {}, kRadius});
    return c;
}

// Started 1 um apart, approaching at 2 x 0.5 mm/s: the pair snaps in, rings (period ~6 ms,
// damping ratio ~0.3 from e = 0.5) and comes to rest at delta_eq.
TEST(CohesionEngine, SjkrPairSettlesAtZeroLoadOverlap) {
    const Timer timer;
    Simulation sim = make_sim(sjkr_pair(1e-6, 5e-4).toml());
    State& s = sim.state;
    ASSERT_TRUE(sim.advance(10000)) << s.diag.failure;  // 0.2 s
    const double delta = 2.0 * kRadius - (s.x[1] - s.x[0]);
    const double expected = sjkr_delta_eq(0.5 * kRadius);
    report("sjkr pair: zero-load overlap [m]", expected, delta, "2 %");
    report("sjkr pair: zero-load overlap, exact lens area [m]", sjkr_pair_equilibrium_exact(),
           delta, "0.1 %");
    // 2 %: the closed form uses A = 2 pi R* delta; the lens area is smaller by delta/(4R)
    // (0.1 %), which moves delta_eq by 0.2 %. Against the exact-lens root: 0.1 % (the ringing
    // has decayed to e^-70).
    EXPECT_LT(rel(delta, expected), 0.02);
    EXPECT_LT(rel(delta, sjkr_pair_equilibrium_exact()), 1e-3);
    EXPECT_LT(std::fabs(s.vx[0]) + std::fabs(s.vx[1]), 1e-9) << "the pair must come to rest";
}

// Quasi-static pull-off: from delta_eq the spheres are moved apart at 1e-5 m/s each
// (separation speed 2e-5 m/s: the dashpot adds 0.4 N s/m x 2e-5 m/s = 8e-6 N, 0.18 % of
// F_po), until they are 2 um apart. Then the prescription stops.
TEST(CohesionEngine, SjkrPairQuasiStaticPullOff) {
    const Timer timer;
    const double v_pull = 1e-5;
    const double d0 = sjkr_pair_equilibrium_exact();
    Simulation sim = make_sim(sjkr_pair(-d0, -v_pull).toml());
    State& s = sim.state;
    double f_max = 0.0, delta_at_max = 0.0, last_touch_delta = 0.0;
    double max_force_apart = 0.0;  // |force| on steps with delta <= 0
    int apart_steps = 0, touching_apart = 0;
    double delta = d0;
    while (delta > -2e-6) {
        prescribe(s, 0, {-v_pull, 0.0, 0.0});
        prescribe(s, 1, {v_pull, 0.0, 0.0});
        step_once(sim);
        ASSERT_FALSE(s.diag.failed) << s.diag.failure;
        ASSERT_LT(s.time, 2.0);
        delta = 2.0 * kRadius - (s.x[1] - s.x[0]);
        const std::int64_t k = pair_entry(s, 0, 1);
        ASSERT_GE(k, 0) << "the pair left the neighbour list";
        const double f_n = s.nbr.touching[k] ? -s.nbr.result_of(k)[0] : 0.0;  // F.n on 0, n = -x; < 0 attracts
        if (delta > 0.0) {
            if (-f_n > f_max) {
                f_max = -f_n;
                delta_at_max = delta;
            }
            last_touch_delta = delta;
        } else {
            ++apart_steps;
            touching_apart += s.nbr.touching[k];
            max_force_apart = std::max(max_force_apart, std::fabs(s.fx[0]) + std::fabs(s.fx[1]));
        }
    }
    const double r_eff = 0.5 * kRadius;
    const double f_exp = sjkr_pull_off(r_eff);
    const double d_star = kPi * kPi * kCohesion * kCohesion * r_eff / (kYStar * kYStar);
    report("sjkr pair: quasi-static pull-off force [N]", f_exp, f_max, "2 %");
    report("sjkr pair: overlap at the pull-off force [m]", d_star, delta_at_max, "2 %");
    report("sjkr pair: |force| at delta <= 0 [N]", 0.0, max_force_apart, "exactly 0");
    // 2 %: exact lens vs 2 pi R* delta (0.1 %) plus the dashpot (0.18 %).
    EXPECT_LT(rel(f_max, f_exp), 0.02);
    EXPECT_LT(rel(delta_at_max, d_star), 0.02);
    EXPECT_LT(last_touch_delta, 2.0 * v_pull * kDt * 1.001) << "must stick until delta = 0";
    ASSERT_GT(apart_steps, 1000);
    EXPECT_EQ(max_force_apart, 0.0) << "no SJKR force once delta <= 0";
    EXPECT_EQ(touching_apart, 0);

    // Released at 2 um apart: the pair separates freely, with zero force and constant speed.
    const double v0 = s.vx[0], v1 = s.vx[1];
    EXPECT_NEAR(v0, -v_pull, 1e-18);
    ASSERT_TRUE(sim.advance(5000)) << s.diag.failure;
    EXPECT_EQ(s.fx[0], 0.0);
    EXPECT_EQ(s.fx[1], 0.0);
    EXPECT_EQ(s.vx[0], v0);
    EXPECT_EQ(s.vx[1], v1);
    EXPECT_GT(s.x[1] - s.x[0], 2.0 * kRadius + 2e-6);
}

// A sphere approaching the plate (no gravity) settles at the wall's delta_eq, R* = R: twice the
// pair value of the same sphere.
TEST(CohesionEngine, SjkrWallEquilibriumUsesParticleRadius) {
    const Timer timer;
    Case c;
    c.cohesion = "sjkr";
    c.plane = true;
    c.spheres.push_back(Sphere{{0.0, 0.0, kRadius + 1e-6}, {0.0, 0.0, -5e-4}, {}, kRadius});
    Simulation sim = make_sim(c.toml());
    State& s = sim.state;
    ASSERT_TRUE(sim.advance(10000)) << s.diag.failure;  // 0.2 s
    const double delta = kRadius - s.z[0];
    const double expected = sjkr_delta_eq(kRadius);
    // Exact wall area pi d (2R - d), m* = m.
    const double exact = bisect(
        [](double d) {
            return (4.0 / 3.0) * kYStar * std::sqrt(kRadius) * std::pow(d, 1.5) -
                   kCohesion * kPi * d * (2.0 * kRadius - d);
        },
        1e-9, 1e-3);
    report("sjkr wall: zero-load overlap (R* = R) [m]", expected, delta, "2 %");
    report("sjkr wall: zero-load overlap, exact wall area [m]", exact, delta, "0.1 %");
    // 2 %: the area pi d (2R - d) is below 2 pi R d by d/(2R) = 0.4 %: delta_eq moves 0.8 %.
    EXPECT_LT(rel(delta, expected), 0.02);
    EXPECT_LT(rel(delta, exact), 1e-3);
    EXPECT_GT(delta, 1.8 * sjkr_delta_eq(0.5 * kRadius)) << "the wall must use R* = R, not R/2";
    EXPECT_LT(std::fabs(s.vz[0]), 1e-9);
}

// SJKR2 (docs "SJKR2"): the pair area is 4 pi R* delta, twice the lens, so with Hertz the
// zero-load overlap solves (4/3) Y* sqrt(R*) d^1.5 = 4 pi k R* d exactly:
// d = 9 pi^2 k^2 R* / Y*^2 = 4 x the sjkr closed form (78.1 um); on the wall the area is
// 2 pi R delta, so there it equals the sjkr closed form with R* = R (39.0 um).
TEST(CohesionEngine, Sjkr2AreaConventionsThroughTheEngine) {
    const Timer timer;
    Case pair = sjkr_pair(1e-6, 5e-4);
    pair.cohesion = "sjkr2";
    Simulation sp = make_sim(pair.toml());
    ASSERT_TRUE(sp.advance(10000)) << sp.state.diag.failure;
    const double d_pair = 2.0 * kRadius - (sp.state.x[1] - sp.state.x[0]);
    Case wall;
    wall.cohesion = "sjkr2";
    wall.plane = true;
    wall.spheres.push_back(Sphere{{0.0, 0.0, kRadius + 1e-6}, {0.0, 0.0, -5e-4}, {}, kRadius});
    Simulation sw = make_sim(wall.toml());
    ASSERT_TRUE(sw.advance(10000)) << sw.state.diag.failure;
    const double d_wall = kRadius - sw.state.z[0];
    const double exp_pair = 4.0 * sjkr_delta_eq(0.5 * kRadius);
    const double exp_wall = sjkr_delta_eq(kRadius);
    report("sjkr2 pair: zero-load overlap 9 pi^2 k^2 R*/Y*^2 [m]", exp_pair, d_pair, "0.1 %");
    report("sjkr2 wall: zero-load overlap (9/4) pi^2 k^2 R/Y*^2 [m]", exp_wall, d_wall, "0.1 %");
    // 0.1 %: both areas are linear in delta, so the closed forms are exact; the ringing has
    // decayed after 0.2 s.
    EXPECT_LT(rel(d_pair, exp_pair), 1e-3);
    EXPECT_LT(rel(d_wall, exp_wall), 1e-3);
}

// ---------------------------------------------------------------------------------------------
// JKR through the engine (benchmarks.md 4.3; docs "JKR"). Radii 5 mm and 2.5 mm (R* = 1.667 mm),
// gamma = 0.05 J/m^2: F_po = 3 pi gamma R* = 0.785 mN, delta_c = (3 pi^2 gamma^2 R*/(16 E^2))^(1/3)
// = 0.647 um. The pair starts at its zero-load overlap (F_ne = 0: a^3 = 9 pi gamma R*^2 / E,
// delta_0 = 1.63 um) and is pulled apart at 2.5e-6 m/s each (dashpot: 0.12 N s/m x 5e-6 m/s =
// 6e-7 N, 0.08 % of F_po). The skin is 0.1 um, so the list is rebuilt every 0.05 um of travel
// of a sphere (about every 1000 steps, 6 times while delta < 0): the "formed" flag must be carried
// over, or the contact would break at the first rebuild after delta = 0.

TEST(CohesionEngine, JkrPullOffAndBreakAtCriticalSeparation) {
    const Timer timer;
    const double gamma = 0.05, r0 = 5e-3, r1 = 2.5e-3, v_pull = 2.5e-6;
    const double r_eff = r0 * r1 / (r0 + r1);
    const double a0 = std::cbrt(9.0 * kPi * gamma * r_eff * r_eff / kYStar);
    const double d0 = a0 * a0 / r_eff - 2.0 * std::sqrt(kPi * gamma * a0 / kYStar);
    const double f_po = 3.0 * kPi * gamma * r_eff;
    const double delta_c =
        std::cbrt(3.0 * kPi * kPi * gamma * gamma * r_eff / (16.0 * kYStar * kYStar));
    Case c;
    c.cohesion = "jkr";
    c.cohesion_energy_density = 0.0;
    c.surface_energy = gamma;
    c.skin = 1e-7;
    c.spheres.push_back(Sphere{{0.0, 0.0, 0.0}, {-v_pull, 0.0, 0.0}, {}, r0});
    c.spheres.push_back(Sphere{{r0 + r1 - d0, 0.0, 0.0}, {v_pull, 0.0, 0.0}, {}, r1});
    Simulation sim = make_sim(c.toml());
    State& s = sim.state;
    double f_max = 0.0, delta_prev = d0, f_prev = 0.0, f_at_zero = 0.0;
    double last_contact = 1.0, first_free = -1.0;
    bool broken = false, resnapped = false;
    std::int64_t builds_at_zero = -1, builds_at_break = -1;
    double delta = d0;
    while (delta > -delta_c - 5e-7) {
        prescribe(s, 0, {-v_pull, 0.0, 0.0});
        prescribe(s, 1, {v_pull, 0.0, 0.0});
        step_once(sim);
        ASSERT_FALSE(s.diag.failed) << s.diag.failure;
        ASSERT_LT(s.time, 2.0);
        delta = r0 + r1 - (s.x[1] - s.x[0]);
        // Once the gap exceeds skin + interaction range a rebuild may drop the pair: allowed
        // only beyond delta_c, where it no longer interacts.
        const std::int64_t k = pair_entry(s, 0, 1);
        if (delta > -delta_c) {
            ASSERT_GE(k, 0) << "the pair left the list at delta = " << delta;
        }
        const bool touching = k >= 0 && s.nbr.touching[k] != 0;
        const double f_n = touching ? -s.nbr.result_of(k)[0] : 0.0;  // F.n on 0 (n = -x), < 0 attracts
        EXPECT_EQ(f_n, -s.fx[0]) << "the pair is the only contact";
        if (delta <= 0.0 && delta_prev > 0.0) {  // F(delta = 0), interpolated
            f_at_zero = f_prev + (f_n - f_prev) * delta_prev / (delta_prev - delta);
            builds_at_zero = s.nbr.builds;
        }
        if (!broken) {
            if (touching) {
                f_max = std::max(f_max, -f_n);
                last_contact = delta;
            } else {
                broken = true;
                first_free = delta;
                builds_at_break = s.nbr.builds;
            }
        } else if (touching || f_n != 0.0) {
            resnapped = true;
        }
        delta_prev = delta;
        f_prev = f_n;
    }
    ASSERT_TRUE(broken) << "the JKR contact never broke";
    const double rebuilds_apart = static_cast<double>(builds_at_break - builds_at_zero);
    report("jkr pair: quasi-static pull-off force [N]", f_po, f_max, "1 %");
    report("jkr pair: force at delta = 0 [N]", -(8.0 / 9.0) * f_po, f_at_zero, "1 %");
    report("jkr pair: last separation in contact [m]", -delta_c, last_contact, "1 % of delta_c");
    report("jkr pair: first separation without force [m]", -delta_c, first_free, "1 % of delta_c");
    report("jkr pair: neighbour rebuilds between delta = 0 and the break", 3.0, rebuilds_apart,
           ">= 3");
    // 1 %: the prescribed kinematics leave only the dashpot (0.08 %); F(delta) is flat at its
    // minimum (the break point), and the step resolves delta to 1e-10 m (1.5e-4 of delta_c).
    EXPECT_LT(rel(f_max, f_po), 0.01);
    EXPECT_LT(rel(-f_at_zero, (8.0 / 9.0) * f_po), 0.01);
    EXPECT_LT(last_contact, 0.0) << "the contact must survive delta < 0";
    EXPECT_GT(last_contact, -delta_c);
    EXPECT_LE(first_free, -delta_c);
    EXPECT_LT(std::fabs(last_contact + delta_c), 0.01 * delta_c);
    EXPECT_LT(std::fabs(first_free + delta_c), 0.01 * delta_c);
    EXPECT_GE(rebuilds_apart, 3.0) << "the test needs rebuilds while delta < 0";
    EXPECT_FALSE(resnapped) << "once broken, the contact must not re-form at delta < 0";
}

// ---------------------------------------------------------------------------------------------
// tangential_reduce (docs "How cohesion enters the contact law"): a cohesive sphere (SJKR,
// k = 3e4 J/m^3 with the plate, gravity) is dragged along the plate at 1 cm/s without spin, so
// it slides and F_t = mu |f_limit| (mu = 0.5):
//   off (default): f_limit = f_normal = m g + k A   (the Coulomb cap sees the Hertz part only)
//   on:            f_limit = f_normal + f_coh = m g (the net normal force)
// with A = pi delta (2R - delta) at the equilibrium overlap (4/3) Y* sqrt(R) delta^1.5 = m g + k A.

struct DragResult {
    double f_t = 0.0;      // mean sliding force [N], opposing the motion
    double f_net = 0.0;    // mean net normal force of the plate [N]
    double delta = 0.0;    // mean overlap [m]
};

DragResult drag_on_plate(bool tangential_reduce, double k_coh, double delta0) {
    const double v = 0.01;
    Case c;
    c.gravity = {0.0, 0.0, -kG};
    c.cohesion = "sjkr";
    c.cohesion_energy_density = k_coh;
    c.tangential_reduce = tangential_reduce;
    c.friction = 0.5;
    c.plane = true;
    c.spheres.push_back(Sphere{{0.0, 0.0, kRadius - delta0}, {v, 0.0, 0.0}, {}, kRadius});
    Simulation sim = make_sim(c.toml());
    State& s = sim.state;
    DragResult r;
    int n = 0;
    for (int k = 0; k < 2500; ++k) {  // 0.05 s
        const double vz = s.vz[0];  // z stays free
        prescribe(s, 0, {v, 0.0, 0.0});
        s.vz[0] = vz;
        step_once(sim);
        EXPECT_FALSE(s.diag.failed) << s.diag.failure;
        if (s.time >= 0.01) {
            EXPECT_TRUE(s.wall_touch[0]) << "the sphere must stay on the wall";
            r.f_t += -s.wall_fx[0];
            r.f_net += s.wall_fz[0];
            r.delta += kRadius - s.z[0];
            ++n;
        }
    }
    r.f_t /= n;
    r.f_net /= n;
    r.delta /= n;
    return r;
}

TEST(CohesionEngine, TangentialReduceChangesSlidingForce) {
    const Timer timer;
    const double k_coh = 3e4, mu = 0.5, m = sphere_mass(kRadius);
    const double delta0 = bisect(
        [&](double d) {
            return (4.0 / 3.0) * kYStar * std::sqrt(kRadius) * std::pow(d, 1.5) - m * kG -
                   k_coh * kPi * d * (2.0 * kRadius - d);
        },
        1e-9, 1e-3);
    const double f_coh = k_coh * kPi * delta0 * (2.0 * kRadius - delta0);
    const DragResult off = drag_on_plate(false, k_coh, delta0);
    const DragResult on = drag_on_plate(true, k_coh, delta0);
    const double exp_off = mu * (m * kG + f_coh), exp_on = mu * m * kG;
    report("tangential_reduce off: sliding force mu (m g + k A) [N]", exp_off, off.f_t, "1 %");
    report("tangential_reduce on: sliding force mu m g [N]", exp_on, on.f_t, "1 %");
    report("tangential_reduce: ratio off/on = 1 + k A/(m g)", 1.0 + f_coh / (m * kG),
           off.f_t / on.f_t, "1 %");
    // 1 %: while sliding there is no tangential dashpot, and the sphere sits at delta0 (the
    // vertical ringing of the start is absent: it starts at equilibrium; ~1e-4 left).
    EXPECT_LT(rel(off.f_t, exp_off), 0.01);
    EXPECT_LT(rel(on.f_t, exp_on), 0.01);
    EXPECT_LT(rel(off.f_net, m * kG), 0.01) << "the net normal force balances the weight";
    EXPECT_LT(rel(off.delta, delta0), 0.01);
    EXPECT_LT(rel(on.delta, delta0), 0.01);
}

// ---------------------------------------------------------------------------------------------
// Bad input: each case gives an InputError whose message names the key and what is allowed.
// The checks are exact substring matches (no tolerance): the file name, the dotted key, the
// offending value and the allowed range or list of names.

const char* const kValidCase = R"(
[run]
dt = 2e-5
steps = 10
[contact]
rolling = "epsd2"
cohesion = "sjkr"
[materials.ball]
youngs_modulus = 1e7
poisson_ratio = 0.25
density = 2500
[materials.plate]
youngs_modulus = 1e7
poisson_ratio = 0.25
density = 2500
[pairs.ball-plate]
restitution = 0.5
friction = 0.8
rolling_friction = 0.1
[pairs.ball-ball]
restitution = 0.5
friction = 0.8
cohesion_energy_density = 1e5
surface_energy = 0.05
[[walls]]
kind = "plane"
material = "plate"
[[particles.spheres]]
position = [0, 0, 0.005]
radius = 0.005
material = "ball"
)";

// The message of the InputError that loading + compiling `text` throws ("" if none).
std::string input_error(const std::string& text) {
    try {
        (void)compile(load_config_string(text, "case.toml").config);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

std::string replaced(const std::string& from, const std::string& to) {
    std::string text = kValidCase;
    const auto pos = text.find(from);
    EXPECT_NE(pos, std::string::npos) << from;
    return text.replace(pos, from.size(), to);
}

void expect_mentions(const std::string& msg, std::initializer_list<const char*> parts) {
    ASSERT_FALSE(msg.empty()) << "no InputError was thrown";
    for (const char* p : parts) EXPECT_NE(msg.find(p), std::string::npos) << "'" << p << "' not in: " << msg;
}

TEST(CohesionEngineInput, ValidCaseCompiles) {
    EXPECT_EQ(input_error(kValidCase), "");
    EXPECT_THROW((void)compile(load_config_string(replaced("rolling_friction = 0.1",
                                                           "rolling_friction = -0.1"),
                                                  "case.toml").config),
                 InputError);
}

TEST(CohesionEngineInput, NegativeRollingFriction) {
    const std::string msg = input_error(replaced("rolling_friction = 0.1", "rolling_friction = -0.1"));
    std::printf("MESSAGE | %s\n", msg.c_str());
    expect_mentions(msg, {"case.toml", "pairs.ball-plate.rolling_friction", "-0.1", ">= 0"});
}

TEST(CohesionEngineInput, NegativeCohesionEnergyDensity) {
    const std::string msg = input_error(
        replaced("cohesion_energy_density = 1e5", "cohesion_energy_density = -1e5"));
    std::printf("MESSAGE | %s\n", msg.c_str());
    expect_mentions(msg, {"case.toml", "pairs.ball-ball.cohesion_energy_density", "-100000", ">= 0"});
}

TEST(CohesionEngineInput, NegativeSurfaceEnergy) {
    const std::string msg = input_error(replaced("surface_energy = 0.05", "surface_energy = -0.05"));
    std::printf("MESSAGE | %s\n", msg.c_str());
    expect_mentions(msg, {"case.toml", "pairs.ball-ball.surface_energy", "-0.05", ">= 0"});
}

TEST(CohesionEngineInput, UnknownRollingModel) {
    const std::string msg = input_error(replaced("rolling = \"epsd2\"", "rolling = \"sticky\""));
    std::printf("MESSAGE | %s\n", msg.c_str());
    expect_mentions(msg, {"case.toml", "contact.rolling", "sticky", "\"none\"", "\"cdt\"",
                          "\"epsd\"", "\"epsd2\"", "\"epsd3\""});
}

TEST(CohesionEngineInput, UnknownCohesionModel) {
    const std::string msg = input_error(replaced("cohesion = \"sjkr\"", "cohesion = \"glue\""));
    std::printf("MESSAGE | %s\n", msg.c_str());
    expect_mentions(msg, {"case.toml", "contact.cohesion", "glue", "\"none\"", "\"sjkr\"",
                          "\"sjkr2\"", "\"jkr\""});
}

// A pair table for a material that is not defined. The message must name the table and the
// unknown material, and, as every other "unknown name" message of the engine does (compile's
// material lookup lists "(defined: ...)"; core/error.h: "what is allowed"), the materials that
// are defined. "plate" and "vessel" do not occur in the table name, so they can only come from
// such a list.
TEST(CohesionEngineInput, PairTableForUnknownMaterial) {
    const std::string msg = input_error(std::string(kValidCase) +
                                        "[pairs.ball-steel]\nrestitution = 0.5\nfriction = 0.5\n");
    std::printf("MESSAGE | %s\n", msg.c_str());
    expect_mentions(msg, {"case.toml", "pairs.ball-steel", "steel"});
    // ENGINE BUG (left failing on purpose): config/load_config.cpp read_pairs() reports
    // "key 'pairs.ball-steel': unknown material 'steel'" without the defined materials.
    expect_mentions(msg, {"plate", "vessel"});
}

}  // namespace
}  // namespace rheo
