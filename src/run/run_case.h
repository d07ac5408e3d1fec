// run_case.h: `rheodem run`: one case from file to run directory.
//
// Order of events (docs/outputs.md): the case is read and compiled first, so bad input exits 2
// before anything is written; then DIR/manifest.json (status "running"), the steps with
// series.csv rows and optional VTK frames, and at the end summary.json (success only) and the
// manifest with its final status: "complete", "failed" (numerical failure, exit 3) or
// "interrupted" (SIGINT/SIGTERM, exit 130).
//
// Checkpoints (docs/reliability.md): DIR/checkpoint.ckpt is rewritten atomically every
// output.checkpoint_interval (simulated) or output.checkpoint_wall_interval (wall) and on
// SIGINT/SIGTERM. `rheodem run --resume DIR` reads the case, overrides and bed named in
// DIR/manifest.json, checks the case against the checkpoint's hash and continues; the resumed
// run's outputs are identical to an uninterrupted run's (wall-time fields aside).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/stop_flag.h"  // g_stop_requested, g_stop_cooperative (the CLI and study set them)
#include "run/progress.h"

namespace rheo {

struct RunOptions {
    std::string case_path;
    std::string out_dir;
    std::vector<std::string> overrides;  // --set key=value, in order
    int threads = -1;                    // --threads; -1 = from the case
    bool quiet = false;
    std::string from_bed;                // --from-bed FILE: the bed instead of the case's particles
    std::string resume_dir;              // --resume DIR: continue the run in DIR from its checkpoint
    bool overwrite = false;              // --overwrite: replace the earlier run in out_dir
    std::uint64_t max_memory = 0;        // --max-memory: the memory limit (0 = MemAvailable)
    // Progress reports of the run (run/progress.h), also when `quiet`: on the run's thread,
    // between steps, at most every 0.5 s and at the end of each phase. It may request a stop
    // (g_stop_requested), which ends the run as SIGINT does: checkpoint, exit 130, resumable.
    ProgressCallback on_progress{};
};

// Directory (run or study) policy and I/O errors (docs/reliability.md):
// - `run CASE -o DIR` refuses (exit 2) a DIR that is not empty unless `overwrite`, which first
//   removes the earlier run's files (io/run_directory.h); DIR/.rheodem.lock is held for the whole
//   run, so a second process on DIR (run or --resume) is refused with the holder's pid.
// - a failed write is exit 4 (IoError): the message names the file and the reason, the manifest
//   is marked "failed" with it where it can still be written, temporaries are removed (the
//   streams' .tmp files stay when a checkpoint makes the run resumable).
//
// Returns the process exit code (0, 2, 3, 4, 130).
int run_case(const RunOptions& options);

// Whether options.out_dir holds an interrupted run of exactly this case (the same case file,
// --set list and bed, the case unchanged since: its hash is the checkpoint's) with a checkpoint
// this executable reads, so that `rheodem run --resume options.out_dir` continues it. Never
// throws; when false, `why` (if given) says why not. Used by `rheodem study --resume`.
bool can_resume(const RunOptions& options, std::string* why = nullptr);

// Whether options.out_dir holds a COMPLETE run of exactly this case: its manifest says complete,
// its summary.json exists, and it was run from the same case file, --set list and bed with the
// same resolved case (manifest "config"; run.threads aside, which changes no bit, and keys that
// only one side holds: added to or removed from rheodem since the run). Never throws;
// the run's wall time goes to `wall_time_s` (if given). Used by `rheodem study --resume` to record
// a case whose run ended after the study itself was killed, instead of running it again.
bool has_complete_run(const RunOptions& options, double* wall_time_s = nullptr);

// `rheodem validate`: reads and compiles; prints a summary of the resolved case, or with
// `print_resolved` the resolved configuration as JSON (a run's manifest "config"). Exit 0 or 2.
// The memory estimate (run/memory_check.h) is printed and checked as `run` checks it.
int validate_case(const std::string& case_path, const std::vector<std::string>& overrides,
                  const std::string& from_bed = "", bool print_resolved = false,
                  std::uint64_t max_memory = 0);

// What `rheodem validate` prints, as JSON (the Python package's Case.validate(), docs/python.md):
// case_file, particles, clumps, walls, materials, dt_s, dt_per_rayleigh_time, steps (a plain
// run's time steps; a program's upper bound over all its phases), program_preset ("none" for a
// plain run), program (its steps by kind) and traverses (program runs), contact {tangential,
// cohesion, rolling}, memory_bytes (the estimate that run checks), memory (its line),
// clump_shapes [{name, spheres, d0_mm, d_v_mm, sphericity_ideal, sphericity_union}], warnings.
// Throws InputError as validate_case reports it (exit 2).
nlohmann::ordered_json validate_report(const std::string& case_path, const std::vector<std::string>& overrides,
                                       const std::string& from_bed = "", std::uint64_t max_memory = 0);

}  // namespace rheo
