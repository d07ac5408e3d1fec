// stop_flag.h: the process's stop request (SIGINT/SIGTERM), read by every loop that must stop
// cleanly: the run drivers' step loops (run/, ft4/) and the study's dispatch (study/). The CLI's
// signal handler (app/main.cpp) writes them; nothing else does, except `run_case` and `rheodem
// study`, which switch on cooperative stopping once stopping cleanly is possible.
#pragma once

#include <atomic>

namespace rheo {

// Set by the CLI's signal handler; the run stops after the current step.
extern std::atomic<bool> g_stop_requested;

// Whether SIGINT/SIGTERM stop cleanly (the handler sets g_stop_requested and the step loop
// writes a checkpoint and marks the manifest "interrupted"): set by run_case once its run
// directory is locked, and by `rheodem study` while it runs. Before that (reading, compiling,
// placing particles, loading a checkpoint, validate) the handler ends the process at once with
// exit 130: nothing has been written that could look complete.
extern std::atomic<bool> g_stop_cooperative;

}  // namespace rheo
