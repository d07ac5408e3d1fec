// preflight.h: every check `rheodem run` makes before its first step, in one place, so that
// `rheodem validate` refuses exactly what `run` would refuse, and `run` refuses it before it writes
// anything (docs/outputs.md, "rheodem validate").
//
// Called on the compiled case by both commands (run/run_case.cpp). It checks what compile()
// cannot see alone: a plain run has steps to run; an FT4 program (docs/ft4.md) has steps, particles
// and a blade that fits the bore, blade speeds that can be meant (tip and axial speed at most 1 m/s
// unless checks.allow_fast_blade), settle times in order, step keys that belong to the step's kind,
// and every height that is fixed before the run (absolute tip heights against each other, the
// floor, the vessel rim and the split height; start_clearance against the rim) and a bounded
// number of time steps per phase. Heights that depend on the settled bed top are checked when the
// program gets there (run/program_run.cpp).
#pragma once

#include <cstdint>
#include <string>

#include "config/config.h"
#include "model/model.h"

namespace rheo {

struct Preflight {
    std::int64_t steps = 0;  // plain run: its time steps; program: an upper bound over all phases
    int traverses = 0;       // program: blade traverses
    std::string program;     // program: its steps by kind, e.g. "3 program steps: 1 fill, 1 settle, 1 test"
};

// Throws InputError naming the key, its value and what is allowed.
Preflight preflight(const Config& config, const CompiledCase& compiled);

}  // namespace rheo
