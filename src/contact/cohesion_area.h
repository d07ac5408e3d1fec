// cohesion_area.h: the part every area-based cohesion model shares (sjkr, sjkr2).
//
// F_coh = -k A, added to the Hertz normal force while the surfaces overlap (delta > 0) and zero
// otherwise (no force at separation, no hysteresis). A model derives from
// CohesionByArea<Model> and provides `static double contact_area(const ContactGeometry&)`.
#pragma once

#include "contact/contact_types.h"
#include "contact/hertz.h"

namespace rheo {

template <class Model>
struct CohesionByArea {
    static constexpr int kHistorySlots = 0;
    static constexpr bool kLongRange = false;

    static double interaction_range(const PairParams&, double) noexcept { return 0.0; }

    static bool in_contact(const PairParams&, const ContactGeometry& g, const double*) noexcept {
        return g.overlap > 0.0;
    }

    static void normal(const PairParams& p, const ContactGeometry& g, double v_n, double*,
                       NormalState& ns) noexcept {
        HertzNormal::evaluate(p, g, v_n, ns);
        ns.f_cohesion = -p.cohesion_energy_density * Model::contact_area(g);
    }
};

}  // namespace rheo
