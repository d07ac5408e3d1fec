// test_chung_ooi.cpp: Chung & Ooi (2011) benchmark tests 1-8, run as real simulations through
// the engine (TOML case -> compile -> velocity-Verlet steps), not by calling kernels.
//
// Inputs and expected closed forms: /work/shared/reference/benchmarks.md sections 1.1-1.5 and
// 2.1 (docs/validation-benchmarks.md tabulates every check with the measured value). Time steps
// are the Kratos ones of benchmarks.md 1.5 or finer.
//
// Axis conventions. Pair impacts: sphere 1 on the left, moving +x; the pair normal is x. Wall
// impacts: the plane z = 0 with normal +z, sphere above it; tangential motion along +x. With a
// sphere sliding in +x on the plane, friction acts in -x at the contact point (0, 0, -R), and
// its torque (-R z) x (-F x) = +R F y spins the sphere up about +y (the forward-rolling sense:
// rolling means v_x = R w_y). The paper plots this spin as negative; here it is positive, and
// every spin check tests the sign as well as the magnitude. The contact-point velocity of the
// sphere is v_cp = v_x - R w_y.
//
// Each tolerance is stated at its check: the Hertz elastic tests to 1 %, the restitution
// table to 0.5 % (attraction allowed) or 1 % (limit_force), gross sliding to 3 %, Test 7 to
// 1e-6 relative. Where the LIGGGHTS law itself departs from the rigid-body closed forms (Test 5
// below Psi1 = 2, Tests 6 and 8 with the default options), the engine is checked against an
// independent integration of the documented law instead (reference_wall_impact), and the
// departure is reported; docs/validation-benchmarks.md explains both findings.
#include <gtest/gtest.h>

#include <omp.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "support/scenarios.h"

namespace rheo {
namespace {

using scenarios::ImpactRecord;
using scenarios::Material;
using scenarios::PairImpact;
using scenarios::WallImpact;

const Material kGlass{"glass", 48e9, 0.20, 2800};
const Material kLimestone{"limestone", 20e9, 0.25, 2500};
const Material kAlAlloy{"al_alloy", 70e9, 0.33, 2700};
const Material kMgAlloy{"mg_alloy", 40e9, 0.35, 1800};
const Material kAlumina{"alumina", 380e9, 0.23, 4000};
const Material kCastIron{"cast_iron", 100e9, 0.25, 7000};
const Material kSteel{"steel", 208e9, 0.30, 7850};
// Test 8, sphere 2: nylon with density and Young's modulus x1000, as Kratos does.
const Material kHeavyNylon{"heavy_nylon", 2.5e12, 0.40, 1.0e6};

constexpr double kDeg = M_PI / 180.0;

// Two-body scenes run on one OpenMP thread (see scenarios::OmpThreads): the whole file then
// takes about a second instead of tens of seconds on a loaded machine.
class OneThreadEnvironment : public ::testing::Environment {
public:
    void SetUp() override { saved_ = omp_get_max_threads(); omp_set_num_threads(1); }
    void TearDown() override { omp_set_num_threads(saved_); }

private:
    int saved_ = 1;
};
[[maybe_unused]] ::testing::Environment* const kOneThread =
    ::testing::AddGlobalTestEnvironment(new OneThreadEnvironment);

double rel_diff(double measured, double expected) {
    return std::fabs(measured - expected) / std::fabs(expected);
}

// One line per check, "BENCH | test | quantity | expected | measured | rel | tol", collected
// into docs/validation-benchmarks.md.
void report(const std::string& test, const std::string& quantity, double expected,
            double measured, double tol) {
    std::printf("BENCH | %s | %s | %.6g | %.6g | %.2e | %.3g\n", test.c_str(), quantity.c_str(),
                expected, measured, rel_diff(measured, expected), tol);
    ::testing::Test::RecordProperty(test + " " + quantity, std::to_string(measured));
}

// EXPECT_NEAR with a relative tolerance, and the report line.
void expect_rel(const std::string& test, const std::string& quantity, double expected,
                double measured, double tol) {
    report(test, quantity, expected, measured, tol);
    EXPECT_NEAR(measured, expected, tol * std::fabs(expected)) << test << ": " << quantity;
}

// Peak force, maximum overlap and contact time of an elastic impact against Hertz.
void expect_hertz(const std::string& test, const ImpactRecord& r,
                  const scenarios::HertzPrediction& h, double tol) {
    ASSERT_TRUE(r.contact && r.separated) << test;
    expect_rel(test, "F_max [N]", h.peak_force, r.peak_force, tol);
    expect_rel(test, "delta_max [m]", h.max_overlap, r.max_overlap, tol);
    expect_rel(test, "t_c [s]", h.contact_time, r.contact_time, tol);
}

// A material and the peaks benchmarks.md 1.1 quotes for its impact: force [N], overlap [m] and
// contact time [s].
struct QuotedPeaks {
    Material mat;
    double quoted_f, quoted_delta, quoted_tc;
};

// The peaks of `r` against the quoted ones, 1 % (the quotes are Hertz rounded to 3-4 digits).
void expect_quoted(const std::string& test, const QuotedPeaks& k, const ImpactRecord& r) {
    expect_rel(test, "F_max vs quoted [N]", k.quoted_f, r.peak_force, 0.01);
    expect_rel(test, "delta_max vs quoted [m]", k.quoted_delta, r.max_overlap, 0.01);
    expect_rel(test, "t_c vs quoted [s]", k.quoted_tc, r.contact_time, 0.01);
}

// ---------------------------------------------------------------- Test 1

// Two identical spheres, R = 10 mm, 10 m/s each towards the other (V = 20 m/s), e = 1.
ImpactRecord test1_impact(const Material& mat, double dt) {
    PairImpact c;
    c.mat1 = c.mat2 = mat;
    c.r1 = c.r2 = 0.010;
    c.v1 = {10.0, 0, 0};
    c.v2 = {-10.0, 0, 0};
    c.restitution = 1.0;
    c.friction = 0.35;
    c.dt = dt;
    return run_pair_impact(c);
}

TEST(ChungOoi, Test1_ElasticNormalImpactOfTwoSpheres) {
    // Tolerance: 1 % against Hertz theory computed here (benchmarks.md 1.5), and 1 % against
    // the numbers quoted in benchmarks.md 1.1 (which are Hertz rounded to 3-4 digits).
    // Kratos dt = 6.4e-8 s, about t_c / 630.
    for (const QuotedPeaks& k : {QuotedPeaks{kGlass, 10.70e3, 274.1e-6, 40.3e-6},
                                 QuotedPeaks{kLimestone, 7.11e3, 368e-6, 54.2e-6}}) {
        const std::string name = "T1 " + k.mat.name;
        const ImpactRecord r = test1_impact(k.mat, 6.4e-8);
        const double m = scenarios::sphere_mass(k.mat, 0.010);
        const auto h = scenarios::hertz_prediction(scenarios::effective_modulus(k.mat, k.mat),
                                                   0.005, 0.5 * m, 20.0);
        expect_hertz(name, r, h, 0.01);
        expect_quoted(name, k, r);
        // Elastic: the spheres swap velocities (e = 1 exactly without damping), 0.1 %.
        expect_rel(name, "v1_x after [m/s]", -10.0, r.v1.x, 1e-3);
    }
}

// ---------------------------------------------------------------- Test 2

TEST(ChungOoi, Test2_ElasticImpactOnRigidPlane) {
    // Tolerance: 1 % against Hertz (sphere on a rigid plane: R* = R, m* = m, E* = E/(1-nu^2)),
    // 1 % against the quoted values. Kratos dt = 3e-6 s (t_c / 240).
    // The YADE variant of the Al alloy (nu = 0.30) is checked too.
    const Material al_yade{"al_alloy_nu030", 70e9, 0.30, 2700};
    for (const QuotedPeaks& k : {QuotedPeaks{kAlAlloy, 11.47e3, 49.3e-6, 726e-6},
                                 QuotedPeaks{al_yade, 11.37e3, 49.7e-6, 732e-6},
                                 QuotedPeaks{kMgAlloy, 7.23e3, 52.1e-6, 767e-6}}) {
        const std::string name = "T2 " + k.mat.name;
        WallImpact c;
        c.sphere = k.mat;
        c.radius = 0.10;
        c.velocity = {0, 0, -0.2};
        c.restitution = 1.0;
        c.friction = 0.0;
        c.dt = 3e-6;
        const ImpactRecord r = run_wall_impact(c);
        const auto h = scenarios::hertz_prediction(
            scenarios::effective_modulus(k.mat, c.wall), 0.10, scenarios::sphere_mass(k.mat, 0.10),
            0.2);
        expect_hertz(name, r, h, 0.01);
        expect_quoted(name, k, r);
    }
}

// ---------------------------------------------------------------- Test 3

WallImpact test3_case(const Material& mat, double e, bool limit_force) {
    WallImpact c;
    c.sphere = mat;
    c.radius = 2.5e-3;
    c.velocity = {0, 0, -3.9};
    c.restitution = e;
    c.friction = 0.0;
    c.limit_force = limit_force;
    c.dt = 1e-8;  // Kratos; t_c / 610 for alumina
    return c;
}

TEST(ChungOoi, Test3_ElasticPeaksOnRigidPlane) {
    // Tolerance: 1 % against Hertz and against the quoted values (benchmarks.md 1.1, Test 3).
    for (const QuotedPeaks& k : {QuotedPeaks{kAlumina, 615.0, 8.09e-6, 6.1e-6},
                                 QuotedPeaks{kCastIron, 507.0, 17.2e-6, 13.0e-6}}) {
        const std::string name = "T3 " + k.mat.name + " e=1";
        const WallImpact c = test3_case(k.mat, 1.0, false);
        const ImpactRecord r = run_wall_impact(c);
        const auto h = scenarios::hertz_prediction(scenarios::effective_modulus(k.mat, c.wall),
                                                   c.radius,
                                                   scenarios::sphere_mass(k.mat, c.radius), 3.9);
        expect_hertz(name, r, h, 0.01);
        expect_quoted(name, k, r);
    }
}

TEST(ChungOoi, Test3_RestitutionWithAttraction) {
    // Default (attraction allowed): output e = input e within 0.5 % (benchmarks.md 2.1, first
    // row), output e = rebound speed / 3.9 m/s after the contact has opened. The contact time
    // (first to last overlap) over the Hertz elastic t_c matches the third row of the table
    // within 1 % (the table has 3 digits; it is the attraction-allowed case: the attractive tail
    // delays the separation).
    struct Row {
        double e_in, tc_ratio;
    };
    for (const Material& mat : {kAlumina, kCastIron}) {
        const WallImpact elastic = test3_case(mat, 1.0, false);
        const double tc_el = scenarios::hertz_prediction(
                                 scenarios::effective_modulus(mat, elastic.wall), elastic.radius,
                                 scenarios::sphere_mass(mat, elastic.radius), 3.9)
                                 .contact_time;
        for (const Row& row : {Row{0.1, 1.51}, Row{0.2, 1.30}, Row{0.3, 1.19}, Row{0.4, 1.13},
                               Row{0.5, 1.09}, Row{0.6, 1.06}, Row{0.7, 1.04}, Row{0.8, 1.02},
                               Row{0.9, 1.01}, Row{0.95, 1.005}, Row{0.99, 1.00}, Row{1.0, 1.00}}) {
            const ImpactRecord r = run_wall_impact(test3_case(mat, row.e_in, false));
            ASSERT_TRUE(r.separated);
            char q[64];
            std::snprintf(q, sizeof q, "e_out (e_in = %.2f)", row.e_in);
            expect_rel("T3 " + mat.name, q, row.e_in, r.v1.z / 3.9, 0.005);
            std::snprintf(q, sizeof q, "t_c/t_Hertz (e_in = %.2f)", row.e_in);
            expect_rel("T3 " + mat.name, q, row.tc_ratio, r.contact_time / tc_el, 0.01);
        }
    }
}

TEST(ChungOoi, Test3_RestitutionWithLimitForce) {
    // [contact] limit_force = true (no attractive normal force): the e_out table of
    // benchmarks.md 2.1 (second row, RK4 integration of the LIGGGHTS law), within 1 %, for
    // alumina and cast iron (the mapping does not depend on the material).
    struct Row {
        double e_in, e_out;
    };
    for (const Material& mat : {kAlumina, kCastIron})
        for (const Row& row : {Row{0.1, 0.253}, Row{0.2, 0.325}, Row{0.3, 0.397}, Row{0.4, 0.472},
                               Row{0.5, 0.550}, Row{0.6, 0.632}, Row{0.7, 0.718}, Row{0.8, 0.808},
                               Row{0.9, 0.902}, Row{0.95, 0.951}, Row{0.99, 0.990}}) {
            const ImpactRecord r = run_wall_impact(test3_case(mat, row.e_in, true));
            ASSERT_TRUE(r.separated);
            char q[64];
            std::snprintf(q, sizeof q, "e_out limit_force (e_in = %.2f)", row.e_in);
            expect_rel("T3 " + mat.name, q, row.e_out, r.v1.z / 3.9, 0.01);
        }
}

// ---------------------------------------------------------------- reference integration

// An independent integration of the documented contact law (contact-models.md 1.2 and 1.3,
// LIGGGHTS hertz + tangential history) for a sphere on the rigid plane z = 0, in the x-z plane
// with spin about y, written from the formulas and not from the engine's code: symplectic Euler
// with its own step. Used to tell the law's own behaviour from the implementation's.
struct ReferenceResult {
    double vx = 0, vz = 0, wy = 0;
};

ReferenceResult reference_wall_impact(const Material& mat, double R, double vx0, double vz0,
                                      double wy0, double e, double mu, bool limit_force,
                                      bool tangential_damping, double dt) {
    const double nu = mat.poisson;
    const double y_eff = mat.youngs / (1.0 - nu * nu);                     // rigid wall
    const double g_eff = mat.youngs / (2.0 * (2.0 - nu) * (1.0 + nu));
    const double m = scenarios::sphere_mass(mat, R), inertia = 0.4 * m * R * R;
    const double le = std::log(e), beta = le / std::sqrt(le * le + M_PI * M_PI);
    const double c5 = 2.0 * std::sqrt(5.0 / 6.0);
    double z = R, vx = vx0, vz = vz0, wy = wy0, xi = 0.0;
    bool touched = false;
    for (;;) {
        const double d = R - z;
        double fx = 0, fz = 0, ty = 0;
        if (d > 0) {
            touched = true;
            const double a = std::sqrt(R * d);
            const double kn = (4.0 / 3.0) * y_eff * a, sn = 2.0 * y_eff * a, kt = 8.0 * g_eff * a;
            const double gn = -c5 * beta * std::sqrt(sn * m), gt = -c5 * beta * std::sqrt(kt * m);
            double fn = kn * d - gn * vz;                  // v_n = vz, negative approaching
            if (limit_force && fn < 0) fn = 0;
            const double c = R - 0.5 * d;                  // lever arm
            const double vtr = vx - c * wy;                // contact-point slip velocity
            xi += vtr * dt;
            double ft = -kt * xi;
            if (std::fabs(ft) > mu * std::fabs(fn)) {      // Coulomb cap on the spring only
                ft = std::copysign(mu * std::fabs(fn), ft);
                xi = -ft / kt;
            } else if (tangential_damping) {
                ft -= gt * vtr;                            // dashpot while sticking
            }
            fx = ft;
            fz = fn;
            ty = -c * ft;                                  // T = -c n x F_t, n = +z
        } else if (touched) {
            break;
        }
        vx += fx / m * dt;
        vz += fz / m * dt;
        wy += ty / inertia * dt;
        z += vz * dt;
    }
    return {vx, vz, wy};
}

// ---------------------------------------------------------------- Test 4

ImpactRecord test4_impact(const Material& mat, double theta_deg) {
    WallImpact c;
    c.sphere = mat;
    c.radius = 2.5e-3;
    const double th = theta_deg * kDeg;
    c.velocity = {3.9 * std::sin(th), 0, -3.9 * std::cos(th)};
    c.restitution = 0.98;
    c.friction = 0.092;
    c.dt = 1.9e-8;  // Kratos
    return run_wall_impact(c);
}

TEST(ChungOoi, Test4_ObliqueImpactConstantSpeed) {
    // Alumina and Al alloy, R = 2.5 mm, |v| = 3.9 m/s at 5 ... 85 deg from the normal, mu = 0.092,
    // e = 0.98.
    // (a) Gross sliding (tan theta >= 3.5 mu (1+e): theta >= 32.5 deg; checked for theta >= 40):
    //     rebound spin w_y' = +(5/2) mu (1+e) v cos(theta) / R = 710.4 cos(theta) rad/s in our
    //     convention (the paper's -710.4 cos(theta)), within 3 % in magnitude and with the
    //     forward-rolling sign; centre tangential restitution e_t = 1 - mu (1+e) cot(theta)
    //     within 3 %.
    // (b) Rolling end state, weaker check, 10 ... 30 deg: the contact-point slip is largely
    //     removed, |v_cp'| <= 0.4 v_t, the centre tangential restitution is within 15 % of the
    //     rigid rolling value 5/7 and the spin within 40 % of (5/7) v sin(theta) / R, forward.
    //     Hertz-Mindlin tangential compliance makes the spin overshoot the rolling value (the
    //     slip reverses), as in the paper's digitised curve (-506 rad/s at 20 deg where rolling
    //     gives -381), so the end state is approached, not reached. At 5 deg (Psi1 = 0.95) the
    //     contact sticks and releases elastically and the spin stays small.
    // (c) Alumina against the paper's digitised spin curve (benchmarks.md 1.2): within 5 % from
    //     10 to 80 deg; at 5 deg, where the digitised value (-21 rad/s) is small, within the
    //     10 rad/s digitisation resolution (absolute).
    const double mu = 0.092, e = 0.98, v = 3.9, R = 2.5e-3;
    struct Digitised {
        int deg;
        double w;
    };
    const Digitised paper[] = {{5, 21},   {10, 211}, {15, 373}, {20, 506}, {25, 593},
                               {30, 609}, {35, 583}, {40, 541}, {50, 461}, {60, 358},
                               {70, 245}, {80, 122}};
    for (const Material& mat : {kAlumina, kAlAlloy}) {
        for (int deg = 5; deg <= 85; deg += 5) {
            const ImpactRecord r = test4_impact(mat, deg);
            ASSERT_TRUE(r.separated);
            const double th = deg * kDeg;
            const double vt = v * std::sin(th);
            const double w_slide = 2.5 * mu * (1 + e) * v * std::cos(th) / R;
            const double w_roll = (5.0 / 7.0) * vt / R;
            const double e_t = r.v1.x / vt;
            const double slip = (r.v1.x - R * r.w1.y) / vt;
            const std::string name = "T4 " + mat.name + " " + std::to_string(deg) + "deg";
            if (deg >= 40) {
                expect_rel(name, "w_y' [rad/s]", w_slide, r.w1.y, 0.03);
                expect_rel(name, "e_t", 1.0 - mu * (1 + e) / std::tan(th), e_t, 0.03);
            } else if (deg >= 10 && deg <= 30) {
                expect_rel(name, "w_y' vs rolling (weak) [rad/s]", w_roll, r.w1.y, 0.40);
                expect_rel(name, "e_t vs 5/7 (weak)", 5.0 / 7.0, e_t, 0.15);
                std::printf("BENCH | %s | v_cp'/v_t (weak) | 0 | %.3g | - | abs 0.4\n",
                            name.c_str(), slip);
                EXPECT_LE(std::fabs(slip), 0.4) << name;
                EXPECT_GT(r.w1.y, 0.0) << name;
            } else {
                report(name, "w_y' (not checked: transition) [rad/s]", w_slide, r.w1.y, 0.0);
            }
            if (mat.name != "alumina") continue;
            for (const Digitised& d : paper) {
                if (d.deg != deg) continue;
                if (deg == 5) {
                    std::printf("BENCH | %s | w_y' vs digitised [rad/s] | %.6g | %.6g | %.2e | "
                                "abs 10 rad/s\n", name.c_str(), d.w, r.w1.y,
                                rel_diff(r.w1.y, d.w));
                    EXPECT_NEAR(r.w1.y, d.w, 10.0) << name;
                } else {
                    expect_rel(name, "w_y' vs digitised [rad/s]", d.w, r.w1.y, 0.05);
                }
            }
        }
    }
}

// ---------------------------------------------------------------- Test 5

struct Test5Result {
    double psi2;       // v_cp' / (mu v_n')
    double spin;       // R w_y' / (mu v_n)   (the paper's -r w' / (mu v_n))
    double psi2_ref;   // psi2 of the reference integration of the same law
};

Test5Result test5_run(double psi1) {
    const double mu = 0.3, vn = 5.0, R = 10e-6;
    WallImpact c;
    c.sphere = kSteel;
    c.radius = R;
    c.velocity = {psi1 * mu * vn, 0, -vn};
    c.restitution = 1.0;
    c.friction = mu;
    c.dt = 1e-10;  // Kratos; t_c = 38 ns
    const ImpactRecord r = run_wall_impact(c);
    EXPECT_TRUE(r.separated);
    const ReferenceResult ref =
        reference_wall_impact(kSteel, R, c.velocity.x, c.velocity.z, 0.0, 1.0, mu, false, true,
                              1e-11);
    return {(r.v1.x - R * r.w1.y) / (mu * r.v1.z), R * r.w1.y / (mu * vn),
            (ref.vx - R * ref.wy) / (mu * ref.vz)};
}

TEST(ChungOoi, Test5_ObliqueImpactConstantNormalVelocity) {
    // Steel, R = 10 um, v_n = 5 m/s, mu = 0.3, e = 1, Psi1 = v_t / (mu v_n).
    // (a) Gross sliding (Psi1 >= 7): Psi2 = Psi1 - 7 and R w'/(mu v_n) = 5 (the paper's -5)
    //     within 3 %, from Psi1 = 10 up to v_t = 70 m/s (Psi1 = 46.7).
    // (b) Hertz-Mindlin reversal: Psi2 < 0 at Psi1 = 2.04, 3, 4, 5 and 6.
    // (c) Every Psi1 (0.05 ... 46.7) against an independent integration of the same law
    //     (reference_wall_impact, dt 1e-11 s): Psi2 within 2 %.
    // Finding (not an engine bug): with this law (Mindlin no-slip stiffness 8 G* sqrt(R* delta),
    // total spring, Coulomb cap) Psi2 is positive for Psi1 <= 1.34 (about +0.93 Psi1 for small
    // Psi1: the tangential spring completes nearly a full oscillation during the contact), where
    // the paper's digitised curve, which follows Maw-Barber-Fawcett microslip theory, is
    // negative (-0.55 at 0.67); the minimum is -1.44 near Psi1 = 5 instead of -2.74 at 4. The
    // reference integration reproduces the engine here, so this is the law's behaviour.
    for (double psi1 : {10.0, 12.3, 15.0, 20.0, 30.0, 70.0 / 1.5}) {
        const Test5Result r = test5_run(psi1);
        char name[64];
        std::snprintf(name, sizeof name, "T5 steel Psi1=%.1f", psi1);
        expect_rel(name, "Psi2", psi1 - 7.0, r.psi2, 0.03);
        expect_rel(name, "R w'/(mu v_n)", 5.0, r.spin, 0.03);
        expect_rel(name, "Psi2 vs reference integration", r.psi2_ref, r.psi2, 0.02);
    }
    const double digitised[][2] = {{0.05, -0.11}, {0.67, -0.55}, {1.34, -1.01}, {2.04, -1.55},
                                   {3.0, -2.45},  {4.0, -2.74},  {5.0, -1.99},  {6.0, -1.03}};
    for (const auto& d : digitised) {
        const double psi1 = d[0];
        const Test5Result r = test5_run(psi1);
        char name[64];
        std::snprintf(name, sizeof name, "T5 steel Psi1=%.2f", psi1);
        report(name, "Psi2 vs digitised paper curve (not checked)", d[1], r.psi2, 0.0);
        expect_rel(name, "Psi2 vs reference integration", r.psi2_ref, r.psi2, 0.02);
        if (psi1 >= 2.0) {
            std::printf("BENCH | %s | Psi2 reversal (< 0) | < 0 | %.4g | - | sign\n", name, r.psi2);
            EXPECT_LT(r.psi2, 0.0) << name << ": no reversal";
        }
    }
}

// ---------------------------------------------------------------- Test 6

WallImpact test6_case(double w, bool limit_force, bool tangential_damping) {
    WallImpact c;
    c.sphere = kAlAlloy;
    c.radius = 0.1;
    c.velocity = {0, 0, -0.2};
    c.spin = {0, w, 0};
    c.restitution = 0.5;
    c.friction = 0.4;
    c.limit_force = limit_force;
    c.tangential_damping = tangential_damping;
    c.dt = 1e-6;  // Kratos
    return c;
}

TEST(ChungOoi, Test6_SpinningSphereOnRigidPlane_CoulombLimit) {
    // Al alloy, R = 0.1 m, v_n = 0.2 m/s, spin w about +y (contact-point speed V_st = w R, no
    // translation), mu = 0.4, e = 0.5. The rigid closed forms (benchmarks.md 1.4) assume a
    // Coulomb tangential impulse mu * (normal impulse). The LIGGGHTS law is a Coulomb law only
    // with limit_force = true (no attractive tail, in which |F_n| would still give friction
    // capacity) and tangential_damping = false (no dashpot during the stick phase at contact
    // onset, where the sum may exceed mu |F_n|); this test uses those options. The normal
    // restitution is then the table value e_out = 0.550 (benchmarks.md 2.1, checked within 1 %)
    // and enters the closed forms: gross sliding for Q = 3.5 mu (1+e_out) v_n / V_st <= 1, with
    // v_x' = mu (1+e_out) v_n, w' = w - (5/2) mu (1+e_out) v_n / R and beta = -v_cp'/v_cp =
    // Q - 1, each within 3 %, for w = 6 ... 21 rad/s (Q = 0.73 ... 0.21).
    const double mu = 0.4, vn = 0.2, R = 0.1;
    for (double w : {6.0, 8.0, 10.0, 14.0, 21.0}) {
        const ImpactRecord r = run_wall_impact(test6_case(w, true, false));
        ASSERT_TRUE(r.separated);
        const double e_out = r.v1.z / vn;
        const double jt = mu * (1 + e_out) * vn;  // tangential impulse / m
        const double q = 3.5 * jt / (w * R);
        const double beta = -(r.v1.x - R * r.w1.y) / (0.0 - R * w);
        char name[64];
        std::snprintf(name, sizeof name, "T6 al_alloy w=%.0f (Coulomb options)", w);
        expect_rel(name, "e_out", 0.550, e_out, 0.01);
        expect_rel(name, "v_x' [m/s]", jt, r.v1.x, 0.03);
        expect_rel(name, "w' [rad/s]", w - 2.5 * jt / R, r.w1.y, 0.03);
        expect_rel(name, "beta", q - 1.0, beta, 0.03);
    }
}

TEST(ChungOoi, Test6_SpinningSphereOnRigidPlane_DefaultLaw) {
    // The same impacts with the default options (attraction allowed, tangential damping on):
    // engine (dt 2.5e-7 s: the stick phase at contact onset needs a finer step than Kratos'
    // 1e-6 s, which is 1.2 % off the converged result) against the independent reference
    // integration of the law (dt 1e-7 s), v_x' and w' within 1 %. Against the rigid closed forms with e = 0.5 (v_x' = 0.12 m/s,
    // w' = w - 3.0 rad/s) the default law gives a 16-17 % larger tangential impulse (not
    // checked, reported): about 11 % from the stick-phase dashpot at contact onset and 6 % from
    // the friction capacity mu |F_n| during the attractive end of the contact.
    const double mu = 0.4, e = 0.5, vn = 0.2, R = 0.1;
    for (double w : {6.0, 10.0, 21.0}) {
        WallImpact c = test6_case(w, false, true);
        c.dt = 2.5e-7;
        const ImpactRecord r = run_wall_impact(c);
        ASSERT_TRUE(r.separated);
        const ReferenceResult ref =
            reference_wall_impact(kAlAlloy, R, 0.0, -vn, w, e, mu, false, true, 1e-7);
        char name[64];
        std::snprintf(name, sizeof name, "T6 al_alloy w=%.0f (default options)", w);
        expect_rel(name, "v_x' vs reference integration [m/s]", ref.vx, r.v1.x, 0.01);
        expect_rel(name, "w' vs reference integration [rad/s]", ref.wy, r.w1.y, 0.01);
        report(name, "v_x' vs rigid closed form (not checked) [m/s]", mu * (1 + e) * vn, r.v1.x,
               0.0);
        report(name, "w' vs rigid closed form (not checked) [rad/s]",
               w - 2.5 * mu * (1 + e) * vn / R, r.w1.y, 0.0);
    }
}

// ---------------------------------------------------------------- Test 7

TEST(ChungOoi, Test7_EqualAndOppositeSpinsDoNotSlip) {
    // Two Al spheres, R = 0.1 m, +-0.2 m/s along x, spins +w z and -w z: the contact points move
    // together, so no friction acts. Spins unchanged within 1e-6 relative; tangential (y, z)
    // velocities stay below 1e-9 of the normal speed; the normal rebound is e = 0.5 within 0.5 %.
    for (double w : {0.175, 1.0, 5.0, 22.0}) {
        PairImpact c;
        c.mat1 = c.mat2 = kAlAlloy;
        c.r1 = c.r2 = 0.1;
        c.v1 = {0.2, 0, 0};
        c.v2 = {-0.2, 0, 0};
        c.w1 = {0, 0, w};
        c.w2 = {0, 0, -w};
        c.restitution = 0.5;
        c.friction = 0.4;
        c.dt = 1e-7;  // Kratos
        const ImpactRecord r = run_pair_impact(c);
        ASSERT_TRUE(r.separated);
        char name[64];
        std::snprintf(name, sizeof name, "T7 al_alloy w=%.3g", w);
        expect_rel(name, "w1_z'", w, r.w1.z, 1e-6);
        expect_rel(name, "w2_z'", -w, r.w2.z, 1e-6);
        const double vt = std::max({std::fabs(r.v1.y), std::fabs(r.v1.z), std::fabs(r.v2.y),
                                    std::fabs(r.v2.z)});
        std::printf("BENCH | %s | max tangential velocity [m/s] | 0 | %.3g | - | abs 2e-10 m/s\n",
                    name, vt);
        EXPECT_LE(vt, 1e-9 * 0.2) << name;
        expect_rel(name, "v1_x' [m/s]", -0.5 * 0.2, r.v1.x, 0.005);
    }
}

// ---------------------------------------------------------------- Test 8

PairImpact test8_case(double w, bool limit_force, bool tangential_damping) {
    PairImpact c;
    c.mat1 = kAlAlloy;
    c.mat2 = kHeavyNylon;
    c.r1 = 0.1;
    c.r2 = 0.5;
    c.v1 = {0.2, 0, 0};
    c.w1 = {0, 0, w};
    c.restitution = 0.5;
    c.friction = 0.4;
    c.limit_force = limit_force;
    c.tangential_damping = tangential_damping;
    c.dt = 1e-6;  // Kratos 5e-6
    return c;
}

TEST(ChungOoi, Test8_SpinningSphereOnLargeHeavySphere) {
    // Sphere 1: Al alloy, R1 = 0.1 m, 0.2 m/s towards sphere 2, spin w about +z (contact-point
    // speed V_st = w R1 along +y). Sphere 2: R2 = 0.5 m at rest, nylon with rho and E x1000
    // (Kratos); R* = 0.0833 m. Coulomb options as in Test 6 (limit_force, no tangential
    // damping; e_out = 0.550 within 1 %). Rigid two-body gross sliding with the normal impulse
    // J_n = m* (1+e_out) v_n and the tangential impulse J_t = mu J_n: v1_y' = -J_t/m1,
    // w1' = w - (5/2) J_t / (m1 R1), and beta = -v_cp'/v_cp = Q - 1 with
    // Q = 3.5 mu (1+e_out) v_n / V_st (the two-body mobility 1/m1 + 1/m2 + R1^2/I1 + R2^2/I2 is
    // 3.5/m*, so the normalisation is Test 6's). Within 3 % for w = 6 ... 21 rad/s. The default
    // options are reported (not checked), as in Test 6.
    const double mu = 0.4, e = 0.5, vn = 0.2, R1 = 0.1, R2 = 0.5;
    const double m1 = scenarios::sphere_mass(kAlAlloy, R1);
    const double m2 = scenarios::sphere_mass(kHeavyNylon, R2);
    const double m_eff = m1 * m2 / (m1 + m2);
    for (double w : {6.0, 8.0, 10.0, 14.0, 21.0}) {
        const ImpactRecord r = run_pair_impact(test8_case(w, true, false));
        ASSERT_TRUE(r.separated);
        const double e_out = (r.v2.x - r.v1.x) / vn;
        const double jt = mu * (1 + e_out) * vn * m_eff;  // tangential impulse
        const double q = 3.5 * mu * (1 + e_out) * vn / (w * R1);
        const double vcp1 = r.v1.y + R1 * r.w1.z - (r.v2.y - R2 * r.w2.z);
        char name[64];
        std::snprintf(name, sizeof name, "T8 al/heavy nylon w=%.0f (Coulomb options)", w);
        expect_rel(name, "e_out", 0.550, e_out, 0.01);
        expect_rel(name, "v1_y' [m/s]", -jt / m1, r.v1.y, 0.03);
        expect_rel(name, "w1_z' [rad/s]", w - 2.5 * jt / (m1 * R1), r.w1.z, 0.03);
        expect_rel(name, "beta", q - 1.0, -vcp1 / (w * R1), 0.03);
    }
    for (double w : {6.0, 21.0}) {
        const ImpactRecord r = run_pair_impact(test8_case(w, false, true));
        ASSERT_TRUE(r.separated);
        const double jt = mu * (1 + e) * vn * m_eff;
        char name[64];
        std::snprintf(name, sizeof name, "T8 al/heavy nylon w=%.0f (default options)", w);
        report(name, "v1_y' vs rigid closed form (not checked) [m/s]", -jt / m1, r.v1.y, 0.0);
        report(name, "w1_z' vs rigid closed form (not checked) [rad/s]", w - 2.5 * jt / (m1 * R1),
               r.w1.z, 0.0);
    }
}

}  // namespace
}  // namespace rheo
