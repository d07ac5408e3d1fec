// cohesion_jkr.h: JKR adhesive elastic contact (surface energy), as LAMMPS `normal jkr`.
//
// Design note. Johnson-Kendall-Roberts contact between two elastic spheres with surface energy
// gamma per surface (work of adhesion w = 2 gamma), in the displacement form LAMMPS implements
// (contact-models.md section 2.3; Johnson, Kendall & Roberts, Proc. R. Soc. A 324 (1971) 301):
//   delta(a) = a^2/R* - 2 sqrt(pi gamma a / E)                 (overlap vs contact radius a)
//   F_ne(a)  = 4 E a^3 / (3 R*) - 4 sqrt(pi gamma E a^3)       (elastic normal force, + repels)
//   F_po     = 3 pi gamma R*                                   (load-controlled pull-off force)
//   delta_c  = (3 pi^2 gamma^2 R* / (16 E^2))^(1/3)            (separation at which it breaks)
// with E = Y* (PairParams::y_eff; LAMMPS's E_eff uses the same mixing formula) and
// gamma = PairParams::surface_energy.
//
// Closed-form inversion (derived here, checked against bisection in the tests). With the scales
//   A = (pi gamma R*^2 / E)^(1/3),  D = A^2 / R* = (pi^2 gamma^2 R* / E^2)^(1/3),  u = sqrt(a/A)
// the relation becomes t = delta/D = u^4 - 2u and the force F_ne = pi gamma R* (4u^6/3 - 4u^3).
// dt/du = 0 at u^3 = 1/2: the stable (displacement-controlled) branch is u >= 2^(-1/3), reaching
// down to t_min = -(27/16)^(1/3); contacts live at t >= -(3/16)^(1/3) (u >= (3/2)^(1/3)), well
// inside it. We need the largest real root of the depressed quartic u^4 - 2u - t = 0.
// Ferrari: for any y,
//   (u^2 + y)^2 = 2y u^2 + 2u + y^2 + t,
// and the right side is the perfect square 2y (u + 1/(2y))^2 when y solves the resolvent cubic
//   y^3 + t y - 1/2 = 0.
// Its discriminant -4t^3 - 27/4 is negative for t > t_min, so it has one real root, positive (the
// product of the roots is 1/2), given by Cardano:
//   c1 = cbrt(1/4 + sqrt(1/16 + t^3/27)),  c2 = -t / (3 c1),  y = c1 + c2.
// For t > 0 the sum cancels (y ~ 1/(2t) at large t), so y is evaluated there as
//   y = (c1^3 + c2^3) / (c1^2 - c1 c2 + c2^2) = (1/2) / (c1^2 + t/3 + c2^2).
// Taking the square root of both sides, u^2 + y = +-sqrt(2y) (u + 1/(2y)); the minus sign has no
// real solution, the plus sign gives, with s = sqrt(2y),
//   u = (s + sqrt(4/s - s^2)) / 2                              (the larger root)
// and a = A u^2. The radicand vanishes only at t = t_min (double root). t > 1e30 uses u = t^(1/4)
// (relative error < 1e-22) so that t^3 cannot overflow. gamma <= 0 falls back to Hertz,
// a = sqrt(R* delta).
//
// Hysteresis: a contact forms only when delta >= 0 and then persists while delta > -delta_c
// (delta_c is the separation of the load-controlled pull-off point, where F = -F_po; the force
// then drops to zero). History slot 0 is the "formed" flag (1 once normal() has run; the contact
// law zeroes it when in_contact() returns false). kLongRange is true and interaction_range() is
// delta_c, so the neighbour search must keep pairs within delta_c of touching. On first touch the
// force jumps from 0 to F_ne(delta = 0) = -(8/3) pi gamma R* (snap-in), as in LAMMPS.
//
// Choices (docs/physics-cohesion-rolling.md):
//   * Damping: the LIGGGHTS restitution dashpot of hertz.h evaluated with the JKR contact radius,
//     S_n = 2 Y* a, gamma_n = -2 sqrt(5/6) beta sqrt(S_n m*), F_d = -gamma_n v_n. (LAMMPS refuses
//     restitution damping with JKR; this is a rheodem choice, and the restitution it produces is
//     not e, because adhesion dissipates energy of its own.)
//   * Split of the normal force, so that with tangential_reduce off the contact law's f_limit is
//     LAMMPS's F_n0 = |F_ne + 2 F_po|:
//       f_elastic  = F_ne + 2 F_po   (>= F_po > 0 on the whole branch: the "Hertz-like" part)
//       f_normal   = f_elastic + F_d (clamped at >= 0 by limit_force, before adhesion, as LIGGGHTS)
//       f_cohesion = -2 F_po         (the adhesive part)
//     so the total is F_ne + F_d; f_limit = |F_ne + 2 F_po + F_d| with tangential_reduce off
//     (LAMMPS uses the elastic part only; the damping term is kept as LIGGGHTS keeps it in |F_n|),
//     and |F_ne + F_d| with it on. CDT rolling uses f_elastic = F_ne + 2 F_po.
//   * Stiffnesses with the JKR contact radius: k_n = (4/3) Y* a (Hertz-form secant, used by the
//     EPSD rolling stiffness), S_t = k_t = 8 G* a.
#pragma once

#include <cmath>
#include <numbers>

#include "contact/contact_types.h"
#include "contact/hertz.h"

namespace rheo {

struct CohesionJkr {
    static constexpr int kHistorySlots = 1;  // [0]: 1.0 once the contact has formed
    static constexpr double kHistoryMirror = 1.0;  // a flag: the same for (j, i)
    static constexpr bool kLongRange = true;
    static constexpr double kPi = std::numbers::pi;
    static constexpr double kTMin = -1.1905507889761495;   // -(27/16)^(1/3), branch end
    static constexpr double kUTurn = 0.79370052598409974;  // 2^(-1/3), u at t_min

    // Largest real root u of u^4 - 2u - t = 0 (t >= t_min = -(27/16)^(1/3); below t_min the
    // turning-point value 2^(-1/3) is returned).
    static double scaled_root(double t) noexcept {
        if (t > 1e30) return std::sqrt(std::sqrt(t));
        if (!(t > kTMin)) return kUTurn;
        const double disc = 0.0625 + t * t * t / 27.0;
        const double c1 = std::cbrt(0.25 + std::sqrt(disc > 0.0 ? disc : 0.0));
        const double c2 = -t / (3.0 * c1);
        const double y = t > 0.0 ? 0.5 / (c1 * c1 + t / 3.0 + c2 * c2) : c1 + c2;
        const double s = std::sqrt(2.0 * y);
        const double rad = 4.0 / s - s * s;
        return 0.5 * (s + std::sqrt(rad > 0.0 ? rad : 0.0));
    }

    // [m] contact-radius scale A = (pi gamma R*^2 / E)^(1/3).
    static double radius_scale(const PairParams& p, double r_eff) noexcept {
        return std::cbrt(kPi * p.surface_energy * r_eff * r_eff / p.y_eff);
    }

    // [m] overlap scale D = (pi^2 gamma^2 R* / E^2)^(1/3).
    static double overlap_scale(const PairParams& p, double r_eff) noexcept {
        const double g = kPi * p.surface_energy / p.y_eff;
        return std::cbrt(g * g * r_eff);
    }

    // [m] delta_c = (3 pi^2 gamma^2 R* / (16 E^2))^(1/3); 0 without adhesion.
    static double critical_separation(const PairParams& p, double r_eff) noexcept {
        if (!(p.surface_energy > 0.0) || !(p.y_eff > 0.0)) return 0.0;
        return std::cbrt(3.0 / 16.0) * overlap_scale(p, r_eff);
    }

    static double interaction_range(const PairParams& p, double r_eff) noexcept {
        return critical_separation(p, r_eff);
    }

    // [N] F_po = 3 pi gamma R* (magnitude of the load-controlled pull-off force).
    static double pull_off_force(const PairParams& p, double r_eff) noexcept {
        return 3.0 * kPi * p.surface_energy * r_eff;
    }

    // [m] delta(a) = a^2/R* - 2 sqrt(pi gamma a / E), the forward relation.
    static double overlap_of_radius(const PairParams& p, double r_eff, double a) noexcept {
        return a * a / r_eff - 2.0 * std::sqrt(kPi * p.surface_energy * a / p.y_eff);
    }

    // [m] contact radius on the stable branch for overlap delta (closed form, see above).
    static double contact_radius(const PairParams& p, double r_eff, double delta) noexcept {
        if (!(p.surface_energy > 0.0)) return delta > 0.0 ? std::sqrt(r_eff * delta) : 0.0;
        const double u = scaled_root(delta / overlap_scale(p, r_eff));
        return radius_scale(p, r_eff) * u * u;
    }

    // [N] F_ne(a) = 4 E a^3 / (3 R*) - 4 sqrt(pi gamma E a^3).
    static double elastic_force(const PairParams& p, double r_eff, double a) noexcept {
        const double a3 = a * a * a;
        return 4.0 * p.y_eff * a3 / (3.0 * r_eff) -
               4.0 * std::sqrt(kPi * p.surface_energy * p.y_eff * a3);
    }

    static bool in_contact(const PairParams& p, const ContactGeometry& g,
                           const double* hist) noexcept {
        if (g.overlap >= 0.0) return true;
        return hist[0] != 0.0 && g.overlap > -critical_separation(p, g.r_eff);
    }

    static void normal(const PairParams& p, const ContactGeometry& g, double v_n, double* hist,
                       NormalState& ns) noexcept {
        hist[0] = 1.0;
        const double r = g.r_eff;
        const double a = contact_radius(p, r, g.overlap);
        const double f_po = pull_off_force(p, r);
        const double s_n = 2.0 * p.y_eff * a;
        ns.k_n = (4.0 / 3.0) * p.y_eff * a;
        ns.s_t = 8.0 * p.g_eff * a;
        ns.k_t = ns.s_t;
        ns.f_elastic = elastic_force(p, r, a) + 2.0 * f_po;
        const double gamma_n =
            -2.0 * HertzNormal::kSqrt5over6 * p.beta * std::sqrt(s_n * g.m_eff);
        double f = ns.f_elastic - gamma_n * v_n;
        if (p.limit_force && f < 0.0) f = 0.0;
        ns.f_normal = f;
        ns.f_cohesion = -2.0 * f_po;
    }
};

}  // namespace rheo
