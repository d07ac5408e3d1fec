// outputs.h: the results of a calibration in its directory (docs/calibration.md "Outputs"):
//   calibration.json  parameters (prior, 5/50/95 % quantiles, mean, MAP, width ratio, R-hat),
//                     correlation matrix, identifiability (directions, next measurement), the fit
//                     of every target, rounds, stop reason, simulations used
//   posterior.csv     the MCMC samples: chain, draw, one column per parameter label, log_posterior
//   convergence.csv   per round: points, simulations, quantile change, each parameter's
//                     q05/q50/q95 and 90 % width
//   best.toml         the base case with [calibration] set and the MAP parameters applied
// Every file is written atomically.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "calibrate/calibrate.h"

namespace rheo::calibrate {

nlohmann::ordered_json result_json(const CalibrationSpec& spec, const CalibrationResult& res);
std::string posterior_csv(const CalibrationSpec& spec, const CalibrationResult& res);
std::string convergence_csv(const CalibrationSpec& spec, const CalibrationResult& res);
// "" when the spec has no base case (an analytic model).
std::string best_case_toml(const CalibrationSpec& spec, const CalibrationResult& res);

// `shared` (shards): each file written once, then compared (write_or_verify).
void write_outputs(const CalibrationSpec& spec, const CalibrationResult& res, const std::string& dir,
                   bool shared = false);

}  // namespace rheo::calibrate
