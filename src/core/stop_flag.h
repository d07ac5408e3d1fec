// stop_flag.h: the process's cooperative stop request (SIGINT/SIGTERM, docs/reliability.md).
//
// The CLI's signal handler (app/main.cpp) sets g_stop_requested when g_stop_cooperative is set;
// the run loop (run/run_loop.h) reads it after every step and stops there with a checkpoint, and
// a study (study/) stops its cases. In core/ so that every layer may read it without depending
// on the run driver.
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
