// test_engine_properties.cpp: whole-engine invariants on many-particle scenes.
//
//   * Newton's third law (sum of all forces = 0 to round-off, every step) and conservation of
//     linear and angular momentum in a dense random box without walls or gravity;
//   * energy conservation of an elastic, frictionless gas in a box of six plane walls;
//   * the neighbour list finds exactly the brute-force contact set, before and after rebuilds,
//     and the rebuild schedule (skin) does not change the trajectory;
//   * frame invariance: rotating the whole scene rotates the forces and torques;
//   * bit-identical results for 1 and 2 OpenMP threads.
// Every scene is built through the TOML input path (tests/support/scenarios.h). Tolerances are
// stated at each check; they are round-off bounds unless said otherwise.
#include <gtest/gtest.h>

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "measure/probes.h"
#include "step/step.h"
#include "support/scenarios.h"

namespace rheo {
namespace {

using scenarios::PackingSpec;
using scenarios::Scene;
using scenarios::SceneMaterial;

double seconds_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

Vec3 particle_vec(const std::vector<double>& ax, const std::vector<double>& ay,
                  const std::vector<double>& az, int i) {
    return {ax[i], ay[i], az[i]};
}

// Total angular momentum about the origin: sum m x × v + I w (I = 0.4 m R^2).
Vec3 angular_momentum(const State& s) {
    Vec3 l;
    for (int i = 0; i < s.n; ++i) {
        const Vec3 x = particle_vec(s.x, s.y, s.z, i), v = particle_vec(s.vx, s.vy, s.vz, i);
        l += s.mass[i] * cross(x, v) + (1.0 / s.inv_inertia[i]) * particle_vec(s.wx, s.wy, s.wz, i);
    }
    return l;
}

// Magnitude scale of the angular momentum: sum |m x × v| + |I w|.
double angular_momentum_scale(const State& s) {
    double a = 0;
    for (int i = 0; i < s.n; ++i) {
        const Vec3 x = particle_vec(s.x, s.y, s.z, i), v = particle_vec(s.vx, s.vy, s.vz, i);
        a += s.mass[i] * norm(cross(x, v)) +
             norm(particle_vec(s.wx, s.wy, s.wz, i)) / s.inv_inertia[i];
    }
    return a;
}

// A dense jittered packing: 7^3 = 343 spheres, R = 1 mm +- 5 %, lattice spacing 1.96 mm,
// jitter +-20 um: neighbours overlap by up to ~0.2 R, so every particle starts in contact.
PackingSpec dense_packing(std::uint64_t seed) {
    PackingSpec p;
    p.nx = p.ny = p.nz = 7;
    p.spacing = 1.96e-3;
    p.origin = {-3 * p.spacing, -3 * p.spacing, -3 * p.spacing};
    p.r_mean = 1e-3;
    p.r_spread = 0.05;
    p.jitter = 2e-5;
    p.v_rms = 0.3;
    p.w_rms = 100.0;
    p.seed = seed;
    return p;
}

// The packing `p` (centred on the origin, 7 spheres a side) in a box of six walls half a
// spacing outside the outer centres.
Scene boxed(const PackingSpec& p) {
    Scene scene = scenarios::random_packing(p);
    const double half = 3.5 * p.spacing;
    scene.walls = scenarios::box_walls({-half, -half, -half}, {half, half, half});
    return scene;
}

// ---------------------------------------------------------------- Newton's third law, momentum

TEST(EngineProperties, NewtonThirdLawAndMomentumConservation) {
    const scenarios::OmpThreads one_thread(1);  // see scenarios.h
    // Dense random box, no gravity, no walls, e = 0.5, mu = 0.3, 343 spheres, 3000 steps.
    // Tolerances: |sum_i F_i| <= 1e-12 sum_i |F_i| every step (round-off: the per-entry pair
    // forces enter i and j with opposite signs); linear momentum conserved to 1e-10 of |P0|
    // (P0 set by a drift velocity) and angular momentum about the origin to 1e-10 of
    // sum |m x × v| + |I w| (torques and forces are consistent: the lever arms
    // c_i + c_j = |x_i - x_j|).
    PackingSpec p = dense_packing(11);
    p.drift = {0.3, -0.2, 0.1};
    const Scene scene = scenarios::random_packing(p);
    SceneMaterial mat;
    mat.dt = 1e-6;
    Simulation sim = scenarios::make_scene(scene, mat);
    State& s = sim.state;
    const Vec3 p0 = linear_momentum(s);
    const Vec3 l0 = angular_momentum(s);
    const double l_scale = angular_momentum_scale(s);
    double worst_f = 0, worst_p = 0, worst_l = 0;
    std::int64_t contacts_max = 0;
    const auto t0 = std::chrono::steady_clock::now();
    for (int k = 0; k < 3000; ++k) {
        step(sim.model(), s);
        ASSERT_FALSE(s.diag.failed) << s.diag.failure;
        Vec3 sum;
        double mag = 0;
        for (int i = 0; i < s.n; ++i) {
            const Vec3 f = particle_vec(s.fx, s.fy, s.fz, i);
            sum += f;
            mag += norm(f);
        }
        if (mag > 0) worst_f = std::max(worst_f, norm(sum) / mag);
        worst_p = std::max(worst_p, norm(linear_momentum(s) - p0) / norm(p0));
        worst_l = std::max(worst_l, norm(angular_momentum(s) - l0) / l_scale);
        contacts_max = std::max(contacts_max, pair_contacts(s));
        EXPECT_LE(norm(sum), 1e-12 * mag) << "step " << s.step;
    }
    const double secs = seconds_since(t0);
    std::printf("BENCH | Newton 3rd law | max norm(sum F)/sum norm(F), 3000 steps | 0 | %.3g | - | 1e-12\n",
                worst_f);
    std::printf("BENCH | Momentum | max norm(P-P0)/norm(P0), 3000 steps | 0 | %.3g | - | 1e-10\n",
                worst_p);
    std::printf("BENCH | Angular momentum | max norm(L-L0)/scale, 3000 steps | 0 | %.3g | - | 1e-10\n",
                worst_l);
    std::printf("  (%d spheres, up to %lld touching pairs, %.2f s)\n", s.n,
                static_cast<long long>(contacts_max), secs);
    EXPECT_GT(contacts_max, s.n);  // the box is dense: more contacts than particles
    EXPECT_LE(worst_p, 1e-10);
    EXPECT_LE(worst_l, 1e-10);
}

// ---------------------------------------------------------------- energy

TEST(EngineProperties, EnergyConservedInElasticFrictionlessGas) {
    const scenarios::OmpThreads one_thread(1);  // see scenarios.h
    // 32 spheres (R = 1 mm +- 10 %, E = 10 MPa) in a 12 mm box of six rigid plane walls, no
    // gravity, e = 1, mu = 0, v_rms = 0.5 m/s per component. dt = t_c / 50, t_c the Hertz
    // contact time of two mean spheres at 2 m/s. Total energy (kinetic + Hertz elastic
    // (8/15) Y* sqrt(R*) delta^(5/2)) sampled every 100 steps stays within 0.1 % of its initial
    // value over 1e5 steps.
    const PackingSpec p{.nx = 4, .ny = 4, .nz = 2, .origin = {1.5e-3, 1.5e-3, 4.5e-3}, .spacing = 3e-3,
                        .r_mean = 1e-3, .r_spread = 0.1, .jitter = 3e-4, .v_rms = 0.5, .drift = {},
                        .w_rms = 50.0, .seed = 5};
    Scene scene = scenarios::random_packing(p);
    scene.walls = scenarios::box_walls({0, 0, 0}, {12e-3, 12e-3, 12e-3});
    SceneMaterial mat;
    mat.restitution = 1.0;
    mat.friction = 0.0;
    const double m_mean = scenarios::sphere_mass(mat.grain, 1e-3);
    const double t_c = scenarios::hertz_prediction(scenarios::effective_modulus(mat.grain, mat.grain),
                                                   0.5e-3, 0.5 * m_mean, 2.0)
                           .contact_time;
    mat.dt = t_c / 50;
    Simulation sim = scenarios::make_scene(scene, mat);
    State& s = sim.state;
    auto energy = [&] {
        const EnergySample k = kinetic_energy(s);
        return k.translational + k.rotational + scenarios::hertz_potential_energy(sim);
    };
    const double e0 = energy();
    double worst = 0;
    std::int64_t pair_hits = 0, wall_hits = 0;
    const auto t0 = std::chrono::steady_clock::now();
    for (int k = 0; k < 100000; ++k) {
        step(sim.model(), s);
        if (s.diag.failed) FAIL() << s.diag.failure;
        pair_hits += pair_contacts(s);
        wall_hits += wall_contacts(s);
        if ((k + 1) % 100 == 0) worst = std::max(worst, std::fabs(energy() - e0) / e0);
    }
    const double secs = seconds_since(t0);
    const double e1 = energy();
    std::printf("BENCH | Energy (e=1, mu=0 gas) | max abs(E-E0)/E0, 1e5 steps | 0 | %.3g | - | 1e-3\n",
                worst);
    // A contact lasts about t_c / dt = 50 steps: contact-steps / 50 estimates the collisions.
    std::printf("  (dt = %.3g s = t_c/50; ~%lld pair and ~%lld wall collisions; final drift %.3g; "
                "%.2f s)\n", mat.dt, static_cast<long long>(pair_hits / 50),
                static_cast<long long>(wall_hits / 50), (e1 - e0) / e0, secs);
    EXPECT_GT(pair_hits / 50, 500);  // frequent collisions
    EXPECT_LE(worst, 1e-3);
}

// ---------------------------------------------------------------- neighbour list

// Steps `sim` for `steps` steps, comparing the list's touching set with brute force every
// `every` steps (and before the first step). Returns the largest contact count seen.
std::size_t check_contact_sets(Simulation& sim, int steps, int every, const char* label) {
    State& s = sim.state;
    std::size_t largest = 0;
    bool equal = true;
    for (int k = 0; k <= steps; k += every) {
        if (k > 0) {
            EXPECT_TRUE(sim.advance(every)) << s.diag.failure;
        }
        const auto listed = scenarios::touching_pairs_from_list(s);
        const auto brute = scenarios::touching_pairs_brute_force(s);
        EXPECT_EQ(listed, brute) << label << ": after " << k << " steps";
        if (listed != brute) {
            equal = false;
            break;
        }
        largest = std::max(largest, brute.size());
    }
    std::printf("BENCH | Neighbour list (%s) | touching set == brute force (%d checks) | equal | "
                "%s | - | exact\n  (%zu touching pairs at most, %lld builds, skin %.3g m)\n",
                label, steps / every + 1, equal ? "equal" : "DIFFERENT",
                largest, static_cast<long long>(s.nbr.builds), sim.model().skin);
    return largest;
}

TEST(EngineProperties, NeighbourListFindsBruteForceContactSet) {
    const scenarios::OmpThreads one_thread(1);  // see scenarios.h
    // The set of pairs flagged touching in the neighbour list equals the brute-force set over
    // all pairs (exact set equality), before the first step and every 50 steps, with the
    // default skin (0.25 R_min) and several rebuilds on the way, in two boxes of walls:
    //   dense:  343 spheres, R = 1 mm +- 5 %, v_rms 1 m/s, 3000 steps;
    //   poly:   343 spheres, R = 0.8 mm +- 40 % (a loose, strongly polydisperse gas),
    //           v_rms 3 m/s, 3000 steps.
    // e = 0.5, mu = 0.3, dt = 1e-6 s.
    SceneMaterial mat;
    mat.dt = 1e-6;
    // The packing p boxed, 3000 steps: more than `builds` rebuilds and a largest contact set of
    // more than `contacts`.
    const auto check = [&](const PackingSpec& p, const char* name, std::int64_t builds, std::size_t contacts) {
        Simulation sim = scenarios::make_scene(boxed(p), mat);
        const std::size_t largest = check_contact_sets(sim, 3000, 50, name);
        EXPECT_GT(sim.state.nbr.builds, builds) << name;
        EXPECT_GT(largest, contacts) << name;
    };
    PackingSpec dense = dense_packing(21);
    dense.v_rms = 1.0;
    check(dense, "dense", 3, 300u);
    PackingSpec poly = dense_packing(22);
    poly.spacing = 2.3e-3;
    poly.origin = {-3 * poly.spacing, -3 * poly.spacing, -3 * poly.spacing};
    poly.r_mean = 0.8e-3;
    poly.r_spread = 0.4;
    poly.v_rms = 3.0;
    check(poly, "poly", 10, 10u);
}

struct Trajectory {
    std::vector<double> x, y, z, vx, vy, vz, wx, wy, wz;
    std::int64_t builds = 0;
};

Trajectory run_with_skin(const Scene& scene, double skin, int capacity, int steps) {
    SceneMaterial mat;
    mat.dt = 1e-6;
    mat.skin = skin;
    mat.capacity_per_particle = capacity;
    Simulation sim = scenarios::make_scene(scene, mat);
    EXPECT_TRUE(sim.advance(steps)) << sim.state.diag.failure;
    const State& s = sim.state;
    return {s.x, s.y, s.z, s.vx, s.vy, s.vz, s.wx, s.wy, s.wz, s.nbr.builds};
}

// Largest |a - b| over the arrays, relative to the largest |a|.
double max_rel_diff(const std::vector<double>& a, const std::vector<double>& b) {
    double d = 0, scale = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        d = std::max(d, std::fabs(a[i] - b[i]));
        scale = std::max(scale, std::fabs(a[i]));
    }
    return scale > 0 ? d / scale : d;
}

TEST(EngineProperties, RebuildScheduleDoesNotChangeTrajectory) {
    const scenarios::OmpThreads one_thread(1);  // see scenarios.h
    // The same dense scene with a huge skin (4 R: rare rebuilds) and a tiny skin (0.01 R: many
    // rebuilds), 2000 steps. Tolerance: positions, velocities and spins equal to 1e-12 of their
    // largest magnitude. Expected to be bit-identical: a listed but non-touching pair is
    // skipped by the gather, rows are sorted by partner and the transposed entries by row, so the touching
    // contributions are summed in the same order for any list; histories are zeroed when a
    // contact opens, so they do not depend on when a pair leaves the list.
    PackingSpec p = dense_packing(31);
    p.v_rms = 1.0;
    Scene scene = boxed(p);
    const Trajectory big = run_with_skin(scene, 4e-3, 200, 2000);
    const Trajectory small = run_with_skin(scene, 1e-5, 24, 2000);
    double worst = 0;
    int differing = 0;
    const std::vector<double> Trajectory::*fields[] = {&Trajectory::x,  &Trajectory::y,
                                                       &Trajectory::z,  &Trajectory::vx,
                                                       &Trajectory::vy, &Trajectory::vz,
                                                       &Trajectory::wx, &Trajectory::wy,
                                                       &Trajectory::wz};
    for (auto f : fields) {
        worst = std::max(worst, max_rel_diff(big.*f, small.*f));
        for (std::size_t i = 0; i < (big.*f).size(); ++i) differing += (big.*f)[i] != (small.*f)[i];
    }
    std::printf("BENCH | Skin independence | max rel. trajectory difference, skin 4R vs 0.01R | 0 | "
                "%.3g | - | 1e-12\n  (%lld vs %lld builds; %d of %zu values differ in any bit)\n",
                worst, static_cast<long long>(big.builds), static_cast<long long>(small.builds),
                differing, 9 * big.x.size());
    EXPECT_LE(big.builds, 3);
    EXPECT_GE(small.builds, 100);
    EXPECT_LE(worst, 1e-12);
    EXPECT_EQ(differing, 0) << "the trajectories are expected to be bit-identical";
}

// ---------------------------------------------------------------- frame invariance

TEST(EngineProperties, RotatingTheSceneRotatesForcesAndTorques) {
    const scenarios::OmpThreads one_thread(1);  // see scenarios.h
    // A dense packing in a box of six walls, gravity -9.81 z, e = 0.5, mu = 0.3, spins; the copy
    // rotated by Q (axis (0.3, -0.5, 0.8), 1.1 rad) rotates positions, velocities, spins, wall
    // points and normals and gravity. After 300 steps: |F'_i - Q F_i| <= 1e-9 max_j |F_j| and
    // likewise for torques; the touching sets are identical.
    PackingSpec p = dense_packing(41);
    p.v_rms = 0.5;
    Scene scene = boxed(p);
    scene.gravity = {0, 0, -9.81};
    const scenarios::Rotation q = scenarios::rotation_about({0.3, -0.5, 0.8}, 1.1);
    SceneMaterial mat;
    mat.dt = 1e-6;
    Simulation a = scenarios::make_scene(scene, mat);
    Simulation b = scenarios::make_scene(scenarios::rotated(scene, q), mat);
    const int kSteps = 300, kEvery = 50;
    double worst_f = 0, worst_t = 0;
    for (int k = kEvery; k <= kSteps; k += kEvery) {
        ASSERT_TRUE(a.advance(kEvery)) << a.state.diag.failure;
        ASSERT_TRUE(b.advance(kEvery)) << b.state.diag.failure;
        const State& sa = a.state;
        const State& sb = b.state;
        double f_scale = 0, t_scale = 0, df = 0, dt = 0;
        for (int i = 0; i < sa.n; ++i) {
            f_scale = std::max(f_scale, norm(particle_vec(sa.fx, sa.fy, sa.fz, i)));
            t_scale = std::max(t_scale, norm(particle_vec(sa.tx, sa.ty, sa.tz, i)));
            df = std::max(df, norm(particle_vec(sb.fx, sb.fy, sb.fz, i) -
                                   q.apply(particle_vec(sa.fx, sa.fy, sa.fz, i))));
            dt = std::max(dt, norm(particle_vec(sb.tx, sb.ty, sb.tz, i) -
                                   q.apply(particle_vec(sa.tx, sa.ty, sa.tz, i))));
        }
        std::printf("  step %d: force error %.3g, torque error %.3g (relative)\n", k, df / f_scale,
                    dt / t_scale);
        worst_f = std::max(worst_f, df / f_scale);
        worst_t = std::max(worst_t, dt / t_scale);
        EXPECT_EQ(scenarios::touching_pairs_from_list(sa), scenarios::touching_pairs_from_list(sb));
    }
    std::printf("BENCH | Frame invariance | max norm(F'-QF)/max norm(F), 300 steps | 0 | %.3g | - | 1e-9\n"
                "BENCH | Frame invariance | max norm(T'-QT)/max norm(T), 300 steps | 0 | %.3g | - | 1e-9\n",
                worst_f, worst_t);
    EXPECT_LE(worst_f, 1e-9);
    EXPECT_LE(worst_t, 1e-9);
}

// ---------------------------------------------------------------- thread determinism

struct Snapshot {
    std::vector<std::vector<double>> d;
    std::vector<std::vector<char>> c;
    std::vector<std::int64_t> start;
    std::vector<int> j;
};

Snapshot snapshot(const State& s) {
    Snapshot out;
    out.d = {s.x,        s.y,        s.z,        s.vx,       s.vy,       s.vz,      s.wx,
             s.wy,       s.wz,       s.fx,       s.fy,       s.fz,       s.tx,      s.ty,
             s.tz,       s.wall_hist, s.wall_fx, s.wall_fy,  s.wall_fz,  s.wall_tx, s.wall_ty,
             s.wall_tz,  s.row_max_overlap};
    const auto used = static_cast<std::size_t>(s.nbr.start[s.n]);
    const auto stride = s.nbr.hist.size() / static_cast<std::size_t>(s.nbr.capacity);
    out.d.emplace_back(s.nbr.hist.begin(), s.nbr.hist.begin() + used * stride);
    out.d.emplace_back(s.nbr.result.begin(),
                       s.nbr.result.begin() + static_cast<std::ptrdiff_t>(used * NeighborList::kResultSize));
    out.c = {s.wall_touch, std::vector<char>(s.nbr.touching.begin(), s.nbr.touching.begin() + used)};
    out.start = s.nbr.start;
    out.j.assign(s.nbr.j.begin(), s.nbr.j.begin() + used);
    return out;
}

TEST(EngineProperties, BitIdenticalForOneAndTwoThreads) {
    // A settling bed: 12 x 12 x 8 = 1152 spheres (more than kParallelMinParticles = 1024, below
    // which the passes run on one thread, and more than the 64-row chunks), 2 % gaps, random velocities 0.1 m/s, gravity, e = 0.5, mu = 0.3, in a box of six
    // walls, dt = 1e-5 s, 3000 steps. Every state array (positions, velocities, spins, forces,
    // torques, per-entry and wall forces and histories, flags, list layout) must be exactly equal.
    const PackingSpec p{.nx = 12, .ny = 12, .nz = 8, .origin = {1.1e-3, 1.1e-3, 1.1e-3}, .spacing = 2.04e-3,
                        .r_mean = 1e-3, .r_spread = 0.0, .v_rms = 0.1, .drift = {}, .seed = 51};
    Scene scene = scenarios::random_packing(p);
    scene.walls = scenarios::box_walls({0, 0, 0}, {24.7e-3, 24.7e-3, 40e-3});
    scene.gravity = {0, 0, -9.81};
    SceneMaterial mat;
    mat.dt = 1e-5;
    Snapshot snaps[2];
    double secs[2];
    std::int64_t contacts = 0;
    int sim_particles = 0;
    for (int t = 0; t < 2; ++t) {
        const scenarios::OmpThreads threads(t + 1);
        ASSERT_EQ(omp_get_max_threads(), t + 1);
        Simulation sim = scenarios::make_scene(scene, mat);
        const auto t0 = std::chrono::steady_clock::now();
        ASSERT_TRUE(sim.advance(3000)) << sim.state.diag.failure;
        secs[t] = seconds_since(t0);
        snaps[t] = snapshot(sim.state);
        contacts = pair_contacts(sim.state) + wall_contacts(sim.state);
        sim_particles = sim.state.n;
    }
    std::printf("BENCH | Threads | 1 vs 2 OpenMP threads, all state arrays | identical | %s | - | exact\n"
                "  (%lld contacts at the end; %.2f s with 1 thread, %.2f s with 2)\n",
                (snaps[0].d == snaps[1].d && snaps[0].c == snaps[1].c) ? "identical" : "DIFFERENT",
                static_cast<long long>(contacts), secs[0], secs[1]);
    ASSERT_GE(sim_particles, kParallelMinParticles);
    EXPECT_GT(contacts, 1152);
    ASSERT_EQ(snaps[0].start, snaps[1].start);
    ASSERT_EQ(snaps[0].j, snaps[1].j);
    ASSERT_EQ(snaps[0].d.size(), snaps[1].d.size());
    for (std::size_t k = 0; k < snaps[0].d.size(); ++k)
        EXPECT_TRUE(snaps[0].d[k] == snaps[1].d[k]) << "array " << k << " differs";
    for (std::size_t k = 0; k < snaps[0].c.size(); ++k)
        EXPECT_TRUE(snaps[0].c[k] == snaps[1].c[k]) << "flag array " << k << " differs";
}

}  // namespace
}  // namespace rheo
