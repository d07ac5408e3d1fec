// rolling_cdt.h: constant directional torque rolling resistance (LIGGGHTS `rolling_friction cdt`).
//
// Design note. Ai et al. (2011) model A, as LIGGGHTS 3.8 implements it (contact-models.md
// section 1.5, benchmarks.md section 3):
//   dw  = w_i - w_j                                  (walls: w_j = the wall's angular velocity)
//   M_r = mu_r (k_n delta) R* dw/|dw|,  then the component along n removed (torsionTorque off)
//   M_r = 0 when |dw| = 0
// applied as -M_r on i and +M_r on j by the contact law, so the torque on i opposes the relative
// rotation. k_n delta is NormalState::f_elastic, the elastic normal force only: no damping, no
// cohesion (for JKR f_elastic is F_ne + 2 F_po, see cohesion_jkr.h). R* = g.r_eff (R_i for walls).
// No history.
// As in LIGGGHTS, dw is normalised with its full length before the normal component is removed,
// so a contact that also spins about n gets |M_r| = mu_r F R* |dw_t|/|dw| <= mu_r F R*.
// Chatter: the torque has a constant magnitude whatever |dw|, so a sphere that should be at rest
// never settles: each step the torque overshoots the residual spin, dw changes sign, and the torque
// flips with it (tests/test_kernels_rolling.cpp shows it). Use epsd/epsd3 for static packings.
#pragma once

#include <cmath>

#include "contact/contact_types.h"

namespace rheo {

struct RollingCdt {
    static constexpr int kHistorySlots = 0;

    static Vec3 torque(const PairParams& p, const ContactGeometry& g, const NormalState& ns,
                       double, double*) noexcept {
        const Vec3 dw = g.w_i - g.w_j;
        const double mag = norm(dw);
        if (!(mag > 0.0)) return Vec3{};
        const Vec3 m_r = (p.rolling_friction * ns.f_elastic * g.r_eff / mag) * dw;
        return reject(m_r, g.n);
    }
};

}  // namespace rheo
