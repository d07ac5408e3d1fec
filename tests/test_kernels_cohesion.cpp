// test_kernels_cohesion.cpp: kernel-level tests of the sjkr, sjkr2 and jkr cohesion models.
//
// Closed forms from benchmarks.md section 4 and contact-models.md section 2.3. Every tolerance is
// stated next to its check; the physics ones (2 % for SJKR, 1 % for JKR) are those the spec asks
// for, the rest are round-off bounds.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "contact/cohesion_jkr.h"
#include "contact/cohesion_sjkr.h"
#include "contact/cohesion_sjkr2.h"
#include "contact/hertz.h"
#include "contact/registry.h"
#include "support/contact_geometry.h"

namespace rheo {
namespace {

constexpr double kPi = std::numbers::pi;

// One material against itself (Y*, G* as in compile()).
PairParams material(double young, double nu, double e = 1.0) {
    PairParams p = test::hertz_params(young, nu, e);
    p.friction = 0.5;
    return p;
}

using test::pair_geometry;
using test::wall_geometry;

// Static (v_n = 0) total normal force of a cohesion kernel at overlap delta.
template <class Cohesion>
double static_force(const PairParams& p, ContactGeometry g, double delta) {
    g.overlap = delta;
    std::array<double, 4> hist{};
    NormalState ns;
    Cohesion::normal(p, g, 0.0, hist.data(), ns);
    return ns.f_normal + ns.f_cohesion;
}

// Root of f on [lo, hi] by bisection (f(lo), f(hi) of opposite signs).
template <class F>
double bisect(F f, double lo, double hi) {
    const bool lo_neg = f(lo) < 0.0;
    for (int it = 0; it < 200; ++it) {
        const double mid = 0.5 * (lo + hi);
        if ((f(mid) < 0.0) == lo_neg) lo = mid; else hi = mid;
    }
    return 0.5 * (lo + hi);
}

// Minimum of f on [lo, hi] (unimodal) by golden-section search.
template <class F>
double golden_min_x(F f, double lo, double hi) {
    const double r = 0.5 * (std::sqrt(5.0) - 1.0);
    double a = lo, b = hi;
    double c = b - r * (b - a), d = a + r * (b - a);
    for (int it = 0; it < 200; ++it) {
        if (f(c) < f(d)) b = d; else a = c;
        c = b - r * (b - a);
        d = a + r * (b - a);
    }
    return 0.5 * (a + b);
}

// ---------------------------------------------------------------------------------------------
// SJKR

TEST(Sjkr, LensAreaEqualsIntersectionDisc) {
    // Independent geometry: the intersection circle lies at x = (r^2 + R_i^2 - R_j^2)/(2r) from
    // centre i, radius^2 = R_i^2 - x^2. Tolerance 1e-10 relative (round-off).
    const double cases[][3] = {{1e-3, 1e-3, 1e-6}, {1e-3, 1e-3, 1e-4}, {1e-3, 2.5e-4, 3e-5},
                               {2e-3, 1e-3, 4e-4}, {5e-4, 5e-4, 5e-4}};
    for (const auto& c : cases) {
        const ContactGeometry g = pair_geometry(c[0], c[1], c[2]);
        const double r = c[0] + c[1] - c[2];
        const double x = (r * r + c[0] * c[0] - c[1] * c[1]) / (2.0 * r);
        const double expected = kPi * (c[0] * c[0] - x * x);
        EXPECT_NEAR(CohesionSjkr::contact_area(g) / expected, 1.0, 1e-10);
    }
    // Wall: pi (R^2 - r^2), r = R - delta.
    const ContactGeometry w = wall_geometry(1e-3, 2e-4);
    const double rw = 1e-3 - 2e-4;
    EXPECT_NEAR(CohesionSjkr::contact_area(w) / (kPi * (1e-6 - rw * rw)), 1.0, 1e-10);
}

TEST(Sjkr, LensAreaTendsToTwoPiRstarDelta) {
    // Small-overlap limit A -> 2 pi R* delta: the relative deviation is O(delta/R), here bounded
    // by 2 delta / min(R_i, R_j) for pairs and delta/(2R) for walls.
    for (double delta : {1e-9, 1e-8, 1e-7, 1e-6}) {
        for (const auto& rr : {std::array<double, 2>{1e-3, 1e-3}, {1e-3, 3e-4}}) {
            const ContactGeometry g = pair_geometry(rr[0], rr[1], delta);
            const double lin = 2.0 * kPi * g.r_eff * delta;
            EXPECT_NEAR(CohesionSjkr::contact_area(g) / lin, 1.0, 2.0 * delta / rr[1]);
        }
        const ContactGeometry w = wall_geometry(1e-3, delta);
        EXPECT_NEAR(CohesionSjkr::contact_area(w) / (2.0 * kPi * 1e-3 * delta), 1.0,
                    delta / 2e-3 + 1e-12);
    }
}

// E = 10 MPa, nu = 0.25, R = 1 mm (equal spheres, R* = 0.5 mm), k = 1e5 J/m^3
// (benchmarks.md section 4.2: delta_eq = 3.90 um, F_po = 0.182 mN).
struct SjkrCase {
    PairParams p = material(1e7, 0.25);
    ContactGeometry g = pair_geometry(1e-3, 1e-3, 0.0);
    SjkrCase() { p.cohesion_energy_density = 1e5; }
    // The geometry at `overlap`, and the static Hertz normal state of a geometry.
    ContactGeometry at(double overlap) const {
        ContactGeometry x = g;
        x.overlap = overlap;
        return x;
    }
    NormalState hertz(const ContactGeometry& x) const {
        NormalState hz;
        HertzNormal::evaluate(p, x, 0.0, hz);
        return hz;
    }
};

TEST(Sjkr, ZeroLoadEquilibriumOverlap) {
    // Root of the static normal force F_el - k A, within 2 % of (9/4) pi^2 k^2 R* / Y*^2.
    SjkrCase c;
    const double k = c.p.cohesion_energy_density, e = c.p.y_eff, r = c.g.r_eff;
    const double expected = 2.25 * kPi * kPi * k * k * r / (e * e);
    auto f = [&](double d) { return static_force<CohesionSjkr>(c.p, c.g, d); };
    EXPECT_LT(f(0.1 * expected), 0.0);
    EXPECT_GT(f(10.0 * expected), 0.0);
    const double root = bisect(f, 0.1 * expected, 10.0 * expected);
    EXPECT_NEAR(root / expected, 1.0, 0.02);
    EXPECT_NEAR(root, 3.90e-6, 0.02 * 3.90e-6);
}

TEST(Sjkr, QuasiStaticPullOffForce) {
    // Maximum attraction over delta, within 2 % of (2/3) pi^3 k^3 R*^2 / Y*^2 (= 0.182 mN), at
    // delta* = pi^2 k^2 R* / Y*^2 (within 2 %).
    SjkrCase c;
    const double k = c.p.cohesion_energy_density, e = c.p.y_eff, r = c.g.r_eff;
    const double expected = (2.0 / 3.0) * kPi * kPi * kPi * k * k * k * r * r / (e * e);
    const double d_star = kPi * kPi * k * k * r / (e * e);
    auto f = [&](double d) { return static_force<CohesionSjkr>(c.p, c.g, d); };
    const double d_min = golden_min_x(f, 1e-3 * d_star, 2.25 * d_star);
    EXPECT_NEAR(-f(d_min) / expected, 1.0, 0.02);
    EXPECT_NEAR(-f(d_min), 0.182e-3, 0.02 * 0.182e-3);
    EXPECT_NEAR(d_min / d_star, 1.0, 0.02);
}

TEST(Sjkr, NoForceWithoutOverlap) {
    // Exact: nothing acts at delta <= 0, and the contact law reports no interaction.
    SjkrCase c;
    for (double d : {0.0, -1e-9, -1e-5}) {
        ContactGeometry g = c.g;
        g.overlap = d;
        EXPECT_FALSE(CohesionSjkr::in_contact(c.p, g, nullptr));
        EXPECT_EQ(CohesionSjkr::contact_area(g), 0.0);
        NormalState ns;
        CohesionSjkr::normal(c.p, g, 0.0, nullptr, ns);
        EXPECT_EQ(ns.f_cohesion, 0.0);
        EXPECT_EQ(ns.f_normal, 0.0);
        using Law = LawOf<TangentialModel::history, CohesionModel::sjkr, RollingModel::none>;
        std::array<double, Law::kHistorySlots> hist{};
        hist.fill(1.0);
        ContactResult out;
        EXPECT_FALSE(Law::evaluate(c.p, g, 1e-6, hist.data(), out));
        for (double h : hist) EXPECT_EQ(h, 0.0);
    }
    EXPECT_FALSE(CohesionSjkr::kLongRange);
    EXPECT_EQ(CohesionKernel<CohesionModel::sjkr>::type::interaction_range(c.p, 1e-3), 0.0);
}

TEST(Sjkr, LimitForceClampsBeforeCohesion) {
    // Separating fast with strong damping: the Hertz part clamps to 0 and the cohesion still
    // pulls (contact-models.md section 1.2). Exact comparison.
    SjkrCase c;
    c.p = material(1e7, 0.25, 0.1);
    c.p.cohesion_energy_density = 1e5;
    c.p.limit_force = true;
    const ContactGeometry g = c.at(1e-6);
    NormalState ns;
    CohesionSjkr::normal(c.p, g, 10.0, nullptr, ns);
    EXPECT_EQ(ns.f_normal, 0.0);
    EXPECT_EQ(ns.f_cohesion, -1e5 * CohesionSjkr::contact_area(g));
    EXPECT_LT(ns.f_cohesion, 0.0);
}

TEST(Sjkr, ThroughContactLawWithTangentialReduce) {
    // Force on i along n = F_hertz - k A (rel 1e-12); a pre-loaded tangential history makes the
    // contact slide, so |F_t| = mu |f_limit| shows which normal force the cap sees (rel 1e-12).
    using Law = LawOf<TangentialModel::history, CohesionModel::sjkr, RollingModel::none>;
    SjkrCase c;
    const ContactGeometry g = c.at(2e-5);
    const NormalState hz = c.hertz(g);
    const double f_coh = -1e5 * CohesionSjkr::contact_area(g);
    for (bool reduce : {false, true}) {
        c.p.tangential_reduce = reduce;
        std::array<double, Law::kHistorySlots> hist{};
        hist[0] = 1.0;  // xi_x = 1 m: far beyond the Coulomb limit
        ContactResult out;
        ASSERT_TRUE(Law::evaluate(c.p, g, 1e-6, hist.data(), out));
        EXPECT_NEAR(out.force.z / (hz.f_normal + f_coh), 1.0, 1e-12);
        EXPECT_NEAR(out.f_normal_total / (hz.f_normal + f_coh), 1.0, 1e-12);
        const double cap = c.p.friction * std::fabs(reduce ? hz.f_normal + f_coh : hz.f_normal);
        EXPECT_NEAR(std::fabs(out.force.x) / cap, 1.0, 1e-12);
        EXPECT_LT(out.force.x, 0.0);  // opposes the stored displacement
    }
}

// ---------------------------------------------------------------------------------------------
// SJKR2

TEST(Sjkr2, AreaConventions) {
    // Exact LIGGGHTS forms: pair 4 pi R* delta (2x the lens area at small overlap), wall
    // 2 pi R_i delta (= the exact wall area at small overlap). Tolerances: 1e-14 for the forms,
    // 1e-5 for the ratios at delta/R = 1e-6.
    const double delta = 1e-9;
    const ContactGeometry g = pair_geometry(1e-3, 4e-4, delta);
    EXPECT_NEAR(CohesionSjkr2::contact_area(g) / (4.0 * kPi * g.r_eff * delta), 1.0, 1e-14);
    EXPECT_NEAR(CohesionSjkr2::contact_area(g) / CohesionSjkr::contact_area(g), 2.0, 1e-5);
    const ContactGeometry w = wall_geometry(1e-3, delta);
    EXPECT_NEAR(CohesionSjkr2::contact_area(w) / (2.0 * kPi * 1e-3 * delta), 1.0, 1e-14);
    EXPECT_NEAR(CohesionSjkr2::contact_area(w) / CohesionSjkr::contact_area(w), 1.0, 1e-5);
    ContactGeometry off = g;
    off.overlap = 0.0;
    EXPECT_FALSE(CohesionSjkr2::in_contact(PairParams{}, off, nullptr));
    EXPECT_EQ(CohesionSjkr2::contact_area(off), 0.0);
}

TEST(Sjkr2, ThroughContactLaw) {
    // Force on i = F_hertz - k 4 pi R* delta (rel 1e-12).
    using Law = LawOf<TangentialModel::history, CohesionModel::sjkr2, RollingModel::none>;
    SjkrCase c;
    const ContactGeometry g = c.at(1e-6);
    const NormalState hz = c.hertz(g);
    std::array<double, Law::kHistorySlots> hist{};
    ContactResult out;
    ASSERT_TRUE(Law::evaluate(c.p, g, 1e-6, hist.data(), out));
    EXPECT_NEAR(out.force.z / (hz.f_normal - 1e5 * 4.0 * kPi * g.r_eff * 1e-6), 1.0, 1e-12);
}

// ---------------------------------------------------------------------------------------------
// JKR

// E = 10 MPa, nu = 0.25, equal spheres R = 1 mm, gamma = 0.05 J/m^2.
struct JkrCase {
    PairParams p = material(1e7, 0.25);
    ContactGeometry g = pair_geometry(1e-3, 1e-3, 0.0);
    JkrCase() { p.surface_energy = 0.05; }
    double r() const { return g.r_eff; }
    double dc() const { return CohesionJkr::critical_separation(p, g.r_eff); }
    double fpo() const { return 3.0 * kPi * p.surface_energy * g.r_eff; }
};

// Contact radius on the stable branch by bisection of delta(a) = delta, a >= a_turn.
double jkr_radius_bisection(const PairParams& p, double r_eff, double delta) {
    const double a_turn =
        CohesionJkr::radius_scale(p, r_eff) * std::pow(2.0, -2.0 / 3.0);  // u = 2^(-1/3)
    double hi = 2.0 * a_turn;
    while (CohesionJkr::overlap_of_radius(p, r_eff, hi) < delta) hi *= 2.0;
    return bisect([&](double a) { return CohesionJkr::overlap_of_radius(p, r_eff, a) - delta; },
                  a_turn, hi);
}

TEST(Jkr, ScaledRootSolvesQuartic) {
    // u^4 - 2u - t = 0, largest root, vs bisection on u in [2^(-1/3), ...]; t from just above
    // t_min = -(27/16)^(1/3) to 1e12. Tolerance: 1e-12 relative, except near t_min where the root
    // is double and its condition number is ~1/sqrt(t - t_min): 1e-6 there.
    const double t_min = -std::cbrt(27.0 / 16.0);
    const double u_turn = std::pow(2.0, -1.0 / 3.0);
    std::array<double, 12> ts = {t_min + 1e-9, t_min + 1e-4, -1.0, -std::cbrt(3.0 / 16.0), -0.3,
                                 0.0, 1e-6, 0.5, 3.0, 1e3, 1e7, 1e12};
    for (double t : ts) {
        double hi = 2.0;
        while (hi * hi * hi * hi - 2.0 * hi < t) hi *= 2.0;
        const double ub =
            bisect([&](double u) { return u * u * u * u - 2.0 * u - t; }, u_turn, hi);
        const double u = CohesionJkr::scaled_root(t);
        const double tol = t < t_min + 1e-3 ? 1e-6 : 1e-12;
        EXPECT_NEAR(u / ub, 1.0, tol) << "t = " << t;
    }
    EXPECT_NEAR(CohesionJkr::scaled_root(0.0), std::cbrt(2.0), 1e-15);
    EXPECT_NEAR(CohesionJkr::kTMin, t_min, 1e-15);
    EXPECT_NEAR(CohesionJkr::kUTurn, u_turn, 1e-15);
    EXPECT_EQ(CohesionJkr::scaled_root(-2.0), CohesionJkr::kUTurn);  // below the branch end
    EXPECT_NEAR(CohesionJkr::scaled_root(1e40), 1e10, 1e-6);         // overflow guard
    EXPECT_NEAR(CohesionJkr::scaled_root(-std::cbrt(3.0 / 16.0)), std::cbrt(1.5), 1e-14);
}

TEST(Jkr, ContactRadiusMatchesBisection) {
    // Dimensional inversion vs bisection of delta(a) over -delta_c .. 1e4 delta_c for a soft and a
    // stiff pair (t = delta/D up to ~6e3). Tolerance 1e-10 relative.
    struct Mat { double e, gamma, r_i, r_j; };
    for (const Mat& m : {Mat{1e7, 0.05, 1e-3, 1e-3}, Mat{1e9, 0.01, 2e-4, 5e-4},
                         Mat{5e6, 0.5, 1e-4, 3e-3}}) {
        PairParams p = material(m.e, 0.3);
        p.surface_energy = m.gamma;
        const double r = m.r_i * m.r_j / (m.r_i + m.r_j);
        const double dc = CohesionJkr::critical_separation(p, r);
        for (double f : {-0.999, -0.9, -0.5, -0.1, 0.0, 0.1, 1.0, 10.0, 1e2, 1e3, 1e4}) {
            const double delta = f * dc;
            const double a = CohesionJkr::contact_radius(p, r, delta);
            EXPECT_NEAR(a / jkr_radius_bisection(p, r, delta), 1.0, 1e-10)
                << "E " << m.e << " delta/dc " << f;
        }
    }
}

TEST(Jkr, PullOffForceIsThreePiGammaR) {
    // Minimum of the static force over the stable branch (delta from near t_min to 3 delta_c):
    // -3 pi gamma R* within 1 %, reached at delta = -delta_c (within 1 %).
    JkrCase c;
    const double d_lo = -0.999 * std::cbrt(27.0 / 16.0) * CohesionJkr::overlap_scale(c.p, c.r());
    auto f = [&](double d) { return static_force<CohesionJkr>(c.p, c.g, d); };
    const double d_min = golden_min_x(f, d_lo, 3.0 * c.dc());
    EXPECT_NEAR(f(d_min) / -c.fpo(), 1.0, 0.01);
    EXPECT_NEAR(d_min / -c.dc(), 1.0, 0.01);
    EXPECT_NEAR(CohesionJkr::pull_off_force(c.p, c.r()) / c.fpo(), 1.0, 1e-15);
    // And on the contact range [-delta_c, 3 delta_c] alone the minimum is at its lower end.
    double f_min = 0.0;
    for (int k = 0; k <= 4000; ++k) f_min = std::min(f_min, f(-c.dc() + k * 1e-3 * c.dc()));
    EXPECT_NEAR(f_min / -c.fpo(), 1.0, 0.01);
}

TEST(Jkr, ForceAtZeroOverlap) {
    // F(delta = 0) = -(8/9) 3 pi gamma R* within 1 % (the closed form gives it to round-off).
    JkrCase c;
    EXPECT_NEAR(static_force<CohesionJkr>(c.p, c.g, 0.0) / (-(8.0 / 9.0) * c.fpo()), 1.0, 0.01);
}

TEST(Jkr, CriticalSeparationAndRange) {
    // delta_c = (3 pi^2 gamma^2 R* / (16 E^2))^(1/3) = 1.2277 (R* gamma^2 / E^2)^(1/3) (rel 1e-4,
    // the 5-digit constant); interaction_range = delta_c through the registry (exact).
    JkrCase c;
    const double e = c.p.y_eff, gm = c.p.surface_energy, r = c.r();
    EXPECT_NEAR(c.dc() / (1.2277 * std::cbrt(r * gm * gm / (e * e))), 1.0, 1e-4);
    EXPECT_EQ(CohesionKernel<CohesionModel::jkr>::type::interaction_range(c.p, r), c.dc());
    EXPECT_TRUE(CohesionJkr::kLongRange);
    PairParams none = c.p;
    none.surface_energy = 0.0;
    EXPECT_EQ(CohesionJkr::critical_separation(none, r), 0.0);
}

TEST(Jkr, ContactFormsAtTouchAndBreaksBeyondCriticalSeparation) {
    // Hysteresis of in_contact (exact logic).
    JkrCase c;
    ContactGeometry g = c.g;
    std::array<double, 1> hist{};
    g.overlap = -0.5 * c.dc();
    EXPECT_FALSE(CohesionJkr::in_contact(c.p, g, hist.data()));  // never formed
    g.overlap = 0.0;
    EXPECT_TRUE(CohesionJkr::in_contact(c.p, g, hist.data()));   // forms at delta >= 0
    NormalState ns;
    CohesionJkr::normal(c.p, g, 0.0, hist.data(), ns);
    EXPECT_EQ(hist[0], 1.0);
    g.overlap = -0.99 * c.dc();
    EXPECT_TRUE(CohesionJkr::in_contact(c.p, g, hist.data()));   // persists after forming
    g.overlap = -1.01 * c.dc();
    EXPECT_FALSE(CohesionJkr::in_contact(c.p, g, hist.data()));  // breaks beyond -delta_c
}

TEST(Jkr, ThroughContactLawLifecycle) {
    // Approach, pull to -0.99 delta_c (attractive force of the static JKR law, rel 1e-12), break
    // at -1.01 delta_c (history zeroed), no re-forming at negative overlap.
    using Law = LawOf<TangentialModel::history, CohesionModel::jkr, RollingModel::epsd>;
    static_assert(Law::kHistorySlots == 3 + 1 + 3);
    JkrCase c;
    ContactGeometry g = c.g;
    std::array<double, Law::kHistorySlots> hist{};
    ContactResult out;
    g.overlap = -0.5 * c.dc();
    EXPECT_FALSE(Law::evaluate(c.p, g, 1e-7, hist.data(), out));
    g.overlap = 0.2 * c.dc();
    ASSERT_TRUE(Law::evaluate(c.p, g, 1e-7, hist.data(), out));
    EXPECT_EQ(hist[Law::kCohesionOffset], 1.0);
    g.overlap = -0.99 * c.dc();
    ASSERT_TRUE(Law::evaluate(c.p, g, 1e-7, hist.data(), out));
    const double a = CohesionJkr::contact_radius(c.p, c.r(), g.overlap);
    const double f_ne = CohesionJkr::elastic_force(c.p, c.r(), a);
    EXPECT_LT(out.force.z, 0.0);
    EXPECT_NEAR(out.force.z / f_ne, 1.0, 1e-12);
    EXPECT_NEAR(f_ne / -c.fpo(), 1.0, 0.01);  // close to the pull-off force there
    g.overlap = -1.01 * c.dc();
    EXPECT_FALSE(Law::evaluate(c.p, g, 1e-7, hist.data(), out));
    for (double h : hist) EXPECT_EQ(h, 0.0);
    g.overlap = -0.5 * c.dc();
    EXPECT_FALSE(Law::evaluate(c.p, g, 1e-7, hist.data(), out));
}

TEST(Jkr, NormalStateFields) {
    // k_n = (4/3) Y* a, k_t = s_t = 8 G* a with the JKR a; f_elastic = F_ne + 2 F_po,
    // f_cohesion = -2 F_po; the dashpot is -gamma_n v_n with S_n = 2 Y* a. Rel 1e-12.
    JkrCase c;
    c.p = material(1e7, 0.25, 0.5);
    c.p.surface_energy = 0.05;
    ContactGeometry g = c.g;
    g.overlap = -0.3 * c.dc();
    const double v_n = -0.01;
    std::array<double, 1> hist{};
    NormalState ns;
    CohesionJkr::normal(c.p, g, v_n, hist.data(), ns);
    const double a = CohesionJkr::contact_radius(c.p, c.r(), g.overlap);
    EXPECT_GT(a, 0.0);
    EXPECT_NEAR(ns.k_n / ((4.0 / 3.0) * c.p.y_eff * a), 1.0, 1e-12);
    EXPECT_NEAR(ns.k_t / (8.0 * c.p.g_eff * a), 1.0, 1e-12);
    EXPECT_EQ(ns.s_t, ns.k_t);
    const double f_ne = CohesionJkr::elastic_force(c.p, c.r(), a);
    EXPECT_NEAR(ns.f_elastic / (f_ne + 2.0 * c.fpo()), 1.0, 1e-12);
    EXPECT_NEAR(ns.f_cohesion / (-2.0 * c.fpo()), 1.0, 1e-12);
    const double gamma_n =
        -2.0 * HertzNormal::kSqrt5over6 * c.p.beta * std::sqrt(2.0 * c.p.y_eff * a * g.m_eff);
    EXPECT_GT(gamma_n, 0.0);
    EXPECT_NEAR((ns.f_normal - ns.f_elastic) / (-gamma_n * v_n), 1.0, 1e-9);
    EXPECT_GE(ns.f_elastic, c.fpo() * (1.0 - 1e-12));  // positive on the whole branch
}

TEST(Jkr, FrictionLimitUsesFnePlusTwoFpo) {
    // Sliding contact: |F_t| = mu |F_ne + 2 F_po| with tangential_reduce off (LAMMPS F_n0),
    // mu |F_ne| with it on (static, so no dashpot in either). Rel 1e-12.
    using Law = LawOf<TangentialModel::history, CohesionModel::jkr, RollingModel::none>;
    JkrCase c;
    ContactGeometry g = c.g;
    g.overlap = 0.5 * c.dc();
    const double a = CohesionJkr::contact_radius(c.p, c.r(), g.overlap);
    const double f_ne = CohesionJkr::elastic_force(c.p, c.r(), a);
    for (bool reduce : {false, true}) {
        c.p.tangential_reduce = reduce;
        std::array<double, Law::kHistorySlots> hist{};
        hist[0] = 1.0;
        hist[Law::kCohesionOffset] = 1.0;
        ContactResult out;
        ASSERT_TRUE(Law::evaluate(c.p, g, 1e-7, hist.data(), out));
        const double cap = c.p.friction * std::fabs(reduce ? f_ne : f_ne + 2.0 * c.fpo());
        EXPECT_NEAR(std::fabs(out.force.x) / cap, 1.0, 1e-12);
        EXPECT_NEAR(out.force.z / f_ne, 1.0, 1e-12);
    }
}

TEST(Jkr, ZeroSurfaceEnergyIsHertz) {
    // gamma = 0: a = sqrt(R* delta), the force and stiffnesses equal hertz.h (rel 1e-12).
    PairParams p = material(1e7, 0.25, 0.7);
    const ContactGeometry g = pair_geometry(1e-3, 5e-4, 3e-6);
    NormalState hz, jk;
    HertzNormal::evaluate(p, g, -0.1, hz);
    std::array<double, 1> hist{};
    CohesionJkr::normal(p, g, -0.1, hist.data(), jk);
    EXPECT_NEAR(jk.f_normal / hz.f_normal, 1.0, 1e-12);
    EXPECT_NEAR(jk.k_n / hz.k_n, 1.0, 1e-12);
    EXPECT_NEAR(jk.k_t / hz.k_t, 1.0, 1e-12);
    EXPECT_EQ(jk.f_cohesion, 0.0);
}

TEST(Jkr, WallUsesParticleRadius) {
    // Sphere-wall: R* = R_i; the force at delta = 0 is -(8/3) pi gamma R_i (rel 1e-9).
    PairParams p = material(1e7, 0.25);
    p.surface_energy = 0.02;
    const ContactGeometry w = wall_geometry(1e-3, 0.0);
    EXPECT_NEAR(static_force<CohesionJkr>(p, w, 0.0) / (-(8.0 / 3.0) * kPi * 0.02 * 1e-3), 1.0,
                1e-9);
}

}  // namespace
}  // namespace rheo
