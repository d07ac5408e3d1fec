// register_contact_law.h: makes a contact law of models outside src/ runnable (docs/architecture.md
// "Adding a contact model").
//
//   register_contact_law<Law>(models)   instantiates the force stages' batches for
//                                       Law = ContactLaw<Tangential, Cohesion, Rolling> and
//                                       registers them and the law's facts for the combination
//                                       `models` (dynamics/law_kernels.h);
//   register_contact_law_in<Tangential, Cohesion, Rolling, t, c, r>()
//                                       the same for the law of enum values (t, c, r) in the
//                                       family tables given (a built-in table extended with
//                                       std::tuple_cat), so the law and its values cannot differ.
// The sub-models must be in the contact table's runtime view first (register_sub_models,
// contact/models.h); throws std::logic_error for a combination that has kernels already. After
// that, compile() accepts the combination and step() runs it like a built-in one.
#pragma once

#include <vector>

#include "contact/registry.h"
#include "dynamics/contact_batches.h"
#include "dynamics/law_kernels.h"
#include "dynamics/mesh_batch.h"

namespace rheo {

template <class Law>
void register_contact_law(const ContactModels& models) {
    RegisteredLaw law{models, Law::kHistorySlots, std::vector<double>(Law::kHistorySlots, 1.0),
                      &Law::interaction_range};
    Law::mirror_signs(law.mirror_signs.data());
    LawKernels k{&batches::pair_batch<Law>, &batches::wall_batch<Law>, &mesh_batches::mesh_batch<Law>};
    const auto lanes = batches::lane_batches<Law>();
    for (int l = 0; l < kLaneKernels; ++l) k.lanes[l] = lanes[l];
    register_law_kernels(std::move(law), k);
}

template <auto& Tangential, auto& Cohesion, auto& Rolling, TangentialModel T, CohesionModel C, RollingModel R>
void register_contact_law_in() {
    register_contact_law<LawIn<Tangential, Cohesion, Rolling, T, C, R>>(
        ContactModels{NormalModel::hertz, T, C, R});
}

}  // namespace rheo
