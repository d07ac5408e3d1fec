// rolling_epsd.h: elastic-plastic spring-dashpot rolling resistance (LIGGGHTS `rolling_friction
// epsd`), the spring/limit/dashpot step shared with epsd2, and the model family of epsd3.
//
// Design note. Ai et al. (2011) model C, as LIGGGHTS 3.8 implements it (contact-models.md
// section 1.5, benchmarks.md section 3). History: the spring torque M_old (3 doubles).
//   dw_t  = (w_i - w_j) - ((w_i - w_j).n) n         (torsionTorque off; walls: w_j = wall's)
//   k_r   = 2.25 k_n mu_r^2 R*^2                     (k_n = NormalState::k_n, R* = g.r_eff)
//   M     = M_old + k_r dw_t dt                      (trial spring torque)
//   M_max = mu_r R* |f_limit|                        (f_limit from the contact law: F_n, plus
//                                                     the cohesive term with tangential_reduce)
//   |M| > M_max: M <- M M_max/|M|, store M, no dashpot (full mobilisation)
//   otherwise:   store M, return M + eta_r 2 sqrt(I_r k_r) dw_t
//   I_r   = 1.4 (m_i R_i^2)(m_j R_j^2) / (m_i R_i^2 + m_j R_j^2)   pairs
//   I_r   = 1.4 m_i R_i^2                                          walls (m_j = 0)
// The contact law applies -M_r on i and +M_r on j; M grows along dw_t, so the torque on i
// opposes the relative rotation (the LIGGGHTS sign: rolling_model_epsd.h adds +k_r dw dt to the
// history and subtracts the result from the torque on i). The stored torque is not rotated with
// the contact frame when the pair rolls (LIGGGHTS; LAMMPS SDS rotates its history), and it is
// re-used with the current k_r only through the increment (incremental spring, unlike the total
// tangential spring). History is zeroed by the contact law when the contact opens.
#pragma once

#include <cmath>

#include "contact/contact_types.h"

namespace rheo {

namespace rolling_detail {

// dw with its component along n removed.
inline Vec3 tangential_spin(const ContactGeometry& g) noexcept {
    return reject(g.w_i - g.w_j, g.n);
}

// [kg m^2] I_r of the EPSD dashpot (3D prefactor 1.4).
inline double rolling_inertia(const ContactGeometry& g) noexcept {
    const double ii = g.m_i * g.r_i * g.r_i;
    if (g.wall) return 1.4 * ii;
    const double ij = g.m_j * g.r_j * g.r_j;
    const double sum = ii + ij;
    return sum > 0.0 ? 1.4 * ii * ij / sum : 0.0;
}

// The spring / limit / optional-dashpot step with a given rolling stiffness k_r [N m/rad] and
// dashpot coefficient c_r [N m s/rad] (0 for no dashpot). hist: the stored spring torque.
inline Vec3 spring_limit_dashpot(const PairParams& p, const ContactGeometry& g,
                                 const NormalState& ns, double dt, double* hist, double k_r,
                                 double c_r) noexcept {
    const Vec3 dw_t = tangential_spin(g);
    Vec3 m{hist[0], hist[1], hist[2]};
    m += (k_r * dt) * dw_t;
    const double m_max = p.rolling_friction * g.r_eff * std::fabs(ns.f_limit);
    const double m2 = norm2(m);
    const bool sliding = m2 > m_max * m_max;
    if (sliding) m *= m_max / std::sqrt(m2);
    hist[0] = m.x;
    hist[1] = m.y;
    hist[2] = m.z;
    if (!sliding && c_r > 0.0) m += c_r * dw_t;
    return m;
}

}  // namespace rolling_detail

// The EPSD model with k_r = c k_n mu_r^2 R*^2, the prefactor c = Model::prefactor(p) (epsd:
// 2.25; epsd3: the user's rolling_stiffness), and the viscous part C_r = eta_r 2 sqrt(I_r k_r).
template <class Model>
struct RollingEpsdFamily {
    static constexpr int kHistorySlots = 3;
    static constexpr double kHistoryMirror = -1.0;  // M grows along w_i - w_j

    // [N m/rad] k_r.
    static double stiffness(const PairParams& p, const ContactGeometry& g,
                            const NormalState& ns) noexcept {
        const double mr = p.rolling_friction * g.r_eff;
        return Model::prefactor(p) * ns.k_n * mr * mr;
    }

    static Vec3 torque(const PairParams& p, const ContactGeometry& g, const NormalState& ns,
                       double dt, double* hist) noexcept {
        const double k_r = stiffness(p, g, ns);
        const double c_r =
            p.rolling_damping * 2.0 * std::sqrt(rolling_detail::rolling_inertia(g) * k_r);
        return rolling_detail::spring_limit_dashpot(p, g, ns, dt, hist, k_r, c_r);
    }
};

struct RollingEpsd : RollingEpsdFamily<RollingEpsd> {
    // k_r = 2.25 k_n mu_r^2 R*^2.
    static constexpr double prefactor(const PairParams&) noexcept { return 2.25; }
};

}  // namespace rheo
