// overload.h: the FT4's overload stop (docs/ft4.md section 10). The instrument stops a test when
// the blade's force or torque exceeds its range; rheodem also stops on a jam: an overlap-guard
// trip (src/step/checks.cpp) under the blade during a traverse, which is how a column of
// particles held between the blade, driven at a prescribed speed, and the floor shows.
#pragma once

#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "core/vec3.h"
#include "model/model.h"
#include "state/state.h"

namespace rheo {

// Why and where a traverse stopped before its stop height (the instrument's overload stop).
struct TraverseOverload {
    std::string kind;           // "force", "torque" (a row mean beyond the limit) or "jam"
    double height = 0;          // [m] tip height above the floor of the last row
    double force = 0;           // [N] mean resisting axial force of the last row
    double torque = 0;          // [N m] mean resisting torque of the last row
    double limit = 0;           // program.max_force [N], max_torque [N m]; jam: checks.max_overlap
    // A jam: the particle whose overlap tripped the guard (src/step/checks.cpp), at that step.
    std::int64_t particle = -1; // its id
    Vec3 position;              // [m] world
    double overlap = 0;         // deepest overlap / smaller radius
    double speed = 0;           // [m/s]
    double radius = 0;          // [m]
    bool touches_blade = false; // one of its contacts is with the blade
    std::string deepest;        // "particle" (a pair contact) or "boundary" (wall or mesh)
    double step_force = 0;      // [N] resisting axial force on the blade at that step
    double step_torque = 0;     // [N m] resisting torque at that step
    std::string message;        // the guard's message
};

// Whether the guard trip of the step just taken (s.diag.failed) is a jam under the mesh body
// `blade`, which is traversing (the first segment of its drive, s.drives): an overlap trip (the
// particle's position and velocity finite, speed within checks.max_speed, inside the domain),
// the blade touching the bed, the particle held (no faster than twice the blade's fastest point,
// tip and axial speed together: a blow-up moves at metres per second) and in the blade's column
// (within the tip radius plus its diameter of the axis, below the blade's top plus its
// diameter). If so, fills the particle fields of `jam` (not height, force, torque).
bool jam_of_failure(const Model& m, const State& s, int blade, TraverseOverload& jam);

// The summary.json form (docs/outputs.md); heights above `floor_z`.
nlohmann::ordered_json overload_json(const TraverseOverload& o, double floor_z);

}  // namespace rheo
