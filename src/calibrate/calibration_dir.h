// calibration_dir.h: the layout of a calibration directory (docs/calibration.md "Directory").
//
//   DIR/plan.json            the calibration file's settings, parameters, targets, base case text
//   DIR/rounds/rNNN.json     one round: its kind, points (mapped and parameter values) and every
//                            replicate's responses; written atomically once the round has ended
//   DIR/rounds/rNNN/         the round's study directory (StudyModel only)
//   DIR/calibration.json, posterior.csv, convergence.csv, best.toml   the results (at the end)
// A fresh calibration needs an empty or absent DIR; --resume needs the same plan. A finished
// round is never simulated again and no file of one is overwritten.
#pragma once

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "calibrate/calibrate.h"
#include "io/run_directory.h"

namespace rheo::calibrate {

nlohmann::ordered_json plan_json(const CalibrationSpec& spec);

// Creates DIR, takes its lock (held by the returned object) and writes or checks plan.json.
// InputError: DIR is not empty (fresh), holds another calibration's plan or none (resume), or
// another process holds it.
DirectoryLock prepare_calibration_dir(const CalibrationSpec& spec, const std::string& dir, bool resume);

std::string round_file(const std::string& dir, int index);
std::string round_dir(const std::string& dir, int index);
std::optional<Round> read_round(const std::string& dir, int index);
void write_round(const std::string& dir, const Round& round);

}  // namespace rheo::calibrate
