// pair_law_lanes.h: W contacts at once (W = 4 or 8 lanes) for the paper's contact law (particle
// pairs and walls).
//
// PairLawLanes<Law>::kAvailable says whether a lane form of ContactLaw `Law` exists; the pair
// stage (dynamics/contact_batches.h) uses it when it does and the scalar Law::evaluate
// otherwise. The one specialisation is ContactLaw<TangentialHistory, CohesionSjkr, RollingEpsd2>
// (Hertz + Mindlin history + SJKR + EPSD2: the paper's and the bench's law), for particle pairs
// (evaluate) and analytic walls (evaluate_wall; mesh contacts stay scalar), written once for
// both widths (core/simd.h): four lanes in the AVX2 kernels, eight in the AVX-512 ones.
// It is the scalar code of contact_law.h, hertz.h, cohesion_sjkr.h, tangential_history.h and
// rolling_epsd.h (spring_limit_dashpot with c_r = 0) written with lane values in the same
// operation order, branches turned into selects, so each lane gives the scalar result bit for
// bit; tests/test_pair_law_lanes.cpp checks that on random contacts of every branch, at both
// widths.
#pragma once

#include <numbers>

#include "contact/cohesion_sjkr.h"
#include "contact/contact_law.h"
#include "contact/hertz.h"
#include "contact/rolling_epsd2.h"
#include "contact/tangential_history.h"
#include "core/simd.h"

namespace rheo {

// PairParams fields the kernel reads, one value per lane (lanes may differ in materials).
template <int W>
struct PairParamsLanes {
    DoubleLanes<W> y_eff{}, g_eff{}, beta{}, friction{}, rolling_friction{}, cohesion{};
    MaskLanes<W> limit_force{}, tangential_damping{}, tangential_reduce{};

    RHEO_SIMD_INLINE static PairParamsLanes from(const PairParams* const p[W]) noexcept {
        PairParamsLanes q;
        for (int l = 0; l < W; ++l) {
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
template <int W>
struct PairInputLanes {
    VecLanes<W> d;
    DoubleLanes<W> r2, r_i, r_j, m_i, m_j;
    VecLanes<W> v_rel, w_i, w_j;
};

// Outputs per lane; meaningful where `touching` holds. hist_t, hist_r: the tangential spring and
// the rolling torque, read on entry and written on return (zero where not touching).
template <int W>
struct PairOutputLanes {
    MaskLanes<W> touching;
    DoubleLanes<W> overlap;
    VecLanes<W> force, torque_i, torque_j;
};

template <class Law>
struct PairLawLanes {
    static constexpr bool kAvailable = false;
};

// The law's inputs per lane once the geometry is known (ContactGeometry's fields; for a wall
// r_j = 0, r_eff = r_i, m_eff = m_i and w_j = 0, as the scalar wall stage sets them).
template <int W>
struct LawInputLanes {
    VecLanes<W> n;
    DoubleLanes<W> overlap, r_i, r_j, r_eff, m_eff;
    VecLanes<W> v_rel, w_i, w_j;
};

template <>
struct PairLawLanes<ContactLaw<TangentialHistory, CohesionSjkr, RollingEpsd2>> {
    static constexpr bool kAvailable = true;
    static constexpr int kHistorySlots = 6;  // [tangential xi (3) | rolling M (3)]

    // Particle pairs: the geometry of contact_batches.h pair_batch, then the law.
    template <int W>
    RHEO_SIMD_INLINE static void evaluate(const PairParamsLanes<W>& p, const PairInputLanes<W>& in, double dt,
                                          VecLanes<W>& hist_t, VecLanes<W>& hist_r, PairOutputLanes<W>& out) noexcept {
        LawInputLanes<W> g;
        const DoubleLanes<W> r = sqrt_lanes(in.r2);
        g.n = VecLanes<W>{in.d.x / r, in.d.y / r, in.d.z / r};
        const DoubleLanes<W> rsum = in.r_i + in.r_j;
        g.overlap = rsum - r;
        g.r_i = in.r_i;
        g.r_j = in.r_j;
        g.r_eff = in.r_i * in.r_j / rsum;
        g.m_eff = in.m_i * in.m_j / (in.m_i + in.m_j);
        g.v_rel = in.v_rel;
        g.w_i = in.w_i;
        g.w_j = in.w_j;
        law<false, W>(p, g, dt, hist_t, hist_r, out);
    }

    // Particle-wall contacts (analytic planes and cylinders): g as the scalar wall stage builds it.
    template <int W>
    RHEO_SIMD_INLINE static void evaluate_wall(const PairParamsLanes<W>& p, const LawInputLanes<W>& g,
                                               double dt, VecLanes<W>& hist_t, VecLanes<W>& hist_r,
                                               PairOutputLanes<W>& out) noexcept {
        law<true, W>(p, g, dt, hist_t, hist_r, out);
    }

    template <bool Wall, int W>
    RHEO_SIMD_INLINE static void law(const PairParamsLanes<W>& p, const LawInputLanes<W>& g, double dt_s,
                                     VecLanes<W>& hist_t, VecLanes<W>& hist_r, PairOutputLanes<W>& out) noexcept {
        using D = DoubleLanes<W>;
        using M = MaskLanes<W>;
        using V = VecLanes<W>;
        const D zero = splat<W>(0.0);
        const D dt = splat<W>(dt_s);
        const V& n = g.n;
        const D overlap = g.overlap;
        const D r_eff = g.r_eff;
        out.overlap = overlap;
        const M touching = overlap > zero;  // CohesionByArea::in_contact
        out.touching = touching;

        // Hertz (hertz.h); delta = overlap where touching, and only those lanes are used.
        const D v_n = dot(g.v_rel, n);
        const D delta = overlap;
        const D a = sqrt_lanes(r_eff * delta);
        const D s_n = 2.0 * p.y_eff * a;
        const D k_n = (4.0 / 3.0) * p.y_eff * a;
        const D s_t = 8.0 * p.g_eff * a;
        const D k_t = s_t;
        const D f_elastic = k_n * delta;
        const D gamma_n = -2.0 * HertzNormal::kSqrt5over6 * p.beta * sqrt_lanes(s_n * g.m_eff);
        D f_normal = f_elastic - gamma_n * v_n;
        f_normal = select(p.limit_force & (f_normal < zero), zero, f_normal);

        // SJKR area (cohesion_sjkr.h)
        constexpr double pi = std::numbers::pi;
        D area;
        if constexpr (Wall) {
            area = pi * delta * (2.0 * g.r_i - delta);
        } else {
            const D rr = g.r_i + g.r_j - delta;
            area = 0.25 * pi * delta * (2.0 * g.r_i - delta) * (2.0 * g.r_j - delta) *
                   (2.0 * (g.r_i + g.r_j) - delta) / (rr * rr);
            area = select(area > zero, area, zero);
        }
        const D f_cohesion = -p.cohesion * area;
        const D f_limit = select(p.tangential_reduce, f_normal + f_cohesion, f_normal);

        // Contact-point velocity (contact_law.h)
        const D half = 0.5 * overlap;
        const D c_i = g.r_i - half;
        const D c_j = Wall ? zero : g.r_j - half;
        const V v_t = g.v_rel - v_n * n;
        const V v_tr = v_t - cross(c_i * g.w_i + c_j * g.w_j, n);

        // Tangential history (tangential_history.h)
        V xi{hist_t.x + v_tr.x * dt, hist_t.y + v_tr.y * dt, hist_t.z + v_tr.z * dt};
        xi = reject(xi, n);
        V f_t = (-k_t) * xi;
        const D f_max = p.friction * abs_lanes(f_limit);
        const D f_el2 = dot(f_t, f_t);
        const M slide = f_el2 > f_max * f_max;
        const V f_slide = (f_max / sqrt_lanes(f_el2)) * f_t;
        const V xi_slide = select(k_t > zero, (-1.0 / k_t) * f_slide, zero_lanes<W>());
        const D gamma_t = -2.0 * HertzNormal::kSqrt5over6 * p.beta * sqrt_lanes(s_t * g.m_eff);
        const V f_damped = f_t - gamma_t * v_tr;
        f_t = select(slide, f_slide, select(p.tangential_damping, f_damped, f_t));
        xi = select(slide, xi_slide, xi);

        // EPSD2 rolling (rolling_epsd2.h: spring_limit_dashpot with k_r = k_t R*^2, c_r = 0)
        const D k_r = k_t * r_eff * r_eff;
        const V dw_t = reject(g.w_i - g.w_j, n);
        V m = hist_r + (k_r * dt) * dw_t;
        const D m_max = p.rolling_friction * r_eff * abs_lanes(f_limit);
        const D m2 = dot(m, m);
        const M roll_slide = m2 > m_max * m_max;
        m = select(roll_slide, (m_max / sqrt_lanes(m2)) * m, m);

        // Loads (contact_law.h)
        const D f_n = f_normal + f_cohesion;
        const V n_x_ft = cross(n, f_t);
        out.force = f_n * n + f_t;
        out.torque_i = (-c_i) * n_x_ft - m;
        out.torque_j = (-c_j) * n_x_ft + m;

        const V none{zero, zero, zero};
        hist_t = select(touching, xi, none);
        hist_r = select(touching, m, none);
    }
};

}  // namespace rheo
