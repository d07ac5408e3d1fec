// rolling_epsd2.h: EPSD rolling resistance with the tangential stiffness (LIGGGHTS
// `rolling_friction epsd2`).
//
// Design note. The spring/limit step of rolling_epsd.h with an Iwashita-Oda style stiffness and no
// dashpot at all (contact-models.md section 1.5):
//   k_r   = k_t R*^2                 (k_t = NormalState::k_t = 8 G* sqrt(R* delta); JKR: 8 G* a)
//   M     = M_old + k_r dw_t dt,     dw_t = w_i - w_j with the component along n removed
//   M_max = mu_r R* |f_limit|;       |M| > M_max: M <- M M_max/|M|
//   store M, return M                (no viscous term, rolling_damping is ignored)
// Applied as -M on i, +M on j (opposes the relative rotation). History: M (3 doubles), not
// rotated with the contact frame. Equivalent to LAMMPS `rolling sds` with an overlap-dependent
// k_roll = k_t and gamma_roll = 0, except for the history rotation and the R* dw x n kinematics.
#pragma once

#include "contact/contact_types.h"
#include "contact/rolling_epsd.h"

namespace rheo {

struct RollingEpsd2 {
    static constexpr int kHistorySlots = 3;
    static constexpr double kHistoryMirror = -1.0;  // M grows along w_i - w_j

    // [N m/rad] k_r = k_t R*^2.
    static double stiffness(const PairParams&, const ContactGeometry& g,
                            const NormalState& ns) noexcept {
        return ns.k_t * g.r_eff * g.r_eff;
    }

    static Vec3 torque(const PairParams& p, const ContactGeometry& g, const NormalState& ns,
                       double dt, double* hist) noexcept {
        return rolling_detail::spring_limit_dashpot(p, g, ns, dt, hist, stiffness(p, g, ns), 0.0);
    }
};

}  // namespace rheo
