// servo_drive.h: the step of the load-controlled mesh bodies (model/motion.h ServoDrive,
// docs/mesh.md "Servo bodies").
//
//   advance_servos  for every body whose drive is an active servo: from the body's force of the
//                   last step (State::bodies[b].force, summed by sum_body_loads), the measured and
//                   target stresses and the new axial speed; then the pose one dt on
//                   (origin += -u a dt, theta += omega dt). Serial, no allocation: the same bits
//                   at any thread count.
// step/step.cpp calls it once per step before update_kinematics of the new time.
#pragma once

#include "model/model.h"
#include "state/state.h"

namespace rheo {

void advance_servos(const Model& m, State& s);

}  // namespace rheo
