// test_clumps.cpp: multisphere clumps as rigid bodies, through the full engine (TOML case ->
// compile -> make_state -> steps): free rotation (angular momentum and energy of a torque-free
// asymmetric body, precession of a symmetric top against the closed form), free fall of a clump
// and of the same spheres unbound, a flat landing identical to two free spheres, a cube clump
// coming to rest on a plane, random fills of clumps without overlap, and bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "core/error.h"
#include "core/quat.h"
#include "dynamics/rigid_body.h"
#include "measure/probes.h"
#include "run/simulation.h"
#include "step/step.h"

namespace rheo {
namespace {

constexpr double kYoung = 5e6, kPoisson = 0.3, kDensity = 2500.0;

std::string vec(const Vec3& v) {
    std::ostringstream s;
    s.precision(17);
    s << "[" << v.x << ", " << v.y << ", " << v.z << "]";
    return s.str();
}

// Materials "grain" and "plate", their pairs, a time step; `body` is appended.
std::string case_text(double dt, const Vec3& gravity, const std::string& body,
                      double restitution = 0.5, double friction = 0.5) {
    std::ostringstream s;
    s.precision(17);
    s << "[run]\ndt = " << dt << "\nsteps = 1\nthreads = 1\ngravity = " << vec(gravity) << "\n";
    for (const char* m : {"grain", "plate"})
        s << "[materials." << m << "]\nyoungs_modulus = " << kYoung << "\npoisson_ratio = " << kPoisson
          << "\ndensity = " << kDensity << "\n";
    for (const char* p : {"grain-grain", "grain-plate"})
        s << "[pairs." << p << "]\nrestitution = " << restitution << "\nfriction = " << friction << "\n";
    s << "[particles]\nmaterial = \"grain\"\n" << body;
    return s.str();
}

Simulation make_sim(const std::string& text) {
#ifdef _OPENMP
    omp_set_num_threads(1);
#endif
    return make_simulation_from_toml(text);
}

const char* kPlane = "[[walls]]\nkind = \"plane\"\npoint = [0, 0, 0]\nnormal = [0, 0, 1]\nmaterial = \"plate\"\n";

// An asymmetric three-sphere template (non-collinear, unequal radii, overlapping).
const char* kAsymmetric =
    "[[particles.templates]]\nname = \"tri\"\noffsets = [[0, 0, 0], [1.2e-3, 0, 0], [0.3e-3, 0.9e-3, 0.2e-3]]\n"
    "radii = [1e-3, 0.7e-3, 0.5e-3]\n";

TEST(Clumps, TorqueFreeAsymmetricBodyKeepsAngularMomentumAndEnergy) {
    // No gravity, no walls: the clump spins freely with w ~ 40 rad/s about a generic axis;
    // w dt = 4e-3 rad per step, 1e5 steps = 64 turns.
    const std::string text = case_text(1e-4, {0, 0, 0}, std::string(kAsymmetric) +
        "[[particles.clumps]]\nshape = \"tri\"\nposition = [0, 0, 0]\nangular_velocity = [30, -12, 25]\n");
    Simulation sim = make_sim(text);
    const State& s = sim.state;
    ASSERT_EQ(s.clumps.nb, 1);
    // Truly asymmetric principal moments.
    EXPECT_LT(s.clumps.i1[0] * 1.05, s.clumps.i2[0]);
    EXPECT_LT(s.clumps.i2[0] * 1.05, s.clumps.i3[0]);
    const Vec3 L0{s.clumps.lx[0], s.clumps.ly[0], s.clumps.lz[0]};
    const double e0 = kinetic_energy(s).rotational;
    double worst_e = 0, worst_l = 0;
    for (int k = 0; k < 100; ++k) {
        ASSERT_TRUE(sim.advance(1000));
        const Vec3 L{s.clumps.lx[0], s.clumps.ly[0], s.clumps.lz[0]};
        worst_l = std::max(worst_l, norm(L - L0) / norm(L0));
        worst_e = std::max(worst_e, std::fabs(kinetic_energy(s).rotational - e0) / e0);
    }
    std::printf("free asymmetric clump, 1e5 steps: max |dL|/|L| = %.3g, max |dE|/E = %.3g\n", worst_l, worst_e);
    EXPECT_LT(worst_l, 1e-6);
    EXPECT_LT(worst_e, 1e-4);
    // The members moved with the body: the first member stays at its body-frame offset.
    const Quat q{s.clumps.qw[0], s.clumps.qx[0], s.clumps.qy[0], s.clumps.qz[0]};
    const int i = s.clumps.member[0];
    const Vec3 r = rotate(q, {s.clumps.ox[0], s.clumps.oy[0], s.clumps.oz[0]});
    EXPECT_NEAR(s.x[i] - s.clumps.x[0], r.x, 1e-15);
    EXPECT_NEAR(s.z[i] - s.clumps.z[0], r.z, 1e-15);
}

TEST(Clumps, SymmetricTopPrecessesAtTheClosedFormRate) {
    // A dimer is a symmetric top: I1 (axial) < I2 = I3. In the body frame w rotates about the
    // symmetry axis at Omega = (I_axial - I_t) / I_t * w_axial (Euler's equations, torque-free).
    const std::string text = case_text(2e-5, {0, 0, 0},
        "[[particles.templates]]\nname = \"dimer\"\noffsets = [[0, 0, 0], [1e-3, 0, 0]]\nradii = [1e-3, 1e-3]\n"
        "[[particles.clumps]]\nshape = \"dimer\"\nposition = [0, 0, 0]\nangular_velocity = [20, 3, 0]\n");
    Simulation sim = make_sim(text);
    const State& s = sim.state;
    const double ia = s.clumps.i1[0], it = s.clumps.i2[0];
    // The union's moments come from quadrature (particles/sphere_union.h): equal to ~1e-5.
    ASSERT_NEAR(s.clumps.i2[0], s.clumps.i3[0], 1e-4 * it);
    auto body_w = [&] {
        const Quat q{s.clumps.qw[0], s.clumps.qx[0], s.clumps.qy[0], s.clumps.qz[0]};
        return rotate_inverse(q, Vec3{s.clumps.wx[0], s.clumps.wy[0], s.clumps.wz[0]});
    };
    const Vec3 w0 = body_w();
    const double phi0 = std::atan2(w0.z, w0.y);
    const double omega = (ia - it) / it * w0.x;
    const int steps = 20000;  // t = 0.4 s
    ASSERT_TRUE(sim.advance(steps));
    const Vec3 w1 = body_w();
    double dphi = std::atan2(w1.z, w1.y) - phi0;
    const double expected = omega * steps * 2e-5;
    // Unwrap to the branch of the expected angle.
    dphi += 2 * M_PI * std::round((expected - dphi) / (2 * M_PI));
    std::printf("symmetric top: precession angle %.6f rad, closed form %.6f rad\n", dphi, expected);
    EXPECT_NEAR(dphi, expected, 1e-3 * std::fabs(expected));
    EXPECT_NEAR(w1.x, w0.x, 1e-4 * std::fabs(w0.x));  // axial component is constant (to I2 - I3)
}

TEST(Clumps, DimerFallsLikeTwoFreeSpheres) {
    // Touching dimer (d = 2r: the union is the sum, mass 2m) and the same two spheres unbound.
    const double r = 1e-3;
    const std::string clump = case_text(1e-5, {0, 0, -9.81},
        "[[particles.templates]]\nname = \"dimer\"\noffsets = [[-1e-3, 0, 0], [1e-3, 0, 0]]\nradii = [1e-3, 1e-3]\n"
        "[[particles.clumps]]\nshape = \"dimer\"\nposition = [0, 0, 0.01]\nvelocity = [0.1, 0, 0.2]\n");
    const std::string free = case_text(1e-5, {0, 0, -9.81},
        "[[particles.spheres]]\nposition = [-1e-3, 0, 0.01]\nvelocity = [0.1, 0, 0.2]\nradius = 1e-3\n"
        "[[particles.spheres]]\nposition = [1e-3, 0, 0.01]\nvelocity = [0.1, 0, 0.2]\nradius = 1e-3\n");
    Simulation a = make_sim(clump), b = make_sim(free);
    const double m = kDensity * 4.0 / 3.0 * M_PI * r * r * r;
    EXPECT_NEAR(a.state.clumps.mass[0], 2 * m, 1e-3 * m);  // union of touching spheres
    ASSERT_TRUE(a.advance(5000));
    ASSERT_TRUE(b.advance(5000));
    for (int i = 0; i < 2; ++i) {
        EXPECT_NEAR(a.state.x[i], b.state.x[i], 1e-12);
        EXPECT_NEAR(a.state.z[i], b.state.z[i], 1e-12);
        EXPECT_NEAR(a.state.vz[i], b.state.vz[i], 1e-10);
    }
}

TEST(Clumps, FlatLandingMatchesTwoFreeSpheresWithMemberDampingMass) {
    // A touching dimer landing flat: by symmetry no torque, so with the member damping mass
    // (each member's share, m) each contact is the free sphere's contact; the union mass is 2 m.
    const std::string common = "clump_damping_mass = \"member\"\n";
    const std::string clump = case_text(1e-6, {0, 0, -9.81}, common + kPlane +
        "[[particles.templates]]\nname = \"dimer\"\noffsets = [[-1e-3, 0, 0], [1e-3, 0, 0]]\nradii = [1e-3, 1e-3]\n"
        "[[particles.clumps]]\nshape = \"dimer\"\nposition = [0, 0, 1.05e-3]\nvelocity = [0, 0, -0.3]\n");
    const std::string free = case_text(1e-6, {0, 0, -9.81}, std::string(kPlane) +
        "[[particles.spheres]]\nposition = [-1e-3, 0, 1.05e-3]\nvelocity = [0, 0, -0.3]\nradius = 1e-3\n"
        "[[particles.spheres]]\nposition = [1e-3, 0, 1.05e-3]\nvelocity = [0, 0, -0.3]\nradius = 1e-3\n");
    Simulation a = make_sim(clump), b = make_sim(free);
    double max_dz = 0, min_z = 1;
    for (int k = 0; k < 400; ++k) {  // 0.4 ms: approach, impact, rebound
        ASSERT_TRUE(a.advance(1));
        ASSERT_TRUE(b.advance(1));
        max_dz = std::max(max_dz, std::fabs(a.state.z[0] - b.state.z[0]));
        min_z = std::min(min_z, b.state.z[0]);
    }
    EXPECT_LT(min_z, 1e-3);   // the spheres did hit the plane
    EXPECT_GT(b.state.vz[0], 0.0);  // and rebounded
    EXPECT_LT(max_dz, 1e-12);
    EXPECT_NEAR(a.state.vz[0], b.state.vz[0], 1e-9);
    EXPECT_NEAR(a.state.vz[1], b.state.vz[1], 1e-9);
}

TEST(Clumps, CubeClumpDroppedOnAPlaneComesToRest) {
    // The paper's cube (64 spheres, d_v = 3 mm), dropped tilted from 5 mm.
    const std::string text = case_text(2e-6, {0, 0, -9.81}, std::string(kPlane) +
        "[[particles.clumps]]\nshape = \"cube\"\nposition = [0, 0, 5e-3]\norientation = [0.9, 0.3, 0.2, 0.1]\n",
        0.3, 0.5);
    Simulation sim = make_sim(text);
    const State& s = sim.state;
    ASSERT_EQ(s.clumps.nb, 1);
    ASSERT_EQ(s.n, 64);
    double e = 0;
    for (int k = 0; k < 150; ++k) {  // 0.3 s
        ASSERT_TRUE(sim.advance(1000)) << s.diag.failure;
        const EnergySample en = kinetic_energy(s);
        e = en.translational + en.rotational;
    }
    const double m = s.clumps.mass[0];
    std::printf("cube clump after 0.3 s: kinetic energy %.3g J (m g d = %.3g J)\n", e, m * 9.81 * 3e-3);
    EXPECT_LT(e, 1e-6 * m * 9.81 * 3e-3);
    double zmin = 1;
    for (int i = 0; i < s.n; ++i) zmin = std::min(zmin, s.z[i] - s.radius[i]);
    EXPECT_LT(zmin, 0.0);       // resting on the plane (small overlap)
    EXPECT_GT(zmin, -1e-5);
    EXPECT_GT(s.clumps.z[0], 0.5e-3);  // not sunk
}

TEST(Clumps, RandomFillPlacesClumpsWithoutOverlapAtRandomOrientations) {
    const std::string text = case_text(1e-5, {0, 0, -9.81},
        "[particles.random]\nregion = \"box\"\nmin = [0, 0, 0]\nmax = [0.02, 0.02, 0.03]\ncount = 60\n"
        "shape = \"tetrahedron\"\ndiameter = 3e-3\n");
    Simulation sim = make_sim(text);
    const State& s = sim.state;
    ASSERT_EQ(s.clumps.nb, 60);
    ASSERT_EQ(s.n, 60 * 56);
    for (int i = 0; i < s.n; ++i)
        for (int j = i + 1; j < s.n; ++j) {
            if (s.body[i] == s.body[j]) continue;
            const double d = std::sqrt((s.x[i] - s.x[j]) * (s.x[i] - s.x[j]) + (s.y[i] - s.y[j]) * (s.y[i] - s.y[j]) +
                                       (s.z[i] - s.z[j]) * (s.z[i] - s.z[j]));
            ASSERT_GE(d, s.radius[i] + s.radius[j]) << i << " " << j;
        }
    // Uniform orientations: the body x axis in the world has mean 0 and E[a_z^2] = 1/3
    // (standard errors over 60 clumps: 0.075 and 0.038; bounds at about 4 standard errors).
    Vec3 mean_axis;
    double mean_z2 = 0;
    for (int b = 0; b < s.clumps.nb; ++b) {
        const Vec3 a = rotate(Quat{s.clumps.qw[b], s.clumps.qx[b], s.clumps.qy[b], s.clumps.qz[b]}, {1, 0, 0});
        mean_axis += a / s.clumps.nb;
        mean_z2 += a.z * a.z / s.clumps.nb;
    }
    EXPECT_LT(norm(mean_axis), 0.3);
    EXPECT_NEAR(mean_z2, 1.0 / 3.0, 0.15);
    // No pair inside one clump is in the neighbour list.
    for (int i = 0; i < s.n; ++i)
        for (std::int64_t k = s.nbr.start[i]; k < s.nbr.start[i + 1]; ++k)
            ASSERT_NE(s.body[i], s.body[s.nbr.j[k]]);
}

void expect_input_error(const std::string& body, const std::string& fragment) {
    try {
        make_sim(case_text(1e-5, {0, 0, -9.81}, body));
        ADD_FAILURE() << "no error for: " << body;
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
}

TEST(Clumps, BadTemplatesAndClumpsAreInputErrors) {
    expect_input_error("[[particles.templates]]\nname = \"t\"\noffsets = [[0, 0, 0]]\nradii = [0]\n"
                       "[[particles.clumps]]\nshape = \"t\"\nposition = [0, 0, 0.01]\n", "t");
    expect_input_error("[[particles.templates]]\nname = \"t\"\noffsets = [[0, 0, 0], [1, 0, 0]]\nradii = [1e-3]\n",
                       "radii");
    expect_input_error("[[particles.templates]]\nname = \"t\"\n", "offsets");
    expect_input_error("[[particles.templates]]\nname = \"cube\"\noffsets = [[0, 0, 0]]\nradii = [1e-3]\n",
                       "built-in");
    expect_input_error("[[particles.clumps]]\nshape = \"pyramid\"\nposition = [0, 0, 0.01]\n", "pyramid");
    expect_input_error("[[particles.clumps]]\nshape = \"cube\"\nposition = [0, 0, 0.01]\norientation = [0, 0, 0, 0]\n",
                       "orientation");
    expect_input_error("[particles.random]\nregion = \"box\"\nmin = [0, 0, 0]\nmax = [0.02, 0.02, 0.03]\ncount = 5\n"
                       "shape = \"cube\"\n[particles.random.size]\ndistribution = \"normal\"\nmean = 3e-3\nsigma = 1e-4\n",
                       "monosized");
    expect_input_error("[particles.random]\nregion = \"box\"\nmin = [0, 0, 0]\nmax = [0.02, 0.02, 0.03]\ncount = 5\n"
                       "[particles.random.size]\ndistribution = \"normal\"\nmean = 2e-3\nsigma = -1e-4\n", "sigma");
    expect_input_error("[particles.random]\nregion = \"box\"\nmin = [0, 0, 0]\nmax = [0.02, 0.02, 0.03]\ncount = 5\n"
                       "[particles.random.size]\ndistribution = \"table\"\ndiameters = [1e-3, 2e-3]\n"
                       "number_fractions = [0.5, 0.4]\n", "fractions");
}

}  // namespace
}  // namespace rheo

namespace rheo {
namespace {

TEST(Clumps, OneAndTwoThreadsGiveTheSameBits) {
    // 60 tetrahedra (3360 member spheres: above the parallel threshold) falling into a box.
    const std::string text = case_text(1e-5, {0, 0, -9.81}, "initial_velocity = [0, 0, -0.5]\n" +
        std::string(kPlane) +
        "[particles.random]\nregion = \"box\"\nmin = [0, 0, 0]\nmax = [0.02, 0.02, 0.03]\ncount = 60\n"
        "shape = \"tetrahedron\"\ndiameter = 3e-3\n");
    auto run = [&](int threads) {
        Simulation sim = make_sim(text);
#ifdef _OPENMP
        omp_set_num_threads(threads);
#endif
        EXPECT_TRUE(sim.advance(150));
        return sim;
    };
    const Simulation a = run(1), b = run(2);
    ASSERT_GT(pair_contacts(a.state) + wall_contacts(a.state), 0);
    for (int i = 0; i < a.state.n; ++i) {
        ASSERT_EQ(a.state.x[i], b.state.x[i]) << i;
        ASSERT_EQ(a.state.z[i], b.state.z[i]) << i;
        ASSERT_EQ(a.state.wx[i], b.state.wx[i]) << i;
    }
    for (int c = 0; c < a.state.clumps.nb; ++c) ASSERT_EQ(a.state.clumps.lz[c], b.state.clumps.lz[c]);
}

}  // namespace
}  // namespace rheo
