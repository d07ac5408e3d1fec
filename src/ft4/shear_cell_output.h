// shear_cell_output.h: the shear cell test's entries of summary.json and its shear_cell.csv
// (docs/ft4-modules.md "summary.json" and "shear_cell.csv"; the trace is module_trace.h).
// `pre_shear_shear_stress` [Pa] has one entry per failure point: the steady shear stress of the
// pre-shear run before it (a size that differs throws std::invalid_argument).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "ft4/yield_locus.h"

namespace rheo {

// to_json(YieldLocus) with "pre_shear_shear_stress_kPa" in every point.
nlohmann::ordered_json shear_cell_json(const YieldLocus& y, const std::vector<double>& pre_shear_shear_stress);

// One row per failure point: point, normal_stress_kPa, shear_stress_kPa, pre_shear_shear_stress_kPa.
std::string shear_cell_csv(const YieldLocus& y, const std::vector<double>& pre_shear_shear_stress);
void write_shear_cell_csv(const std::string& path, const YieldLocus& y,
                          const std::vector<double>& pre_shear_shear_stress);

// Adds cohesion_kPa, ffc, unconfined_yield_strength_kPa, major_principal_stress_kPa and
// angle_internal_friction_deg to `summary` (null where the value is NaN or infinite).
void add_shear_cell_responses(nlohmann::ordered_json& summary, const YieldLocus& y);

}  // namespace rheo
