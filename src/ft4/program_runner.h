// program_runner.h: runs an FT4 test program (docs/ft4.md): fill, settle, conditioning, split,
// test traverses, pauses; records every traverse and computes the FT4 indices.
//
// The blade is the mesh body named "blade". For each phase the runner derives a Model whose
// blade motion is that phase's segment (the Model stays immutable within a phase). Between
// phases the blade, clear of the bed, is placed directly at the next start height.
// The prepared bed (after settling, after the split) is written as a particle file and the run
// continues from that file, exactly as `--from-bed` does: a bed is positions, velocities and
// spins (contact history is not part of it), so starting from a saved bed is bit-identical to
// running straight through.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "config/config.h"
#include "model/model.h"

namespace rheo {

struct ProgramRunOptions {
    std::string out_dir;
    bool quiet = false;
    bool from_bed = false;   // the particles come from a bed file: skip fill and settle
};

// Runs the program; writes traverse CSVs, beds, series.csv and returns the summary entries
// (status in "status": "complete", "failed" or "interrupted"). Exit code in `exit_code`.
nlohmann::ordered_json run_program(const Config& config, const CompiledCase& compiled,
                                   const ProgramRunOptions& options, int& exit_code);

}  // namespace rheo
