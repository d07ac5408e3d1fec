// compressibility_output.h: the compressibility test's entries of summary.json and its
// compressibility.csv (docs/ft4-modules.md "summary.json" and "compressibility.csv").
// `steady` and `hold_time_s` have one entry per step of the result (whether the step met the
// program's settled test before its hold ended, and the hold time [s] it took); a size that
// differs throws std::invalid_argument.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "ft4/compressibility.h"

namespace rheo {

// {"initial_height_mm", "initial_bulk_density_kg_per_m3", "steps": [{"normal_stress_kPa",
// "height_mm", "compressibility_pct", "bulk_density_kg_per_m3", "hold_time_s", "steady"}]}
nlohmann::ordered_json compressibility_json(const CompressibilityResult& r, const std::vector<bool>& steady,
                                            const std::vector<double>& hold_time_s);

// One row per step, the columns of a step in compressibility_json.
std::string compressibility_csv(const CompressibilityResult& r, const std::vector<bool>& steady,
                                const std::vector<double>& hold_time_s);
void write_compressibility_csv(const std::string& path, const CompressibilityResult& r,
                               const std::vector<bool>& steady, const std::vector<double>& hold_time_s);

// Adds the top-level responses to `summary`: compressibility_pct_at_{X} for every step (X from
// stress_key(); a stress repeated in the program: the last step at it) and
// bulk_density_at_{X}_kg_per_m3 for the last step.
void add_compressibility_responses(nlohmann::ordered_json& summary, const CompressibilityResult& r);

}  // namespace rheo
