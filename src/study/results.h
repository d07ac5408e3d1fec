// results.h: DIR/results.csv and DIR/results.json, one row per case (design point x replicate):
// case id, point, replicate, seed, the factor values (by label; a categorical factor's level
// as text), the responses its summary.json
// gives (kResponseKeys, the columns present in at least one case), wall time (s) and status.
// Rebuilt from the case directories, so it is the same whoever (a job slot, a rank, a shard,
// `rheodem analyze`) writes it last.
#pragma once

#include <string>
#include <vector>

#include "study/study_file.h"

namespace rheo::study {

// summary.json keys taken as responses, in column order: the dynamic test's, then the FT4
// modules' headline values (docs/ft4-modules.md; the other per-step keys are not responses).
inline const std::vector<std::string> kResponseKeys = {
    "flow_energy_mJ", "bfe_mJ", "si", "fri", "se_mJ_per_g", "cbd_g_per_mL", "bed_height_mm", "bed_mass_g",
    "compressibility_pct_at_15kPa", "bulk_density_at_15kPa_kg_per_m3", "cohesion_kPa", "ffc",
    "unconfined_yield_strength_kPa", "major_principal_stress_kPa", "angle_internal_friction_deg",
    "wall_friction_angle_deg"};

struct ResultRow {
    std::string id;
    int point = 0, replicate = 0;
    std::uint64_t seed = 0;
    std::vector<double> factors;
    std::vector<double> responses;  // NaN where the case gave none
    double wall_time_s = 0;
    std::string status;
};

struct Results {
    std::vector<std::string> factor_labels;
    // Per factor: the level texts of a categorical factor (row values are indices into them),
    // empty for a numeric factor.
    std::vector<std::vector<std::string>> factor_categories;
    bool categorical(std::size_t j) const { return j < factor_categories.size() && !factor_categories[j].empty(); }
    // Per factor: sampled on a log scale (`scale = "log"`); the analysis codes it on log10.
    std::vector<bool> factor_log;
    // The value the effects, surface and PCA use: log10(v) for a log-scale factor, else v.
    double analysis_value(std::size_t j, double v) const;
    // A factor value as text: the level text of a categorical factor, else the shortest
    // round-trip decimal ("" for NaN).
    std::string factor_text(std::size_t j, double v) const;
    std::vector<std::string> response_names;  // the kResponseKeys present
    std::vector<ResultRow> rows;
};

// Reads every case's status and summary.json.
Results gather_results(const Study& st, const std::string& dir);

// Writes DIR/results.csv and DIR/results.json (atomically); returns what it wrote.
Results collect_results(const Study& st, const std::string& dir);

// The study of an existing study directory, from its study.json alone (study_plan.h): the study
// file may have been edited, moved or deleted since. InputError if there is no readable plan.
Study study_of_dir(const std::string& dir);

}  // namespace rheo::study
