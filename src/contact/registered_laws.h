// registered_laws.h: contact laws registered at run time, for models outside src/ (the test
// tree's toy model, tests/support/toy_rolling.h).
//
// The force stage instantiates its batch functions for every combination of the built-in
// family tables (contact/models.h); a combination with a model that is not in them has none.
// dynamics/register_contact_law.h registers one: its batch functions in the dynamics layer
// (dynamics/law_kernels.h) and, here, what compile() needs to know of its law: the history
// slots, their mirror signs and the cohesion model's interaction range. contact/registry.h's
// has_kernels(), history_slots(), history_mirror_signs() and interaction_range() find a built-in
// combination as before and a registered one next. Register before the first case is compiled
// (nothing here is locked).
#pragma once

#include <vector>

#include "contact/contact_types.h"
#include "contact/models.h"

namespace rheo {

struct RegisteredLaw {
    ContactModels models;              // the combination (the normal model is always Hertz)
    int history_slots = 0;             // ContactLaw::kHistorySlots
    std::vector<double> mirror_signs;  // ContactLaw::mirror_signs, one per history slot
    double (*interaction_range)(const PairParams&, double r_eff) = nullptr;  // Cohesion's
};

// Adds a law (throws std::logic_error if the combination has kernels already, built in or
// registered, or names a sub-model the runtime view (contact_table()) does not have). Called by
// register_law_kernels (dynamics/law_kernels.h) with the law's batches: a law added here alone
// would compile but have no batches to step.
void register_law(RegisteredLaw law);

// The registered law of the combination, or null.
const RegisteredLaw* registered_law(const ContactModels& m);

// True if a and b select the same tangential, cohesion and rolling models.
inline bool same_combination(const ContactModels& a, const ContactModels& b) {
    return a.tangential == b.tangential && a.cohesion == b.cohesion && a.rolling == b.rolling;
}

}  // namespace rheo
