// cohesion_none.h: no cohesion. Defines the cohesion sub-model interface the others follow.
//
// A cohesion sub-model decides whether a pair is in contact (long-range models such as JKR keep
// a contact beyond delta = 0) and computes the normal force. Interface (all static, noexcept):
//   kHistorySlots                      doubles of per-contact history it needs
//   kLongRange                         true if it acts at delta <= 0
//   interaction_range(p, r_eff)        [m] how far beyond touching (delta < 0) it may act; the
//                                      neighbour search keeps pairs within this distance
//   in_contact(p, g, hist)             true if the pair interacts this step
//   normal(p, g, v_n, hist, ns)        fill the NormalState (Hertz part + f_cohesion)
#pragma once

#include "contact/contact_types.h"
#include "contact/hertz.h"

namespace rheo {

// What the models that act only while the surfaces overlap share (none, sjkr, sjkr2): no
// history, no range beyond touching, in contact while delta > 0.
struct CohesionWhileOverlapping {
    static constexpr int kHistorySlots = 0;
    static constexpr bool kLongRange = false;
    static double interaction_range(const PairParams&, double) noexcept { return 0.0; }
    static bool in_contact(const PairParams&, const ContactGeometry& g, const double*) noexcept {
        return g.overlap > 0.0;
    }
};

struct CohesionNone : CohesionWhileOverlapping {
    static void normal(const PairParams& p, const ContactGeometry& g, double v_n, double*,
                       NormalState& ns) noexcept {
        HertzNormal::evaluate(p, g, v_n, ns);
        ns.f_cohesion = 0.0;
    }
};

}  // namespace rheo
