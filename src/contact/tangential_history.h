// tangential_history.h: Mindlin tangential spring with Coulomb cap (LIGGGHTS `tangential history`).
//
// History: the shear displacement xi (3 doubles). Each step (contact-models.md section 1.3):
//   1. xi <- xi + v_tr dt, then projected onto the current tangent plane: xi <- xi - (xi.n) n
//      (projection, no rescaling, as LIGGGHTS);
//   2. elastic trial force F_el = -k_t xi with the current k_t = 8 G* sqrt(R* delta) (total, not
//      incremental);
//   3. if k_t |xi| > mu |F_n|: sliding, F_t = mu |F_n| (-xi/|xi|), no dashpot, and the history is
//      truncated to xi = -F_t / k_t; otherwise F_t = -k_t xi - gamma_t v_tr (dashpot only while
//      sticking, so the sum may exceed mu |F_n| briefly).
// v_tr is the relative tangential velocity at the contact point,
//   v_tr = v_t - (c_i w_i + c_j w_j) x n,  c = R - delta/2   (walls: only the particle term),
// and the torques are T_i = -c_i n x F_t, T_j = -c_j n x F_t.
#pragma once

#include <cmath>

#include "contact/contact_types.h"
#include "contact/hertz.h"

namespace rheo {

struct TangentialNone {
    static constexpr int kHistorySlots = 0;
    static Vec3 force(const PairParams&, const ContactGeometry&, const NormalState&, const Vec3&,
                      double, double*) noexcept {
        return Vec3{};
    }
};

struct TangentialHistory {
    static constexpr int kHistorySlots = 3;
    // The spring is the displacement of i relative to j: swapping i and j negates it.
    static constexpr double kHistoryMirror = -1.0;

    // v_tr: relative tangential velocity at the contact point; returns F_t on i.
    static Vec3 force(const PairParams& p, const ContactGeometry& g, const NormalState& ns,
                      const Vec3& v_tr, double dt, double* hist) noexcept {
        Vec3 xi{hist[0] + v_tr.x * dt, hist[1] + v_tr.y * dt, hist[2] + v_tr.z * dt};
        xi = reject(xi, g.n);
        Vec3 f_t = -ns.k_t * xi;
        const double f_max = p.friction * std::fabs(ns.f_limit);
        const double f_el2 = norm2(f_t);
        if (f_el2 > f_max * f_max) {
            const double f_el = std::sqrt(f_el2);
            f_t = (f_max / f_el) * f_t;
            xi = ns.k_t > 0.0 ? (-1.0 / ns.k_t) * f_t : Vec3{};
        } else if (p.tangential_damping) {
            f_t -= HertzNormal::gamma_t(p, g, ns) * v_tr;
        }
        hist[0] = xi.x;
        hist[1] = xi.y;
        hist[2] = xi.z;
        return f_t;
    }
};

}  // namespace rheo
