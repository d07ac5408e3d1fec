// calibration_file.h: a calibration file (TOML, docs/calibration.md) -> CalibrationSpec.
//
//   [calibration]  base_case, budget (simulations), initial (space-filling points), replicates,
//                  seed, batch (points per sequential round), tolerance, patience, verify, set,
//                  replicate_variance, reuse_beds, design, candidates
//   [[parameters]] key (a case key, as a study factor), label, low, high, scale = linear|log
//   [[targets]]    response (a numeric summary.json key), value, sd; or curve = "energy_gradient",
//                  test, points = [[height_mm, gradient, sd], ...] or file (CSV), bin_mm: one
//                  target per height (curve_target.h)
// load_calibration() checks everything before anything runs: unknown keys, a parameter key that
// is not a numeric key of the base case, bounds the case reader rejects, a budget too small for
// the start design; InputError (exit 2) naming the file, the line, the key, the value and what
// is allowed.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace rheo::calibrate {

struct Parameter {
    std::string key;      // dotted case key, e.g. "pairs.particle-particle.friction"
    std::string label;    // column name (default: the key)
    double low = 0, high = 1;
    bool log_scale = false;   // mapped to [0,1] in log(value)
};

struct Target {
    std::string response;  // summary.json key, e.g. "bfe_mJ"
    double value = 0;      // measured value
    double sd = 0;         // its standard deviation (> 0), same unit
    // A bin of an energy gradient curve target (curve_target.h; curve_test 0: a summary.json key):
    // the mean energy_gradient_mJ_per_mm of test curve_test's rows within curve_half_width_mm of
    // curve_height_mm.
    int curve_test = 0;
    double curve_height_mm = 0;
    double curve_half_width_mm = 0;
};

struct CalibrationSpec {
    std::string file;        // the calibration file ("" when built in code)
    std::string name;
    std::string base_case;   // absolute path ("" for an analytic model)
    std::vector<std::string> overrides;  // [calibration] set: every case's first --set entries
    int budget = 40;         // simulations in all (points x replicates), the verification included
    int initial = 0;         // start design points (0 in the file: 2 d + 2)
    int replicates = 1;      // runs per point (fill seeds derive_seed(seed, 0, r))
    std::uint64_t seed = 1;
    int batch = 2;           // points per sequential round
    double tolerance = 0.02; // posterior change (mapped units) below which a round counts as converged
    int patience = 2;        // converged rounds in a row that stop the calibration
    bool verify = true;      // run the best point at the end (one point x replicates)
    bool replicate_variance = true;  // add a single bed's replicate variance to each target's (likelihood.h)
    bool reuse_beds = true;  // start a case from an earlier round's bed when it would fill the same bed
    std::string design = "latin-hypercube";  // start design: latin-hypercube or sobol
    std::vector<std::string> candidates;  // responses offered as the next measurement (default: all known)
    std::vector<Parameter> parameters;
    std::vector<Target> targets;

    int dimension() const { return static_cast<int>(parameters.size()); }
    // Points the budget pays for at most (budget / replicates).
    int max_points() const { return budget / replicates; }
};

CalibrationSpec load_calibration(const std::string& path);

// The checks that do not need a file (a spec built in code); InputError naming `where`.
void check_spec(const CalibrationSpec& spec, const std::string& where);

// A parameter value <-> its coordinate in [0,1] (log scale: in log(value)).
double to_unit(const Parameter& p, double value);
double from_unit(const Parameter& p, double u);

}  // namespace rheo::calibrate
