// test_rolling_engine.cpp: engine-level tests of the rolling-resistance models (cdt, epsd, epsd2)
// and of sliding friction, through the full engine: TOML case -> compile -> make_state ->
// velocity-Verlet steps with the analytic plane wall and the neighbour list. Nothing here calls a
// kernel directly (tests/test_kernels_rolling.cpp does that).
//
// Closed forms: /work/shared/reference/benchmarks.md section 3.1; model equations:
// contact-models.md section 1.5 and docs/physics-cohesion-rolling.md ("Engine-level checks"
// tabulates every number printed here as "ENGINE | ...").
//
// Set-up shared by the tests (the Itasca/Ai et al. flat-surface ball of benchmarks.md section 3):
// ball R = 5 mm, rho = 2500 kg/m^3, E = 10 MPa, nu = 0.25 on a plate of the same material
// (Y* = 5.33 MPa), e = 0.5, mu_r = 0.1, dt = 2e-5 s (0.047 of the Rayleigh time). The plane is
// z = 0 with normal +z. Axis convention: a sphere rolling in +x spins about +y, and its
// contact-point velocity is v_x - c w_y with the lever arm c = R - delta/2 the engine uses.
// Every sphere starts at its Hertz equilibrium overlap m g_n = (4/3) Y* sqrt(R) delta^(3/2), so
// it does not bounce.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "run/simulation.h"
#include "step/step.h"
#include "support/ball_plate.h"

namespace rheo {
namespace {

using namespace rheo::test::ball_plate;

// Hertz overlap that carries the load f on a sphere of effective radius r_eff.
double hertz_overlap(double f, double r_eff) {
    return std::pow(f / ((4.0 / 3.0) * kYStar * std::sqrt(r_eff)), 2.0 / 3.0);
}

// The ball/plate case (tests/support/ball_plate.h) with the rolling parameters, on the plane.
struct Case : test::ball_plate::Case {
    Case() {
        rolling = "none";
        cohesion = "none";
        rolling_friction = 0.1;
        rolling_damping = 0.3;
        cohesion_energy_density = 0.0;
    }
};

// A sphere resting on the plane (at its equilibrium overlap under the normal gravity g_n),
// moving with v_x and spinning with w_y.
Sphere resting_sphere(double g_n, double vx, double wy) {
    const double delta = hertz_overlap(sphere_mass(kRadius) * g_n, kRadius);
    return Sphere{{0.0, 0.0, kRadius - delta}, {vx, 0.0, 0.0}, {0.0, wy, 0.0}, kRadius};
}

// w_y of rolling without slip at speed v: the engine's lever arm is R - delta/2.
double rolling_spin(double v, double g_n) {
    const double delta = hertz_overlap(sphere_mass(kRadius) * g_n, kRadius);
    return v / (kRadius - 0.5 * delta);
}

// Least-squares slope of y(t).
double slope(const std::vector<double>& t, const std::vector<double>& y) {
    const double n = static_cast<double>(t.size());
    double st = 0, sy = 0, stt = 0, sty = 0;
    for (std::size_t k = 0; k < t.size(); ++k) {
        st += t[k];
        sy += y[k];
        stt += t[k] * t[k];
        sty += t[k] * y[k];
    }
    return (n * sty - st * sy) / (n * stt - st * st);
}

// ---------------------------------------------------------------------------------------------
// A sphere rolling without slip on a horizontal plane decelerates at (5/7) mu_r g and stops
// after 7 v0^2/(10 mu_r g) at t = 7 v0/(5 mu_r g) (benchmarks.md 3.1). v0 = 0.5 m/s: 0.1784 m
// and 0.7135 s. The brief's check is CDT; epsd and epsd2 are run too. With epsd the contact
// already exists when the rolling starts, so its spring starts at zero and the uncapped dashpot
// gives the documented entry kick (docs: ~1.6 % of the spin for 3 steps), ~ -1 % in distance.

void expect_stops(const std::string& model) {
    const double v0 = 0.5, mu_r = 0.1;
    Case c;
    c.rolling = model;
    c.rolling_friction = mu_r;
    c.spheres.push_back(resting_sphere(kG, v0, rolling_spin(v0, kG)));
    Simulation sim = make_sim(c.toml());
    State& s = sim.state;
    const double x0 = s.x[0];
    double t_stop = -1.0, x_stop = 0.0, vmax = v0;
    for (int k = 0; k < 60000 && t_stop < 0.0; ++k) {
        const double t_prev = s.time, x_prev = s.x[0], v_prev = s.vx[0];
        step_once(sim);
        ASSERT_FALSE(s.diag.failed) << s.diag.failure;
        vmax = std::max(vmax, s.vx[0]);
        if (s.vx[0] <= 0.0) {  // linear interpolation of the zero crossing of v_x
            const double f = v_prev / (v_prev - s.vx[0]);
            t_stop = t_prev + f * (s.time - t_prev);
            x_stop = x_prev + f * (s.x[0] - x_prev) - x0;
        }
    }
    ASSERT_GT(t_stop, 0.0) << "the sphere never stopped";
    const double d_exp = 7.0 * v0 * v0 / (10.0 * mu_r * kG);
    const double t_exp = 7.0 * v0 / (5.0 * mu_r * kG);
    report(model + " rolling: stopping distance [m]", d_exp, x_stop, "2 %");
    report(model + " rolling: stop time [s]", t_exp, t_stop, "2 %");
    // 2 %: the lever arm R - delta/2 (delta/R = 1.7e-3) and the tangential-spring start-up
    // transient are far below that; the step quantises t to 2e-5 s (3e-5 relative).
    EXPECT_LT(rel(x_stop, d_exp), 0.02);
    EXPECT_LT(rel(t_stop, t_exp), 0.02);
    EXPECT_LE(vmax, v0 * (1.0 + 1e-6)) << "a rolling sphere must never speed up";
}

TEST(RollingEngine, CdtStoppingDistanceAndTime) {
    const Timer timer;
    expect_stops("cdt");
}

TEST(RollingEngine, EpsdStoppingDistanceAndTime) {
    const Timer timer;
    expect_stops("epsd");
}

TEST(RollingEngine, Epsd2StoppingDistanceAndTime) {
    const Timer timer;
    expect_stops("epsd2");
}

// ---------------------------------------------------------------------------------------------
// Pure spin: a sphere spinning in place about a horizontal axis, v = 0. With sliding friction
// the slipping contact would also accelerate the centre (and spin down through friction), which
// is not the closed form; with friction = 0 only the rolling torque mu_r m g R acts, and
// w(t) = w0 - (5 mu_r g/(2R)) t exactly (benchmarks.md 3.1). 490.5 rad/s^2 here.

void expect_pure_spin(const std::string& model) {
    const double w0 = 60.0, mu_r = 0.1;
    Case c;
    c.rolling = model;
    c.rolling_friction = mu_r;
    c.friction = 0.0;
    c.spheres.push_back(resting_sphere(kG, 0.0, w0));
    Simulation sim = make_sim(c.toml());
    State& s = sim.state;
    std::vector<double> t, w;
    double max_v = 0.0;
    while (s.wy[0] > 0.2 * w0) {
        step_once(sim);
        ASSERT_FALSE(s.diag.failed) << s.diag.failure;
        max_v = std::max(max_v, std::hypot(s.vx[0], s.vy[0]));
        if (s.time > 2e-3) {  // skip the first steps (EPSD2: the spring saturates in one step)
            t.push_back(s.time);
            w.push_back(s.wy[0]);
        }
        ASSERT_LT(s.time, 1.0) << "the spin does not decay";
    }
    const double alpha = -slope(t, w);
    const double expected = 5.0 * mu_r * kG / (2.0 * kRadius);
    report(model + " pure spin: angular deceleration [rad/s^2]", expected, alpha, "2 %");
    // 2 %: only the lever arm R* = R and the elastic force k_n delta = m g (start at the Hertz
    // equilibrium) enter; both are exact to ~1e-4 here.
    EXPECT_LT(rel(alpha, expected), 0.02);
    EXPECT_LT(max_v, 1e-9) << "without friction the centre must not move";
}

TEST(RollingEngine, CdtPureSpinDeceleration) {
    const Timer timer;
    expect_pure_spin("cdt");
}

TEST(RollingEngine, Epsd2PureSpinDeceleration) {
    const Timer timer;
    expect_pure_spin("epsd2");
}

// ---------------------------------------------------------------------------------------------
// Incline (gravity tilted, plane fixed): g = g (sin th, 0, -cos th), mu = 0.8, mu_r = 0.1.
// tan th = 0.05 < mu_r: the sphere must stay put; after 0.5 s of settling it may drift less than
// 1e-6 m over the next 1 s (the elastic give of the tangential and rolling springs, ~1e-5 m for
// epsd, happens during the settling).
// tan th = 0.2 > mu_r: it rolls (no slip: the friction needed is 0.13 m g cos th < mu m g cos th)
// with a = (5/7) g (sin th - mu_r cos th) = 0.6872 m/s^2, fitted to v_x over 0.1 s - 0.5 s.

Case incline_case(const std::string& model, double tan_theta) {
    const double th = std::atan(tan_theta);
    Case c;
    c.rolling = model;
    c.rolling_friction = 0.1;
    c.gravity = {kG * std::sin(th), 0.0, -kG * std::cos(th)};
    c.spheres.push_back(resting_sphere(kG * std::cos(th), 0.0, 0.0));
    return c;
}

void expect_held_on_incline(const std::string& model) {
    Simulation sim = make_sim(incline_case(model, 0.05).toml());
    State& s = sim.state;
    const double x_start = s.x[0];
    ASSERT_TRUE(sim.advance(25000)) << s.diag.failure;  // 0.5 s
    const double x_settled = s.x[0];
    double drift = 0.0;
    for (int k = 0; k < 50000; ++k) {  // 1 s
        step_once(sim);
        ASSERT_FALSE(s.diag.failed) << s.diag.failure;
        drift = std::max(drift, std::fabs(s.x[0] - x_settled));
    }
    report(model + " incline tan th = 0.05 < mu_r: drift over 1 s [m]", 0.0, drift, "< 1e-6 m");
    report(model + " incline tan th = 0.05: elastic give while settling [m]", 0.0,
           x_settled - x_start, "< 1e-4 m");
    // Tolerances: drift < 1e-6 m over 1 s; the elastic give is bounded by 1e-4 m (measured
    // 0.7 um for epsd2 and 20 um for epsd, whose k_r = 2.25 k_n mu_r^2 R^2 is 57x softer).
    EXPECT_LT(drift, 1e-6);
    EXPECT_LT(std::fabs(x_settled - x_start), 1e-4);
    EXPECT_LT(std::fabs(s.wy[0]), 1e-6);
}

void expect_rolls_down_incline(const std::string& model) {
    const double tan_theta = 0.2, mu_r = 0.1, th = std::atan(tan_theta);
    Simulation sim = make_sim(incline_case(model, tan_theta).toml());
    State& s = sim.state;
    std::vector<double> t, v;
    double max_slip = 0.0;
    while (s.time < 0.5) {
        step_once(sim);
        ASSERT_FALSE(s.diag.failed) << s.diag.failure;
        if (s.time >= 0.1) {
            t.push_back(s.time);
            v.push_back(s.vx[0]);
            const double c = kRadius - 0.5 * (kRadius - s.z[0]);
            max_slip = std::max(max_slip, std::fabs(s.vx[0] - c * s.wy[0]));
        }
    }
    const double a = slope(t, v);
    const double expected = (5.0 / 7.0) * kG * (std::sin(th) - mu_r * std::cos(th));
    report(model + " incline tan th = 0.2 > mu_r: acceleration [m/s^2]", expected, a, "3 %");
    // 3 %: the fit window starts after the spring has saturated (epsd: ~20 ms, with the
    // eta_r = 0.3 dashpot ringing out by 0.1 s); lever-arm corrections are ~1e-3.
    EXPECT_LT(rel(a, expected), 0.03);
    EXPECT_LT(max_slip, 1e-4) << "it must roll, not slide";
}

TEST(RollingEngine, Epsd2HoldsOnShallowIncline) {
    const Timer timer;
    expect_held_on_incline("epsd2");
}

TEST(RollingEngine, EpsdHoldsOnShallowIncline) {
    const Timer timer;
    expect_held_on_incline("epsd");
}

TEST(RollingEngine, Epsd2RollsDownSteepIncline) {
    const Timer timer;
    expect_rolls_down_incline("epsd2");
}

TEST(RollingEngine, EpsdRollsDownSteepIncline) {
    const Timer timer;
    expect_rolls_down_incline("epsd");
}

// ---------------------------------------------------------------------------------------------
// Slip-to-roll transition (rolling none, sliding friction mu = 0.3): a sphere launched with
// u0 = 1 m/s and w = 0 slides with u = u0 - mu g t, w = (5/2) mu g t/R until
// t* = 2 u0/(7 mu g) = 0.0971 s, then rolls at 5 u0/7 = 0.7143 m/s (benchmarks.md 3.1).

TEST(RollingEngine, SlipToRollTransition) {
    const Timer timer;
    const double u0 = 1.0, mu = 0.3;
    Case c;
    c.rolling = "none";
    c.friction = mu;
    c.spheres.push_back(resting_sphere(kG, u0, 0.0));
    Simulation sim = make_sim(c.toml());
    State& s = sim.state;
    const double t_exp = 2.0 * u0 / (7.0 * mu * kG);
    auto slip = [&]() { return s.vx[0] - (kRadius - 0.5 * (kRadius - s.z[0])) * s.wy[0]; };
    double t_star = -1.0, u_half = 0.0;
    std::vector<double> after;
    while (s.time < 3.0 * t_exp) {
        const double t_prev = s.time, slip_prev = slip();
        step_once(sim);
        ASSERT_FALSE(s.diag.failed) << s.diag.failure;
        const double sl = slip();
        if (t_star < 0.0 && sl <= 0.0) t_star = t_prev + slip_prev / (slip_prev - sl) * kDt;
        if (u_half == 0.0 && s.time >= 0.5 * t_exp) u_half = s.vx[0];
        if (s.time >= 2.0 * t_exp) after.push_back(s.vx[0]);
    }
    ASSERT_GT(t_star, 0.0) << "the sphere never started rolling";
    double u_final = 0.0;
    for (double u : after) u_final += u / static_cast<double>(after.size());
    report("slip-to-roll: transition time [s]", t_exp, t_star, "2 %");
    report("slip-to-roll: final speed [m/s]", 5.0 * u0 / 7.0, u_final, "2 %");
    report("slip-to-roll: speed at t*/2 [m/s]", u0 - mu * kG * 0.5 * t_exp, u_half, "2 %");
    // 2 %: Coulomb sliding is exact while slipping (F_t = mu |F_n|, F_n = m g at the Hertz
    // equilibrium); the time is resolved to one step (2e-4 of t*).
    EXPECT_LT(rel(t_star, t_exp), 0.02);
    EXPECT_LT(rel(u_final, 5.0 * u0 / 7.0), 0.02);
    EXPECT_LT(rel(u_half, u0 - mu * kG * 0.5 * t_exp), 0.02);
}

// ---------------------------------------------------------------------------------------------
// At rest. A sphere rolls from 0.02 m/s to a stop (at 0.029 s), then sits. Over the window
// 0.1 s - 0.5 s (20000 steps) we count the steps on which the sign changes ("flips") of
//   * w_y at the end of the step, and of the spin the kernel saw (the half-step spin of
//     velocity Verlet, w_y - (dt/2) T_y/I with the step's torque T_y), and
//   * the torque T_y of the wall on the sphere (rolling + friction).
// epsd/epsd2: after the stop the sphere rocks once or twice on its rolling spring and the
// rocking decays (epsd: its eta_r = 0.3 dashpot, ~e^(-40 t); epsd2: through the tangential
// dashpot). A rocking period is >= 150 steps, so flips are < 1 % of the steps; over the last
// 0.1 s of the window |w_y| is below 1e-5 rad/s (the spin at 0.02 m/s is 4 rad/s) and the
// sphere moves less than 1e-9 m.
// cdt: the torque has the constant magnitude mu_r m g R whatever |w|, so it overshoots on every
// step and flips sign on every step (Ai et al.'s model A chatter; benchmarks.md section 3,
// docs/physics-cohesion-rolling.md "Chatter at rest"). With velocity Verlet the alternating
// torque cancels over each full step: the half-step spin flips sign every step while the
// full-step spin w_y stays at a constant non-zero value, and the sphere creeps at v = R w_y
// without ever stopping. This test documents that behaviour (numbers in the docs table).

struct RestRecord {
    int steps = 0;
    int spin_flips = 0;       // w_y at the end of the step
    int half_spin_flips = 0;  // the half-step spin the kernel evaluated
    int torque_flips = 0;     // T_y of the wall on the sphere
    double max_w_early = 0.0;  // max |w_y| over the first 0.1 s of the window
    double max_w_late = 0.0;   // max |w_y| over the last 0.1 s of the window
    double min_torque = 1e300;  // min |T_y| over the window
    double creep = 0.0;         // displacement over the last 0.1 s of the window [m]
};

RestRecord rest_after_rolling(const std::string& model) {
    const double v0 = 0.02;
    Case c;
    c.rolling = model;
    c.rolling_friction = 0.1;
    c.spheres.push_back(resting_sphere(kG, v0, rolling_spin(v0, kG)));
    Simulation sim = make_sim(c.toml());
    State& s = sim.state;
    const double inv_i = s.inv_inertia[0];
    RestRecord r;
    EXPECT_TRUE(sim.advance(5000)) << s.diag.failure;  // 0.1 s: it stopped at 0.029 s
    double x_late = 0.0;
    auto flip = [](double a, double b) { return a != 0.0 && b != 0.0 && (a > 0.0) != (b > 0.0); };
    double w_prev = s.wy[0], half_prev = 0.0, t_prev = s.ty[0];
    const int n = 20000;
    for (int k = 0; k < n; ++k) {
        step_once(sim);
        EXPECT_FALSE(s.diag.failed) << s.diag.failure;
        const double half = s.wy[0] - 0.5 * kDt * s.ty[0] * inv_i;
        ++r.steps;
        r.spin_flips += flip(s.wy[0], w_prev);
        if (k > 0) r.half_spin_flips += flip(half, half_prev);
        r.torque_flips += flip(s.ty[0], t_prev);
        w_prev = s.wy[0];
        half_prev = half;
        t_prev = s.ty[0];
        if (k < 5000) r.max_w_early = std::max(r.max_w_early, std::fabs(s.wy[0]));
        if (k == n - 5001) x_late = s.x[0];
        if (k >= n - 5000) r.max_w_late = std::max(r.max_w_late, std::fabs(s.wy[0]));
        r.min_torque = std::min(r.min_torque, std::fabs(s.ty[0]));
    }
    r.creep = s.x[0] - x_late;
    return r;
}

void expect_no_chatter(const std::string& model) {
    const RestRecord r = rest_after_rolling(model);
    const double steps = r.steps;
    report(model + " at rest: fraction of steps on which w_y flips sign", 0.0, r.spin_flips / steps,
           "< 0.01");
    report(model + " at rest: fraction of steps on which the half-step spin flips", 0.0,
           r.half_spin_flips / steps, "< 0.01");
    report(model + " at rest: fraction of steps on which the wall torque flips", 0.0,
           r.torque_flips / steps, "< 0.01");
    report(model + " at rest: max |w_y| over 0.1-0.2 s [rad/s]", 0.0, r.max_w_early, "-");
    report(model + " at rest: max |w_y| over 0.4-0.5 s [rad/s]", 0.0, r.max_w_late, "< 1e-5");
    report(model + " at rest: creep over 0.4-0.5 s [m]", 0.0, r.creep, "< 1e-9");
    // Tolerances: flips on < 1 % of the steps (chatter would be ~100 %); |w_y| < 1e-5 rad/s and
    // motion < 1e-9 m over the last 0.1 s (the decayed rocking; 4 rad/s before the stop).
    EXPECT_LT(r.spin_flips / steps, 0.01);
    EXPECT_LT(r.half_spin_flips / steps, 0.01);
    EXPECT_LT(r.torque_flips / steps, 0.01);
    EXPECT_LT(r.max_w_late, 1e-5);
    EXPECT_LT(r.max_w_late, 0.01 * r.max_w_early) << "the rocking must decay";
    EXPECT_LT(std::fabs(r.creep), 1e-9);
}

TEST(RollingEngine, EpsdHoldsRestingSphereWithoutChatter) {
    const Timer timer;
    expect_no_chatter("epsd");
}

TEST(RollingEngine, Epsd2HoldsRestingSphereWithoutChatter) {
    const Timer timer;
    expect_no_chatter("epsd2");
}

TEST(RollingEngine, CdtChattersAtRest) {
    const Timer timer;
    const RestRecord r = rest_after_rolling("cdt");
    const double steps = r.steps;
    const double m = sphere_mass(kRadius);
    const double m_max = 0.1 * m * kG * kRadius;  // mu_r m g R
    report("cdt at rest: fraction of steps on which the wall torque flips (chatter)", 1.0,
           r.torque_flips / steps, "> 0.9");
    report("cdt at rest: fraction of steps on which the half-step spin flips", 1.0,
           r.half_spin_flips / steps, "> 0.9");
    report("cdt at rest: fraction of steps on which w_y flips sign", 0.0, r.spin_flips / steps,
           "documented");
    report("cdt at rest: min |T_y| / (mu_r m g R)", 1.0, r.min_torque / m_max, "documented");
    report("cdt at rest: max |w_y| over 0.4-0.5 s [rad/s]", 0.0, r.max_w_late, "documented");
    report("cdt at rest: creep over 0.4-0.5 s [m]", 0.0, r.creep, "documented");
    // Documented behaviour of the model (not an implementation defect): the torque and the spin
    // the kernel sees flip sign on > 90 % of the steps, and the torque keeps (about) its full
    // magnitude instead of decaying.
    EXPECT_GT(r.torque_flips / steps, 0.9);
    EXPECT_GT(r.half_spin_flips / steps, 0.9);
    EXPECT_GT(r.min_torque, 0.5 * m_max);
}

// ---------------------------------------------------------------------------------------------
// Particle-particle rolling resistance. There is no gravity; two R = 5 mm spheres along x are
// held together by SJKR cohesion (k = 1e5 J/m^3), which gives them a compressive elastic
// normal force F_el = k A at the zero-load overlap delta_eq (about 19.5 um, solved below with
// the exact lens area), so the rolling cap mu_r R* F_el is not zero. R* = 2.5 mm.

constexpr double kCohesion = 1e5;

// Zero-load overlap of two equal spheres with SJKR + Hertz: (4/3) Y* sqrt(R*) d^(3/2) = k A(d),
// A = (pi/4) d (4R - d) (exact lens for equal radii). Bisection on the stable root.
double sjkr_pair_equilibrium(double r) {
    const double r_eff = 0.5 * r;
    auto net = [&](double d) {
        return (4.0 / 3.0) * kYStar * std::sqrt(r_eff) * std::pow(d, 1.5) -
               kCohesion * 0.25 * kPi * d * (4.0 * r - d);
    };
    double lo = 1e-9, hi = 1e-3;  // net < 0 at lo (attraction wins), > 0 at hi
    for (int k = 0; k < 200; ++k) {
        const double mid = 0.5 * (lo + hi);
        (net(mid) < 0.0 ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

Case cohesive_pair(const std::string& model, const Vec3& w0, const Vec3& w1) {
    const double d = sjkr_pair_equilibrium(kRadius);
    Case c;
    c.rolling = model;
    c.cohesion = "sjkr";
    c.cohesion_energy_density = kCohesion;
    c.gravity = {0.0, 0.0, 0.0};
    c.plane = false;
    const double half = kRadius - 0.5 * d;
    c.spheres.push_back(Sphere{{-half, 0.0, 0.0}, {}, w0, kRadius});
    c.spheres.push_back(Sphere{{half, 0.0, 0.0}, {}, w1, kRadius});
    return c;
}

std::int64_t pair_entry(const State& s, int i, int j) {
    for (std::int64_t k = s.nbr.start[i]; k < s.nbr.start[i + 1]; ++k)
        if (s.nbr.j[k] == j) return k;
    return -1;
}

// Counter-rotating spheres (w0 = +w ez, w1 = -w ez) roll on each other without slip: the
// contact-point velocities match, no friction acts, and each sphere spins down at
// mu_r R* F_el / I (CDT and, once saturated after one step, EPSD2): 587 rad/s^2.
void expect_pair_rolling_decelerates(const std::string& model) {
    const double w = 50.0, mu_r = 0.1;
    Simulation sim = make_sim(
        cohesive_pair(model, {0.0, 0.0, w}, {0.0, 0.0, -w}).toml());
    State& s = sim.state;
    const double d = sjkr_pair_equilibrium(kRadius);
    const double f_el = kCohesion * 0.25 * kPi * d * (4.0 * kRadius - d);
    const double inertia = 0.4 * sphere_mass(kRadius) * kRadius * kRadius;
    const double expected = mu_r * 0.5 * kRadius * f_el / inertia;
    std::vector<double> t, w0, w1;
    bool monotonic = true;
    double w_prev = s.wz[0];
    while (s.wz[0] > 0.2 * w) {
        step_once(sim);
        ASSERT_FALSE(s.diag.failed) << s.diag.failure;
        ASSERT_LT(s.time, 1.0) << "the relative rotation does not decay";
        if (s.wz[0] > w_prev) monotonic = false;
        w_prev = s.wz[0];
        if (s.time > 1e-3) {
            t.push_back(s.time);
            w0.push_back(s.wz[0]);
            w1.push_back(s.wz[1]);
        }
    }
    const double a0 = -slope(t, w0), a1 = slope(t, w1);
    report(model + " pair rolling: spin-down of sphere 0 [rad/s^2]", expected, a0, "2 %");
    report(model + " pair rolling: spin-down of sphere 1 [rad/s^2]", expected, a1, "2 %");
    // 2 %: F_el = k A(delta_eq) holds while the pair sits at delta_eq (it starts there);
    // R* = R/2 exactly.
    EXPECT_TRUE(monotonic) << "the relative rotation must decay monotonically";
    EXPECT_LT(rel(a0, expected), 0.02);
    EXPECT_LT(rel(a1, expected), 0.02);
}

TEST(RollingEngine, CdtPairRollingDecelerates) {
    const Timer timer;
    expect_pair_rolling_decelerates("cdt");
}

TEST(RollingEngine, Epsd2PairRollingDecelerates) {
    const Timer timer;
    expect_pair_rolling_decelerates("epsd2");
}

// Newton's third law for the torques. Sphere 0 spins about z, sphere 1 about y (dw is normal to
// n = -ex, and the contact slips, so friction acts too). For the neighbour-list entry of the
// pair, with F the force on 0 and c_0 + c_1 = r:
//   torque on 0 = -c_0 n x F - M_r,  torque on 1 = -c_1 n x F + M_r
// so (a) tau_0 + tau_1 + (x_0 - x_1) x F = 0 (angular momentum is exchanged, not created),
// (b) the rolling parts -M_r and +M_r are equal and opposite, and (CDT) -M_r is exactly
// -mu_r R* F_el dw_t/|dw|: normal to n and opposing the relative rotation; and (c) the total
// angular momentum L = sum(I w + x x m v) of the isolated pair is conserved by the integrator.
void expect_torque_pair_balances(const std::string& model) {
    const double w = 40.0, mu_r = 0.1;
    Simulation sim = make_sim(
        cohesive_pair(model, {0.0, 0.0, w}, {0.0, 0.3 * w, 0.0}).toml());
    State& s = sim.state;
    auto ang_mom = [&]() {
        Vec3 l;
        for (int i = 0; i < s.n; ++i) {
            const double inertia = 1.0 / s.inv_inertia[i];
            const Vec3 x{s.x[i], s.y[i], s.z[i]}, v{s.vx[i], s.vy[i], s.vz[i]};
            l += inertia * Vec3{s.wx[i], s.wy[i], s.wz[i]} + s.mass[i] * cross(x, v);
        }
        return l;
    };
    const Vec3 l0 = ang_mom();
    double worst_balance = 0.0, worst_rolling = 0.0, worst_perp = 0.0, worst_cdt = 0.0;
    double max_mr = 0.0, worst_dl = 0.0;
    for (int step_k = 0; step_k < 2000; ++step_k) {
        step_once(sim);
        ASSERT_FALSE(s.diag.failed) << s.diag.failure;
        const std::int64_t k = pair_entry(s, 0, 1);
        ASSERT_GE(k, 0);
        ASSERT_TRUE(s.nbr.touching[k]);
        const Vec3 d{s.x[0] - s.x[1], s.y[0] - s.y[1], s.z[0] - s.z[1]};
        const double r = norm(d);
        const Vec3 n = d / r;
        const double delta = 2.0 * kRadius - r;
        const double c = kRadius - 0.5 * delta;
        const double* rec = s.nbr.result_of(k);
        const Vec3 f{rec[0], rec[1], rec[2]};
        const Vec3 t0{rec[3], rec[4], rec[5]};
        const Vec3 t1{rec[6], rec[7], rec[8]};
        const double scale = norm(t0) + norm(t1);
        worst_balance = std::max(worst_balance, norm(t0 + t1 + cross(d, f)) / scale);
        const Vec3 roll0 = t0 + c * cross(n, f);  // -M_r
        const Vec3 roll1 = t1 + c * cross(n, f);  // +M_r
        max_mr = std::max(max_mr, norm(roll0));
        worst_rolling = std::max(worst_rolling, norm(roll0 + roll1) / norm(roll0));
        if (model == "cdt") {
            // The kernel saw the half-step spins w - (dt/2) T/I (T: the step's total torque,
            // here the one contact's). CDT: -M_r on 0 is -mu_r F_el R* dw_t/|dw| with the full
            // |dw| (a small normal component of dw appears as the pair turns), and
            // F_el = (4/3) Y* sqrt(R*) delta^(3/2).
            auto half = [&](int i) {
                const double h = 0.5 * kDt * s.inv_inertia[i];
                return Vec3{s.wx[i] - h * s.tx[i], s.wy[i] - h * s.ty[i], s.wz[i] - h * s.tz[i]};
            };
            const Vec3 dw = half(0) - half(1);
            const Vec3 dw_t = dw - dot(dw, n) * n;
            const double f_el =
                (4.0 / 3.0) * kYStar * std::sqrt(0.5 * kRadius) * std::pow(delta, 1.5);
            const Vec3 expected = (-mu_r * f_el * 0.5 * kRadius / norm(dw)) * dw_t;
            worst_cdt = std::max(worst_cdt, norm(roll0 - expected) / norm(expected));
            worst_perp = std::max(worst_perp, std::fabs(dot(roll0, n)) / norm(roll0));
        }
        worst_dl = std::max(worst_dl, norm(ang_mom() - l0) / norm(l0));
    }
    report(model + " pair torques: |tau_0 + tau_1 + d x F| / (|tau_0| + |tau_1|)", 0.0,
           worst_balance, "1e-12");
    report(model + " pair torques: |M_r(0) + M_r(1)| / |M_r|", 0.0, worst_rolling, "1e-12");
    report(model + " pair: total angular momentum drift (relative)", 0.0, worst_dl, "1e-10");
    // Round-off bounds: every identity is exact algebra in the contact law and the integrator.
    EXPECT_LT(worst_balance, 1e-12);
    EXPECT_LT(worst_rolling, 1e-12);
    EXPECT_LT(worst_perp, 1e-12);
    EXPECT_GT(max_mr, 0.0);
    EXPECT_LT(worst_dl, 1e-10);
    if (model == "cdt") {
        report("cdt pair torques: |M_r - mu_r R* F_el dw_t/|dw|| / |M_r|", 0.0, worst_cdt, "1e-9");
        EXPECT_LT(worst_cdt, 1e-9);
    }
}

TEST(RollingEngine, CdtPairTorquesObeyNewtonsThirdLaw) {
    const Timer timer;
    expect_torque_pair_balances("cdt");
}

TEST(RollingEngine, EpsdPairTorquesObeyNewtonsThirdLaw) {
    const Timer timer;
    expect_torque_pair_balances("epsd");
}

}  // namespace
}  // namespace rheo
