// pair_law_x4.h: four contacts at once for the paper's contact law (particle pairs and walls).
//
// PairLawX4<Law>::kAvailable says whether a four-lane form of ContactLaw `Law` exists; the pair
// stage (dynamics/contact_batches.h) uses it when it does and the scalar Law::evaluate
// otherwise. The one specialisation is ContactLaw<TangentialHistory, CohesionSjkr, RollingEpsd2>
// (Hertz + Mindlin history + SJKR + EPSD2: the paper's and the bench's law), for particle pairs
// (evaluate) and analytic walls (evaluate_wall; mesh contacts stay scalar).
// It is the scalar code of contact_law.h, hertz.h, cohesion_sjkr.h, tangential_history.h and
// rolling_epsd.h (spring_limit_dashpot with c_r = 0) written with D4 (core/simd4.h) in the same
// operation order, branches turned into selects, so each lane gives the scalar result bit for
// bit; tests/test_pair_law_x4.cpp checks that on random contacts of every branch.
#pragma once

#include <numbers>

#include "contact/cohesion_sjkr.h"
#include "contact/contact_law.h"
#include "contact/hertz.h"
#include "contact/rolling_epsd2.h"
#include "contact/tangential_history.h"
#include "core/simd4.h"

namespace rheo {

// PairParams fields the kernel reads, one value per lane (lanes may differ in materials).
struct PairParamsX4 {
    D4 y_eff{}, g_eff{}, beta{}, friction{}, rolling_friction{}, cohesion{};
    M4 limit_force{}, tangential_damping{}, tangential_reduce{};

    RHEO_SIMD_INLINE static PairParamsX4 from(const PairParams* const p[kLanes]) noexcept {
        PairParamsX4 q;
        for (int l = 0; l < kLanes; ++l) {
            q.y_eff[l] = p[l]->y_eff;
            q.g_eff[l] = p[l]->g_eff;
            q.beta[l] = p[l]->beta;
            q.friction[l] = p[l]->friction;
            q.rolling_friction[l] = p[l]->rolling_friction;
            q.cohesion[l] = p[l]->cohesion_energy_density;
            q.limit_force[l] = -std::int64_t{p[l]->limit_force};
            q.tangential_damping[l] = -std::int64_t{p[l]->tangential_damping};
            q.tangential_reduce[l] = -std::int64_t{p[l]->tangential_reduce};
        }
        return q;
    }
};

// The narrow phase's inputs per lane: centre difference d = x_i - x_j with r2 = |d|^2 as the
// caller computed them, radii, masses, velocities.
struct PairInputX4 {
    V4 d;
    D4 r2, r_i, r_j, m_i, m_j;
    V4 v_rel, w_i, w_j;
};

// Outputs per lane; meaningful where `touching` holds. hist_t, hist_r: the tangential spring and
// the rolling torque, read on entry and written on return (zero where not touching).
struct PairOutputX4 {
    M4 touching;
    D4 overlap;
    V4 force, torque_i, torque_j;
};

template <class Law>
struct PairLawX4 {
    static constexpr bool kAvailable = false;
};

// The law's inputs per lane once the geometry is known (ContactGeometry's fields; for a wall
// r_j = 0, r_eff = r_i, m_eff = m_i and w_j = 0, as the scalar wall stage sets them).
struct LawInputX4 {
    V4 n;
    D4 overlap, r_i, r_j, r_eff, m_eff;
    V4 v_rel, w_i, w_j;
};

template <>
struct PairLawX4<ContactLaw<TangentialHistory, CohesionSjkr, RollingEpsd2>> {
    static constexpr bool kAvailable = true;
    static constexpr int kHistorySlots = 6;  // [tangential xi (3) | rolling M (3)]

    // Particle pairs: the geometry of contact_batches.h pair_batch, then the law.
    RHEO_SIMD_INLINE static void evaluate(const PairParamsX4& p, const PairInputX4& in, double dt,
                                          V4& hist_t, V4& hist_r, PairOutputX4& out) noexcept {
        LawInputX4 g;
        const D4 r = sqrt4(in.r2);
        g.n = V4{in.d.x / r, in.d.y / r, in.d.z / r};
        const D4 rsum = in.r_i + in.r_j;
        g.overlap = rsum - r;
        g.r_i = in.r_i;
        g.r_j = in.r_j;
        g.r_eff = in.r_i * in.r_j / rsum;
        g.m_eff = in.m_i * in.m_j / (in.m_i + in.m_j);
        g.v_rel = in.v_rel;
        g.w_i = in.w_i;
        g.w_j = in.w_j;
        law<false>(p, g, dt, hist_t, hist_r, out);
    }

    // Particle-wall contacts (analytic planes and cylinders): g as the scalar wall stage builds it.
    RHEO_SIMD_INLINE static void evaluate_wall(const PairParamsX4& p, const LawInputX4& g,
                                               double dt, V4& hist_t, V4& hist_r,
                                               PairOutputX4& out) noexcept {
        law<true>(p, g, dt, hist_t, hist_r, out);
    }

    template <bool Wall>
    RHEO_SIMD_INLINE static void law(const PairParamsX4& p, const LawInputX4& g, double dt_s,
                                     V4& hist_t, V4& hist_r, PairOutputX4& out) noexcept {
        const D4 zero = splat(0.0);
        const D4 dt = splat(dt_s);
        const V4& n = g.n;
        const D4 overlap = g.overlap;
        const D4 r_eff = g.r_eff;
        out.overlap = overlap;
        const M4 touching = overlap > zero;  // CohesionByArea::in_contact
        out.touching = touching;

        // Hertz (hertz.h); delta = overlap where touching, and only those lanes are used.
        const D4 v_n = dot(g.v_rel, n);
        const D4 delta = overlap;
        const D4 a = sqrt4(r_eff * delta);
        const D4 s_n = 2.0 * p.y_eff * a;
        const D4 k_n = (4.0 / 3.0) * p.y_eff * a;
        const D4 s_t = 8.0 * p.g_eff * a;
        const D4 k_t = s_t;
        const D4 f_elastic = k_n * delta;
        const D4 gamma_n = -2.0 * HertzNormal::kSqrt5over6 * p.beta * sqrt4(s_n * g.m_eff);
        D4 f_normal = f_elastic - gamma_n * v_n;
        f_normal = select(p.limit_force & (f_normal < zero), zero, f_normal);

        // SJKR area (cohesion_sjkr.h)
        constexpr double pi = std::numbers::pi;
        D4 area;
        if constexpr (Wall) {
            area = pi * delta * (2.0 * g.r_i - delta);
        } else {
            const D4 rr = g.r_i + g.r_j - delta;
            area = 0.25 * pi * delta * (2.0 * g.r_i - delta) * (2.0 * g.r_j - delta) *
                   (2.0 * (g.r_i + g.r_j) - delta) / (rr * rr);
            area = select(area > zero, area, zero);
        }
        const D4 f_cohesion = -p.cohesion * area;
        const D4 f_limit = select(p.tangential_reduce, f_normal + f_cohesion, f_normal);

        // Contact-point velocity (contact_law.h)
        const D4 half = 0.5 * overlap;
        const D4 c_i = g.r_i - half;
        const D4 c_j = Wall ? zero : g.r_j - half;
        const V4 v_t = g.v_rel - v_n * n;
        const V4 v_tr = v_t - cross(c_i * g.w_i + c_j * g.w_j, n);

        // Tangential history (tangential_history.h)
        V4 xi{hist_t.x + v_tr.x * dt, hist_t.y + v_tr.y * dt, hist_t.z + v_tr.z * dt};
        xi = reject(xi, n);
        V4 f_t = (-k_t) * xi;
        const D4 f_max = p.friction * abs4(f_limit);
        const D4 f_el2 = dot(f_t, f_t);
        const M4 slide = f_el2 > f_max * f_max;
        const V4 f_slide = (f_max / sqrt4(f_el2)) * f_t;
        const V4 xi_slide = select(k_t > zero, (-1.0 / k_t) * f_slide, V4{zero, zero, zero});
        const D4 gamma_t = -2.0 * HertzNormal::kSqrt5over6 * p.beta * sqrt4(s_t * g.m_eff);
        const V4 f_damped = f_t - gamma_t * v_tr;
        f_t = select(slide, f_slide, select(p.tangential_damping, f_damped, f_t));
        xi = select(slide, xi_slide, xi);

        // EPSD2 rolling (rolling_epsd2.h: spring_limit_dashpot with k_r = k_t R*^2, c_r = 0)
        const D4 k_r = k_t * r_eff * r_eff;
        const V4 dw_t = reject(g.w_i - g.w_j, n);
        V4 m = hist_r + (k_r * dt) * dw_t;
        const D4 m_max = p.rolling_friction * r_eff * abs4(f_limit);
        const D4 m2 = dot(m, m);
        const M4 roll_slide = m2 > m_max * m_max;
        m = select(roll_slide, (m_max / sqrt4(m2)) * m, m);

        // Loads (contact_law.h)
        const D4 f_n = f_normal + f_cohesion;
        const V4 n_x_ft = cross(n, f_t);
        out.force = f_n * n + f_t;
        out.torque_i = (-c_i) * n_x_ft - m;
        out.torque_j = (-c_j) * n_x_ft + m;

        const V4 none{zero, zero, zero};
        hist_t = select(touching, xi, none);
        hist_r = select(touching, m, none);
    }
};

}  // namespace rheo
