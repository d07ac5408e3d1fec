// servo_drive.cpp: see servo_drive.h.
#include "dynamics/servo_drive.h"

#include <algorithm>

namespace rheo {

void advance_servos(const Model& m, State& s) {
    for (std::size_t b = 0; b < s.drives.size(); ++b) {
        ServoDrive& sv = s.drives[b].servo;
        if (!sv.active) continue;
        const double f = dot(s.bodies[b].force, sv.axis);  // [N] pushing the body along +axis
        sv.measured = f / sv.area;
        sv.time += m.dt;
        const double ramp = sv.ramp_time > 0 ? std::min(1.0, sv.time / sv.ramp_time) : 1.0;
        sv.target = sv.stress * ramp;
        const double u = sv.gain * (sv.target - sv.measured) / sv.stress * sv.max_speed;
        sv.speed = std::clamp(u, -sv.max_speed, sv.max_speed);
        sv.origin += (-sv.speed * m.dt) * sv.axis;
        sv.theta += sv.omega * m.dt;
    }
}

}  // namespace rheo
