// program_run.h: runs an FT4 test program (docs/ft4.md): fill, settle, conditioning, split,
// test traverses, pauses; records every traverse and computes the FT4 indices.
//
// Design: the program is a run kind of the one run loop (run/run_loop.h). It supplies the
// segments (settle, each traverse, each pause) and what it records (traverses, beds, the program
// position); stepping, the stop request, checkpoints, failure snapshots, series.csv, progress
// lines and the profile are the loop's. The instrument itself (presets, the helix of a traverse,
// the traverse records, the indices, the overload rules) is ft4/, which steps nothing.
//
// The blade is the mesh body named "blade". The Model is never changed: a phase sets the blade's
// drive in the State (State::drives): held still at a height, or on the helix of one traverse.
// Between phases the blade, clear of the bed, is placed directly at the next start height. The
// settle steps a second Model made once at the start, without cohesion unless fill.cohesion
// (only the pair parameters differ; a copy per phase is never made).
// The prepared bed (after settling, after the split) is written as a particle file and the run
// continues from that file, exactly as `--from-bed` does: a bed is positions, velocities and
// spins (contact history is not part of it), so starting from a saved bed is bit-identical to
// running straight through.
//
// Checkpoints (docs/reliability.md) are taken after a step inside a loop that advances time
// (settle, traverse, pause), never inside fill or split. The program position is (program step,
// loop number within it, iterations done) plus the values the program step computed from the
// state before that point (start heights, start time, blade angle: "memo"), so a resumed runner
// replays the step's control flow with the same values, skips the loops that had finished and
// enters the interrupted one at the saved iteration. The blade's drive is part of the State.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "config/config.h"
#include "io/checkpoint.h"
#include "model/model.h"
#include "run/progress.h"

namespace rheo {

struct ProgramRunOptions {
    std::string out_dir;
    bool quiet = false;
    bool from_bed = false;   // the particles come from a bed file: skip fill and settle
    std::uint64_t case_hash = 0;          // written into checkpoints
    const Checkpoint* resume = nullptr;   // continue from this checkpoint (kind "program")
    ProgressCallback on_progress;         // run/progress.h (RunOptions::on_progress)
};

// Runs the program; writes traverse CSVs, beds, series.csv and returns the summary entries
// (status in "status": "complete", "failed" or "interrupted"). Exit code in `exit_code`.
nlohmann::ordered_json run_program(const Config& config, const CompiledCase& compiled,
                                   const ProgramRunOptions& options, int& exit_code);

}  // namespace rheo
