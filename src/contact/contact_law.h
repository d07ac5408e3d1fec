// contact_law.h: composition of the sub-models into one contact law, at compile time.
//
// ContactLaw<Tangential, Cohesion, Rolling> (normal is Hertz, called through the cohesion model
// so that models that replace the elastic law, such as JKR, can) evaluates one contact:
//   1. Cohesion::in_contact decides whether the pair interacts; if not, history is zeroed;
//   2. Cohesion::normal fills the NormalState (Hertz stiffnesses, F_n, cohesive term);
//   3. f_limit = |F_n| or |F_n + F_coh| with tangential_reduce (LIGGGHTS order:
//      surface -> normal -> cohesion -> tangential -> rolling);
//   4. tangential force from the contact-point velocity v_tr = v_t - (c_i w_i + c_j w_j) x n;
//   5. rolling torque;
//   6. force on i = (F_n + F_coh) n + F_t; T_i = -c_i n x F_t - M_r; T_j = -c_j n x F_t + M_r.
// History layout per contact: [tangential | cohesion | rolling], each sub-model's kHistorySlots.
// Everything inlines; there is no virtual call. Registry: contact/registry.h.
#pragma once

#include "contact/contact_types.h"

namespace rheo {

template <class Tangential, class Cohesion, class Rolling>
struct ContactLaw {
    static constexpr int kTangentialOffset = 0;
    static constexpr int kCohesionOffset = Tangential::kHistorySlots;
    static constexpr int kRollingOffset = kCohesionOffset + Cohesion::kHistorySlots;
    static constexpr int kHistorySlots = kRollingOffset + Rolling::kHistorySlots;

    // Sign of each history slot when the pair is stored the other way round, (j, i) instead of
    // (i, j) (collide/spatial_sort.h re-orders particles): -1 for a quantity of i relative to j,
    // +1 for a symmetric one. Every sub-model with history declares kHistoryMirror.
    static void mirror_signs(double* sign) noexcept {
        fill_signs<Tangential>(sign + kTangentialOffset);
        fill_signs<Cohesion>(sign + kCohesionOffset);
        fill_signs<Rolling>(sign + kRollingOffset);
    }

    // How far beyond touching (delta < 0) the law can act for a pair [m]: its cohesion model's.
    static double interaction_range(const PairParams& p, double r_eff) noexcept {
        return Cohesion::interaction_range(p, r_eff);
    }

    // Returns false (and zeroes the history) when the pair does not interact this step.
    static bool evaluate(const PairParams& p, const ContactGeometry& g, double dt, double* hist,
                         ContactResult& out) noexcept {
        if (!Cohesion::in_contact(p, g, hist + kCohesionOffset)) {
            for (int k = 0; k < kHistorySlots; ++k) hist[k] = 0.0;
            return false;
        }
        const Vec3& n = g.n;
        const double v_n = dot(g.v_rel, n);
        NormalState ns;
        Cohesion::normal(p, g, v_n, hist + kCohesionOffset, ns);
        ns.f_limit = p.tangential_reduce ? ns.f_normal + ns.f_cohesion : ns.f_normal;

        const double half = 0.5 * g.overlap;
        const double c_i = g.r_i - half;
        const double c_j = g.wall ? 0.0 : g.r_j - half;
        const Vec3 v_t = g.v_rel - v_n * n;
        const Vec3 v_tr = v_t - cross(c_i * g.w_i + c_j * g.w_j, n);
        const Vec3 f_t = Tangential::force(p, g, ns, v_tr, dt, hist + kTangentialOffset);
        const Vec3 m_r = Rolling::torque(p, g, ns, dt, hist + kRollingOffset);

        const double f_n = ns.f_normal + ns.f_cohesion;
        const Vec3 n_x_ft = cross(n, f_t);
        out.force = f_n * n + f_t;
        out.torque_i = -c_i * n_x_ft - m_r;
        out.torque_j = -c_j * n_x_ft + m_r;
        out.f_normal_total = f_n;
        return true;
    }

private:
    template <class Sub>
    static void fill_signs(double* sign) noexcept {
        if constexpr (Sub::kHistorySlots > 0) {
            static_assert(requires { Sub::kHistoryMirror; },
                          "a sub-model with history must declare kHistoryMirror (+1 or -1)");
            for (int k = 0; k < Sub::kHistorySlots; ++k) sign[k] = Sub::kHistoryMirror;
        }
    }
};

}  // namespace rheo
