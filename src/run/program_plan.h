// program_plan.h: the loops of time steps an FT4 program runs, in order, and how many steps each
// takes: the pre-flight check's bound of the whole program (run/preflight.cpp) and the progress
// lines' estimate of the time left in it (run/program_run.cpp). One place for both, so that the
// ETA of a program and the steps `validate` announces are counted the same way.
//
// A loop is what the program runner enters one at a time (ProgramRunner::enter_loop): settling,
// each blade traverse, each pause (program.pause after a traverse, or a "pause" step). Fill and
// split take no time steps. Settling ends when the bed is still, so its count is an upper bound
// (fill.settle_max_time), marked `bound`; so are the module steps' holds (program.hold.max_hold)
// and their rotations to a plateau or to failure (the largest angle over the rotation speed).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "config/config.h"

namespace rheo {

bool moves_blade(ProgramStepKind k);
// compress, consolidate, shear, wall_shear: the steps of the FT4 modules (run/module_steps.h).
bool is_module_step(ProgramStepKind k);

// One loop of a module step, in the runner's order: its label and its longest simulated time
// (`bound`: it may end earlier, when the bed height is steady, tau reaches its plateau or failure).
struct ModuleLoop {
    const char* label = "";
    double time = 0;   // [s]
    bool bound = false;
};
std::vector<ModuleLoop> module_loops(const ProgramConfig& p, const ProgramStepConfig& st);
int traverses_of(const ProgramStepConfig& st);  // blade traverses of one program step

struct ProgramLoop {
    std::size_t step = 0;  // index into program.steps
    int loop = 0;          // its number within the step (the runner's enter_loop order)
    double steps = 0;      // time steps it takes (settling: at most)
    bool bound = false;    // settling: `steps` is an upper bound
    bool traverse = false; // a blade traverse (else settling or a pause)
    double distance = 0;   // a traverse: the tip's travel along the axis [m]
    double axial_speed = 0;  // a traverse: tip speed x tan|helix angle| [m/s]
};

// The loops of c.program.steps. A traverse whose start or stop height is the bed's runs from or
// to `top` (tip height above the floor: the bed top + program.start_clearance). With
// `upper_bound`, such a traverse is counted from the floor to the highest of `top` and its fixed
// heights (the pre-flight bound, before the bed is known); else over |stop - start|.
std::vector<ProgramLoop> program_loops(const Config& c, double dt, double top, bool upper_bound);

}  // namespace rheo
