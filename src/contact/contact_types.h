// contact_types.h: the data a contact kernel reads and writes.
//
// Contact physics in rheodem is a set of stateless kernels (docs/physics.md). A kernel sees one
// contact at a time through three small structs:
//   PairParams       - everything that depends only on the two materials, precomputed once in
//                      compile() (effective moduli, beta from restitution, friction, ...);
//   ContactGeometry  - what the narrow phase measured for this contact this step;
//   ContactResult    - the force on i and the torques on i and j the kernel produced.
// plus a pointer to the contact's history slots (a fixed stride per model, see registry.h).
// Nothing here depends on State, so tests and benchmarks call kernels directly.
//
// Conventions (LIGGGHTS 3.8, contact-models.md section 1.0):
//   n        unit normal pointing from j to i (from the wall to the particle);
//   overlap  delta = R_i + R_j - r for pairs, R_i - r for walls; > 0 while touching;
//   v_rel    v_i - v_j of the centres (wall: v_j is the wall velocity at the contact point);
//   v_n      = v_rel . n, negative while approaching;
//   c_i, c_j contact lever arms R - delta/2 (wall: c_j unused).
#pragma once

#include "core/vec3.h"

namespace rheo {

// The per-pair values a case gives ([pairs.A-B] keys). Each is declared once, with unit, range,
// default and the models that read it, in contact/models.h (the contact model table); a key of
// a model whose kernel has no named field here lives in `extra`, at the slot the table gives it.
// These member defaults are those of a bare PairParams (kernel tests); a case's defaults are the
// table's (config/config.h PairConfig).
inline constexpr int kExtraPairKeys = 4;

struct PairKeys {
    double restitution = 1.0;      // [-] e, given per pair (no mixing)
    double friction = 0.0;         // [-] mu, sliding (Coulomb) friction
    double rolling_friction = 0.0; // [-] mu_r
    double rolling_damping = 0.0;  // [-] eta_r, viscous rolling damping ratio (epsd, epsd3)
    double rolling_stiffness = 0.0;// [-] k_rs, stiffness prefactor (epsd3)
    double cohesion_energy_density = 0.0;  // [J/m^3] k of F = k A (sjkr, sjkr2)
    double surface_energy = 0.0;   // [J/m^2] gamma per surface (jkr); work of adhesion w = 2 gamma
    double extra[kExtraPairKeys] = {};  // keys without a named field (contact/models.h PairKey::slot)
};

// Per material pair, precomputed in compile() (model/compile.cpp make_pair_params). Units SI.
struct PairParams : PairKeys {
    double y_eff = 0.0;            // [Pa] Y* = 1/((1-nu_i^2)/Y_i + (1-nu_j^2)/Y_j)
    double g_eff = 0.0;            // [Pa] G* = 1/(2(2-nu_i)(1+nu_i)/Y_i + 2(2-nu_j)(1+nu_j)/Y_j)
    double beta = 0.0;             // [-] ln e / sqrt(ln^2 e + pi^2), <= 0
    bool limit_force = false;      // clamp elastic+damping normal force at >= 0 (LIGGGHTS limitForce)
    bool tangential_damping = true;// tangential dashpot while sticking (LIGGGHTS default on)
    bool tangential_reduce = false;// Coulomb/rolling limits see the cohesive force
};

// What the narrow phase measured for one contact (one step).
struct ContactGeometry {
    Vec3 n;              // [-]  unit normal from j to i
    double overlap = 0;  // [m]  delta (> 0 touching; long-range models see delta < 0 too)
    double r_i = 0;      // [m]  radius of i
    double r_j = 0;      // [m]  radius of j; 0 for a wall
    double r_eff = 0;    // [m]  R* = R_i R_j / (R_i + R_j); R_i for a wall
    double m_i = 0;      // [kg] mass of i (body mass for clump members)
    double m_j = 0;      // [kg] mass of j; 0 for a wall
    double m_eff = 0;    // [kg] m* = m_i m_j / (m_i + m_j); m_i for a wall
    Vec3 v_rel;          // [m/s] v_i - v_j of the centres (wall: v_j = wall velocity)
    Vec3 w_i;            // [rad/s] angular velocity of i
    Vec3 w_j;            // [rad/s] angular velocity of j (0 for a wall)
    bool wall = false;   // true for particle-wall and particle-mesh contacts
};

// Normal-force quantities later sub-models (cohesion, tangential, rolling) need.
struct NormalState {
    double k_n = 0;        // [N/m] Hertz secant stiffness (4/3) Y* sqrt(R* delta)
    double k_t = 0;        // [N/m] Mindlin tangential stiffness 8 G* sqrt(R* delta)
    double s_t = 0;        // [N/m] = k_t (LIGGGHTS S_t), used by tangential damping
    double f_elastic = 0;  // [N]   elastic part k_n delta (CDT uses only this)
    double f_normal = 0;   // [N]   elastic + damping (after limit_force), no cohesion
    double f_cohesion = 0; // [N]   cohesive term (negative = attractive), added by cohesion models
    double f_limit = 0;    // [N]   normal force magnitude used for the Coulomb and rolling caps
};

// What a kernel produces: force on i (the force on j is its negative) and torques.
struct ContactResult {
    Vec3 force;     // [N]   on i
    Vec3 torque_i;  // [N m] on i
    Vec3 torque_j;  // [N m] on j
    double f_normal_total = 0;  // [N] normal force including cohesion (diagnostics, probes)
};

}  // namespace rheo
