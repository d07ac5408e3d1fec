// wall_friction_output.h: the wall friction test's entries of summary.json and its
// wall_friction.csv (docs/ft4-modules.md "summary.json" and "wall_friction.csv"; the trace,
// wall_friction_trace.csv, is module_trace.h).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "ft4/wall_friction.h"

namespace rheo {

// {"wall_material", "points": [...], "locus_angle_deg", "locus_slope", "adhesion_kPa",
//  "r_squared", "notes"}
nlohmann::ordered_json wall_friction_json(const WallFrictionResult& r, const std::string& wall_material);

// One row per step: point, normal_stress_kPa, shear_stress_kPa, wall_friction_angle_deg.
std::string wall_friction_csv(const WallFrictionResult& r);
void write_wall_friction_csv(const std::string& path, const WallFrictionResult& r);

// Adds wall_friction_angle_deg (the locus angle) and wall_friction_angle_deg_at_{X} per step.
void add_wall_friction_responses(nlohmann::ordered_json& summary, const WallFrictionResult& r);

}  // namespace rheo
