// hertz.h: Hertz normal force with restitution-based damping (LIGGGHTS `model hertz`).
//
// With a = sqrt(R* delta) (contact-models.md section 1.2):
//   S_n = 2 Y* a,   k_n = (4/3) Y* a          (secant stiffness; elastic force k_n delta)
//   S_t = 8 G* a,   k_t = S_t
//   gamma_n = -2 sqrt(5/6) beta sqrt(S_n m*)   (>= 0 because beta <= 0)
//   F_n = k_n delta - gamma_n v_n              (v_n < 0 approaching; positive F_n repels)
// limit_force clamps F_n >= 0 before any cohesion is added, as LIGGGHTS does.
// The damping form gives a velocity-independent restitution equal to e when attraction is allowed
// (benchmarks.md section 2.1); tests/test_chung_ooi.cpp checks it.
#pragma once

#include <cmath>

#include "contact/contact_types.h"

namespace rheo {

struct HertzNormal {
    static constexpr int kHistorySlots = 0;
    static constexpr double kSqrt5over6 = 0.91287092917527690;  // sqrt(5/6)

    // Fills k_n, k_t, s_t, f_elastic, f_normal for overlap > 0; v_n = v_rel . n.
    static void evaluate(const PairParams& p, const ContactGeometry& g, double v_n,
                         NormalState& out) noexcept {
        const double delta = g.overlap > 0.0 ? g.overlap : 0.0;
        const double a = std::sqrt(g.r_eff * delta);
        const double s_n = 2.0 * p.y_eff * a;
        out.k_n = (4.0 / 3.0) * p.y_eff * a;
        out.s_t = 8.0 * p.g_eff * a;
        out.k_t = out.s_t;
        out.f_elastic = out.k_n * delta;
        const double gamma_n = -2.0 * kSqrt5over6 * p.beta * std::sqrt(s_n * g.m_eff);
        double f = out.f_elastic - gamma_n * v_n;
        if (p.limit_force && f < 0.0) f = 0.0;
        out.f_normal = f;
    }

    // Tangential damping coefficient gamma_t = -2 sqrt(5/6) beta sqrt(S_t m*).
    static double gamma_t(const PairParams& p, const ContactGeometry& g,
                          const NormalState& ns) noexcept {
        return -2.0 * kSqrt5over6 * p.beta * std::sqrt(ns.s_t * g.m_eff);
    }
};

}  // namespace rheo
