// progress.h: what a run says about how far it is and how long it has left: the progress lines
// on stderr (run/run_loop.cpp draws them) and the same report given to a caller's callback
// (RunOptions::on_progress; the Python package's `progress=`).
//
// Estimates (docs/outputs.md "Progress"): a phase (a segment of the run loop: a plain run's
// steps, settling, one traverse, a pause) takes the rest of its fraction at the rate it has
// run at since it started in this process; the whole run adds the phases still to come (their
// time steps from the program's plan, run/program_plan.h) at the wall time per step measured
// since the process started. Settling ends when the bed is still, somewhere before
// fill.settle_max_time, so an ETA that counts a settle is an upper bound ("ETA <= ...").
#pragma once

#include <cstdint>
#include <functional>
#include <string>

namespace rheo {

struct ProgressReport {
    std::string phase;             // the segment's label ("settle", "test", "conditioning-up", ...)
    double phase_fraction = 0;     // of the phase done, 0 to 1
    double phase_eta_s = -1;       // wall seconds left in the phase; -1: not known yet
    bool phase_eta_bound = false;  // the phase may end earlier (settling): at most phase_eta_s
    bool whole = false;            // the run has phases after this one (an FT4 program): run_* below
    double run_fraction = -1;      // of the run's time steps done (estimated), -1: not known
    double run_eta_s = -1;         // wall seconds left in the run; -1: not known yet
    bool run_eta_bound = false;    // an upper bound (a settle is counted)
    double time_s = 0;             // simulated time of the phase's state
    double elapsed_s = 0;          // wall seconds since the run started (this process)
    std::int64_t steps = 0;        // time steps of the run so far (with those before a resume)
    bool phase_done = false;       // the last report of the phase (at its end)
    std::string note;              // the run kind's part ("blade 12.34 mm", "step 100/5000")
};

using ProgressCallback = std::function<void(const ProgressReport&)>;

// "0 s", "42 s", "3 min 05 s", "2 h 07 min"; "?" for a negative (unknown) value.
std::string format_duration(double seconds);

// The progress line of a report, without a line end: with `bar`, a 30-character bar after the
// phase label (the terminal form, redrawn in place); without, the plain form (logs, one line
// every 10 s).
std::string progress_line(const ProgressReport& r, bool bar);

}  // namespace rheo
