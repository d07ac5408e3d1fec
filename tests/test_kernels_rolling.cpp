// test_kernels_rolling.cpp: kernel-level tests of the cdt, epsd, epsd2 and epsd3 rolling models.
//
// Formulas from contact-models.md section 1.5, closed forms from benchmarks.md section 3.1. Each
// tolerance is stated next to its check: round-off bounds (1e-12) for the algebra, a few per cent
// for the small time-integrated scenarios, where the contact dynamics add small transients.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>

#include "contact/hertz.h"
#include "contact/registry.h"
#include "contact/rolling_cdt.h"
#include "contact/rolling_epsd.h"
#include "contact/rolling_epsd2.h"
#include "contact/rolling_epsd3.h"
#include "support/contact_geometry.h"

namespace rheo {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kGravity = 9.81;

PairParams material(double young, double nu, double e, double mu, double mu_r) {
    PairParams p = test::hertz_params(young, nu, e);
    p.friction = mu;
    p.rolling_friction = mu_r;
    p.rolling_damping = 0.3;
    p.rolling_stiffness = 5.0;
    return p;
}

// Pair along z (n from j to i = +z), radii 1 mm and 0.6 mm, overlap 2 um.
ContactGeometry pair_geometry() {
    ContactGeometry g = test::pair_geometry(1e-3, 6e-4, 2e-6, 1.05e-5, 2.3e-6);
    g.w_i = {3.0, -1.0, 0.5};
    g.w_j = {-2.0, 1.5, 4.0};
    return g;
}

ContactGeometry wall_geometry() {
    ContactGeometry g = test::wall_geometry(1e-3, 2e-6, 1.05e-5);
    g.w_i = {0.0, 20.0, 3.0};
    return g;
}

// NormalState as the contact law fills it (Hertz, no cohesion, f_limit = f_normal).
NormalState hertz_state(const PairParams& p, const ContactGeometry& g, double v_n = 0.0) {
    NormalState ns;
    HertzNormal::evaluate(p, g, v_n, ns);
    ns.f_limit = ns.f_normal;
    return ns;
}

Vec3 spin_t(const ContactGeometry& g) { return reject(g.w_i - g.w_j, g.n); }

double rel_err(const Vec3& a, const Vec3& b) { return norm(a - b) / norm(b); }

double inertia_pair(const ContactGeometry& g) {
    const double a = g.m_i * g.r_i * g.r_i, b = g.m_j * g.r_j * g.r_j;
    return 1.4 * a * b / (a + b);
}

// ---------------------------------------------------------------------------------------------
// CDT

TEST(RollingCdt, MagnitudeAndDirection) {
    // dw in the tangent plane: M_r = mu_r k_n delta R* dw/|dw| exactly (rel 1e-12).
    const PairParams p = material(1e7, 0.25, 0.5, 0.5, 0.1);
    ContactGeometry g = pair_geometry();
    g.w_i = {3.0, -1.0, 0.0};
    g.w_j = {-2.0, 1.5, 0.0};
    const NormalState ns = hertz_state(p, g, -0.3);  // damping must not enter
    const Vec3 dw = g.w_i - g.w_j;
    const Vec3 expected = (0.1 * ns.k_n * g.overlap * g.r_eff / norm(dw)) * dw;
    const Vec3 m = RollingCdt::torque(p, g, ns, 1e-6, nullptr);
    EXPECT_LT(rel_err(m, expected), 1e-12);
    EXPECT_NEAR(norm(m) / (0.1 * ns.f_elastic * g.r_eff), 1.0, 1e-12);
}

TEST(RollingCdt, NormalComponentRemovedAfterNormalising) {
    // LIGGGHTS: dw/|dw| with the full |dw|, then the component along n removed, so a spinning
    // contact gets mu_r F R* |dw_t|/|dw| (rel 1e-12), and the result lies in the tangent plane.
    const PairParams p = material(1e7, 0.25, 0.5, 0.5, 0.1);
    const ContactGeometry g = pair_geometry();
    const NormalState ns = hertz_state(p, g);
    const Vec3 dw = g.w_i - g.w_j;
    const Vec3 m = RollingCdt::torque(p, g, ns, 1e-6, nullptr);
    EXPECT_NEAR(dot(m, g.n), 0.0, 1e-15 * norm(m));
    EXPECT_NEAR(norm(m) / (0.1 * ns.f_elastic * g.r_eff * norm(spin_t(g)) / norm(dw)), 1.0,
                1e-12);
    EXPECT_LT(rel_err(normalized(m), normalized(spin_t(g))), 1e-12);
}

TEST(RollingCdt, ZeroSpinGivesZeroTorque) {
    // Exact zero, no NaN.
    const PairParams p = material(1e7, 0.25, 0.5, 0.5, 0.1);
    ContactGeometry g = pair_geometry();
    g.w_i = g.w_j = {1.0, 2.0, 3.0};
    const Vec3 m = RollingCdt::torque(p, g, hertz_state(p, g), 1e-6, nullptr);
    EXPECT_EQ(m, Vec3{});
}

TEST(RollingCdt, ChattersAtRest) {
    // A sphere resting on a plane with a tiny residual spin, rotation integrated alone under the
    // CDT torque: since |M| is constant, every step overshoots and the spin flips sign; it cycles
    // between w0 and w0 - dw_step and never decays. EPSD (spring + dashpot) instead settles:
    // |w| < 1e-3 w0 after 2000 steps.
    const PairParams p = material(1e7, 0.25, 0.5, 0.8, 0.1);
    ContactGeometry g = wall_geometry();
    const double r = g.r_i, m = g.m_i, inertia = 0.4 * m * r * r, dt = 2e-5;
    g.overlap = std::pow(m * kGravity / ((4.0 / 3.0) * p.y_eff * std::sqrt(r)), 2.0 / 3.0);
    const NormalState ns = hertz_state(p, g);
    EXPECT_NEAR(ns.f_elastic / (m * kGravity), 1.0, 1e-12);
    const double dw_step = 0.1 * ns.f_elastic * r * dt / inertia;
    const double w0 = 0.3 * dw_step;
    double w = w0;
    int flips = 0;
    for (int k = 0; k < 1000; ++k) {
        g.w_i = {0.0, w, 0.0};
        const double w_new = w - RollingCdt::torque(p, g, ns, dt, nullptr).y * dt / inertia;
        if (w_new * w < 0.0) ++flips;
        EXPECT_GE(std::fabs(w_new), 0.29 * dw_step);
        w = w_new;
    }
    EXPECT_EQ(flips, 1000);

    std::array<double, 3> hist{};
    w = w0;
    for (int k = 0; k < 2000; ++k) {
        g.w_i = {0.0, w, 0.0};
        w -= RollingEpsd::torque(p, g, ns, dt, hist.data()).y * dt / inertia;
    }
    EXPECT_LT(std::fabs(w), 1e-3 * w0);
}

// ---------------------------------------------------------------------------------------------
// EPSD family: one step from zero history

TEST(RollingEpsd, StiffnessAndDampingFirstStep) {
    // k_r = 2.25 k_n mu_r^2 R*^2; stored = k_r dw_t dt; returned = stored + eta_r 2 sqrt(I_r k_r)
    // dw_t with the pair I_r. Rel 1e-12.
    const PairParams p = material(1e7, 0.25, 0.5, 0.5, 0.1);
    const ContactGeometry g = pair_geometry();
    const NormalState ns = hertz_state(p, g);
    const double dt = 1e-6;
    const double k_r = 2.25 * ns.k_n * 0.01 * g.r_eff * g.r_eff;
    EXPECT_NEAR(RollingEpsd::stiffness(p, g, ns) / k_r, 1.0, 1e-12);
    std::array<double, 3> hist{};
    const Vec3 m = RollingEpsd::torque(p, g, ns, dt, hist.data());
    const Vec3 spring = (k_r * dt) * spin_t(g);
    EXPECT_LT(rel_err(Vec3{hist[0], hist[1], hist[2]}, spring), 1e-12);
    const Vec3 damp = (0.3 * 2.0 * std::sqrt(inertia_pair(g) * k_r)) * spin_t(g);
    EXPECT_LT(rel_err(m, spring + damp), 1e-12);
    EXPECT_GT(norm(damp), norm(spring));  // the dashpot really is in there
}

TEST(RollingEpsd, WallInertia) {
    // Walls: R* = R_i and I_r = 1.4 m_i R_i^2 (m_j = 0). Rel 1e-12.
    const PairParams p = material(1e7, 0.25, 0.5, 0.5, 0.1);
    const ContactGeometry g = wall_geometry();
    const NormalState ns = hertz_state(p, g);
    const double dt = 1e-6;
    const double k_r = 2.25 * ns.k_n * 0.01 * 1e-6;
    std::array<double, 3> hist{};
    const Vec3 m = RollingEpsd::torque(p, g, ns, dt, hist.data());
    const Vec3 expected =
        (k_r * dt + 0.3 * 2.0 * std::sqrt(1.4 * g.m_i * 1e-6 * k_r)) * spin_t(g);
    EXPECT_LT(rel_err(m, expected), 1e-12);
}

TEST(RollingEpsd, SaturatesAtRollingLimitWithoutDamping) {
    // Constant dw for many steps: |M| -> mu_r R* |F_n| (rel 1e-12), the stored and the returned
    // torque are equal (no dashpot at full mobilisation), and the direction is dw_t.
    const PairParams p = material(1e7, 0.25, 0.5, 0.5, 0.1);
    const ContactGeometry g = pair_geometry();
    const NormalState ns = hertz_state(p, g, -0.05);  // |F_n| includes the damping term
    std::array<double, 3> hist{};
    Vec3 m;
    for (int k = 0; k < 20000; ++k) m = RollingEpsd::torque(p, g, ns, 1e-6, hist.data());
    const double m_max = 0.1 * g.r_eff * std::fabs(ns.f_normal);
    EXPECT_NEAR(norm(m) / m_max, 1.0, 1e-12);
    EXPECT_EQ(m, (Vec3{hist[0], hist[1], hist[2]}));
    EXPECT_LT(rel_err(normalized(m), normalized(spin_t(g))), 1e-12);
}

TEST(RollingEpsd2, StiffnessFromKtAndNoDamping) {
    // k_r = k_t R*^2 with k_t = 8 G* sqrt(R* delta); returned = stored even with eta_r > 0, both
    // below and at the limit. Rel 1e-12.
    const PairParams p = material(1e7, 0.25, 0.5, 0.5, 0.1);
    const ContactGeometry g = pair_geometry();
    const NormalState ns = hertz_state(p, g);
    const double k_t = 8.0 * p.g_eff * std::sqrt(g.r_eff * g.overlap);
    const double k_r = k_t * g.r_eff * g.r_eff;
    EXPECT_NEAR(RollingEpsd2::stiffness(p, g, ns) / k_r, 1.0, 1e-12);
    std::array<double, 3> hist{};
    const Vec3 m = RollingEpsd2::torque(p, g, ns, 1e-7, hist.data());
    EXPECT_LT(rel_err(m, (k_r * 1e-7) * spin_t(g)), 1e-12);
    EXPECT_EQ(m, (Vec3{hist[0], hist[1], hist[2]}));
    Vec3 ms;
    for (int k = 0; k < 100000; ++k) ms = RollingEpsd2::torque(p, g, ns, 1e-6, hist.data());
    EXPECT_NEAR(norm(ms) / (0.1 * g.r_eff * ns.f_normal), 1.0, 1e-12);
}

TEST(RollingEpsd3, UserStiffnessAndDamping) {
    // k_r = k_rs k_n mu_r^2 R*^2 (k_rs = 5); dashpot as epsd. Rel 1e-12.
    const PairParams p = material(1e7, 0.25, 0.5, 0.5, 0.1);
    const ContactGeometry g = pair_geometry();
    const NormalState ns = hertz_state(p, g);
    const double k_r = 5.0 * ns.k_n * 0.01 * g.r_eff * g.r_eff;
    EXPECT_NEAR(RollingEpsd3::stiffness(p, g, ns) / k_r, 1.0, 1e-12);
    std::array<double, 3> hist{};
    const Vec3 m = RollingEpsd3::torque(p, g, ns, 1e-6, hist.data());
    const Vec3 expected =
        (k_r * 1e-6 + 0.3 * 2.0 * std::sqrt(inertia_pair(g) * k_r)) * spin_t(g);
    EXPECT_LT(rel_err(m, expected), 1e-12);
    // Saturated: no dashpot.
    for (int k = 0; k < 20000; ++k) RollingEpsd3::torque(p, g, ns, 1e-6, hist.data());
    const Vec3 ms = RollingEpsd3::torque(p, g, ns, 1e-6, hist.data());
    EXPECT_EQ(ms, (Vec3{hist[0], hist[1], hist[2]}));
    EXPECT_NEAR(norm(ms) / (0.1 * g.r_eff * ns.f_normal), 1.0, 1e-12);
}

TEST(RollingEpsd, LimitSeesCohesionWithTangentialReduce) {
    // SJKR pair through the contact law, saturated: |M_r| = mu_r R* |F_n| with tangential_reduce
    // off, mu_r R* |F_n + F_coh| with it on (rel 1e-12). M_r = T_j + c_j n x F_t, read back.
    using Law = LawOf<TangentialModel::none, CohesionModel::sjkr, RollingModel::epsd>;
    PairParams p = material(1e7, 0.25, 1.0, 0.5, 0.1);
    p.cohesion_energy_density = 3e5;
    ContactGeometry g = pair_geometry();
    NormalState hz = hertz_state(p, g);
    const double f_coh = -3e5 * CohesionSjkr::contact_area(g);
    for (bool reduce : {false, true}) {
        p.tangential_reduce = reduce;
        std::array<double, Law::kHistorySlots> hist{};
        ContactResult out;
        for (int k = 0; k < 20000; ++k) ASSERT_TRUE(Law::evaluate(p, g, 1e-6, hist.data(), out));
        const double f = reduce ? hz.f_normal + f_coh : hz.f_normal;
        EXPECT_NEAR(norm(out.torque_j) / (0.1 * g.r_eff * std::fabs(f)), 1.0, 1e-12);
    }
}

// ---------------------------------------------------------------------------------------------
// Sign: through the contact law, the torque on i opposes dw and the torque on j is its negative.

template <RollingModel R>
void expect_opposes(int steps) {
    using Law = LawOf<TangentialModel::none, CohesionModel::none, R>;
    const PairParams p = material(1e7, 0.25, 0.5, 0.5, 0.1);
    for (const ContactGeometry& g : {pair_geometry(), wall_geometry()}) {
        std::array<double, Law::kHistorySlots + 1> hist{};
        ContactResult out;
        for (int k = 0; k < steps; ++k) ASSERT_TRUE(Law::evaluate(p, g, 1e-6, hist.data(), out));
        const Vec3 dw = spin_t(g);
        EXPECT_LT(dot(out.torque_i, dw), 0.0);
        EXPECT_LT(rel_err(-1.0 * out.torque_i, out.torque_j), 1e-15);
        // Antiparallel to dw_t (rel 1e-12).
        EXPECT_LT(rel_err(normalized(out.torque_i), -1.0 * normalized(dw)), 1e-12);
    }
}

TEST(RollingSign, TorqueOnIOpposesRelativeRotation) {
    expect_opposes<RollingModel::cdt>(1);
    expect_opposes<RollingModel::epsd>(1);
    expect_opposes<RollingModel::epsd>(50000);
    expect_opposes<RollingModel::epsd2>(1);
    expect_opposes<RollingModel::epsd2>(50000);
    expect_opposes<RollingModel::epsd3>(1);
    expect_opposes<RollingModel::epsd3>(50000);
}

// ---------------------------------------------------------------------------------------------
// A sphere rolling on a horizontal plane (the kernel's own contact law, symplectic Euler):
// it must decelerate, with a = -(5/7) mu_r g once the rolling torque is mobilised, and stop after
// 7 v0^2 / (10 mu_r g) (benchmarks.md section 3.1). Ball R = 5 mm, rho = 2500, E = 10 MPa,
// nu = 0.25, mu = 0.8, e = 0.5, mu_r = 0.1, eta_r = 0.3, v0 = 0.5 m/s: 0.1784 m.
// The contact forms while the ball already rolls, so EPSD/EPSD3 start with an unsaturated spring
// and their (uncapped, as in LIGGGHTS) dashpot gives eta_r 2 sqrt(I_r k_r) w ~ 60 M_max for the
// ~3 steps until the spring saturates: the spin drops by ~1.6 % and the tangential spring rings
// for ~2 ms, during which v_x may rise by ~1e-5 m/s. Monotonic deceleration is therefore checked
// after the first 5 ms (and v_x must never exceed v0).

struct RollResult {
    double distance = 0.0;  // x when v_x first reaches 0
    double time = 0.0;
    bool stopped = false;
    bool decelerating = true;  // v_x never increased after the first 5 ms, never above v0
};

template <RollingModel R>
RollResult roll_on_plane(double v0) {
    using Law = LawOf<TangentialModel::history, CohesionModel::none, R>;
    const PairParams p = material(1e7, 0.25, 0.5, 0.8, 0.1);
    const double rad = 5e-3, m = 2500.0 * (4.0 / 3.0) * kPi * rad * rad * rad;
    const double inertia = 0.4 * m * rad * rad, dt = 2e-5;
    const double delta0 =
        std::pow(m * kGravity / ((4.0 / 3.0) * p.y_eff * std::sqrt(rad)), 2.0 / 3.0);
    double x = 0.0, z = rad - delta0, vx = v0, vz = 0.0, w = v0 / (rad - 0.5 * delta0);
    std::array<double, Law::kHistorySlots + 1> hist{};
    RollResult res;
    ContactGeometry g = test::wall_geometry(rad, 0.0, m);
    for (int k = 1; k < 200000; ++k) {
        g.overlap = rad - z;
        g.v_rel = {vx, 0.0, vz};
        g.w_i = {0.0, w, 0.0};
        ContactResult out;
        if (!Law::evaluate(p, g, dt, hist.data(), out)) out = ContactResult{};
        const double vx_new = vx + out.force.x / m * dt;
        if ((vx_new > vx && k * dt > 5e-3) || vx_new > v0) res.decelerating = false;
        vx = vx_new;
        vz += (out.force.z / m - kGravity) * dt;
        w += out.torque_i.y / inertia * dt;
        x += vx * dt;
        z += vz * dt;
        if (vx <= 0.0) {
            res.distance = x;
            res.time = k * dt;
            res.stopped = true;
            break;
        }
    }
    return res;
}

template <RollingModel R>
void expect_stops() {
    const double v0 = 0.5, mu_r = 0.1;
    const RollResult r = roll_on_plane<R>(v0);
    ASSERT_TRUE(r.stopped);
    EXPECT_TRUE(r.decelerating);
    // 2 %: the start-up transients (EPSD: the dashpot kick above, -1 % in distance) and the
    // lever arm R - delta/2 stay below that.
    EXPECT_NEAR(r.distance / (7.0 * v0 * v0 / (10.0 * mu_r * kGravity)), 1.0, 0.02);
    EXPECT_NEAR(r.time / (7.0 * v0 / (5.0 * mu_r * kGravity)), 1.0, 0.02);
}

TEST(RollingOnPlane, CdtStopsAtClosedFormDistance) { expect_stops<RollingModel::cdt>(); }
TEST(RollingOnPlane, EpsdStopsAtClosedFormDistance) { expect_stops<RollingModel::epsd>(); }
TEST(RollingOnPlane, Epsd2StopsAtClosedFormDistance) { expect_stops<RollingModel::epsd2>(); }
TEST(RollingOnPlane, Epsd3StopsAtClosedFormDistance) { expect_stops<RollingModel::epsd3>(); }

// ---------------------------------------------------------------------------------------------
// Every registered combination instantiates and gives a finite result for a touching pair.

template <TangentialModel T, CohesionModel C, RollingModel R>
void check_combination() {
    using Law = LawOf<T, C, R>;
    PairParams p = material(1e7, 0.25, 0.5, 0.5, 0.1);
    p.cohesion_energy_density = 1e5;
    p.surface_energy = 0.05;
    for (ContactGeometry g : {pair_geometry(), wall_geometry()}) {
        g.v_rel = {0.01, -0.02, -0.1};
        std::array<double, Law::kHistorySlots + 1> hist{};
        ContactResult out;
        for (int k = 0; k < 3; ++k) ASSERT_TRUE(Law::evaluate(p, g, 1e-6, hist.data(), out));
        EXPECT_TRUE(is_finite(out.force) && is_finite(out.torque_i) && is_finite(out.torque_j));
    }
}

template <TangentialModel T, CohesionModel C, std::size_t... I>
void check_rolling(std::index_sequence<I...>) {
    (check_combination<T, C, kRollingKernels[I]>(), ...);
}

template <TangentialModel T, std::size_t... I>
void check_cohesion(std::index_sequence<I...>) {
    constexpr std::size_t n = sizeof(kRollingKernels) / sizeof(kRollingKernels[0]);
    (check_rolling<T, kCohesionKernels[I]>(std::make_index_sequence<n>{}), ...);
}

TEST(Registry, EveryCombinationEvaluates) {
    constexpr std::size_t n = sizeof(kCohesionKernels) / sizeof(kCohesionKernels[0]);
    check_cohesion<TangentialModel::none>(std::make_index_sequence<n>{});
    check_cohesion<TangentialModel::history>(std::make_index_sequence<n>{});
    static_assert(LawOf<TangentialModel::history, CohesionModel::jkr,
                        RollingModel::epsd3>::kHistorySlots == 7);
}

}  // namespace
}  // namespace rheo
