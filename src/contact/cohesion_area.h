// cohesion_area.h: the part every area-based cohesion model shares (sjkr, sjkr2).
//
// F_coh = -k A, added to the Hertz normal force while the surfaces overlap (delta > 0) and zero
// otherwise (no force at separation, no hysteresis). A model derives from
// CohesionByArea<Model> and provides `static double lens_area(const ContactGeometry&, double
// delta)`, its area for an overlap delta > 0.
#pragma once

#include "contact/cohesion_none.h"
#include "contact/contact_types.h"
#include "contact/hertz.h"

namespace rheo {

template <class Model>
struct CohesionByArea : CohesionWhileOverlapping {
    // [m^2] the model's contact area for the geometry g; 0 when not overlapping.
    static double contact_area(const ContactGeometry& g) noexcept {
        const double d = g.overlap;
        if (!(d > 0.0)) return 0.0;
        return Model::lens_area(g, d);
    }

    static void normal(const PairParams& p, const ContactGeometry& g, double v_n, double*,
                       NormalState& ns) noexcept {
        HertzNormal::evaluate(p, g, v_n, ns);
        ns.f_cohesion = -p.cohesion_energy_density * contact_area(g);
    }
};

}  // namespace rheo
