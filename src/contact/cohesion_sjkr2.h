// cohesion_sjkr2.h: simplified JKR cohesion with a linearised area (LIGGGHTS `cohesion sjkr2`).
//
// Design note. As cohesion_sjkr.h (purely normal attraction while delta > 0, nothing beyond
// contact, Hertz normal force underneath), but with the areas LIGGGHTS 3.8 uses for sjkr2
// (contact-models.md section 1.4, benchmarks.md section 4.1):
//   F_coh = -k A                          (k = cohesion_energy_density [J/m^3])
//   pair: A = 2 pi delta (2 R*) = 4 pi R* delta
//   wall: A = 2 pi R_i delta
// This convention is internally inconsistent by a factor 2: at small overlap the pair area is
// twice the exact lens area (2 pi R* delta, see sjkr), while the wall area equals the exact one
// (for a wall R* = R_i, so the pair formula would give 4 pi R_i delta). It is reproduced as is so
// that cases calibrated in LIGGGHTS with sjkr2 carry over; prefer sjkr for new calibrations.
#pragma once

#include <numbers>

#include "contact/cohesion_area.h"

namespace rheo {

struct CohesionSjkr2 : CohesionByArea<CohesionSjkr2> {
    // [m^2] the sjkr2 area for the geometry g at overlap d > 0.
    static double lens_area(const ContactGeometry& g, double d) noexcept {
        constexpr double two_pi = 2.0 * std::numbers::pi;
        return g.wall ? two_pi * g.r_i * d : two_pi * d * (2.0 * g.r_eff);
    }
};

}  // namespace rheo
