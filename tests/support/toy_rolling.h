// toy_rolling.h: the test tree's toy contact model, added without touching src/
// (docs/architecture.md "Adding a contact model"): a viscous rolling torque M_r = c (w_i - w_j)
// with one per-pair key, toy_rolling_viscosity = c [N m s]. This header is all it takes: the
// kernel, its key, the rolling table extended with it, and one registration that makes the
// reader, compile() and the force stage know it (the key and the model in the contact table's
// runtime view, the batches of the law (tangential "none", cohesion "none", rolling "toy")).
// Used by tests/test_contact_table.cpp (reader, table) and tests/test_contact_toy_run.cpp (runs).
#pragma once

#include <tuple>

#include "contact/models.h"
#include "dynamics/register_contact_law.h"

namespace rheo::test::toy {

struct ToyRolling {
    static constexpr int kHistorySlots = 0;
    static constexpr int kSlot = 0;  // PairKeys::extra[0]: the key has no named field
    static Vec3 torque(const PairParams& p, const ContactGeometry& g, const NormalState&, double,
                       double*) noexcept {
        return p.extra[kSlot] * (g.w_i - g.w_j);
    }
};

inline constexpr RollingModel kToy = static_cast<RollingModel>(5);  // the first value after epsd3

inline constexpr PairKey kToyKey{.name = "toy_rolling_viscosity", .unit = "N m s",
                                 .what = "toy rolling viscosity in N m s", .def = 0.0,
                                 .range = Bounds::non_negative(), .slot = ToyRolling::kSlot, .liggghts = {}};

// The built-in rolling table plus the toy: the compile-time table its kernel is found in.
inline constexpr std::tuple kRollingWithToy =
    std::tuple_cat(kRollingModels, std::tuple{SubModel<kToy, ToyRolling>{"toy", {"toy_rolling_viscosity"}}});

// The combination that runs: no tangential force, no cohesion, the toy's torque.
using ToyLaw = LawIn<kTangentialModels, kCohesionModels, kRollingWithToy, TangentialModel::none,
                     CohesionModel::none, kToy>;

// Registers the key, the model and the law's batches once per test program (before any case is read).
inline const bool kToyRegistered = [] {
    register_pair_key(kToyKey);
    register_sub_models<kRollingWithToy>(Family::rolling);
    register_contact_law_in<kTangentialModels, kCohesionModels, kRollingWithToy, TangentialModel::none,
                            CohesionModel::none, kToy>();
    return true;
}();

}  // namespace rheo::test::toy
