// rolling_epsd3.h: EPSD rolling resistance with a user stiffness prefactor (LIGGGHTS
// `rolling_friction epsd3`).
//
// Design note. As rolling_epsd.h with the prefactor 2.25 replaced by the user's k_rs
// (PairParams::rolling_stiffness; LIGGGHTS global `rollingStiffness`, >= 1 in SI there)
// (contact-models.md section 1.5):
//   k_r   = k_rs k_n mu_r^2 R*^2
//   M     = M_old + k_r dw_t dt,     dw_t = w_i - w_j with the component along n removed
//   M_max = mu_r R* |f_limit|;       |M| > M_max: M <- M M_max/|M|, store, no dashpot
//   otherwise store M, return M + eta_r 2 sqrt(I_r k_r) dw_t   (I_r as in rolling_epsd.h)
// Applied as -M on i, +M on j (opposes the relative rotation). R* = R_i and I_r = 1.4 m_i R_i^2 for
// walls. History: M (3 doubles), not rotated with the contact frame.
#pragma once

#include <cmath>

#include "contact/contact_types.h"
#include "contact/rolling_epsd.h"

namespace rheo {

struct RollingEpsd3 : RollingEpsdFamily<RollingEpsd3> {
    // k_r = k_rs k_n mu_r^2 R*^2.
    static double prefactor(const PairParams& p) noexcept { return p.rolling_stiffness; }
};

}  // namespace rheo
