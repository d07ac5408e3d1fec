// wall_friction.h: the wall friction test's evaluation (docs/ft4-modules.md section 3). At each
// normal stress step the coupon slides over the bed; the steady wall shear stress tau_w gives
//   per point: phi_w = atan(tau_w / sigma_w)
//   wall yield locus (least squares over the points): tau_w = adhesion + slope sigma_w,
//   locus angle = atan(slope)
// Edge cases (a sentence in `notes` each; NaN is null in the JSON): fewer than 2 points or all
// at one normal stress: no locus (slope, adhesion, angle, r_squared NaN); a point with
// sigma_w <= 0: its angle NaN. tau_w comes from the head torque by shear_stress_of_torque()
// (declared in yield_locus.h, included here: both shear tests use it).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "ft4/yield_locus.h"

namespace rheo {

struct WallFrictionPoint { double normal_stress = 0, shear_stress = 0, angle_deg = 0; };  // [Pa] [Pa] [deg] atan(tau/sigma)
struct WallFrictionResult {
    std::vector<WallFrictionPoint> points;
    double locus_slope = 0, adhesion = 0, locus_angle_deg = 0, r_squared = 0;  // [-] [Pa] [deg] [-]
    std::vector<std::string> notes;  // beyond the brief: one sentence per edge case met
};

// Throws std::invalid_argument for a non-finite stress.
WallFrictionResult wall_friction(const std::vector<ShearPoint>& steps);

// {"points": [{"normal_stress_kPa", "shear_stress_kPa", "wall_friction_angle_deg"}],
//  "locus_angle_deg", "adhesion_kPa", "r_squared", "notes"} (wall_friction_output.h adds
//  "wall_material").
void to_json(nlohmann::ordered_json& j, const WallFrictionResult& r);

}  // namespace rheo
