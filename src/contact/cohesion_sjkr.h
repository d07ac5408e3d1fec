// cohesion_sjkr.h: simplified JKR cohesion with the exact lens area (LIGGGHTS `cohesion sjkr`).
//
// Design note. A purely normal attractive force proportional to the contact area acts while the
// surfaces overlap, and nothing acts once they separate (contact-models.md section 1.4,
// benchmarks.md section 4.1):
//   F_coh = -k A                                       (k = cohesion_energy_density [J/m^3])
//   pair: A = (pi/4) (R_i+R_j-r)(r+R_i-R_j)(r-R_i+R_j)(r+R_i+R_j) / r^2,   r = R_i + R_j - delta
//   wall: A = pi (R_i^2 - r^2),                                         r = R_i - delta
// A is the area of the disc in which the two sphere surfaces (or the sphere and the plane)
// intersect. With r = R_i + R_j - delta the four factors become delta, 2R_i - delta,
// 2R_j - delta and 2(R_i + R_j) - delta, and the wall area becomes pi delta (2R_i - delta); the
// kernel uses those forms so that a small overlap is not computed as a difference of two nearly
// equal radii. For delta << R both areas tend to 2 pi R* delta.
// The normal force is the Hertz law of hertz.h (elastic + restitution dashpot, limit_force applied
// before cohesion is added, as LIGGGHTS does); the cohesive term goes into NormalState::f_cohesion
// and the contact law adds it. With tangential_reduce the Coulomb and rolling caps see
// F_n + F_coh, otherwise F_n only (handled in contact_law.h).
// Not modelled: LIGGGHTS multiplies the wall term by area_ratio twice; area_ratio is 1 for the
// default surface model, which is the only one rheodem has.
// Closed forms for the combination with Hertz (benchmarks.md section 4.2): zero-load overlap
// delta_eq = (9/4) pi^2 k^2 R* / Y*^2, pull-off force (2/3) pi^3 k^3 R*^2 / Y*^2 at
// delta = pi^2 k^2 R* / Y*^2; tests/test_kernels_cohesion.cpp checks both.
#pragma once

#include <numbers>

#include "contact/cohesion_area.h"

namespace rheo {

struct CohesionSjkr : CohesionByArea<CohesionSjkr> {
    // [m^2] the intersection disc area for the geometry g at overlap d > 0.
    static double lens_area(const ContactGeometry& g, double d) noexcept {
        constexpr double pi = std::numbers::pi;
        if (g.wall) return pi * d * (2.0 * g.r_i - d);
        const double r = g.r_i + g.r_j - d;
        const double area = 0.25 * pi * d * (2.0 * g.r_i - d) * (2.0 * g.r_j - d) *
                            (2.0 * (g.r_i + g.r_j) - d) / (r * r);
        return area > 0.0 ? area : 0.0;
    }
};

}  // namespace rheo
