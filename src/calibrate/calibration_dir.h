// calibration_dir.h: the layout of a calibration directory (docs/calibration.md "Directory").
//
//   DIR/plan.json            the calibration file's settings, parameters, targets, base case text
//   DIR/rounds/rNNN.json     one round: its kind, points (mapped and parameter values) and every
//                            replicate's responses; written atomically once the round has ended
//   DIR/rounds/rNNN/         the round's study directory (StudyModel only)
//   DIR/calibration.json, posterior.csv, convergence.csv, best.toml   the results (at the end)
// A fresh calibration needs an empty or absent DIR; --resume needs the same plan. A finished
// round is never simulated again and no file of one is overwritten. Shards (--shard I/N, several
// processes on one DIR) share DIR/.rheodem.lock, each holds DIR/.rheodem-shard-I-of-N.lock, and
// write every file that way: written once, then only compared (write_or_verify).
#pragma once

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "calibrate/calibrate.h"
#include "io/run_directory.h"

namespace rheo::calibrate {

nlohmann::ordered_json plan_json(const CalibrationSpec& spec);

// The locks of a calibration directory, held for the whole calibration: DIR/.rheodem.lock,
// exclusive, or shared by the shards, each of which also holds its shard lock exclusively.
struct CalibrationLocks {
    DirectoryLock dir, shard;
};

// The shard lock's file name in DIR: ".rheodem-shard-I-of-N.lock".
std::string shard_lock_file(int index, int count);

// Creates DIR, takes its locks (held by the returned object) and writes or checks plan.json.
// InputError: DIR is not empty (fresh), holds another calibration's plan or none (resume), or
// another process holds it (or this shard's lock). With shard_count > 1 an existing plan.json of
// the same calibration is accepted without --resume (the first shard writes it).
CalibrationLocks prepare_calibration_dir(const CalibrationSpec& spec, const std::string& dir, bool resume,
                                         int shard_index = 0, int shard_count = 1);

// Writes `text` to `path` atomically when the file does not exist; when it does (another shard
// wrote it), compares the bytes: InputError naming the file when they differ.
void write_or_verify(const std::string& path, const std::string& text);

std::string round_file(const std::string& dir, int index);
std::string round_dir(const std::string& dir, int index);
std::optional<Round> read_round(const std::string& dir, int index);
// `shared`: write_or_verify (shards) instead of writing.
void write_round(const std::string& dir, const Round& round, bool shared = false);

}  // namespace rheo::calibrate
