// rolling_none.h: no rolling resistance. Defines the rolling sub-model interface.
//
// A rolling sub-model returns the rolling resistance torque M_r, applied as -M_r on i and +M_r on
// j (LIGGGHTS convention, contact-models.md section 1.5). Interface (static, noexcept):
//   kHistorySlots
//   torque(p, g, ns, dt, hist) -> Vec3 M_r
// The relative angular velocity is g.w_i - g.w_j (for walls w_j is the wall's own angular
// velocity, zero for static walls; see docs/physics.md).
#pragma once

#include "contact/contact_types.h"

namespace rheo {

struct RollingNone {
    static constexpr int kHistorySlots = 0;
    static Vec3 torque(const PairParams&, const ContactGeometry&, const NormalState&, double,
                       double*) noexcept {
        return Vec3{};
    }
};

}  // namespace rheo
