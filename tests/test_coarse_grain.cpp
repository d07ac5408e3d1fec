// Coarse graining: the scaled parameters keep the dimensionless groups of a binary collision
// (overlap / radius, restitution, friction) and the granular Bond number; identity at s = 1.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/error.h"
#include "particles/coarse_grain.h"
#include "support/input_error.h"

namespace rheo {
namespace {

constexpr double kPi = 3.14159265358979323846;

GrainParameters paper_grain() {
    GrainParameters p;
    p.diameter = 2e-3;
    p.density = 2500;
    p.youngs_modulus = 0.02e9;  // the paper's E_p
    p.poisson_ratio = 0.25;
    p.restitution = 0.5;
    p.friction = 0.5;
    p.rolling_friction = 0.45;
    p.cohesion_energy_density = 1e5;  // k_pp [J/m^3]
    return p;
}

double mass(const GrainParameters& p) { return p.density * kPi * std::pow(p.diameter, 3) / 6.0; }

// Hertz head-on collision of two equal spheres at relative speed v: maximum overlap
// delta = (15 m* v^2 / (16 E* sqrt(R*)))^(2/5), m* = m/2, R* = R/2, E* = E / (2 (1 - nu^2)).
double hertz_max_overlap(const GrainParameters& p, double v) {
    const double R = 0.5 * p.diameter, Rs = 0.5 * R, ms = 0.5 * mass(p);
    const double Es = p.youngs_modulus / (2.0 * (1.0 - p.poisson_ratio * p.poisson_ratio));
    return std::pow(15.0 * ms * v * v / (16.0 * Es * std::sqrt(Rs)), 0.4);
}

// SJKR cohesive force at that overlap (A = pi a^2 with the Hertz contact radius a^2 = R* delta)
// divided by the weight: a granular Bond number.
double bond_number(const GrainParameters& p, double v) {
    const double Rs = 0.25 * p.diameter;
    const double A = kPi * Rs * hertz_max_overlap(p, v);
    return p.cohesion_energy_density * A / (mass(p) * 9.81);
}

// Rayleigh time step pi R sqrt(rho / G) / (0.1631 nu + 0.8766).
double rayleigh(const GrainParameters& p) {
    const double G = p.youngs_modulus / (2.0 * (1.0 + p.poisson_ratio));
    return kPi * 0.5 * p.diameter * std::sqrt(p.density / G) / (0.1631 * p.poisson_ratio + 0.8766);
}

TEST(CoarseGrain, ScaleOneIsTheIdentity) {
    const GrainParameters p = paper_grain();
    const CoarseGrained c = coarse_grain(p, 1.0);
    EXPECT_EQ(c.parameters.diameter, p.diameter);
    EXPECT_EQ(c.parameters.cohesion_energy_density, p.cohesion_energy_density);
    EXPECT_EQ(c.count_factor, 1.0);
    EXPECT_EQ(c.time_step_factor, 1.0);
}

TEST(CoarseGrain, KeepsCollisionSimilarityAndBondNumber) {
    const GrainParameters p = paper_grain();
    for (double s : {1.5, 2.0, 4.0, 10.0}) {
        const GrainParameters q = coarse_grain(p, s).parameters;
        EXPECT_DOUBLE_EQ(q.diameter, s * p.diameter);
        for (double v : {0.05, 0.5}) {
            // overlap / diameter and the Bond number are scale invariant (1e-12: round-off only).
            EXPECT_NEAR((hertz_max_overlap(q, v) / q.diameter) / (hertz_max_overlap(p, v) / p.diameter), 1.0, 1e-12);
            EXPECT_NEAR(bond_number(q, v) / bond_number(p, v), 1.0, 1e-12) << s;
        }
        EXPECT_EQ(q.density, p.density);
        EXPECT_EQ(q.youngs_modulus, p.youngs_modulus);
        EXPECT_EQ(q.restitution, p.restitution);
        EXPECT_EQ(q.friction, p.friction);
        EXPECT_EQ(q.rolling_friction, p.rolling_friction);
        // Derived factors: count s^-3 (same bulk mass), time step s (Rayleigh ~ R).
        const CoarseGrained c = coarse_grain(p, s);
        EXPECT_NEAR(c.count_factor * mass(q) / mass(p), 1.0, 1e-12);
        EXPECT_NEAR(rayleigh(q) / rayleigh(p), c.time_step_factor, 1e-12);
    }
}

TEST(CoarseGrain, StressScalingKeepsCohesiveForceOverArea) {
    const GrainParameters p = paper_grain();
    const GrainParameters q = coarse_grain(p, 3.0, CohesionScaling::stress).parameters;
    EXPECT_EQ(q.cohesion_energy_density, p.cohesion_energy_density);
    // Cohesive force ~ s^2: force / d^2 unchanged, so the Bond number drops by 1/s.
    EXPECT_NEAR(bond_number(q, 0.1) / bond_number(p, 0.1), 1.0 / 3.0, 1e-12);
}

TEST(CoarseGrain, BadScaleNamesTheKey) {
    for (double s : {0.5, 0.0, -2.0, std::nan(""), std::numeric_limits<double>::infinity()})
        test::expect_input_error(
            [&] { coarse_grain(paper_grain(), s, CohesionScaling::bond_number, "particles.coarse_grain.scale"); },
            {"particles.coarse_grain.scale", ">= 1"});
}

}  // namespace
}  // namespace rheo
